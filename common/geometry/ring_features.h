#pragma once

#include <Eigen/Core>

#include "geometry/face_geometry.h"
#include "geometry/gaussian_curvature.h"
#include "geometry/vertex_adjacency.h"

namespace gbc {

struct RingFeaturesOptions {
  int rings = 1;  ///< k >= 1, the neighbourhood's ring count (thesis 5.1.1: 1 for coarse meshes, 3 for a noisy 7k-vertex one, 6 for 120k-180k-vertex scans)
  BoundaryCurvature boundary = BoundaryCurvature::kTurningAngle;  ///< deficit rule at open-boundary vertices
  int threads = 0;  ///< worker threads; 0 = hardware concurrency (one thread below 20,000 vertices); results are identical for every value
};

struct RingFeatures {
  Eigen::VectorXd curvature;           ///< #V, 1/m^2: k-ring Gaussian curvature (see compute_ring_features)
  Eigen::VectorXd curvature_scaled;    ///< #V, dimensionless: curvature * mean_edge_length^2
  Eigen::VectorXd concaveness;         ///< #V, m: k-ring signed distance d_s; > 0 concave, <= 0 convex
  Eigen::VectorXd concaveness_scaled;  ///< #V, dimensionless: concaveness / mean_edge_length
  Eigen::MatrixXd plane_normals;       ///< #V x 3 unit normal of the k-ring average plane (zero if undefined)
  double mean_edge_length = 0.0;       ///< m, over unique edges
  int rings = 0;                       ///< k used
  int threads_used = 0;                ///< worker threads actually run
  int num_hyperbolic = 0;              ///< vertices with curvature < 0
  int num_concave = 0;                 ///< vertices with concaveness > 0
  int num_boundary_vertices = 0;       ///< vertices on an open boundary
  double mean_ring_vertices = 0.0;     ///< mean size of the (k-1)-ring R the features sum over
  int max_ring_vertices = 0;           ///< largest R (high-valence poles make it large)
  double seconds = 0.0;                ///< wall time of the whole call
};

/// Gaussian curvature and signed concaveness of every vertex over its k-ring neighbourhood
/// (Chen & Georganas 2006, thesis 3.5.1.4 and 5.1.1), both reducing exactly to the one-ring
/// thesis equations at k = 1.
///
/// Let R = the (k-1)-ring of p (vertices within k-1 edges; R = {p} at k = 1). The stars of R
/// (faces with a corner in R) are exactly the faces spanned by the k-ring, the patch P.
///  - curvature: K_k(p) = sum_{v in R} delta(v) / sum_{v in R} A(v), with delta the angle
///    deficit and A = sum(A_i)/3 of eq. 3.1. By discrete Gauss-Bonnet the numerator is the
///    integrated curvature of the union of R's barycentric cells, so K_k is the mean Gaussian
///    curvature over a geodesic disc of about k edges; at k = 1 it is eq. 3.1.
///  - concaveness: eqs. 3.2-3.4 with the sums over the N faces at p replaced by sums over the
///    stars of R: N = normalised sum_{v in R} sum_{f at v} A_f n_f,
///    p_c = sum_{v in R} sum_{f at v} A_f c_f / sum_{v in R} sum_{f at v} A_f,
///    d_s = (p_c - p) . N. This is the average plane of P with each face weighted by how many
///    of its corners lie in R (1 or 2 on the rim, 3 inside): a kernel that tapers towards the
///    rim and lets the pass add one precomputed record per ring vertex instead of visiting
///    every patch face. At k = 1 it is compute_concaveness() exactly.
///
/// Cost: one stamp-based BFS of depth k-1 per vertex over per-vertex records, split over
/// threads by vertex blocks (each vertex's result depends only on the mesh, so the thread count
/// does not change a bit).
///
/// @param vertices #V x 3 positions, metres.
/// @param faces    #F x 3 zero-based indices, counter-clockwise seen from outside.
/// @throws std::invalid_argument on wrong shapes, non-finite coordinates, indices out of range,
///         rings < 1 or threads < 0.
RingFeatures compute_ring_features(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                   const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                   const RingFeaturesOptions& options = {});

/// Same from a precomputed adjacency and face geometry (for callers that already hold them,
/// e.g. to try several ring counts). Does not re-validate the mesh arrays.
/// @param adjacency  build_vertex_adjacency(faces, #V).
/// @param geometry   compute_face_geometry(vertices, faces).
/// @throws std::invalid_argument on rings < 1 or threads < 0.
/// @throws std::logic_error if the parts disagree on #V or #F.
RingFeatures compute_ring_features(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                   const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                   const VertexAdjacency& adjacency, const FaceGeometry& geometry,
                                   const RingFeaturesOptions& options = {});

}  // namespace gbc
