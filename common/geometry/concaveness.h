#pragma once

#include <Eigen/Core>

#include "geometry/face_geometry.h"
#include "geometry/vertex_adjacency.h"

namespace gbc {

struct ConcavenessResult {
  Eigen::VectorXd signed_distance;  ///< #V, m: d_s of thesis eq. 3.4; > 0 concave, <= 0 convex
  Eigen::VectorXd scaled;           ///< #V, dimensionless: d_s / mean_edge_length (0 if that is 0)
  Eigen::MatrixXd plane_normals;    ///< #V x 3 unit average-plane normal N_p (eq. 3.2, normalised)
  Eigen::MatrixXd plane_centres;    ///< #V x 3 average-plane centre p_c, m (eq. 3.2)
  double mean_edge_length = 0.0;    ///< m, the scale used by `scaled`
  int num_concave = 0;              ///< vertices with d_s > 0
  int num_undefined = 0;            ///< isolated vertices, zero-area stars or cancelling normals (d_s = 0)
};

/// Signed concaveness of every vertex by the average plane of Schroeder et al. 1992 (thesis
/// eqs. 3.2-3.4, used by Chen & Georganas 2006). Over the N faces around p:
///   N_p = sum(n_i A_i) / sum(A_i),  p_c = sum(c_i A_i) / sum(A_i),  d_s = (p_c - p) . N_p
/// with A_i, n_i, c_i the area, unit normal and centroid of face i (the thesis' "p_i of the
/// adjacent face"). N_p is normalised so that |d_s| is the distance of eq. 3.3; the sign is
/// unchanged. With outward normals, p_c lies below a convex vertex (d_s <= 0, convex) and above
/// a vertex in a valley or crease (d_s > 0, concave), as in thesis fig. 3.13.
///
/// @param vertices #V x 3 positions, metres.
/// @param faces    #F x 3 zero-based indices, counter-clockwise seen from outside; a mesh wound
///                 the other way swaps concave and convex.
/// @throws std::invalid_argument on wrong shapes, non-finite coordinates or indices out of range.
ConcavenessResult compute_concaveness(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                      const Eigen::Ref<const Eigen::MatrixXi>& faces);

/// Same from precomputed parts.
/// @param adjacency  build_vertex_adjacency(faces, #V).
/// @param geometry   compute_face_geometry(vertices, faces).
/// @throws std::logic_error if the parts disagree on #V or #F.
ConcavenessResult compute_concaveness(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                      const VertexAdjacency& adjacency,
                                      const FaceGeometry& geometry);

}  // namespace gbc
