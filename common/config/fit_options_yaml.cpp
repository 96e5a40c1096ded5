#include "config/fit_options_yaml.h"

#include "config/yaml_fields.h"

namespace gbc {

namespace {

using config_yaml::EnumNames;
using config_yaml::FieldReader;
using config_yaml::FieldWriter;
using config_yaml::NumberRange;

// RobustLoss has no to_string: its enumerators in snake case.
const EnumNames<RobustLoss>& loss_names() {
  static const EnumNames<RobustLoss> names = {
      {"none", RobustLoss::kNone},
      {"huber", RobustLoss::kHuber},
      {"cauchy", RobustLoss::kCauchy},
  };
  return names;
}

template <class Visitor, class Options>
void fit_fields(Visitor& v, Options& o) {
  v.integer("min_points", o.min_points, 1);
  v.number("flatness", o.flatness, NumberRange::between(0.0, false, 1.0, true));
  v.integer("exploration_points", o.exploration_points);
  v.integer("refine_points", o.refine_points);
  v.integer("max_iterations", o.max_iterations, 1);
  v.integer("refine_iterations", o.refine_iterations, 1);
  v.integer("race_iterations", o.race_iterations, 0);
  v.integer("bend_axes", o.bend_axes, 1, 3);
  v.number("arc_gamma", o.arc_gamma, NumberRange::at_least(0.0));
  v.boolean("switch_candidates", o.switch_candidates);
  v.number("symmetry_axis_tolerance", o.symmetry_axis_tolerance, NumberRange::finite());
  v.boolean("fit_tapering", o.fit_tapering);
  v.boolean("fit_bending", o.fit_bending);
  v.number("min_relative_gain", o.min_relative_gain, NumberRange::between(0.0, false, 1.0, true));
  v.number("min_absolute_gain", o.min_absolute_gain, NumberRange::at_least(0.0));
  v.number("trim_fraction", o.trim_fraction, NumberRange::between(0.0, true, 1.0, false));
  v.enumeration("loss", o.loss, loss_names());
  v.number("robust_scale_factor", o.robust_scale_factor, NumberRange::above(0.0));
  v.number("noise_floor_factor", o.noise_floor_factor, NumberRange::finite());
  v.integer("noise_queries", o.noise_queries, 0);
  v.integer("noise_neighbours", o.noise_neighbours, 0);
  v.integer("seed", o.seed);
}

}  // namespace

SuperquadricFitOptions load_fit_options(const YAML::Node& node, const std::string& section) {
  SuperquadricFitOptions options;
  FieldReader reader(node, section);
  fit_fields(reader, options);
  reader.finish();
  return options;
}

YAML::Node fit_options_to_yaml(const SuperquadricFitOptions& options) {
  FieldWriter writer(YAML::Node(YAML::NodeType::Map));
  fit_fields(writer, options);
  return writer.node();
}

}  // namespace gbc
