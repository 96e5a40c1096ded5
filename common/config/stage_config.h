#pragma once

#include <string>

#include "config/plan_options_yaml.h"
#include "pipeline/segment_mesh.h"
#include "superquadric/fit_superquadric.h"

namespace gbc {

/// The classifier stage's settings.
struct ClassifierConfig {
  /// Handle model file (gbc train's output), resolved against the configuration file's
  /// directory; empty (the default): the built-in model (common/classify/model/handle_model.yml,
  /// which the caller knows).
  std::string model;
};

/// The options of every stage of the pipeline (the segmenter, fitter, classifier and planner
/// services, and `gbc plan`), as one configuration file gives them.
struct StageConfig {
  SegmenterOptions segmenter;       ///< `segmenter:` (segmenter_options_yaml.h)
  SuperquadricFitOptions fitter;    ///< `fitter:` (fit_options_yaml.h)
  ClassifierConfig classifier;      ///< `classifier:` (`model:` only)
  PlannerConfig planner;            ///< `planner:` (plan_options_yaml.h)
};

/// Reads a configuration from YAML text: a map with the optional sections `segmenter:`,
/// `fitter:`, `classifier:` and `planner:`. An absent section or key keeps its documented
/// default, so an empty document gives StageConfig{}; common/config/gbc_defaults.yaml lists
/// every key with its default and meaning.
/// @param yaml     the document.
/// @param base_dir directory against which relative paths (planner.hand, classifier.model) are
///                 resolved; empty: the working directory.
/// @param source   file name or "<string>", quoted in messages.
/// @throws std::invalid_argument "config SOURCE: ..." for malformed YAML, a document that is not
///         a map, an unknown key (naming it and its section, listing the valid keys), a value of
///         the wrong type or out of range (naming the key and the value), or options the
///         library's own checks refuse (see load_segmenter_options, load_fit_options,
///         load_plan_options).
StageConfig parse_stage_config(const std::string& yaml, const std::string& base_dir = "",
                               const std::string& source = "<string>");

/// Reads a configuration file (parse_stage_config, relative paths resolved against the file's
/// directory).
/// @throws std::runtime_error naming the path when the file does not exist or cannot be read.
/// @throws std::invalid_argument as parse_stage_config.
StageConfig load_stage_config(const std::string& path);

/// The effective configuration as a YAML document with every key of every section (what
/// `--print-config` shows); parse_stage_config of it gives back equal options.
std::string describe(const StageConfig& config);

}  // namespace gbc
