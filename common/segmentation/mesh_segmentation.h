#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace gbc {

/// One part of a segmented mesh.
struct MeshPart {
  std::vector<int> vertices;  ///< vertex indices, ascending
  std::vector<int> faces;     ///< face indices, ascending (faces whose label is this part)
  double area = 0.0;          ///< m^2, sum of the barycentric cells of `vertices`
};

/// An edge of the part adjacency graph: parts a < b touch along a boundary of this length.
struct PartAdjacency {
  int a = 0;
  int b = 0;
  double boundary_length = 0.0;  ///< m, along the cut through the faces they share (edge midpoints)
};

/// What a segmentation run did, for logs and benchmarks.
struct SegmentationDiagnostics {
  std::string method;                 ///< "chen" or "zhang"
  int rings = 0;                      ///< neighbourhood ring count the features used (0: the geodesic radius patch)
  double patch_radius = 0.0;          ///< m, radius patch: the largest per-component radius used (0 with rings)
  int patch_samples = 0;              ///< radius patch: vertices the patch features were evaluated at
  double mean_patch_vertices = 0.0;   ///< radius patch: mean vertices per patch
  int stopped_patches = 0;            ///< radius patch: sample patches that stopped short of the radius to stay on one side of a thin part
  bool rings_from_density = false;    ///< true when the ring count was chosen from the mesh density
  double edge_spread = 0.0;           ///< Chen: 90th / 10th percentile edge length (the tessellation statistic of the automatic choice; 0 when not measured)
  double roughness = 0.0;             ///< Chen: median one-ring |d_s| / r of the input (0 when not measured)
  double roughness_ratio = 0.0;       ///< Chen: roughness after 5 Taubin steps over roughness before (the noise test; 0 when not measured)
  bool noisy = false;                 ///< Chen: the noise test fired, the features were computed on the smoothed mesh
  int denoise_iterations = 0;         ///< Chen: Taubin iterations applied before the features
  double concaveness_spread = 0.0;    ///< median absolute deviation of d_s / scale at the neighbourhood used (a noise level)
  double boundary_area_fraction = 0.0; ///< fraction of the surface area the boundary vertices cover
  int rings_narrowed = 0;             ///< rings taken off the density rule because the boundary covered too much (see max_boundary_fraction)
  int patch_narrowed = 0;             ///< radius patch: times the radius was narrowed because the boundary band leaked (see patch_narrowing)
  int boundary_vertices = 0;          ///< vertices marked boundary (plateau) before growing / erosion
  int hyperbolic_vertices = 0;        ///< of them, marked by the curvature test
  int concave_vertices = 0;           ///< of them, marked by the concaveness test (Chen only)
  double curvature_threshold = 0.0;   ///< 1/m^2, the curvature below which a vertex was boundary
  double concaveness_threshold = 0.0; ///< dimensionless, d_s / local scale above which a vertex was boundary
  int components = 0;                 ///< vertex-connected components of the mesh
  int regions_before_merging = 0;     ///< basins (Chen) or grown regions (Zhang)
  int regions_after_merging = 0;      ///< parts in the result
  int merges = 0;                     ///< region merges performed
  double seconds_features = 0.0;      ///< curvature and concaveness
  double seconds_regions = 0.0;       ///< minima detection and plateau erosion / region growing
  double seconds_merging = 0.0;       ///< region merging and building the result
  double seconds_total = 0.0;         ///< whole call
};

/// A mesh cut into parts. Part labels are 0..parts.size()-1, ordered by decreasing area.
struct MeshSegmentation {
  Eigen::VectorXi vertex_labels;        ///< #V part label of every vertex
  Eigen::VectorXi face_labels;          ///< #F part label of every face (majority of its corners; if all differ, the largest part among them)
  std::vector<MeshPart> parts;          ///< per part: vertices, faces, area
  std::vector<PartAdjacency> adjacency; ///< part adjacency graph, sorted by (a, b)
  SegmentationDiagnostics diagnostics;  ///< counts and timings

  int num_parts() const { return static_cast<int>(parts.size()); }
};

/// Builds the result from per-vertex region labels (any non-negative ids): relabels the
/// regions 0..P-1 by decreasing area (ties by smallest vertex index), derives face labels,
/// part vertex and face lists, areas and the adjacency graph with boundary lengths.
/// Diagnostics are left default.
///
/// @param vertices       #V x 3 positions, m.
/// @param faces          #F x 3 zero-based indices.
/// @param vertex_labels  #V region ids >= 0.
/// @throws std::invalid_argument on wrong sizes or a negative label.
MeshSegmentation build_mesh_segmentation(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                         const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                         const Eigen::Ref<const Eigen::VectorXi>& vertex_labels);

/// The segmentation summary as one JSON object: method, parts [{label, vertices, faces, area}],
/// adjacency [{a, b, boundary_length}], diagnostics {...}. Areas and lengths are multiplied by
/// `length_scale` (and its square) so that a caller can report in the file's own unit.
std::string to_json(const MeshSegmentation& segmentation, double length_scale = 1.0);

}  // namespace gbc
