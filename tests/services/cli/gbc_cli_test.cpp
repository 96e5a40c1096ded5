// Runs the gbc executable as a user would and checks statuses, messages and JSON.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct CommandOutput {
  int status = -1;
  std::string out, err;
};

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class GbcCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(GBC_TEST_BINARY_DIR) /
           ("gbc_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `gbc ARGS` (ARGS already shell-quoted) and collects its status and output.
  CommandOutput gbc(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = std::string("'") + GBC_CLI_PATH + "' " + args + " >'" +
                                out.string() + "' 2>'" + err.string() + "'";
    const int raw = std::system(command.c_str());
    CommandOutput result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    result.out = read_file(out);
    result.err = read_file(err);
    return result;
  }

  fs::path dir_;
};

TEST_F(GbcCli, HelpListsCommandsAndExitsZero) {
  const CommandOutput help = gbc("-h");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("inspect"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("generate"), std::string::npos) << help.out;
  const CommandOutput inspect_help = gbc("inspect -h");
  EXPECT_EQ(inspect_help.status, 0);
  EXPECT_NE(inspect_help.out.find("usage: gbc inspect FILE"), std::string::npos) << inspect_help.out;
  EXPECT_NE(inspect_help.out.find("header-counts-exceed-file"), std::string::npos)
      << "the help lists every refusal status";
}

TEST_F(GbcCli, UsageErrorsExitTwo) {
  EXPECT_EQ(gbc("").status, 2);
  const CommandOutput unknown = gbc("frobnicate");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("unknown command 'frobnicate'"), std::string::npos) << unknown.err;
  const CommandOutput missing = gbc("inspect");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("expected 1 argument(s), got 0"), std::string::npos) << missing.err;
  const CommandOutput bad_units = gbc("inspect x.ply --units furlong");
  EXPECT_EQ(bad_units.status, 2);
  EXPECT_NE(bad_units.err.find("furlong"), std::string::npos) << bad_units.err;
  const CommandOutput bad_count = gbc("inspect x.ply --max-vertices lots");
  EXPECT_EQ(bad_count.status, 2);
  EXPECT_NE(bad_count.err.find("--max-vertices needs a whole number, got 'lots'"),
            std::string::npos)
      << bad_count.err;
  const CommandOutput unknown_object = gbc("generate teapot --out t.ply");
  EXPECT_EQ(unknown_object.status, 2);
  EXPECT_NE(unknown_object.err.find("teapot"), std::string::npos) << unknown_object.err;
}

TEST_F(GbcCli, GeneratedMugInspectsAsOneWatertightSolid) {
  const std::string mug = (dir_ / "mug.ply").string();
  const CommandOutput generated = gbc("generate mug --out '" + mug + "'");
  ASSERT_EQ(generated.status, 0) << generated.err;
  EXPECT_NE(generated.out.find("handle"), std::string::npos) << generated.out;

  const CommandOutput inspected = gbc("inspect '" + mug + "' --units m --json");
  ASSERT_EQ(inspected.status, 0) << inspected.err;
  const nlohmann::json report = nlohmann::json::parse(inspected.out);
  for (const char* key : {"vertices", "faces", "components", "boundary_edges", "non_manifold_edges",
                          "watertight", "area", "volume", "centroid", "bbox_min", "bbox_max",
                          "units"}) {
    EXPECT_TRUE(report.contains(key)) << key;
  }
  EXPECT_EQ(report["components"], 1);
  EXPECT_EQ(report["boundary_edges"], 0);
  EXPECT_EQ(report["non_manifold_edges"], 0);
  EXPECT_TRUE(report["watertight"].get<bool>());
  EXPECT_GT(report["volume"].get<double>(), 0.0);
  EXPECT_EQ(report["units"], "m");
  EXPECT_EQ(report["centroid"].size(), 3u);
}

