#include "config/plan_options_yaml.h"

#include <stdexcept>

#include "config/yaml_fields.h"

namespace gbc {

namespace {

using config_yaml::EnumNames;
using config_yaml::FieldReader;
using config_yaml::FieldWriter;
using config_yaml::NumberRange;

// ForceClosureMethod, NthFingerWrenches and BasisQuality have no to_string: their enumerators
// in snake case.
const EnumNames<ForceClosureMethod>& method_names() {
  static const EnumNames<ForceClosureMethod> names = {
      {"new", ForceClosureMethod::kNew},
      {"classic", ForceClosureMethod::kClassic},
  };
  return names;
}

const EnumNames<NthFingerWrenches>& nth_wrenches_names() {
  static const EnumNames<NthFingerWrenches> names = {
      {"normal", NthFingerWrenches::kNormal},
      {"edges", NthFingerWrenches::kEdges},
      {"normal_and_edges", NthFingerWrenches::kNormalAndEdges},
  };
  return names;
}

const EnumNames<BasisQuality>& measure_names() {
  static const EnumNames<BasisQuality> names = {
      {"normalised_volume", BasisQuality::kNormalisedVolume},
      {"simplex_volume", BasisQuality::kSimplexVolume},
  };
  return names;
}

// Ranges as checked by check_grasp_planner_options, check_wrench_options,
// NewForceClosureTest, plan_hand_grasp; fingers and edges capped as on the command line.
template <class Visitor, class Config>
void planner_fields(Visitor& v, Config& c) {
  const NumberRange non_negative = NumberRange::at_least(0.0);
  auto& p = c.options.planner;
  v.integer("fingers", p.fingers, 4, 64);
  auto wrenches = v.child("wrenches");
  wrenches.number("mu", p.wrenches.mu, NumberRange::above(0.0));
  wrenches.integer("edges", p.wrenches.edges, 3, 64);
  wrenches.number_or_auto("torque_length", p.wrenches.torque_length, c.torque_length_auto, non_negative);
  wrenches.finish();
  v.enumeration("method", p.method, method_names());
  auto new_test = v.child("new_test");
  new_test.enumeration("nth_wrenches", p.new_test.nth_wrenches, nth_wrenches_names());
  new_test.boolean("best_basis_only", p.new_test.best_basis_only);
  new_test.number("tolerance", p.new_test.tolerance, non_negative);
  auto basis = new_test.child("basis");
  basis.number("min_hadamard_ratio", p.new_test.basis.min_hadamard_ratio, NumberRange::between(0.0, false, 1.0, true));
  basis.integer("max_bases", p.new_test.basis.max_bases, 0);
  basis.enumeration("measure", p.new_test.basis.measure, measure_names());
  basis.finish();
  new_test.finish();
  auto hull = v.child("hull");
  hull.number("rank_tolerance", p.hull.rank_tolerance, non_negative);
  hull.number("tolerance", p.hull.tolerance, non_negative);
  hull.finish();
  v.number("quality_threshold", p.quality_threshold, non_negative);
  v.number("quality_quantile", p.quality_quantile, NumberRange::between(0.0, false, 1.0, true));
  v.integer("quantile_samples", p.quantile_samples, 1);
  v.boolean("closed_form_quality", p.closed_form_quality);
  v.boolean("force_cone_screen", p.force_cone_screen);
  v.boolean("redraw_closed_first", p.redraw_closed_first);
  v.number("alpha", p.alpha, NumberRange::between(0.0, false, 1.0, false));
  v.integer("nmax", p.nmax, 0);
  v.integer("best_of", p.best_of, 1);
  v.number("min_spacing", p.min_spacing, non_negative);
  v.number("alignment_tolerance", p.alignment_tolerance, NumberRange::between(0.0, false, 1.0, true));
  v.integer("max_nth_tests", p.max_nth_tests, 1);
  v.integer("max_first_draws", p.max_first_draws, 1);
  v.number("time_budget_ms", p.time_budget_ms, NumberRange::not_nan());
  v.integer("seed", p.seed);
  v.boolean("compute_quality", p.compute_quality);
  v.path("hand", c.hand_path);
  v.integer("approach_directions", c.options.approach_directions, 1);
  v.integer("min_reachable", c.options.min_reachable, 1);
  v.integer("surface_samples", c.options.surface_samples, 0);
  auto check = v.child("check");
  check.number("min_hadamard_ratio", c.options.check.min_hadamard_ratio, non_negative);
  check.number("negativity", c.options.check.negativity, non_negative);
  check.number("coefficient_tolerance", c.options.check.coefficient_tolerance, non_negative);
  check.finish();
}

}  // namespace

PlannerConfig load_plan_options(const YAML::Node& node, const std::string& config_dir, const std::string& section) {
  PlannerConfig config;
  FieldReader reader(node, section, config_dir);
  planner_fields(reader, config);
  reader.finish();
  if (!config.hand_path.empty()) {
    try {
      config.options.hand = load_hand_model(config.hand_path);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(reader.where("hand") + ": " + e.what());
    }
    const int hand_fingers = static_cast<int>(config.options.hand->fingers.size());
    if (reader.has("fingers") && config.options.planner.fingers != hand_fingers) {
      throw std::invalid_argument(reader.where("fingers") + " is " + std::to_string(config.options.planner.fingers) +
                                  " but the hand '" + config.options.hand->name + "' (" + config.hand_path + ") has " +
                                  std::to_string(hand_fingers) + " fingers (leave fingers out with a hand)");
    }
    config.options.planner.fingers = hand_fingers;
  }
  try {
    check_grasp_planner_options(config.options.planner);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument((section.empty() ? std::string("planner") : section) + ": " + e.what());
  }
  return config;
}

YAML::Node plan_options_to_yaml(const PlannerConfig& config) {
  FieldWriter writer(YAML::Node(YAML::NodeType::Map));
  planner_fields(writer, config);
  return writer.node();
}

HandlePlanOptions resolve_plan_options(const PlannerConfig& config, const Eigen::Ref<const Eigen::MatrixXd>& vertices) {
  if (vertices.cols() != 3) {
    throw std::invalid_argument("resolve_plan_options: vertices must be #V x 3, got " + std::to_string(vertices.rows()) +
                                " x " + std::to_string(vertices.cols()));
  }
  if (!vertices.allFinite()) throw std::invalid_argument("resolve_plan_options: vertices hold a non-finite value");
  HandlePlanOptions options = config.options;
  if (config.torque_length_auto) {
    options.planner.wrenches.torque_length =
        vertices.rows() > 0 ? (vertices.colwise().maxCoeff() - vertices.colwise().minCoeff()).norm() : 0.0;
  }
  return options;
}

}  // namespace gbc
