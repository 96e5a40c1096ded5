#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "superquadric/fit_superquadric.h"

namespace gbc {

/// Reads the fitter's options (SuperquadricFitOptions, superquadric/fit_superquadric.h) from a
/// YAML map whose keys are the struct's field names (min_points, flatness, ..., seed); `loss`
/// is none | huber | cauchy (RobustLoss). An absent key keeps the default documented in the
/// struct, so an undefined or null node or an empty map give the default-constructed options
/// (common/config/gbc_defaults.yaml lists every key with its default).
/// fit_superquadric has no option checks of its own; the ranges enforced here are those under
/// which its documentation holds: min_points >= 1, flatness in [0, 1), max_iterations and
/// refine_iterations >= 1, race_iterations >= 0, bend_axes in [1, 3], arc_gamma >= 0,
/// min_relative_gain in [0, 1), min_absolute_gain >= 0, trim_fraction in (0, 1],
/// robust_scale_factor > 0, noise_queries and noise_neighbours >= 0, seed in [0, 2^32 - 1];
/// exploration_points, refine_points and noise_floor_factor take any value (<= 0 has a
/// documented meaning).
/// @param node    the `fitter:` section (a map, or undefined / null).
/// @param section its dotted name, quoted in messages.
/// @throws std::invalid_argument for an unknown key (naming it and the section, listing the
///         valid keys), or a value of the wrong type or out of range (naming the key and the
///         value, e.g. "fitter.bend_axes must be an integer in [1, 3], got 4").
SuperquadricFitOptions load_fit_options(const YAML::Node& node, const std::string& section = "fitter");

/// Every field of the options as a YAML map, in the layout load_fit_options reads (which gives
/// back equal options).
YAML::Node fit_options_to_yaml(const SuperquadricFitOptions& options);

}  // namespace gbc
