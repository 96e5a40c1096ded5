// Segmenter options from YAML: documented defaults for absent fields, every field read, and
// errors that name the key, the section and the value.
#include <gtest/gtest.h>

#include <string>

#include "config/segmenter_options_yaml.h"
#include "options_equal.h"

namespace gbc {
namespace {

using test::expect_equal;
using test::invalid_argument_message;

std::string load_error(const std::string& yaml) {
  return invalid_argument_message([&] { load_segmenter_options(YAML::Load(yaml)); });
}

TEST(SegmenterOptionsYaml, AbsentFieldsKeepDefaults) {
  const SegmenterOptions defaults;
  const YAML::Node root = YAML::Load("{}");
  const YAML::Node& const_root = root;
  expect_equal(load_segmenter_options(const_root["segmenter"]), defaults);  // undefined: no section
  expect_equal(load_segmenter_options(YAML::Node()), defaults);              // null: `segmenter:`
  expect_equal(load_segmenter_options(YAML::Load("{}")), defaults);
  expect_equal(load_segmenter_options(YAML::Load("chen:\nzhang: {}\n")), defaults);
  SegmenterOptions expected;
  expected.chen.rings = 2;
  expect_equal(load_segmenter_options(YAML::Load("chen: {rings: 2}")), expected);
}

TEST(SegmenterOptionsYaml, ReadsEveryField) {
  const SegmenterOptions o = load_segmenter_options(YAML::Load(R"(
method: zhang
chen:
  neighbourhood: radius_patch
  rings: 3
  adaptive_edge_spread: 4
  max_rings: 4
  max_boundary_fraction: 0.6
  patch_radius_fraction: 0.1
  patch_stop_coherence: 0.4
  noise_roughness_ratio: 0.4
  denoise_iterations: 0
  saddle_balance: 0.7
  concaveness_threshold: 0.03
  curvature_threshold: 0.07
  use_curvature: false
  min_part_area_fraction: 0.05
  threads: 2
zhang:
  curvature_threshold: 0.08
  boundary_dilation: 0
  min_part_area_fraction: 0
)"));
  SegmenterOptions e;
  e.method = SegmentationMethod::kZhang;
  e.chen.neighbourhood = ChenNeighbourhood::kRadiusPatch;
  e.chen.rings = 3;
  e.chen.adaptive_edge_spread = 4.0;
  e.chen.max_rings = 4;
  e.chen.max_boundary_fraction = 0.6;
  e.chen.patch_radius_fraction = 0.1;
  e.chen.patch_stop_coherence = 0.4;
  e.chen.noise_roughness_ratio = 0.4;
  e.chen.denoise_iterations = 0;
  e.chen.saddle_balance = 0.7;
  e.chen.concaveness_threshold = 0.03;
  e.chen.curvature_threshold = 0.07;
  e.chen.use_curvature = false;
  e.chen.min_part_area_fraction = 0.05;
  e.chen.threads = 2;
  e.zhang.curvature_threshold = 0.08;
  e.zhang.boundary_dilation = 0;
  e.zhang.min_part_area_fraction = 0.0;
  expect_equal(o, e);
  // And back: the dump reads as the same options.
  expect_equal(load_segmenter_options(segmenter_options_to_yaml(o)), o);
  EXPECT_EQ(load_segmenter_options(YAML::Load("method: none")).method, SegmentationMethod::kNone);
}

TEST(SegmenterOptionsYaml, UnknownKeyNamesKeySectionAndValidKeys) {
  EXPECT_EQ(load_error("chen: {ringz: 2}"),
            "unknown key 'ringz' in section segmenter.chen; valid keys: neighbourhood, rings, adaptive_edge_spread, "
            "max_rings, max_boundary_fraction, patch_radius_fraction, min_patch_radius_fraction, patch_narrowing, "
            "leaking_boundary_fraction, patch_stop_coherence, "
            "noise_roughness_ratio, denoise_iterations, saddle_balance, concaveness_threshold, curvature_threshold, "
            "use_curvature, min_part_area_fraction, threads");
  EXPECT_EQ(load_error("metod: zhang"), "unknown key 'metod' in section segmenter; valid keys: method, chen, zhang");
  EXPECT_EQ(load_error("zhang: {dilation: 1}"),
            "unknown key 'dilation' in section segmenter.zhang; valid keys: curvature_threshold, boundary_dilation, "
            "min_part_area_fraction");
}

TEST(SegmenterOptionsYaml, WrongTypeNamesKeyAndValue) {
  EXPECT_EQ(load_error("chen: {rings: two}"), "segmenter.chen.rings must be an integer in [0, 64], got two");
  EXPECT_EQ(load_error("chen: {rings: 1.5}"), "segmenter.chen.rings must be an integer in [0, 64], got 1.5");
  EXPECT_EQ(load_error("chen: {use_curvature: maybe}"), "segmenter.chen.use_curvature must be true or false, got maybe");
  EXPECT_EQ(load_error("chen: {patch_stop_coherence: [1]}"),
            "segmenter.chen.patch_stop_coherence must be a number in [0, 1], got [1]");
  EXPECT_EQ(load_error("chen: {concaveness_threshold: }"),
            "segmenter.chen.concaveness_threshold must be a finite number >= 0, got null");
  EXPECT_EQ(load_error("chen: [1, 2]"), "segmenter.chen must be a map of `key: value` options, got [1, 2]");
  EXPECT_EQ(load_error("method: watershed"), "segmenter.method must be one of chen, zhang, none, got watershed");
  EXPECT_EQ(load_error("chen: {neighbourhood: density}"),
            "segmenter.chen.neighbourhood must be one of auto, rings_from_density, radius_patch, got density");
}

TEST(SegmenterOptionsYaml, OutOfRangeNamesKeyAndValue) {
  EXPECT_EQ(load_error("chen: {patch_radius_fraction: 1.5}"),
            "segmenter.chen.patch_radius_fraction must be a number in (0, 1], got 1.5");
  EXPECT_EQ(load_error("chen: {patch_radius_fraction: 0}"),
            "segmenter.chen.patch_radius_fraction must be a number in (0, 1], got 0");
  EXPECT_EQ(load_error("chen: {max_rings: 0}"), "segmenter.chen.max_rings must be an integer in [1, 64], got 0");
  EXPECT_EQ(load_error("chen: {adaptive_edge_spread: 0.5}"),
            "segmenter.chen.adaptive_edge_spread must be a finite number >= 1, got 0.5");
  EXPECT_EQ(load_error("chen: {denoise_iterations: 1001}"),
            "segmenter.chen.denoise_iterations must be an integer in [0, 1000], got 1001");
  EXPECT_EQ(load_error("chen: {noise_roughness_ratio: 0}"),
            "segmenter.chen.noise_roughness_ratio must be a number in (0, 1], got 0");
  EXPECT_EQ(load_error("chen: {threads: -1}"), "segmenter.chen.threads must be an integer >= 0, got -1");
  EXPECT_EQ(load_error("chen: {curvature_threshold: .nan}"),
            "segmenter.chen.curvature_threshold must be a finite number >= 0, got .nan");
  EXPECT_EQ(load_error("zhang: {boundary_dilation: 17}"),
            "segmenter.zhang.boundary_dilation must be an integer in [0, 16], got 17");
  EXPECT_EQ(load_error("zhang: {min_part_area_fraction: 1}"),
            "segmenter.zhang.min_part_area_fraction must be a number in [0, 1), got 1");
}

TEST(SegmenterOptionsYaml, SectionNameIsTheCallers) {
  EXPECT_EQ(invalid_argument_message([] { load_segmenter_options(YAML::Load("chen: {rings: -1}"), "stages.seg"); }),
            "stages.seg.chen.rings must be an integer in [0, 64], got -1");
}

}  // namespace
}  // namespace gbc
