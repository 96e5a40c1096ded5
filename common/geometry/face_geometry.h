#pragma once

#include <Eigen/Core>

namespace gbc {

/// Per-face quantities every vertex feature is built from, computed once per mesh so that
/// ring passes only add precomputed numbers.
struct FaceGeometry {
  Eigen::VectorXd areas;          ///< #F, m^2
  Eigen::MatrixXd normals;        ///< #F x 3 unit normals by the right-hand rule on the winding; zero rows for degenerate faces
  Eigen::MatrixXd centroids;      ///< #F x 3, m
  Eigen::MatrixXd corner_angles;  ///< #F x 3, radians; (f, c) is the interior angle at vertex faces(f, c)
  int num_degenerate_faces = 0;   ///< faces of zero area (collinear or repeated corners)
};

/// Areas, unit normals, centroids and corner angles of every face.
///
/// @param vertices #V x 3 positions, metres.
/// @param faces    #F x 3 zero-based indices; counter-clockwise seen from outside gives outward normals.
/// Angles use atan2(|a x b|, a . b), accurate near 0 and pi, and 0 at a zero-length edge.
/// @throws std::invalid_argument on wrong shapes, non-finite coordinates or indices out of range.
FaceGeometry compute_face_geometry(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                   const Eigen::Ref<const Eigen::MatrixXi>& faces);

}  // namespace gbc
