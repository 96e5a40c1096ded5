#include "dds/installed_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using gbc::dds::installed_file;

namespace {

// A scratch installation prefix, removed afterwards.
class Prefix {
 public:
  Prefix() : root_(fs::temp_directory_path() / ("gbc_installed_file_" + std::to_string(getpid()))) {
    fs::remove_all(root_);
    fs::create_directories(root_ / "bin");
  }
  ~Prefix() { fs::remove_all(root_); }
  const fs::path& root() const { return root_; }
  void add(const std::string& relative) const {
    fs::create_directories((root_ / "share" / relative).parent_path());
    std::ofstream(root_ / "share" / relative) << "x";
  }

 private:
  fs::path root_;
};

}  // namespace

TEST(InstalledFile, PrefersTheShareDirectoryBesideBin) {
  const Prefix prefix;
  prefix.add("dds/qos.xml");
  const std::string exe = (prefix.root() / "bin" / "gbc").string();
  EXPECT_EQ(installed_file("dds/qos.xml", "/src/deploy/dds/qos.xml", exe),
            (prefix.root() / "share" / "dds" / "qos.xml").string());
}

TEST(InstalledFile, FallsBackToTheBuildTreeCopy) {
  const Prefix prefix;
  prefix.add("dds/qos.xml");
  const std::string exe = (prefix.root() / "bin" / "gbc").string();
  // Not installed there.
  EXPECT_EQ(installed_file("model/handle_model.yml", "/src/model.yml", exe), "/src/model.yml");
  // Not run from a bin/ directory (a build tree: build/services/cli/gbc).
  EXPECT_EQ(installed_file("dds/qos.xml", "/src/qos.xml", (prefix.root() / "services" / "gbc").string()),
            "/src/qos.xml");
  EXPECT_EQ(installed_file("dds/qos.xml", "/src/qos.xml", ""), "/src/qos.xml");
}

TEST(InstalledFile, ATestBinaryInTheBuildTreeGetsTheSourceTreeFiles) {
  EXPECT_EQ(gbc::dds::default_qos_file(), GBC_DEFAULT_QOS_FILE);
  EXPECT_EQ(gbc::dds::default_handle_model(), GBC_DEFAULT_HANDLE_MODEL);
}
