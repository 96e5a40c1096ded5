#include "segmentation/chen_segmentation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/face_geometry.h"
#include "geometry/ring_features.h"
#include "geometry/vertex_adjacency.h"
#include "segmentation/patch_features.h"
#include "segmentation/segmentation_steps.h"
#include "segmentation/taubin_smoothing.h"

namespace gbc {
namespace {

using segmentation_detail::seconds_since;

// Taubin steps of the noise test: enough to flatten vertex noise (it loses 60-75 % of its
// roughness), too few to move geometry a few edges wide.
constexpr int kNoiseTestIterations = 5;

void check_options(const ChenSegmentationOptions& o) {
  auto bad = [](const char* field, double value) {
    throw std::invalid_argument(std::string("segment_chen: ") + field + " out of range: " +
                                std::to_string(value));
  };
  auto fraction = [&](const char* field, double value) {  // (0, 1]
    if (!(value > 0.0 && value <= 1.0)) bad(field, value);
  };
  if (o.rings < 0 || o.rings > 64) bad("rings (0..64)", o.rings);
  if (!(o.adaptive_edge_spread >= 1.0) || !std::isfinite(o.adaptive_edge_spread)) {
    bad("adaptive_edge_spread (>= 1)", o.adaptive_edge_spread);
  }
  if (o.max_rings < 1 || o.max_rings > 64) bad("max_rings (1..64)", o.max_rings);
  fraction("max_boundary_fraction (0, 1]", o.max_boundary_fraction);
  fraction("patch_radius_fraction (0, 1]", o.patch_radius_fraction);
  fraction("min_patch_radius_fraction (0, 1]", o.min_patch_radius_fraction);
  if (!(o.patch_narrowing > 0.0 && o.patch_narrowing < 1.0)) bad("patch_narrowing (0, 1)", o.patch_narrowing);
  if (!(o.leaking_boundary_fraction >= 0.0 && o.leaking_boundary_fraction <= 1.0)) {
    bad("leaking_boundary_fraction [0, 1]", o.leaking_boundary_fraction);
  }
  if (!(o.patch_stop_coherence >= 0.0 && o.patch_stop_coherence <= 1.0)) {
    bad("patch_stop_coherence [0, 1]", o.patch_stop_coherence);
  }
  fraction("noise_roughness_ratio (0, 1]", o.noise_roughness_ratio);
  if (o.denoise_iterations < 0 || o.denoise_iterations > 1000) bad("denoise_iterations (0..1000)", o.denoise_iterations);
  if (!(o.saddle_balance >= 0.0 && o.saddle_balance <= 1.0)) bad("saddle_balance [0, 1]", o.saddle_balance);
  if (!(o.concaveness_threshold >= 0.0) || !std::isfinite(o.concaveness_threshold)) {
    bad("concaveness_threshold (>= 0)", o.concaveness_threshold);
  }
  if (!(o.curvature_threshold >= 0.0) || !std::isfinite(o.curvature_threshold)) {
    bad("curvature_threshold (>= 0)", o.curvature_threshold);
  }
  if (!(o.min_part_area_fraction >= 0.0 && o.min_part_area_fraction < 1.0)) {
    bad("min_part_area_fraction [0, 1)", o.min_part_area_fraction);
  }
  if (o.threads < 0) bad("threads (>= 0)", o.threads);
}

// Per-vertex inputs of the boundary test, whichever neighbourhood produced them.
struct VertexFeatures {
  Eigen::VectorXd measure;    // dimensionless concaveness d_s / scale
  Eigen::VectorXd curvature;  // 1/m^2, Gauss-Bonnet mean over the neighbourhood
  Eigen::VectorXd scale;      // m: the neighbourhood's radius at every vertex
  // Radius patch only (empty with rings): the quadric fit's K and its weaker |principal curvature|.
  Eigen::VectorXd fit_curvature;
  Eigen::VectorXd weaker_curvature;
};

class ChenRun {
 public:
  ChenRun(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
          const ChenSegmentationOptions& options)
      : vertices_(vertices),
        faces_(faces),
        options_(options),
        geometry_(compute_face_geometry(vertices, faces)),  // validates the arrays
        adjacency_(build_vertex_adjacency(faces, static_cast<int>(vertices.rows()))),
        n_(adjacency_.num_vertices()),
        cell_area_(segmentation_detail::vertex_cell_areas(adjacency_, geometry_)),
        total_area_(cell_area_.sum()),
        is_boundary_(static_cast<std::size_t>(n_), 0) {
    d_.method = "chen";
    d_.components = segmentation_detail::label_components(adjacency_, component_);
  }

