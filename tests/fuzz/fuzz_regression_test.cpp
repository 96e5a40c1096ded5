// Replays every kept fuzz input through the fuzz targets' entry points (fuzz_entry_points.h), in
// every build, with or without clang: tests/fuzz/regressions/<target>/ holds the inputs that once
// crashed or broke an invariant, named "<expected outcome>-<what it was>" ("refused-..." or
// "accepted-..."); tests/fuzz/corpus/<target>/ holds the seeds, all of which must be accepted.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_entry_points.h"

namespace gbc::fuzz {

// Test names and failure messages show the target's name.
void PrintTo(Target target, std::ostream* os) { *os << target_name(target); }

namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = GBC_FUZZ_SOURCE_DIR;

std::vector<std::uint8_t> read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Regular files of a directory, sorted (none if it does not exist).
std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Outcome run_file(Target target, const fs::path& file) {
  const std::vector<std::uint8_t> bytes = read_bytes(file);
  return run_input(target, bytes.data(), bytes.size());
}

class FuzzRegression : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzRegression, KeptInputsGiveTheirExpectedOutcome) {
  const Target target = GetParam();
  for (const fs::path& file : files_in(kFuzzDir / "regressions" / target_name(target))) {
    const std::string name = file.filename().string();
    const bool refused = name.rfind("refused-", 0) == 0;
    ASSERT_TRUE(refused || name.rfind("accepted-", 0) == 0)
        << file << ": a regression input's name starts with its expected outcome, refused- or accepted-";
    Outcome outcome = Outcome::kAccepted;
    ASSERT_NO_THROW(outcome = run_file(target, file)) << file;
    EXPECT_EQ(to_string(outcome), std::string(refused ? "refused" : "accepted")) << file;
  }
}

TEST_P(FuzzRegression, EverySeedIsAccepted) {
  const Target target = GetParam();
  const std::vector<fs::path> seeds = files_in(kFuzzDir / "corpus" / target_name(target));
  EXPECT_FALSE(seeds.empty()) << "no seed in tests/fuzz/corpus/" << target_name(target)
                              << " (regenerate with make_fuzz_corpus)";
  for (const fs::path& file : seeds) {
    Outcome outcome = Outcome::kRefused;
    ASSERT_NO_THROW(outcome = run_file(target, file)) << file;
    EXPECT_EQ(to_string(outcome), std::string("accepted")) << file;
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzRegression, ::testing::ValuesIn(all_targets()),
                         [](const ::testing::TestParamInfo<Target>& p) { return std::string(target_name(p.param)); });

TEST(FuzzTargets, RefuseEmptyAndOneByteInputs) {
  const std::uint8_t byte = 0;
  for (Target target : all_targets()) {
    EXPECT_EQ(run_input(target, nullptr, 0), Outcome::kRefused) << target_name(target);
    EXPECT_EQ(run_input(target, &byte, 1), Outcome::kRefused) << target_name(target);
  }
}

TEST(FuzzTargets, NamesRoundTripAndUnknownNamesAreRefused) {
  for (Target target : all_targets()) EXPECT_EQ(target_from_name(target_name(target)), target);
  try {
    target_from_name("mesh_fbx");
    FAIL() << "mesh_fbx was taken for a target";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown fuzz target 'mesh_fbx'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gbc::fuzz
