// Fitter options from YAML: documented defaults for absent fields, every field read, and errors
// that name the key, the section and the value.
#include <gtest/gtest.h>

#include <string>

#include "config/fit_options_yaml.h"
#include "options_equal.h"

namespace gbc {
namespace {

using test::expect_equal;
using test::invalid_argument_message;

std::string load_error(const std::string& yaml) {
  return invalid_argument_message([&] { load_fit_options(YAML::Load(yaml)); });
}

TEST(FitOptionsYaml, AbsentFieldsKeepDefaults) {
  const SuperquadricFitOptions defaults;
  const YAML::Node root = YAML::Load("{}");
  const YAML::Node& const_root = root;
  expect_equal(load_fit_options(const_root["fitter"]), defaults);
  expect_equal(load_fit_options(YAML::Node()), defaults);
  expect_equal(load_fit_options(YAML::Load("{}")), defaults);
  SuperquadricFitOptions expected;
  expected.bend_axes = 3;
  expect_equal(load_fit_options(YAML::Load("bend_axes: 3")), expected);
}

TEST(FitOptionsYaml, ReadsEveryField) {
  const SuperquadricFitOptions o = load_fit_options(YAML::Load(R"(
min_points: 20
flatness: 0.002
exploration_points: 0
refine_points: -1
max_iterations: 40
refine_iterations: 50
race_iterations: 0
bend_axes: 2
arc_gamma: 0.7
switch_candidates: false
symmetry_axis_tolerance: -1
fit_tapering: false
fit_bending: false
min_relative_gain: 0.2
min_absolute_gain: 0.001
trim_fraction: 1
loss: huber
robust_scale_factor: 3
noise_floor_factor: -1
noise_queries: 50
noise_neighbours: 12
seed: 4294967295
)"));
  SuperquadricFitOptions e;
  e.min_points = 20;
  e.flatness = 0.002;
  e.exploration_points = 0;
  e.refine_points = -1;
  e.max_iterations = 40;
  e.refine_iterations = 50;
  e.race_iterations = 0;
  e.bend_axes = 2;
  e.arc_gamma = 0.7;
  e.switch_candidates = false;
  e.symmetry_axis_tolerance = -1.0;
  e.fit_tapering = false;
  e.fit_bending = false;
  e.min_relative_gain = 0.2;
  e.min_absolute_gain = 0.001;
  e.trim_fraction = 1.0;
  e.loss = RobustLoss::kHuber;
  e.robust_scale_factor = 3.0;
  e.noise_floor_factor = -1.0;
  e.noise_queries = 50;
  e.noise_neighbours = 12;
  e.seed = 4294967295u;
  expect_equal(o, e);
  expect_equal(load_fit_options(fit_options_to_yaml(o)), o);
  EXPECT_EQ(load_fit_options(YAML::Load("loss: none")).loss, RobustLoss::kNone);
}

TEST(FitOptionsYaml, UnknownKeyNamesKeySectionAndValidKeys) {
  const std::string message = load_error("bend_axis: 2");
  EXPECT_EQ(message.rfind("unknown key 'bend_axis' in section fitter; valid keys: min_points, flatness, ", 0), 0u)
      << message;
  EXPECT_NE(message.find(", bend_axes, "), std::string::npos) << message;
  EXPECT_NE(message.find(", noise_neighbours, seed"), std::string::npos) << message;
}

TEST(FitOptionsYaml, WrongTypeOrRangeNamesKeyAndValue) {
  EXPECT_EQ(load_error("bend_axes: 4"), "fitter.bend_axes must be an integer in [1, 3], got 4");
  EXPECT_EQ(load_error("min_points: 0"), "fitter.min_points must be an integer >= 1, got 0");
  EXPECT_EQ(load_error("trim_fraction: 0"), "fitter.trim_fraction must be a number in (0, 1], got 0");
  EXPECT_EQ(load_error("robust_scale_factor: -2"), "fitter.robust_scale_factor must be a finite number > 0, got -2");
  EXPECT_EQ(load_error("loss: l2"), "fitter.loss must be one of none, huber, cauchy, got l2");
  EXPECT_EQ(load_error("seed: 4294967296"), "fitter.seed must be an integer in [0, 4294967295], got 4294967296");
  EXPECT_EQ(load_error("seed: -1"), "fitter.seed must be an integer in [0, 4294967295], got -1");
  EXPECT_EQ(load_error("fit_bending: 1"), "fitter.fit_bending must be true or false, got 1");
  EXPECT_EQ(load_error("refine_points: many"), "fitter.refine_points must be an integer, got many");
  EXPECT_EQ(load_error("7"), "fitter must be a map of `key: value` options, got 7");
}

}  // namespace
}  // namespace gbc
