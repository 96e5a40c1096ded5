#include "mesh/vertex_normals.h"

#include <Eigen/Geometry>
#include <sstream>
#include <stdexcept>

namespace gbc {
namespace {

void check_shapes(const char* who, const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                  const Eigen::Ref<const Eigen::MatrixXi>& faces) {
  if ((vertices.rows() > 0 && vertices.cols() != 3) || (faces.rows() > 0 && faces.cols() != 3)) {
    std::ostringstream msg;
    msg << who << ": expected #V x 3 vertices and #F x 3 faces, got " << vertices.rows() << " x "
        << vertices.cols() << " and " << faces.rows() << " x " << faces.cols();
    throw std::invalid_argument(msg.str());
  }
  const Eigen::Index n = vertices.rows();
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      if (faces(f, c) < 0 || faces(f, c) >= n) {
        std::ostringstream msg;
        msg << who << ": face " << f << " = (" << faces(f, 0) << ", " << faces(f, 1) << ", "
            << faces(f, 2) << ") has an index outside [0, " << n << ")";
        throw std::invalid_argument(msg.str());
      }
    }
  }
}

Eigen::Vector3d face_cross(const Eigen::Ref<const Eigen::MatrixXd>& v,
                           const Eigen::Ref<const Eigen::MatrixXi>& f, Eigen::Index i) {
  const Eigen::Vector3d a = v.row(f(i, 0)).transpose();
  const Eigen::Vector3d b = v.row(f(i, 1)).transpose();
  const Eigen::Vector3d c = v.row(f(i, 2)).transpose();
  return (b - a).cross(c - a);
}

}  // namespace

Eigen::MatrixXd compute_vertex_normals(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                       const Eigen::Ref<const Eigen::MatrixXi>& faces) {
  check_shapes("compute_vertex_normals", vertices, faces);
  Eigen::MatrixXd normals = Eigen::MatrixXd::Zero(vertices.rows(), 3);
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const Eigen::RowVector3d n = face_cross(vertices, faces, f).transpose();  // 2 * area * unit normal
    for (int c = 0; c < 3; ++c) normals.row(faces(f, c)) += n;
  }
  for (Eigen::Index i = 0; i < normals.rows(); ++i) {
    const double len = normals.row(i).norm();
    if (len > 0.0) normals.row(i) /= len;
  }
  return normals;
}

Eigen::MatrixXd compute_face_normals(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                     const Eigen::Ref<const Eigen::MatrixXi>& faces) {
  check_shapes("compute_face_normals", vertices, faces);
  Eigen::MatrixXd normals = Eigen::MatrixXd::Zero(faces.rows(), 3);
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector3d n = face_cross(vertices, faces, f);
    const double len = n.norm();
    if (len > 0.0) normals.row(f) = n.transpose() / len;
  }
  return normals;
}

}  // namespace gbc
