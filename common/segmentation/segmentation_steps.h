#pragma once

// Internal to common/segmentation: the steps Chen's and Zhang's methods share.
// Not part of the public API.

#include <Eigen/Core>
#include <chrono>
#include <string>
#include <vector>

#include "geometry/face_geometry.h"
#include "geometry/vertex_adjacency.h"
#include "segmentation/mesh_segmentation.h"

namespace gbc {
namespace segmentation_detail {

/// Local length scale of every vertex, m: the area-weighted mean distance from the vertex to the
/// centroids of its faces (the radius of its one-ring patch). Unlike the global mean edge length
/// it follows the local tessellation, which on CAD meshes varies a hundredfold between a fan of
/// slivers and a fine fillet. 0 for isolated vertices.
Eigen::VectorXd one_ring_radius(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                const VertexAdjacency& adjacency, const FaceGeometry& geometry);

/// Vertex-connected components: component[v] in [0, count); returns count.
int label_components(const VertexAdjacency& adjacency, std::vector<int>& component);

/// Minima detection: every connected set of non-boundary vertices gets its own label
/// 0, 1, ...; boundary vertices get -1. Returns the number of basins.
int label_basins(const VertexAdjacency& adjacency, const std::vector<unsigned char>& is_boundary,
                 std::vector<int>& labels);

/// Plateau erosion: every vertex labelled -1 takes the label of the basin nearest to it along
/// the mesh edges (multi-source Dijkstra from all basins at once, edge lengths as weights), so
/// plateaus are eaten from the basins outward and the cut settles in their middle. Vertices that
/// no basin reaches (a component with no basin) get one new label per component.
/// Returns the number of labels created for basin-less components.
int erode_plateaus(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                   const VertexAdjacency& adjacency, std::vector<int>& labels, int next_label);

/// Median of |x - median(x)| (0 for an empty vector): a spread robust to the few true features.
double median_absolute_deviation(const Eigen::Ref<const Eigen::VectorXd>& x);

/// Barycentric cell areas from face areas (sum of A_f / 3 over the faces at the vertex), m^2.
Eigen::VectorXd vertex_cell_areas(const VertexAdjacency& adjacency, const FaceGeometry& geometry);

/// Ratio of the 90th to the 10th percentile of the (unique) edge lengths: about 2 on a uniform
/// tessellation, tens on a CAD export whose fans of slivers meet fine fillets. 1 without
/// edges; +inf if the 10th percentile is 0 and the 90th is not.
double edge_length_spread(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const VertexAdjacency& adjacency);

/// Median over the vertices with a star of |d_s| / r, d_s the one-ring concaveness (eq. 3.4)
/// and r the one-ring radius: dimensionless roughness, the sagitta of the surface at the scale
/// of an edge (r kappa / 2 on a smooth surface; the noise over r on a noisy one).
double one_ring_roughness(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const VertexAdjacency& adjacency,
                          const FaceGeometry& geometry);

/// Throws std::invalid_argument "<who>: the mesh is empty (...)" when either array has no rows.
void require_non_empty(const char* who, const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                       const Eigen::Ref<const Eigen::MatrixXi>& faces);

/// The last step both methods share: regions under `min_part_area_fraction` of the area merge
/// into their longest-boundary neighbour (none when 0), the result is built, and `d` gets the
/// merge count, the part count and the merging and total times (from `merge_start`, `start`).
MeshSegmentation merge_and_build(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                 const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                 const Eigen::Ref<const Eigen::VectorXd>& cell_area, const std::vector<int>& labels,
                                 double min_part_area_fraction, SegmentationDiagnostics d,
                                 std::chrono::steady_clock::time_point start);

/// Seconds since `start` (steady clock).
double seconds_since(std::chrono::steady_clock::time_point start);

}  // namespace segmentation_detail
}  // namespace gbc
