#pragma once

#include <Eigen/Core>
#include <vector>

namespace gbc {

/// Points on some faces of a triangle mesh, with the faces' normals.
struct FaceSamples {
  Eigen::MatrixXd points;   ///< #S x 3, each on its face, in the mesh's unit
  Eigen::MatrixXd normals;  ///< #S x 3 unit normals of their faces, by the winding (counter-clockwise from outside: outward)
  std::vector<int> faces;   ///< #S the face of each point
};

/// Spreads points over the faces `face_ids` about `spacing` apart, for surfaces whose vertices are
/// far apart: CAD meshes put vertices only where the surface bends, so a straight handle can be
/// long, thin triangles from one end to the other with no vertex in between. A face of area A gets
/// floor(A / spacing^2) points (faces smaller than spacing^2 get none: their own corners are
/// already that close), placed by the R2 low-discrepancy sequence folded into the triangle
/// (Roberts 2018), so they cover even a sliver evenly and the result is deterministic.
/// Zero-area faces get none.
/// @param vertices #V x 3.  @param faces #F x 3 zero-based indices.
/// @param face_ids faces to sample, indices into `faces` (repeats sample a face again).
/// @param spacing  > 0, in the vertices' unit.
/// @throws std::invalid_argument on malformed arrays, an index out of range, or spacing not > 0
///         and finite (the values named).
FaceSamples sample_faces(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                         const std::vector<int>& face_ids, double spacing);

}  // namespace gbc
