// The four services as separate processes grasp the synthetic mug, hammer and bottle, and their
// results (`gbc submit --json`) equal the in-process pipeline's (`gbc plan --json`) with the same
// seed: status, handle part, parts, contacts, quality, certificate; the handle axis direction to
// 1e-9 (the planner's axis comes through an Euler-angle round trip in PartModels).
//
// DDS domain 60 (tests/CMakeLists.txt); the only test of this executable.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline_client.h"
#include "service_processes.h"

namespace {

using gbc_test::fs::path;
using nlohmann::json;

// |a - b| <= tol * scale for every component, scale the larger norm of the two vectors.
::testing::AssertionResult near_vector(const json& a, const json& b, double tol, const std::string& what) {
  if (!a.is_array() || !b.is_array() || a.size() != b.size()) {
    return ::testing::AssertionFailure() << what << ": " << a.dump() << " vs " << b.dump();
  }
  double na = 0, nb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    na += a[i].get<double>() * a[i].get<double>();
    nb += b[i].get<double>() * b[i].get<double>();
  }
  const double scale = std::max({std::sqrt(na), std::sqrt(nb), 1e-300});
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::fabs(a[i].get<double>() - b[i].get<double>()) > tol * scale) {
      return ::testing::AssertionFailure() << what << ": " << a.dump(-1) << " vs " << b.dump(-1) << " (tolerance "
                                           << tol << " relative)";
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult near_number(const json& a, const json& b, double tol, const std::string& what) {
  if (a.is_null() || b.is_null()) {
    if (a == b) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << what << ": " << a.dump() << " vs " << b.dump();
  }
  const double x = a.get<double>(), y = b.get<double>();
  if (std::fabs(x - y) <= tol * std::max({std::fabs(x), std::fabs(y), 1e-300})) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << ": " << x << " vs " << y << " (tolerance " << tol << " relative)";
}

void expect_same_grasp(const json& distributed, const json& local, const std::string& object) {
  SCOPED_TRACE(object);
  const double tol = 1e-12;
  EXPECT_EQ(distributed["status"], local["status"]);
  EXPECT_EQ(distributed["reason"], local["reason"]);
  EXPECT_EQ(distributed["units"], local["units"]);
  EXPECT_EQ(distributed["fingers"], local["fingers"]);
  EXPECT_EQ(distributed["seed"], local["seed"]);
  EXPECT_TRUE(near_vector(distributed["center_of_mass"], local["center_of_mass"], tol, "center_of_mass"));

  // Handle and parts.
  ASSERT_TRUE(distributed["handle"].is_object()) << distributed.dump(1);
  ASSERT_TRUE(local["handle"].is_object()) << local.dump(1);
  EXPECT_EQ(distributed["handle"]["part"], local["handle"]["part"]);
  EXPECT_EQ(distributed["handle"]["shape"], local["handle"]["shape"]);
  EXPECT_EQ(distributed["handle"]["candidates"], local["handle"]["candidates"]);
  EXPECT_TRUE(near_number(distributed["handle"]["score"], local["handle"]["score"], tol, "handle score"));
  EXPECT_TRUE(near_vector(distributed["handle"]["axis"]["point"], local["handle"]["axis"]["point"], 1e-9, "axis point"));
  EXPECT_TRUE(near_vector(distributed["handle"]["axis"]["direction"], local["handle"]["axis"]["direction"], 1e-9,
                          "axis direction"));
  ASSERT_EQ(distributed["parts"].size(), local["parts"].size()) << distributed["parts"].dump() << local["parts"].dump();
  for (std::size_t i = 0; i < local["parts"].size(); ++i) {
    const json& d = distributed["parts"][i];
    const json& l = local["parts"][i];
    EXPECT_EQ(d["label"], l["label"]) << i;
    EXPECT_EQ(d["shape"], l["shape"]) << i;
    EXPECT_EQ(d["fit_status"], l["fit_status"]) << i;
    EXPECT_EQ(d["vertices"], l["vertices"]) << i;
    EXPECT_TRUE(near_number(d["score"], l["score"], tol, "part " + std::to_string(i) + " score"));
  }

  // Contacts.
  ASSERT_EQ(distributed["contacts"].size(), local["contacts"].size());
  ASSERT_FALSE(local["contacts"].empty());
  for (std::size_t i = 0; i < local["contacts"].size(); ++i) {
    const json& d = distributed["contacts"][i];
    const json& l = local["contacts"][i];
    const std::string c = "contact " + std::to_string(i);
    EXPECT_EQ(d["finger"], l["finger"]) << c;
    EXPECT_EQ(d["part"], l["part"]) << c;
    EXPECT_EQ(d["vertex"], l["vertex"]) << c;
    EXPECT_TRUE(near_vector(d["position"], l["position"], tol, c + " position"));
    EXPECT_TRUE(near_vector(d["normal"], l["normal"], tol, c + " normal"));
  }

  // Quality and certificate.
  EXPECT_TRUE(near_number(distributed["quality"], local["quality"], tol, "quality"));
  EXPECT_TRUE(near_number(distributed["basis_quality"], local["basis_quality"], tol, "basis_quality"));
  ASSERT_TRUE(distributed["certificate"].is_object()) << distributed.dump(1);
  ASSERT_TRUE(local["certificate"].is_object());
  const json& dc = distributed["certificate"];
  const json& lc = local["certificate"];
  EXPECT_EQ(dc["basis"], lc["basis"]);
  EXPECT_EQ(dc["gamma"], lc["gamma"]);
  EXPECT_EQ(dc["verified"], lc["verified"]);
  EXPECT_TRUE(dc["verified"].get<bool>());
  EXPECT_TRUE(near_vector(dc["coefficients"], lc["coefficients"], tol, "certificate coefficients"));
  EXPECT_TRUE(near_number(dc["max_coefficient"], lc["max_coefficient"], tol, "max_coefficient"));
  EXPECT_TRUE(near_number(dc["hadamard_ratio"], lc["hadamard_ratio"], tol, "hadamard_ratio"));

  // Provenance: the stages really ran in the services.
  EXPECT_EQ(distributed["trace"]["segment"], "segmenter-1");
  EXPECT_EQ(distributed["trace"]["fit"], "fitter-1");
  EXPECT_EQ(distributed["trace"]["classify"], "classifier-1");
  EXPECT_EQ(distributed["trace"]["plan"], "planner-1");
}

}  // namespace

