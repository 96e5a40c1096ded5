#pragma once

// Field-by-field comparison of the options structs that common/config reads (EXPECT_EQ on every
// field, exact for doubles), shared by the tests of tests/common/config.

#include <gtest/gtest.h>

#include "config/plan_options_yaml.h"
#include "config/stage_config.h"
#include "pipeline/segment_mesh.h"
#include "superquadric/fit_superquadric.h"

namespace gbc::test {

inline void expect_equal(const ChenSegmentationOptions& a, const ChenSegmentationOptions& b) {
  EXPECT_EQ(a.neighbourhood, b.neighbourhood);
  EXPECT_EQ(a.rings, b.rings);
  EXPECT_EQ(a.adaptive_edge_spread, b.adaptive_edge_spread);
  EXPECT_EQ(a.max_rings, b.max_rings);
  EXPECT_EQ(a.max_boundary_fraction, b.max_boundary_fraction);
  EXPECT_EQ(a.patch_radius_fraction, b.patch_radius_fraction);
  EXPECT_EQ(a.min_patch_radius_fraction, b.min_patch_radius_fraction);
  EXPECT_EQ(a.patch_narrowing, b.patch_narrowing);
  EXPECT_EQ(a.leaking_boundary_fraction, b.leaking_boundary_fraction);
  EXPECT_EQ(a.patch_stop_coherence, b.patch_stop_coherence);
  EXPECT_EQ(a.noise_roughness_ratio, b.noise_roughness_ratio);
  EXPECT_EQ(a.denoise_iterations, b.denoise_iterations);
  EXPECT_EQ(a.saddle_balance, b.saddle_balance);
  EXPECT_EQ(a.concaveness_threshold, b.concaveness_threshold);
  EXPECT_EQ(a.curvature_threshold, b.curvature_threshold);
  EXPECT_EQ(a.use_curvature, b.use_curvature);
  EXPECT_EQ(a.min_part_area_fraction, b.min_part_area_fraction);
  EXPECT_EQ(a.threads, b.threads);
}

inline void expect_equal(const ZhangSegmentationOptions& a, const ZhangSegmentationOptions& b) {
  EXPECT_EQ(a.curvature_threshold, b.curvature_threshold);
  EXPECT_EQ(a.boundary_dilation, b.boundary_dilation);
  EXPECT_EQ(a.min_part_area_fraction, b.min_part_area_fraction);
}

inline void expect_equal(const SegmenterOptions& a, const SegmenterOptions& b) {
  EXPECT_EQ(a.method, b.method);
  expect_equal(a.chen, b.chen);
  expect_equal(a.zhang, b.zhang);
}

inline void expect_equal(const SuperquadricFitOptions& a, const SuperquadricFitOptions& b) {
  EXPECT_EQ(a.min_points, b.min_points);
  EXPECT_EQ(a.flatness, b.flatness);
  EXPECT_EQ(a.exploration_points, b.exploration_points);
  EXPECT_EQ(a.refine_points, b.refine_points);
  EXPECT_EQ(a.max_iterations, b.max_iterations);
  EXPECT_EQ(a.refine_iterations, b.refine_iterations);
  EXPECT_EQ(a.race_iterations, b.race_iterations);
  EXPECT_EQ(a.bend_axes, b.bend_axes);
  EXPECT_EQ(a.arc_gamma, b.arc_gamma);
  EXPECT_EQ(a.switch_candidates, b.switch_candidates);
  EXPECT_EQ(a.symmetry_axis_tolerance, b.symmetry_axis_tolerance);
  EXPECT_EQ(a.fit_tapering, b.fit_tapering);
  EXPECT_EQ(a.fit_bending, b.fit_bending);
  EXPECT_EQ(a.min_relative_gain, b.min_relative_gain);
  EXPECT_EQ(a.min_absolute_gain, b.min_absolute_gain);
  EXPECT_EQ(a.trim_fraction, b.trim_fraction);
  EXPECT_EQ(a.loss, b.loss);
  EXPECT_EQ(a.robust_scale_factor, b.robust_scale_factor);
  EXPECT_EQ(a.noise_floor_factor, b.noise_floor_factor);
  EXPECT_EQ(a.noise_queries, b.noise_queries);
  EXPECT_EQ(a.noise_neighbours, b.noise_neighbours);
  EXPECT_EQ(a.seed, b.seed);
}

inline void expect_equal(const GraspPlannerOptions& a, const GraspPlannerOptions& b) {
  EXPECT_EQ(a.fingers, b.fingers);
  EXPECT_EQ(a.wrenches.mu, b.wrenches.mu);
  EXPECT_EQ(a.wrenches.edges, b.wrenches.edges);
  EXPECT_EQ(a.wrenches.torque_length, b.wrenches.torque_length);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.new_test.nth_wrenches, b.new_test.nth_wrenches);
  EXPECT_EQ(a.new_test.best_basis_only, b.new_test.best_basis_only);
  EXPECT_EQ(a.new_test.tolerance, b.new_test.tolerance);
  EXPECT_EQ(a.new_test.basis.min_hadamard_ratio, b.new_test.basis.min_hadamard_ratio);
  EXPECT_EQ(a.new_test.basis.max_bases, b.new_test.basis.max_bases);
  EXPECT_EQ(a.new_test.basis.measure, b.new_test.basis.measure);
  EXPECT_EQ(a.hull.rank_tolerance, b.hull.rank_tolerance);
  EXPECT_EQ(a.hull.tolerance, b.hull.tolerance);
  EXPECT_EQ(a.quality_threshold, b.quality_threshold);
  EXPECT_EQ(a.quality_quantile, b.quality_quantile);
  EXPECT_EQ(a.quantile_samples, b.quantile_samples);
  EXPECT_EQ(a.closed_form_quality, b.closed_form_quality);
  EXPECT_EQ(a.force_cone_screen, b.force_cone_screen);
  EXPECT_EQ(a.redraw_closed_first, b.redraw_closed_first);
  EXPECT_EQ(a.alpha, b.alpha);
  EXPECT_EQ(a.nmax, b.nmax);
  EXPECT_EQ(a.best_of, b.best_of);
  EXPECT_EQ(a.min_spacing, b.min_spacing);
  EXPECT_EQ(a.alignment_tolerance, b.alignment_tolerance);
  EXPECT_EQ(a.max_nth_tests, b.max_nth_tests);
  EXPECT_EQ(a.max_first_draws, b.max_first_draws);
  EXPECT_EQ(a.time_budget_ms, b.time_budget_ms);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.compute_quality, b.compute_quality);
  EXPECT_EQ(a.part, b.part);
  EXPECT_EQ(a.finger_candidates, b.finger_candidates);
}