  MeshSegmentation run(std::chrono::steady_clock::time_point start) {
    const ChenSegmentationOptions& o = options_;
    const bool patch = choose_and_classify();
    d_.seconds_features = seconds_since(start);
    MeshSegmentation s = regions_and_merging(start);
    // A band that separates nothing although it covers part of the surface leaked around a part
    // thinner than the patch: narrow the patch until a part separates (or the floor is reached).
    double fraction = o.patch_radius_fraction;
    while (patch && static_cast<int>(s.parts.size()) <= d_.components &&
           d_.boundary_area_fraction >= o.leaking_boundary_fraction &&
           fraction * o.patch_narrowing >= o.min_patch_radius_fraction) {
      fraction *= o.patch_narrowing;
      ++d_.patch_narrowed;
      const auto features_start = std::chrono::steady_clock::now();
      patch_path(d_.noisy, fraction);
      d_.seconds_features += seconds_since(features_start);
      s = regions_and_merging(start);
    }
    return s;
  }

 private:
  MeshSegmentation regions_and_merging(std::chrono::steady_clock::time_point start) {
    const auto regions_start = std::chrono::steady_clock::now();
    d_.boundary_vertices = static_cast<int>(std::count(is_boundary_.begin(), is_boundary_.end(), 1));
    d_.concaveness_threshold = options_.concaveness_threshold;
    d_.curvature_threshold = options_.curvature_threshold;
    std::vector<int> labels;
    const int basins = segmentation_detail::label_basins(adjacency_, is_boundary_, labels);
    const int extra = segmentation_detail::erode_plateaus(vertices_, adjacency_, labels, basins);
    d_.regions_before_merging = basins + extra;
    d_.seconds_regions = seconds_since(regions_start);
    return segmentation_detail::merge_and_build(vertices_, faces_, cell_area_, labels,
                                                options_.min_part_area_fraction, d_, start);
  }

  // Features and boundary by the neighbourhood rule; true when the radius patch was used.
  bool choose_and_classify() {
    const ChenSegmentationOptions& o = options_;
    if (o.rings > 0 || o.neighbourhood == ChenNeighbourhood::kRingsFromDensity) {
      rings_path();
      return false;
    }
    // Noise first: it decides the neighbourhood whatever the tessellation.
    const bool noisy = o.denoise_iterations > 0 && noise_test();
    if (o.neighbourhood == ChenNeighbourhood::kAuto && !noisy) {
      d_.edge_spread = segmentation_detail::edge_length_spread(vertices_, adjacency_);
      if (d_.edge_spread > o.adaptive_edge_spread) {
        rings_path();
        return false;
      }
    }
    patch_path(noisy, o.patch_radius_fraction);
    return true;
  }

  // Vertex noise loses most of its one-ring roughness to a few Taubin steps; geometry does not.
  bool noise_test() {
    d_.roughness = segmentation_detail::one_ring_roughness(vertices_, adjacency_, geometry_);
    if (!(d_.roughness > 0.5 * options_.concaveness_threshold)) return false;  // too smooth to matter
    TaubinSmoothingOptions test;
    test.iterations = kNoiseTestIterations;
    const Eigen::MatrixXd smoothed = taubin_smooth(vertices_, adjacency_, test);
    const FaceGeometry g = compute_face_geometry(smoothed, faces_);
    d_.roughness_ratio = segmentation_detail::one_ring_roughness(smoothed, adjacency_, g) / d_.roughness;
    return d_.roughness_ratio < options_.noise_roughness_ratio;
  }

