#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>

#include "pipeline/plan_on_handle.h"

namespace gbc {

/// The planner's options as a configuration file gives them: HandlePlanOptions, plus what the
/// file says that depends on the object or on another file.
struct PlannerConfig {
  /// Every option but the per-object ones: planner.part and planner.finger_candidates are set by
  /// the pipeline, planner.wrenches.torque_length is 0 while torque_length_auto holds, and
  /// progress is the caller's.
  HandlePlanOptions options;
  /// `wrenches: {torque_length: auto}` (the default, as `gbc plan --torque-length auto`): the
  /// torque length is the object's bounding-box diagonal, m, set per object by
  /// resolve_plan_options; false: options.planner.wrenches.torque_length is used as it is.
  bool torque_length_auto = true;
  /// The hand file loaded into options.hand (`hand:`, resolved against the configuration file's
  /// directory); empty: no hand, free fingertips.
  std::string hand_path;
};

/// Reads the planner's options from a YAML map:
///
///   fingers: 4
///   wrenches: {mu: 0.5, edges: 3, torque_length: auto}    # torque_length: auto | metres >= 0
///   method: new                                            # new | classic (ForceClosureMethod)
///   new_test: {nth_wrenches: normal, best_basis_only: false, tolerance: 1e-06,
///              basis: {min_hadamard_ratio: 1e-06, max_bases: 0, measure: normalised_volume}}
///   hull: {rank_tolerance: 1e-09, tolerance: 1e-09}
///   quality_threshold, quality_quantile, quantile_samples, closed_form_quality, force_cone_screen, redraw_closed_first, alpha, nmax, best_of, min_spacing, alignment_tolerance, max_nth_tests,
///   max_first_draws, time_budget_ms, seed, compute_quality   # GraspPlannerOptions, same names
///   hand: ""                                               # path to a hand YAML (deploy/hands/)
///   approach_directions: 8
///   min_reachable: 3
///   surface_samples: 1000                                  # points spread over the handle's faces (0: vertices only)
///   check: {min_hadamard_ratio: 1e-09, negativity: 1e-09, coefficient_tolerance: 1e-06}
///
/// nth_wrenches is normal | edges | normal_and_edges (NthFingerWrenches); measure is
/// normalised_volume | simplex_volume (BasisQuality). An absent key keeps the default documented
/// in the structs, so an undefined or null node or an empty map give PlannerConfig{}
/// (common/config/gbc_defaults.yaml lists every key with its default). With a hand, fingers is
/// the hand's finger count (a `fingers:` that differs is an error). fingers and edges are capped
/// at 64 as on the gbc command line. The result is then checked by check_grasp_planner_options.
/// @param node       the `planner:` section (a map, or undefined / null).
/// @param config_dir directory of the configuration file, against which a relative `hand:` path
///                   is resolved; empty: the working directory.
/// @param section    its dotted name, quoted in messages.
/// @throws std::invalid_argument for an unknown key (naming it and the section, listing the
///         valid keys), a value of the wrong type or out of range (naming the key and the value,
///         e.g. "planner.wrenches.mu must be a finite number > 0, got -1"), a hand file that
///         cannot be read or is invalid (load_hand_model's message after "planner.hand: "), a
///         finger count contradicting the hand, or options check_grasp_planner_options refuses.
PlannerConfig load_plan_options(const YAML::Node& node, const std::string& config_dir,
                                const std::string& section = "planner");

/// Every field as a YAML map, in the layout load_plan_options reads (torque_length `auto` when
/// torque_length_auto, `hand` the hand_path). Reading it back gives equal options.
YAML::Node plan_options_to_yaml(const PlannerConfig& config);

/// The options for one object: config.options with, when config.torque_length_auto, the torque
/// length set to the bounding-box diagonal of the vertices (0 for none).
/// @param vertices #V x 3, m.
/// @throws std::invalid_argument if vertices is not #V x 3 or holds a non-finite value.
HandlePlanOptions resolve_plan_options(const PlannerConfig& config, const Eigen::Ref<const Eigen::MatrixXd>& vertices);

}  // namespace gbc