inline void expect_equal(const HandlePlanOptions& a, const HandlePlanOptions& b) {
  expect_equal(a.planner, b.planner);
  ASSERT_EQ(a.hand.has_value(), b.hand.has_value());
  if (a.hand) {
    EXPECT_EQ(a.hand->name, b.hand->name);
    EXPECT_EQ(a.hand->fingers.size(), b.hand->fingers.size());
    EXPECT_EQ(a.hand->finger_width, b.hand->finger_width);
    EXPECT_EQ(a.hand->palm_clearance, b.hand->palm_clearance);
  }
  EXPECT_EQ(a.approach_directions, b.approach_directions);
  EXPECT_EQ(a.min_reachable, b.min_reachable);
  EXPECT_EQ(a.surface_samples, b.surface_samples);
  EXPECT_EQ(a.check.min_hadamard_ratio, b.check.min_hadamard_ratio);
  EXPECT_EQ(a.check.negativity, b.check.negativity);
  EXPECT_EQ(a.check.coefficient_tolerance, b.check.coefficient_tolerance);
}

inline void expect_equal(const PlannerConfig& a, const PlannerConfig& b) {
  expect_equal(a.options, b.options);
  EXPECT_EQ(a.torque_length_auto, b.torque_length_auto);
  EXPECT_EQ(a.hand_path, b.hand_path);
}

inline void expect_equal(const StageConfig& a, const StageConfig& b) {
  expect_equal(a.segmenter, b.segmenter);
  expect_equal(a.fitter, b.fitter);
  EXPECT_EQ(a.classifier.model, b.classifier.model);
  expect_equal(a.planner, b.planner);
}

/// The message of the std::invalid_argument that f throws ("" and a failure when none).
template <class F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return "";
}

}  // namespace gbc::test
