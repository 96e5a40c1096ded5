// One configuration file for every stage: absent sections keep the defaults, the documented
// defaults file (common/config/gbc_defaults.yaml) is exactly the default options and lists
// every key, describe() reads back as the same options, and errors name the file, the key and
// the value.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "config/stage_config.h"
#include "options_equal.h"

namespace gbc {
namespace {

namespace fs = std::filesystem;
using test::expect_equal;
using test::invalid_argument_message;

const std::string kDefaultsFile = std::string(GBC_SOURCE_DIR) + "/common/config/gbc_defaults.yaml";

// A fresh directory for this test's files.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(GBC_TEST_BINARY_DIR) / "stage_config_test_files" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

// Dotted path of every leaf key of a YAML map ("planner.wrenches.mu") with its text.
void collect_keys(const YAML::Node& node, const std::string& prefix, std::map<std::string, std::string>& keys) {
  for (const auto& kv : node) {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      collect_keys(kv.second, key + ".", keys);
    } else {
      keys[key] = kv.second.as<std::string>();
    }
  }
}

TEST(StageConfigYaml, AbsentSectionsKeepDefaults) {
  const StageConfig defaults;
  expect_equal(parse_stage_config(""), defaults);
  expect_equal(parse_stage_config("# nothing but a comment\n"), defaults);
  expect_equal(parse_stage_config("segmenter:\nfitter:\nclassifier:\nplanner:\n"), defaults);
  expect_equal(parse_stage_config("segmenter: {}\nfitter: {}\nclassifier: {}\nplanner: {}\n"), defaults);
  StageConfig expected;
  expected.fitter.seed = 7;
  expect_equal(parse_stage_config("fitter: {seed: 7}"), expected);
  const fs::path dir = scratch("empty");
  write_file(dir / "gbc.yaml", "");
  expect_equal(load_stage_config((dir / "gbc.yaml").string()), defaults);
}

TEST(StageConfigYaml, DefaultsFileGivesTheDefaultStructs) {
  const StageConfig loaded = load_stage_config(kDefaultsFile);
  const StageConfig defaults;
  expect_equal(loaded.segmenter.chen, defaults.segmenter.chen);
  expect_equal(loaded.segmenter.zhang, defaults.segmenter.zhang);
  expect_equal(loaded.segmenter, defaults.segmenter);
  expect_equal(loaded.fitter, defaults.fitter);
  EXPECT_EQ(loaded.classifier.model, defaults.classifier.model);
  expect_equal(loaded.planner.options.planner, defaults.planner.options.planner);
  expect_equal(loaded.planner, defaults.planner);
  expect_equal(loaded, defaults);
}

TEST(StageConfigYaml, DefaultsFileListsEveryKey) {
  // Every key the loaders know (= every key describe writes) is documented in the file, and the
  // file holds no other: a field added to a loader must be added there with its comment.
  // The values are written as describe() writes them (2000, not 2e3), so the two read alike.
  std::map<std::string, std::string> documented, known;
  collect_keys(YAML::LoadFile(kDefaultsFile), "", documented);
  collect_keys(YAML::Load(describe(StageConfig{})), "", known);
  EXPECT_EQ(documented, known);
  EXPECT_GT(known.size(), 70u);
  // One comment per key: every line with a key carries one.
  std::ifstream in(kDefaultsFile);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    ++lines;
    EXPECT_NE(line.find(" # "), std::string::npos) << "no comment on: " << line;
  }
  EXPECT_GT(lines, 70);
}