// An assembly of two interpenetrating cubes (two closed bodies): inspect says how much of the
// surface lies inside the other body; a single body says nothing of the kind.
TEST_F(GbcCli, InspectCountsSurfaceInsideAnotherBody) {
  const std::string cubes = (dir_ / "cubes.obj").string();
  {
    std::ofstream obj(cubes);
    const char* faces = "1 3 2\n1 4 3\n5 6 7\n5 7 8\n1 2 6\n1 6 5\n2 3 7\n2 7 6\n3 4 8\n3 8 7\n4 1 5\n4 5 8\n";
    for (const double o : {0.0, 0.5}) {
      for (const char* corner : {"0 0 0", "1 0 0", "1 1 0", "0 1 0", "0 0 1", "1 0 1", "1 1 1", "0 1 1"}) {
        std::istringstream c(corner);
        double x, y, z;
        c >> x >> y >> z;
        obj << "v " << x + o << " " << y + o * 0.9 << " " << z + o * 0.8 << "\n";
      }
    }
    for (const int base : {0, 8}) {
      std::istringstream again(faces);
      int a, b, c;
      while (again >> a >> b >> c) obj << "f " << a + base << " " << b + base << " " << c + base << "\n";
    }
  }
  const CommandOutput inspected = gbc("inspect '" + cubes + "' --units m");
  ASSERT_EQ(inspected.status, 0) << inspected.err;
  EXPECT_NE(inspected.out.find("2 component(s)"), std::string::npos) << inspected.out;
  EXPECT_NE(inspected.out.find("bodies       2 of 2 component(s) closed; "), std::string::npos) << inspected.out;
  // Each cube has one corner inside the other and parts of three faces.
  EXPECT_NE(inspected.out.find("and 2 vertices inside another closed body"), std::string::npos) << inspected.out;
  EXPECT_EQ(inspected.out.find("; 0 faces"), std::string::npos) << inspected.out;

  const std::string mug = (dir_ / "mug.ply").string();
  ASSERT_EQ(gbc("generate mug --out '" + mug + "'").status, 0);
  const CommandOutput one = gbc("inspect '" + mug + "' --units m");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out.find("inside another closed body"), std::string::npos) << one.out;
}

TEST_F(GbcCli, MillimetreOutputIsReadBackInMetres) {
  const std::string metres = (dir_ / "m.ply").string(), millimetres = (dir_ / "mm.ply").string();
  ASSERT_EQ(gbc("generate bottle --out '" + metres + "'").status, 0);
  ASSERT_EQ(gbc("generate bottle --units mm --ascii --out '" + millimetres + "'").status, 0);
  const nlohmann::json a = nlohmann::json::parse(gbc("inspect '" + metres + "' --json").out);
  const nlohmann::json b = nlohmann::json::parse(gbc("inspect '" + millimetres + "' --json").out);
  EXPECT_EQ(a["units"], "m");
  EXPECT_EQ(b["units"], "mm") << "auto reads a bottle-sized object in file units > 5 as mm";
  EXPECT_NEAR(a["volume"].get<double>(), b["volume"].get<double>(),
              1e-4 * a["volume"].get<double>());
}

TEST_F(GbcCli, RefusedFileExitsWithItsCauseAndNamesTheFile) {
  const fs::path empty = dir_ / "empty.obj";
  std::ofstream(empty).close();
  const CommandOutput result = gbc("inspect '" + empty.string() + "'");
  EXPECT_EQ(result.status, 12) << "kEmptyFile";
  EXPECT_NE(result.err.find(empty.string()), std::string::npos) << result.err;
  EXPECT_EQ(result.out, "");

  const CommandOutput missing = gbc("inspect '" + (dir_ / "absent.ply").string() + "'");
  EXPECT_EQ(missing.status, 10) << "kFileNotFound";
}

TEST_F(GbcCli, InspectsEveryWorkshopTool) {
  const fs::path tools = fs::path(GBC_SHARED_DIR) / "data" / "workshop-tools";
  if (!fs::is_directory(tools)) GTEST_SKIP() << "no " << tools;
  int inspected = 0;
  for (const auto& entry : fs::directory_iterator(tools)) {
    const fs::path mesh = entry.path() / "mesh.ply";
    if (!fs::exists(mesh)) continue;
    const CommandOutput result = gbc("inspect '" + mesh.string() + "' --json");
    ASSERT_EQ(result.status, 0) << mesh << ": " << result.err;
    const nlohmann::json report = nlohmann::json::parse(result.out);
    EXPECT_EQ(report["units"], "mm") << mesh;
    EXPECT_TRUE(report["watertight"].is_boolean()) << mesh;
    EXPECT_GT(report["faces"].get<int>(), 100) << mesh;
    ++inspected;
  }
  EXPECT_EQ(inspected, 6);
}

}  // namespace
