// deploy/systemd/install.sh into a staging root (--root): the installed programs find their data
// files in /opt/gbc/share (endpoint QoS, the handle model) without --qos or --model, so a host needs
// no source tree; an installed `gbc handle` classifies the mug with the installed model.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command, its stdout and stderr into files of `dir`; returns the exit status.
int run(const std::string& command, const fs::path& dir) {
  const int status = std::system((command + " > '" + (dir / "out.txt").string() + "' 2> '" +
                                  (dir / "err.txt").string() + "'").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class StagedInstall : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gbc_install_test_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    root_ = dir_ / "root";
    ASSERT_EQ(run("'" GBC_DEPLOY_DIR "/systemd/install.sh' --root '" + root_.string() + "' --build-dir '" GBC_BUILD_DIR "'",
                  dir_),
              0)
        << read_text(dir_ / "err.txt");
    bin_ = root_ / "opt/gbc/bin";
    share_ = root_ / "opt/gbc/share";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_, root_, bin_, share_;
};

}  // namespace

TEST_F(StagedInstall, ProgramsDefaultToTheInstalledQosAndModel) {
  ASSERT_TRUE(fs::is_regular_file(share_ / "dds/qos.xml"));
  ASSERT_TRUE(fs::is_regular_file(share_ / "model/handle_model.yml"));
  // The defaults shown in the help are the ones used.
  ASSERT_EQ(run("'" + (bin_ / "gbc").string() + "' submit -h", dir_), 0) << read_text(dir_ / "err.txt");
  EXPECT_NE(read_text(dir_ / "out.txt").find((share_ / "dds/qos.xml").string()), std::string::npos)
      << read_text(dir_ / "out.txt");
  ASSERT_EQ(run("'" + (bin_ / "gbc").string() + "' handle -h", dir_), 0) << read_text(dir_ / "err.txt");
  EXPECT_NE(read_text(dir_ / "out.txt").find((share_ / "model/handle_model.yml").string()), std::string::npos)
      << read_text(dir_ / "out.txt");
  for (const char* service : {"gbc-segmenter", "gbc-fitter", "gbc-classifier", "gbc-planner"}) {
    ASSERT_EQ(run("'" + (bin_ / service).string() + "' -h", dir_), 0) << service << ": " << read_text(dir_ / "err.txt");
    EXPECT_NE(read_text(dir_ / "out.txt").find((share_ / "dds/qos.xml").string()), std::string::npos) << service;
  }
}

TEST_F(StagedInstall, InstalledGbcHandleClassifiesTheMugWithTheInstalledModel) {
  const std::string gbc = "'" + (bin_ / "gbc").string() + "'";
  const fs::path mug = dir_ / "mug.ply";
  ASSERT_EQ(run(gbc + " generate mug --out '" + mug.string() + "'", dir_), 0) << read_text(dir_ / "err.txt");
  // From another working directory, with no --model.
  ASSERT_EQ(run("cd / && " + gbc + " handle '" + mug.string() + "' --json", dir_), 0) << read_text(dir_ / "err.txt");
  const std::string out = read_text(dir_ / "out.txt");
  EXPECT_NE(out.find("\"handle\""), std::string::npos) << out;
}
