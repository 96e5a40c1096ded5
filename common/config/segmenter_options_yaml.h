#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "pipeline/segment_mesh.h"

namespace gbc {

/// Reads the segmenter's options (SegmenterOptions, pipeline/segment_mesh.h) from a YAML map:
///
///   method: chen            # chen | zhang | none
///   chen:                   # every field of ChenSegmentationOptions, same names
///     neighbourhood: auto   # auto | rings_from_density | radius_patch
///     rings: 0
///     ...
///   zhang:                  # every field of ZhangSegmentationOptions, same names
///     curvature_threshold: 0.05
///     ...
///
/// An absent key keeps the default documented in the struct, so an undefined or null node, an
/// empty map or a missing `chen:` / `zhang:` map give the default-constructed options
/// (common/config/gbc_defaults.yaml lists every key with its default). Values are checked
/// against the ranges segment_chen and segment_zhang enforce, so a bad value is refused when the
/// file is read rather than when the first mesh arrives.
/// @param node    the `segmenter:` section (a map, or undefined / null).
/// @param section its dotted name, quoted in messages.
/// @throws std::invalid_argument for an unknown key (naming it and the section, listing the
///         valid keys), or a value of the wrong type or out of range (naming the key and the
///         value, e.g. "segmenter.chen.rings must be an integer in [0, 64], got 65").
SegmenterOptions load_segmenter_options(const YAML::Node& node, const std::string& section = "segmenter");

/// Every field of the options as a YAML map, in the layout load_segmenter_options reads (which
/// gives back equal options).
YAML::Node segmenter_options_to_yaml(const SegmenterOptions& options);

}  // namespace gbc
