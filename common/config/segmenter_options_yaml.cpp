#include "config/segmenter_options_yaml.h"

#include "config/yaml_fields.h"

namespace gbc {

namespace {

using config_yaml::EnumNames;
using config_yaml::FieldReader;
using config_yaml::FieldWriter;
using config_yaml::NumberRange;

const EnumNames<SegmentationMethod>& method_names() {
  static const EnumNames<SegmentationMethod> names = {
      {to_string(SegmentationMethod::kChen), SegmentationMethod::kChen},
      {to_string(SegmentationMethod::kZhang), SegmentationMethod::kZhang},
      {to_string(SegmentationMethod::kNone), SegmentationMethod::kNone},
  };
  return names;
}

// ChenNeighbourhood has no to_string: its enumerators in snake case.
const EnumNames<ChenNeighbourhood>& neighbourhood_names() {
  static const EnumNames<ChenNeighbourhood> names = {
      {"auto", ChenNeighbourhood::kAuto},
      {"rings_from_density", ChenNeighbourhood::kRingsFromDensity},
      {"radius_patch", ChenNeighbourhood::kRadiusPatch},
  };
  return names;
}

// Ranges as checked by segment_chen (chen_segmentation.cpp).
template <class Visitor, class Options>
void chen_fields(Visitor& v, Options& o) {
  const NumberRange unit_open_closed = NumberRange::between(0.0, true, 1.0, false);
  const NumberRange unit_closed = NumberRange::between(0.0, false, 1.0, false);
  const NumberRange unit_closed_open = NumberRange::between(0.0, false, 1.0, true);
  v.enumeration("neighbourhood", o.neighbourhood, neighbourhood_names());
  v.integer("rings", o.rings, 0, 64);
  v.number("adaptive_edge_spread", o.adaptive_edge_spread, NumberRange::at_least(1.0));
  v.integer("max_rings", o.max_rings, 1, 64);
  v.number("max_boundary_fraction", o.max_boundary_fraction, unit_open_closed);
  v.number("patch_radius_fraction", o.patch_radius_fraction, unit_open_closed);
  v.number("min_patch_radius_fraction", o.min_patch_radius_fraction, unit_open_closed);
  v.number("patch_narrowing", o.patch_narrowing, NumberRange::between(0.0, true, 1.0, true));
  v.number("leaking_boundary_fraction", o.leaking_boundary_fraction, unit_closed);
  v.number("patch_stop_coherence", o.patch_stop_coherence, unit_closed);
  v.number("noise_roughness_ratio", o.noise_roughness_ratio, unit_open_closed);
  v.integer("denoise_iterations", o.denoise_iterations, 0, 1000);
  v.number("saddle_balance", o.saddle_balance, unit_closed);
  v.number("concaveness_threshold", o.concaveness_threshold, NumberRange::at_least(0.0));
  v.number("curvature_threshold", o.curvature_threshold, NumberRange::at_least(0.0));
  v.boolean("use_curvature", o.use_curvature);
  v.number("min_part_area_fraction", o.min_part_area_fraction, unit_closed_open);
  v.integer("threads", o.threads, 0);
}

// Ranges as checked by segment_zhang (zhang_segmentation.cpp).
template <class Visitor, class Options>
void zhang_fields(Visitor& v, Options& o) {
  v.number("curvature_threshold", o.curvature_threshold, NumberRange::at_least(0.0));
  v.integer("boundary_dilation", o.boundary_dilation, 0, 16);
  v.number("min_part_area_fraction", o.min_part_area_fraction, NumberRange::between(0.0, false, 1.0, true));
}

template <class Visitor, class Options>
void segmenter_fields(Visitor& v, Options& o) {
  v.enumeration("method", o.method, method_names());
  auto chen = v.child("chen");
  chen_fields(chen, o.chen);
  chen.finish();
  auto zhang = v.child("zhang");
  zhang_fields(zhang, o.zhang);
  zhang.finish();
}

}  // namespace

SegmenterOptions load_segmenter_options(const YAML::Node& node, const std::string& section) {
  SegmenterOptions options;
  FieldReader reader(node, section);
  segmenter_fields(reader, options);
  reader.finish();
  return options;
}

YAML::Node segmenter_options_to_yaml(const SegmenterOptions& options) {
  FieldWriter writer(YAML::Node(YAML::NodeType::Map));
  segmenter_fields(writer, options);
  return writer.node();
}

}  // namespace gbc
