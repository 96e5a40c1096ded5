#pragma once

#include <Eigen/Core>

namespace gbc {

/// Area-weighted per-vertex normals: each vertex gets the normalised sum of the
/// (unnormalised) cross products of its incident faces, so large faces weigh more and the
/// result does not depend on how finely flat regions are triangulated.
///
/// @param vertices #V x 3 positions (any unit).
/// @param faces    #F x 3 zero-based indices; normals follow the winding (counter-clockwise
///                 seen from the side the normal points to).
/// @return #V x 3 unit normals; a vertex with no incident face of positive area gets (0, 0, 0).
/// @throws std::invalid_argument if an index is outside [0, #V) or a shape is wrong.
Eigen::MatrixXd compute_vertex_normals(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                       const Eigen::Ref<const Eigen::MatrixXi>& faces);

/// Unit face normals (#F x 3), (0, 0, 0) for zero-area faces. Same arguments as above.
Eigen::MatrixXd compute_face_normals(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                     const Eigen::Ref<const Eigen::MatrixXi>& faces);

}  // namespace gbc
