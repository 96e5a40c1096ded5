// Planner options from YAML: documented defaults for absent fields (torque length auto, no
// hand), every field read, the hand file resolved against the configuration's directory, and
// errors that name the key, the section and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "config/plan_options_yaml.h"
#include "options_equal.h"

namespace gbc {
namespace {

using test::expect_equal;
using test::invalid_argument_message;

const std::string kDeployDir = std::string(GBC_SOURCE_DIR) + "/deploy";

std::string load_error(const std::string& yaml, const std::string& dir = "") {
  return invalid_argument_message([&] { load_plan_options(YAML::Load(yaml), dir); });
}

TEST(PlanOptionsYaml, AbsentFieldsKeepDefaults) {
  const PlannerConfig defaults;
  EXPECT_TRUE(defaults.torque_length_auto);
  EXPECT_FALSE(defaults.options.hand.has_value());
  const YAML::Node root = YAML::Load("{}");
  const YAML::Node& const_root = root;
  expect_equal(load_plan_options(const_root["planner"], ""), defaults);
  expect_equal(load_plan_options(YAML::Node(), ""), defaults);
  expect_equal(load_plan_options(YAML::Load("{}"), ""), defaults);
  expect_equal(load_plan_options(YAML::Load("wrenches:\nnew_test: {basis: }\nhull: {}\ncheck:\nhand: \"\"\n"), ""),
               defaults);
  PlannerConfig expected;
  expected.options.planner.wrenches.mu = 0.3;
  expect_equal(load_plan_options(YAML::Load("wrenches: {mu: 0.3}"), ""), expected);
}

TEST(PlanOptionsYaml, ReadsEveryField) {
  const PlannerConfig c = load_plan_options(YAML::Load(R"(
fingers: 5
wrenches: {mu: 0.8, edges: 6, torque_length: 0.25}
method: classic
new_test:
  nth_wrenches: normal_and_edges
  best_basis_only: true
  tolerance: 1e-5
  basis: {min_hadamard_ratio: 1e-4, max_bases: 10, measure: simplex_volume}
hull: {rank_tolerance: 1e-8, tolerance: 1e-7}
quality_threshold: 0.01
quality_quantile: 0.75
quantile_samples: 50
closed_form_quality: false
force_cone_screen: false
redraw_closed_first: false
alpha: 0.5
nmax: 20
best_of: 3
min_spacing: 0.015
alignment_tolerance: 0.1
max_nth_tests: 5000000000
max_first_draws: 1000
time_budget_ms: .inf
seed: 18446744073709551615
compute_quality: false
approach_directions: 4
min_reachable: 2
surface_samples: 300
check: {min_hadamard_ratio: 1e-8, negativity: 1e-7, coefficient_tolerance: 1e-5}
)"),
                                            "");
  PlannerConfig e;
  GraspPlannerOptions& p = e.options.planner;
  p.fingers = 5;
  p.wrenches.mu = 0.8;
  p.wrenches.edges = 6;
  p.wrenches.torque_length = 0.25;
  e.torque_length_auto = false;
  p.method = ForceClosureMethod::kClassic;
  p.new_test.nth_wrenches = NthFingerWrenches::kNormalAndEdges;
  p.new_test.best_basis_only = true;
  p.new_test.tolerance = 1e-5;
  p.new_test.basis.min_hadamard_ratio = 1e-4;
  p.new_test.basis.max_bases = 10;
  p.new_test.basis.measure = BasisQuality::kSimplexVolume;
  p.hull.rank_tolerance = 1e-8;
  p.hull.tolerance = 1e-7;
  p.quality_threshold = 0.01;
  p.quality_quantile = 0.75;
  p.quantile_samples = 50;
  p.closed_form_quality = false;
  p.force_cone_screen = false;
  p.redraw_closed_first = false;
  p.alpha = 0.5;
  p.nmax = 20;
  p.best_of = 3;
  p.min_spacing = 0.015;
  p.alignment_tolerance = 0.1;
  p.max_nth_tests = 5000000000LL;
  p.max_first_draws = 1000;
  p.time_budget_ms = INFINITY;
  p.seed = 18446744073709551615ULL;
  p.compute_quality = false;
  e.options.approach_directions = 4;
  e.options.min_reachable = 2;
  e.options.surface_samples = 300;
  e.options.check.min_hadamard_ratio = 1e-8;
  e.options.check.negativity = 1e-7;
  e.options.check.coefficient_tolerance = 1e-5;
  expect_equal(c, e);
  expect_equal(load_plan_options(plan_options_to_yaml(c), ""), c);
}

TEST(PlanOptionsYaml, TorqueLengthAutoIsAFlagResolvedPerObject) {
  PlannerConfig c = load_plan_options(YAML::Load("wrenches: {torque_length: auto}"), "");
  EXPECT_TRUE(c.torque_length_auto);
  EXPECT_EQ(c.options.planner.wrenches.torque_length, 0.0);
  Eigen::MatrixXd box(2, 3);
  box << 0, 0, 0, 0.3, 0.4, 1.2;  // diagonal 1.3
  EXPECT_DOUBLE_EQ(resolve_plan_options(c, box).planner.wrenches.torque_length, 1.3);
  EXPECT_EQ(resolve_plan_options(c, Eigen::MatrixXd(0, 3)).planner.wrenches.torque_length, 0.0);
  c = load_plan_options(YAML::Load("wrenches: {torque_length: 0}"), "");
  EXPECT_FALSE(c.torque_length_auto);
  EXPECT_EQ(resolve_plan_options(c, box).planner.wrenches.torque_length, 0.0);
  EXPECT_EQ(plan_options_to_yaml(c)["wrenches"]["torque_length"].as<std::string>(), "0");
  EXPECT_EQ(plan_options_to_yaml(PlannerConfig{})["wrenches"]["torque_length"].as<std::string>(), "auto");
  EXPECT_EQ(load_error("wrenches: {torque_length: big}"),
            "planner.wrenches.torque_length must be auto or a finite number >= 0, got big");
  EXPECT_EQ(load_error("wrenches: {torque_length: -1}"),
            "planner.wrenches.torque_length must be auto or a finite number >= 0, got -1");
  EXPECT_THROW(resolve_plan_options(c, Eigen::MatrixXd(2, 2)), std::invalid_argument);
}

TEST(PlanOptionsYaml, HandPathIsRelativeToTheConfigDirectory) {
  const PlannerConfig c = load_plan_options(YAML::Load("hand: hands/dlr4.yaml"), kDeployDir);
  EXPECT_EQ(c.hand_path, kDeployDir + "/hands/dlr4.yaml");
  ASSERT_TRUE(c.options.hand.has_value());
  const HandModel hand = load_hand_model(kDeployDir + "/hands/dlr4.yaml");
  EXPECT_EQ(c.options.hand->name, hand.name);
  EXPECT_EQ(c.options.planner.fingers, static_cast<int>(hand.fingers.size()));
  // Absolute paths are kept; the dump names the resolved file and reads back the same.
  expect_equal(load_plan_options(YAML::Load("hand: " + c.hand_path), "/elsewhere"), c);
  expect_equal(load_plan_options(plan_options_to_yaml(c), "/elsewhere"), c);
  // A finger count that agrees with the hand is accepted, one that does not is refused.
  const std::string agree = "fingers: " + std::to_string(hand.fingers.size()) + "\nhand: hands/dlr4.yaml";
  expect_equal(load_plan_options(YAML::Load(agree), kDeployDir), c);
  EXPECT_EQ(load_error("fingers: 6\nhand: hands/dlr4.yaml", kDeployDir),
            "planner.fingers is 6 but the hand '" + hand.name + "' (" + kDeployDir + "/hands/dlr4.yaml) has " +
                std::to_string(hand.fingers.size()) + " fingers (leave fingers out with a hand)");
}

TEST(PlanOptionsYaml, BadHandFileIsNamed) {
  EXPECT_EQ(load_error("hand: nope.yaml", "/nowhere"),
            "planner.hand: hand model /nowhere/nope.yaml: cannot read the file");
  EXPECT_EQ(load_error("hand: [a, b]"), "planner.hand must be a file path, got [a, b]");
}

TEST(PlanOptionsYaml, UnknownKeyNamesKeySectionAndValidKeys) {
  // part and finger_candidates are the pipeline's, not the file's.
  const std::string part = load_error("part: 3");
  EXPECT_EQ(part.rfind("unknown key 'part' in section planner; valid keys: fingers, wrenches, method, new_test, hull, ", 0),
            0u)
      << part;
  EXPECT_NE(part.find("compute_quality, hand, approach_directions, min_reachable, surface_samples, check"), std::string::npos)
      << part;
  EXPECT_EQ(load_error("finger_candidates: []").rfind("unknown key 'finger_candidates' in section planner;", 0), 0u);
  EXPECT_EQ(load_error("wrenches: {m: 0.5}"),
            "unknown key 'm' in section planner.wrenches; valid keys: mu, edges, torque_length");
  EXPECT_EQ(load_error("new_test: {basis: {measures: simplex_volume}}"),
            "unknown key 'measures' in section planner.new_test.basis; valid keys: min_hadamard_ratio, max_bases, "
            "measure");
  EXPECT_EQ(load_error("check: {tolerance: 1}"),
            "unknown key 'tolerance' in section planner.check; valid keys: min_hadamard_ratio, negativity, "
            "coefficient_tolerance");
}

TEST(PlanOptionsYaml, WrongTypeOrRangeNamesKeyAndValue) {
  EXPECT_EQ(load_error("fingers: 3"), "planner.fingers must be an integer in [4, 64], got 3");
  EXPECT_EQ(load_error("wrenches: {mu: -1}"), "planner.wrenches.mu must be a finite number > 0, got -1");
  EXPECT_EQ(load_error("wrenches: {edges: 2}"), "planner.wrenches.edges must be an integer in [3, 64], got 2");
  EXPECT_EQ(load_error("method: lp"), "planner.method must be one of new, classic, got lp");
  EXPECT_EQ(load_error("new_test: {nth_wrenches: all}"),
            "planner.new_test.nth_wrenches must be one of normal, edges, normal_and_edges, got all");
  EXPECT_EQ(load_error("alpha: 1.5"), "planner.alpha must be a number in [0, 1], got 1.5");
  EXPECT_EQ(load_error("best_of: 0"), "planner.best_of must be an integer >= 1, got 0");
  EXPECT_EQ(load_error("max_nth_tests: 0"), "planner.max_nth_tests must be an integer >= 1, got 0");
  EXPECT_EQ(load_error("time_budget_ms: .nan"), "planner.time_budget_ms must be a number (.inf allowed), got .nan");
  EXPECT_EQ(load_error("seed: -1"), "planner.seed must be an integer in [0, 18446744073709551615], got -1");
  EXPECT_EQ(load_error("approach_directions: 0"), "planner.approach_directions must be an integer >= 1, got 0");
  EXPECT_EQ(load_error("check: {negativity: x}"), "planner.check.negativity must be a finite number >= 0, got x");
  EXPECT_EQ(load_error("hull: 1"), "planner.hull must be a map of `key: value` options, got 1");
}

TEST(PlanOptionsYaml, LoadedOptionsPassTheLibraryChecks) {
  const PlannerConfig c = load_plan_options(YAML::Load("{}"), "");
  EXPECT_NO_THROW(check_grasp_planner_options(c.options.planner));
  EXPECT_NO_THROW(check_plan_inputs(Eigen::MatrixXd(0, 3), Eigen::MatrixXi(0, 3), Eigen::MatrixXd(0, 3),
                                    resolve_plan_options(c, Eigen::MatrixXd(0, 3))));
}

}  // namespace
}  // namespace gbc