TEST(ServicesPipeline, SeparateProcessesGraspLikeGbcPlan) {
  const path dir = path(GBC_TEST_BINARY_DIR) / ("equivalence_tmp_" + std::to_string(::getpid()));
  gbc_test::fs::remove_all(dir);
  gbc_test::fs::create_directories(dir);
  const std::vector<std::string> objects = {"mug", "hammer", "bottle"};

  // The in-process results first (before the services compete for the cores).
  std::vector<json> local;
  std::string files;
  for (const std::string& object : objects) {
    const path file = dir / (object + ".ply"), json_file = dir / (object + "_plan.json");
    ASSERT_EQ(gbc_test::run_gbc("generate " + object + " --out '" + file.string() + "'", dir / "out.txt", dir / "err.txt"), 0)
        << gbc_test::read_text(dir / "err.txt");
    const int plan = gbc_test::run_gbc("plan '" + file.string() + "' --seed 1 --json '" + json_file.string() + "'",
                                       dir / (object + "_plan.out"), dir / (object + "_plan.err"));
    ASSERT_EQ(plan, 0) << gbc_test::read_text(dir / (object + "_plan.err"));
    local.push_back(json::parse(gbc_test::read_text(json_file)));
    files += " '" + file.string() + "'";
  }

  gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "equivalence");
  for (const char* stage : {"segmenter", "fitter", "classifier", "planner"}) pipeline.start(stage, std::string(stage) + "-1");
  ASSERT_TRUE(pipeline.wait_accepting({"segmenter-1", "fitter-1", "classifier-1", "planner-1"}));

  const auto t = gbc_test::Clock::now();
  const int submit = gbc_test::run_gbc("submit" + files + " --domain " + std::to_string(GBC_TEST_DOMAIN) +
                                           " --seed 1 --timeout 90 --json",
                                       dir / "submit.json", dir / "submit.err");
  const double seconds = std::chrono::duration<double>(gbc_test::Clock::now() - t).count();
  std::cerr << "gbc submit of " << objects.size() << " objects: " << seconds << " s\n";
  ASSERT_EQ(submit, 0) << gbc_test::read_text(dir / "submit.err") << gbc_test::read_text(dir / "submit.json");
  const json distributed = json::parse(gbc_test::read_text(dir / "submit.json"));
  ASSERT_TRUE(distributed.is_array());
  ASSERT_EQ(distributed.size(), objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    EXPECT_EQ(distributed[i]["file"], local[i]["file"]);
    expect_same_grasp(distributed[i], local[i], objects[i]);
  }

  const auto ended = pipeline.stop_all();
  for (const auto& [instance, how] : ended) EXPECT_EQ(how, "exit 0") << instance << " did not stop cleanly on SIGTERM";
  if (!::testing::Test::HasFailure()) gbc_test::fs::remove_all(dir);
}
