#include "segmentation/zhang_segmentation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/face_geometry.h"
#include "geometry/gaussian_curvature.h"
#include "geometry/vertex_adjacency.h"
#include "segmentation/segmentation_steps.h"

namespace gbc {

using segmentation_detail::seconds_since;

MeshSegmentation segment_zhang(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                               const Eigen::Ref<const Eigen::MatrixXi>& faces,
                               const ZhangSegmentationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (!(options.curvature_threshold >= 0.0) || !std::isfinite(options.curvature_threshold)) {
    throw std::invalid_argument("segment_zhang: curvature_threshold must be finite and >= 0, got " +
                                std::to_string(options.curvature_threshold));
  }
  if (!(options.min_part_area_fraction >= 0.0 && options.min_part_area_fraction < 1.0)) {
    throw std::invalid_argument("segment_zhang: min_part_area_fraction must be in [0, 1), got " +
                                std::to_string(options.min_part_area_fraction));
  }
  if (options.boundary_dilation < 0 || options.boundary_dilation > 16) {
    throw std::invalid_argument("segment_zhang: boundary_dilation must be in [0, 16], got " +
                                std::to_string(options.boundary_dilation));
  }
  segmentation_detail::require_non_empty("segment_zhang", vertices, faces);
  const FaceGeometry geometry = compute_face_geometry(vertices, faces);  // validates the arrays
  const VertexAdjacency adjacency = build_vertex_adjacency(faces, static_cast<int>(vertices.rows()));
  const int n = adjacency.num_vertices();
  GaussianCurvatureOptions curvature_options;
  curvature_options.boundary = BoundaryCurvature::kZero;
  const GaussianCurvatureResult curvature =
      compute_gaussian_curvature(faces, adjacency, geometry, curvature_options);
  const Eigen::VectorXd radius = segmentation_detail::one_ring_radius(vertices, adjacency, geometry);

  SegmentationDiagnostics d;
  d.method = "zhang";
  d.rings = 1;
  d.curvature_threshold = options.curvature_threshold;
  d.seconds_features = seconds_since(start);

  const auto regions_start = std::chrono::steady_clock::now();
  std::vector<unsigned char> is_boundary(static_cast<size_t>(n), 0);
  for (int v = 0; v < n; ++v) {
    const double r2 = radius(v) * radius(v);
    if (-curvature.curvature(v) * r2 > options.curvature_threshold) is_boundary[static_cast<size_t>(v)] = 1;
  }
  d.hyperbolic_vertices = static_cast<int>(std::count(is_boundary.begin(), is_boundary.end(), 1));
  // A crease that runs through triangles leaves hyperbolic vertices on alternate sides with
  // gaps between them; growing the boundary by a ring closes the cut (thesis 3.5.1.3: the
  // boundary must separate the seeds of different parts).
  for (int ring = 0; ring < options.boundary_dilation; ++ring) {
    std::vector<unsigned char> grown_boundary = is_boundary;
    for (int v = 0; v < n; ++v) {
      if (!is_boundary[static_cast<size_t>(v)]) continue;
      for (int u : adjacency.neighbours(v)) grown_boundary[static_cast<size_t>(u)] = 1;
    }
    is_boundary.swap(grown_boundary);
  }
  d.boundary_vertices = static_cast<int>(std::count(is_boundary.begin(), is_boundary.end(), 1));
  std::vector<int> component;
  d.components = segmentation_detail::label_components(adjacency, component);
  std::vector<int> labels;
  const int regions = segmentation_detail::label_basins(adjacency, is_boundary, labels);
  // Each boundary vertex: the label of its nearest neighbour that is a grown seed.
  std::vector<int> grown = labels;
  for (int v = 0; v < n; ++v) {
    if (!is_boundary[static_cast<size_t>(v)]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (int u : adjacency.neighbours(v)) {
      if (labels[static_cast<size_t>(u)] < 0) continue;
      const double dist = (vertices.row(u) - vertices.row(v)).squaredNorm();
      if (dist < best) {
        best = dist;
        grown[static_cast<size_t>(v)] = labels[static_cast<size_t>(u)];
      }
    }
  }
  // Isolated leftovers join the nearest labelled region (or form one per seedless component).
  const int extra = segmentation_detail::erode_plateaus(vertices, adjacency, grown, regions);
  d.regions_before_merging = regions + extra;
  d.seconds_regions = seconds_since(regions_start);

  return segmentation_detail::merge_and_build(vertices, faces, curvature.vertex_area, grown,
                                              options.min_part_area_fraction, d, start);
}

}  // namespace gbc
