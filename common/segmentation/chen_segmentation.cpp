#include "segmentation/chen_segmentation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/face_geometry.h"
#include "geometry/ring_features.h"
#include "geometry/vertex_adjacency.h"
#include "segmentation/region_merging.h"
#include "segmentation/segmentation_steps.h"

namespace gbc {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void check_options(const ChenSegmentationOptions& o) {
  auto bad = [](const char* field, double value) {
    throw std::invalid_argument(std::string("segment_chen: ") + field + " out of range: " +
                                std::to_string(value));
  };
  if (o.rings < 0 || o.rings > 64) bad("rings (0..64)", o.rings);
  if (o.max_rings < 1 || o.max_rings > 64) bad("max_rings (1..64)", o.max_rings);
  if (!(o.noise_spread_limit >= 0.0)) bad("noise_spread_limit (>= 0)", o.noise_spread_limit);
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
  if (faces.rows() == 0 || vertices.rows() == 0) {
    throw std::invalid_argument("segment_chen: the mesh is empty (" +
                                std::to_string(vertices.rows()) + " vertices, " +
                                std::to_string(faces.rows()) + " faces)");
  }
  const FaceGeometry geometry = compute_face_geometry(vertices, faces);  // validates the arrays
  const VertexAdjacency adjacency = build_vertex_adjacency(faces, static_cast<int>(vertices.rows()));
  const int n = adjacency.num_vertices();

  SegmentationDiagnostics d;
  d.method = "chen";
  d.rings_from_density = options.rings == 0;
  d.rings = options.rings > 0 ? options.rings
                            : std::min(ring_count_for_density(n), options.max_rings);
  RingFeaturesOptions ring_options;
  ring_options.boundary = BoundaryCurvature::kZero;  // an open rim is not a part boundary
  ring_options.threads = options.threads;
  const Eigen::VectorXd radius = segmentation_detail::one_ring_radius(vertices, adjacency, geometry);
  RingFeatures features;
  Eigen::VectorXd measure(n);  // d_s / (k r): dimensionless concaveness
  for (;;) {
    ring_options.rings = d.rings;
    features = compute_ring_features(vertices, faces, adjacency, geometry, ring_options);
    for (int v = 0; v < n; ++v) {
      const double scale = d.rings * radius(v);
      measure(v) = scale > 0.0 ? features.concaveness(v) / scale : 0.0;
    }
    d.concaveness_spread = segmentation_detail::median_absolute_deviation(measure);
    // Noise makes d_s flicker around the threshold everywhere; a wider ring averages it out
    // (thesis 5.1.1: 3 rings for a coarse, noisy reconstructed object).
    if (!d.rings_from_density || d.rings >= options.max_rings || options.noise_spread_limit <= 0.0 ||
        d.concaveness_spread <= options.noise_spread_limit * options.concaveness_threshold) {
      break;
    }
    ++d.rings;
  }
  d.seconds_features = seconds_since(start);

  // Boundary (plateau) vertices: concave or hyperbolic at the ring's own scale.
  const auto regions_start = std::chrono::steady_clock::now();
  std::vector<unsigned char> is_boundary(static_cast<size_t>(n), 0);
  for (int v = 0; v < n; ++v) {
    const double scale = d.rings * radius(v);
    if (scale <= 0.0) continue;
    const bool concave = measure(v) > options.concaveness_threshold;
    const bool hyperbolic = options.use_curvature &&
                            -features.curvature(v) * scale * scale > options.curvature_threshold;
    d.concave_vertices += concave;
    d.hyperbolic_vertices += hyperbolic;
    if (concave || hyperbolic) is_boundary[static_cast<size_t>(v)] = 1;
  }
  d.boundary_vertices = static_cast<int>(std::count(is_boundary.begin(), is_boundary.end(), 1));
  d.concaveness_threshold = options.concaveness_threshold;
  d.curvature_threshold = options.curvature_threshold;

  std::vector<int> component;
  d.components = segmentation_detail::label_components(adjacency, component);
  std::vector<int> labels;
  const int basins = segmentation_detail::label_basins(adjacency, is_boundary, labels);
  const int extra = segmentation_detail::erode_plateaus(vertices, adjacency, labels, basins);
  d.regions_before_merging = basins + extra;
  d.seconds_regions = seconds_since(regions_start);

  const auto merge_start = std::chrono::steady_clock::now();
  Eigen::VectorXi region = Eigen::Map<const Eigen::VectorXi>(labels.data(), n);
  RegionMergingOptions merging;
  merging.min_area_fraction = options.min_part_area_fraction;
  const RegionMergingResult merged = merge_small_regions(
      vertices, faces, segmentation_detail::vertex_cell_areas(adjacency, geometry), region, merging);
  d.merges = merged.merges;
  MeshSegmentation result = build_mesh_segmentation(vertices, faces, region);
  d.regions_after_merging = result.num_parts();
  d.seconds_merging = seconds_since(merge_start);
  d.seconds_total = seconds_since(start);
  result.diagnostics = d;
  return result;
}

}  // namespace gbc
