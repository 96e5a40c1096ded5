#pragma once

#include <Eigen/Core>

#include "geometry/face_geometry.h"
#include "geometry/vertex_adjacency.h"

namespace gbc {

/// What the angle deficit means at a vertex on an open boundary (an edge with one face).
enum class BoundaryCurvature {
  /// pi - sum(theta): the turning angle of the boundary curve (discrete geodesic curvature),
  /// the term that makes sum(deficits) = 2 pi chi hold on meshes with boundary (Gauss-Bonnet).
  /// A straight border reads 0, a convex corner of a flat sheet pi/2 (> 0) and the rim of a
  /// hole cut into a surface < 0, i.e. hyperbolic: choose kZero if holes are scan artefacts.
  kTurningAngle,
  /// 0: boundary vertices read as parabolic, so they never become curvature boundaries.
  kZero,
};

struct GaussianCurvatureOptions {
  BoundaryCurvature boundary = BoundaryCurvature::kTurningAngle;  ///< deficit rule at boundary vertices
};

struct GaussianCurvatureResult {
  Eigen::VectorXd curvature;      ///< #V, 1/m^2: thesis eq. 3.1, angle_deficit / vertex_area (0 where the area is 0)
  Eigen::VectorXd angle_deficit;  ///< #V, radians: 2 pi - sum(theta_i) inside, boundary rule on the boundary, 0 if isolated
  Eigen::VectorXd vertex_area;    ///< #V, m^2: sum(A_i) / 3 over the faces at the vertex (barycentric cell)
  double total_angle_deficit = 0.0;  ///< sum of angle_deficit; 2 pi chi (4 pi for a sphere) with kTurningAngle
  int num_boundary_vertices = 0;  ///< vertices on an edge with one face
  int num_isolated_vertices = 0;  ///< vertices in no face (curvature 0)
  int num_negative = 0;           ///< hyperbolic vertices (curvature < 0)
};

/// Discrete Gaussian curvature by angle deficit, thesis eq. 3.1 (Zhang et al. 2002):
///   k(p) = 3 (2 pi - sum_i theta_i) / sum_i A_i
/// over the N triangles at p, theta_i the interior angle at p and A_i the triangle's area.
/// Boundary vertices use `options.boundary` in place of 2 pi - sum(theta).
///
/// @param vertices #V x 3 positions, metres.
/// @param faces    #F x 3 zero-based indices (winding does not matter for curvature).
/// @throws std::invalid_argument on wrong shapes, non-finite coordinates or indices out of range.
GaussianCurvatureResult compute_gaussian_curvature(
    const Eigen::Ref<const Eigen::MatrixXd>& vertices,
    const Eigen::Ref<const Eigen::MatrixXi>& faces, const GaussianCurvatureOptions& options = {});

/// Same from precomputed parts (no validation beyond size consistency).
/// @param faces      #F x 3 zero-based indices.
/// @param adjacency  build_vertex_adjacency(faces, #V).
/// @param geometry   compute_face_geometry(vertices, faces).
/// @throws std::logic_error if the three do not describe the same mesh sizes.
GaussianCurvatureResult compute_gaussian_curvature(const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                                   const VertexAdjacency& adjacency,
                                                   const FaceGeometry& geometry,
                                                   const GaussianCurvatureOptions& options = {});

}  // namespace gbc