TEST(StageConfigYaml, DescribeReadsBackAsTheSameOptions) {
  expect_equal(parse_stage_config(describe(StageConfig{})), StageConfig{});
  StageConfig c;
  c.segmenter.method = SegmentationMethod::kZhang;
  c.segmenter.chen.patch_stop_coherence = 0.123456789012345678;
  c.segmenter.zhang.boundary_dilation = 3;
  c.fitter.loss = RobustLoss::kHuber;
  c.fitter.min_absolute_gain = 1.0 / 3.0;
  c.classifier.model = "/models/handle.yml";
  c.planner.torque_length_auto = false;
  c.planner.options.planner.wrenches.torque_length = 0.2;
  c.planner.options.planner.method = ForceClosureMethod::kClassic;
  c.planner.options.planner.time_budget_ms = -1.0;
  c.planner.options.check.negativity = 1e-12;
  const std::string text = describe(c);
  EXPECT_NE(text.find("method: zhang"), std::string::npos) << text;
  EXPECT_NE(text.find("torque_length: 0.2"), std::string::npos) << text;
  EXPECT_NE(text.find("time_budget_ms: -1\n"), std::string::npos) << text;
  expect_equal(parse_stage_config(text), c);
}

TEST(StageConfigYaml, MissingFileThrowsRuntimeErrorNamingThePath) {
  const std::string path = (scratch("missing") / "absent.yaml").string();
  try {
    load_stage_config(path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "config " + path + ": no such file");
  }
  EXPECT_THROW(load_stage_config(scratch("directory").string()), std::runtime_error);
}

TEST(StageConfigYaml, ErrorsNameTheFileTheKeyAndTheValue) {
  const fs::path dir = scratch("errors");
  const std::string path = (dir / "gbc.yaml").string();
  write_file(path, "planner:\n  wrenches:\n    mu: lots\n");
  EXPECT_EQ(invalid_argument_message([&] { load_stage_config(path); }),
            "config " + path + ": planner.wrenches.mu must be a finite number > 0, got lots");
  write_file(path, "segmentr:\n  method: zhang\n");
  EXPECT_EQ(invalid_argument_message([&] { load_stage_config(path); }),
            "config " + path + ": unknown key 'segmentr' at the top level; valid keys: segmenter, fitter, "
            "classifier, planner");
  EXPECT_EQ(invalid_argument_message([] { parse_stage_config("classifier: {modle: x}"); }),
            "config <string>: unknown key 'modle' in section classifier; valid keys: model");
  EXPECT_EQ(invalid_argument_message([] { parse_stage_config("- segmenter"); }),
            "config <string>: the document must be a map of `key: value` options, got [segmenter]");
  EXPECT_EQ(invalid_argument_message([] { parse_stage_config("planner:\n  hull:\n    - a: 1\n      b: [2]\n"); }),
            "config <string>: planner.hull must be a map of `key: value` options, got [{a: 1, b: [2]}]");
  const std::string malformed = invalid_argument_message([] { parse_stage_config("planner: {fingers: [4"); });
  EXPECT_EQ(malformed.rfind("config <string>: not valid YAML: ", 0), 0u) << malformed;
}

TEST(StageConfigYaml, RelativePathsAreRelativeToTheFile) {
  const fs::path dir = scratch("relative");
  fs::create_directories(dir / "hands");
  fs::copy_file(std::string(GBC_SOURCE_DIR) + "/deploy/hands/human5.yaml", dir / "hands" / "human5.yaml");
  write_file(dir / "gbc.yaml", "classifier:\n  model: models/handle.yml\nplanner:\n  hand: hands/human5.yaml\n");
  const StageConfig c = load_stage_config((dir / "gbc.yaml").string());
  EXPECT_EQ(c.classifier.model, (dir / "models" / "handle.yml").string());
  EXPECT_EQ(c.planner.hand_path, (dir / "hands" / "human5.yaml").string());
  ASSERT_TRUE(c.planner.options.hand.has_value());
  EXPECT_EQ(c.planner.options.planner.fingers, static_cast<int>(c.planner.options.hand->fingers.size()));
  // The dump names the resolved files, so it reads the same from anywhere.
  expect_equal(parse_stage_config(describe(c), "/elsewhere"), c);
}

}  // namespace
}  // namespace gbc