  // Boundary test over whatever features f holds; returns the boundary's area fraction.
  double classify(const VertexFeatures& f, bool balanced_saddles) {
    const ChenSegmentationOptions& o = options_;
    const double saddle_scale = o.saddle_balance * std::sqrt(o.curvature_threshold);
    d_.concave_vertices = 0;
    d_.hyperbolic_vertices = 0;
    double boundary_area = 0.0;
    for (int v = 0; v < n_; ++v) {
      const std::size_t i = static_cast<std::size_t>(v);
      is_boundary_[i] = 0;
      const double s = f.scale(v);
      if (!(s > 0.0)) continue;
      const bool concave = f.measure(v) > o.concaveness_threshold;
      bool hyperbolic = o.use_curvature && -f.curvature(v) * s * s > o.curvature_threshold;
      if (hyperbolic && f.fit_curvature.size() > 0) {
        // The angle deficits see sharp saddles, the fit averages noise: both must agree.
        hyperbolic = f.fit_curvature(v) < 0.0 && (!balanced_saddles || f.weaker_curvature(v) * s > saddle_scale);
      }
      d_.concave_vertices += concave;
      d_.hyperbolic_vertices += hyperbolic;
      if (concave || hyperbolic) {
        is_boundary_[i] = 1;
        boundary_area += cell_area_(v);
      }
    }
    return total_area_ > 0.0 ? boundary_area / total_area_ : 0.0;
  }

  // k rings (fixed or from density, narrowed while the plateaus cover most of the surface).
  void rings_path() {
    const ChenSegmentationOptions& o = options_;
    d_.rings_from_density = o.rings == 0;
    const Eigen::VectorXd radius = segmentation_detail::one_ring_radius(vertices_, adjacency_, geometry_);
    d_.rings = o.rings > 0 ? o.rings : std::min(ring_count_for_density(n_), o.max_rings);
    RingFeaturesOptions ring_options;
    ring_options.boundary = BoundaryCurvature::kZero;  // an open rim is not a part boundary
    ring_options.threads = o.threads;
    VertexFeatures f;
    f.measure.resize(n_);
    f.scale.resize(n_);
    auto features_at = [&](int rings) {
      ring_options.rings = rings;
      const RingFeatures features = compute_ring_features(vertices_, faces_, adjacency_, geometry_, ring_options);
      for (int v = 0; v < n_; ++v) {
        f.scale(v) = rings * radius(v);
        f.measure(v) = f.scale(v) > 0.0 ? features.concaveness(v) / f.scale(v) : 0.0;
      }
      f.curvature = features.curvature;
      d_.concaveness_spread = segmentation_detail::median_absolute_deviation(f.measure);
      return classify(f, false);
    };
    d_.boundary_area_fraction = features_at(d_.rings);
    // Plateaus are the thin bands between parts (Chen & Georganas' watershed); when they cover
    // most of the surface the rings reach past the features of the parts themselves (a CAD
    // mesh whose vertices crowd in fans and fillets has more of them than its size calls for,
    // e.g. the workshop hammer: 3 rings from its 58k vertices, 88 % boundary): narrow them.
    while (d_.rings_from_density && d_.rings > 1 && d_.boundary_area_fraction > o.max_boundary_fraction) {
      d_.boundary_area_fraction = features_at(--d_.rings);
      ++d_.rings_narrowed;
    }
  }

