#include "geometry/face_geometry.h"

#include <Eigen/Geometry>
#include <cmath>

#include "geometry/input_checks.h"

namespace gbc {

FaceGeometry compute_face_geometry(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                   const Eigen::Ref<const Eigen::MatrixXi>& faces) {
  geometry_detail::check_mesh_arrays("compute_face_geometry", vertices, faces);
  const Eigen::Index nf = faces.rows();
  FaceGeometry g;
  g.areas.resize(nf);
  g.normals.resize(nf, 3);
  g.centroids.resize(nf, 3);
  g.corner_angles.resize(nf, 3);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Eigen::Vector3d p[3] = {vertices.row(faces(f, 0)).transpose(),
                                  vertices.row(faces(f, 1)).transpose(),
                                  vertices.row(faces(f, 2)).transpose()};
    const Eigen::Vector3d cross = (p[1] - p[0]).cross(p[2] - p[0]);
    const double twice_area = cross.norm();
    g.areas(f) = 0.5 * twice_area;
    if (twice_area > 0.0) {
      g.normals.row(f) = (cross / twice_area).transpose();
    } else {
      g.normals.row(f).setZero();
      ++g.num_degenerate_faces;
    }
    g.centroids.row(f) = ((p[0] + p[1] + p[2]) / 3.0).transpose();
    // |a x b| is twice the area at every corner, so one cross product serves all three.
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d a = p[(c + 1) % 3] - p[c];
      const Eigen::Vector3d b = p[(c + 2) % 3] - p[c];
      g.corner_angles(f, c) = std::atan2(twice_area, a.dot(b));
    }
  }
  return g;
}

}  // namespace gbc
