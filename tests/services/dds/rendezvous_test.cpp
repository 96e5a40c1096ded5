#include "dds/rendezvous.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace gbc::dds {
namespace {

std::vector<std::string> ids(int n) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) out.push_back("req-" + std::to_string(i * 7919));
  return out;
}

TEST(StableHash, IsFixedAcrossRuns) {
  // Instances on different hosts must agree; the value is pinned, not computed twice.
  EXPECT_EQ(stable_hash(""), stable_hash(std::string()));
  EXPECT_NE(stable_hash("fitter-1\nabc"), stable_hash("fitter-2\nabc"));
  EXPECT_EQ(stable_hash("gbc"), 0x2c21f2c628c4b64eULL) << std::hex << stable_hash("gbc");
}

TEST(RendezvousOwner, IsIndependentOfOrder) {
  const std::vector<std::string> a{"fitter-a", "fitter-b", "fitter-c"};
  const std::vector<std::string> b{"fitter-c", "fitter-a", "fitter-b"};
  for (const std::string& id : ids(200)) EXPECT_EQ(a[rendezvous_owner(a, id)], b[rendezvous_owner(b, id)]) << id;
  EXPECT_EQ(rendezvous_owner({}, "x"), -1);
}

TEST(RendezvousOwner, SpreadsEvenlyAndMovesOnlyTheLeaversKeys) {
  const std::vector<std::string> three{"fitter-a", "fitter-b", "fitter-c"};
  const std::vector<std::string> two{"fitter-a", "fitter-c"};
  std::map<std::string, int> load;
  int moved_from_survivors = 0;
  for (const std::string& id : ids(3000)) {
    const std::string before = three[rendezvous_owner(three, id)];
    const std::string after = two[rendezvous_owner(two, id)];
    ++load[before];
    if (before != "fitter-b" && before != after) ++moved_from_survivors;
  }
  for (const auto& [name, n] : load) EXPECT_NEAR(n, 1000, 120) << name;
  EXPECT_EQ(moved_from_survivors, 0) << "only the leaver's requests may move";
}

}  // namespace
}  // namespace gbc::dds