  // Geodesic radius patch: a fixed fraction of the object's own size, sqrt(area) of the
  // vertex's component, whatever its tessellation; on the smoothed mesh when noisy (smoothed
  // once: a narrowed patch reuses it).
  void patch_path(bool noisy, double radius_fraction) {
    const ChenSegmentationOptions& o = options_;
    d_.rings = 0;
    d_.noisy = noisy;
    if (noisy && smoothed_.rows() == 0) {
      TaubinSmoothingOptions denoise;
      denoise.iterations = o.denoise_iterations;
      smoothed_ = taubin_smooth(vertices_, adjacency_, denoise);
      smoothed_geometry_ = compute_face_geometry(smoothed_, faces_);
      d_.denoise_iterations = o.denoise_iterations;
    }
    const Eigen::Ref<const Eigen::MatrixXd> points = noisy ? Eigen::Ref<const Eigen::MatrixXd>(smoothed_) : vertices_;
    const FaceGeometry& geometry = noisy ? smoothed_geometry_ : geometry_;
    const Eigen::VectorXd cells = noisy ? segmentation_detail::vertex_cell_areas(adjacency_, geometry) : cell_area_;
    std::vector<double> component_area(static_cast<std::size_t>(d_.components), 0.0);
    for (int v = 0; v < n_; ++v) component_area[static_cast<std::size_t>(component_[static_cast<std::size_t>(v)])] += cells(v);
    Eigen::VectorXd radius_of(n_);
    d_.patch_radius = 0.0;
    for (int v = 0; v < n_; ++v) {
      radius_of(v) = radius_fraction * std::sqrt(component_area[static_cast<std::size_t>(component_[static_cast<std::size_t>(v)])]);
      d_.patch_radius = std::max(d_.patch_radius, radius_of(v));
    }
    PatchFeaturesOptions patch_options;
    patch_options.threads = o.threads;
    patch_options.stop_coherence = o.patch_stop_coherence;
    const PatchFeatures pf = compute_patch_features(points, faces_, adjacency_, geometry, radius_of, patch_options);
    d_.patch_samples = pf.num_samples;
    d_.mean_patch_vertices = pf.mean_patch_vertices;
    d_.stopped_patches = pf.stopped_samples;
    VertexFeatures f;
    f.scale = pf.scale;
    f.curvature = pf.curvature;
    f.fit_curvature = pf.fit_curvature;
    f.measure.resize(n_);
    f.weaker_curvature.resize(n_);
    for (int v = 0; v < n_; ++v) {
      f.measure(v) = pf.scale(v) > 0.0 ? pf.concaveness(v) / pf.scale(v) : 0.0;
      f.weaker_curvature(v) = std::min(std::abs(pf.fit_principal_min(v)), std::abs(pf.fit_principal_max(v)));
    }
    d_.concaveness_spread = segmentation_detail::median_absolute_deviation(f.measure);
    d_.boundary_area_fraction = classify(f, noisy);
  }

  const Eigen::Ref<const Eigen::MatrixXd> vertices_;
  const Eigen::Ref<const Eigen::MatrixXi> faces_;
  const ChenSegmentationOptions& options_;
  const FaceGeometry geometry_;
  const VertexAdjacency adjacency_;
  const int n_;
  const Eigen::VectorXd cell_area_;
  const double total_area_;
  std::vector<int> component_;
  std::vector<unsigned char> is_boundary_;
  Eigen::MatrixXd smoothed_;        // noisy radius patch: the Taubin-smoothed vertices (empty until needed)
  FaceGeometry smoothed_geometry_;  // and their face geometry
  SegmentationDiagnostics d_;
};

}  // namespace

int ring_count_for_density(int num_vertices) {
  const double k = std::round(std::sqrt(std::max(num_vertices, 0) / 5000.0));
  return static_cast<int>(std::clamp(k, 1.0, 6.0));
}

MeshSegmentation segment_chen(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                              const Eigen::Ref<const Eigen::MatrixXi>& faces,
                              const ChenSegmentationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_options(options);
  segmentation_detail::require_non_empty("segment_chen", vertices, faces);
  ChenRun run(vertices, faces, options);
  return run.run(start);
}

}  // namespace gbc
