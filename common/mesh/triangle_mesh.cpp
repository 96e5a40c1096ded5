#include "mesh/triangle_mesh.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace gbc {

TriangleMesh::TriangleMesh() : vertices_(0, 3), faces_(0, 3) {}

TriangleMesh::TriangleMesh(Eigen::MatrixXd vertices, Eigen::MatrixXi faces)
    : vertices_(std::move(vertices)), faces_(std::move(faces)) {
  if (vertices_.cols() != 3 && !(vertices_.rows() == 0)) {
    std::ostringstream msg;
    msg << "TriangleMesh: vertices must be #V x 3, got " << vertices_.rows() << " x "
        << vertices_.cols();
    throw std::invalid_argument(msg.str());
  }
  if (faces_.cols() != 3 && !(faces_.rows() == 0)) {
    std::ostringstream msg;
    msg << "TriangleMesh: faces must be #F x 3, got " << faces_.rows() << " x " << faces_.cols();
    throw std::invalid_argument(msg.str());
  }
  if (vertices_.rows() == 0) vertices_.resize(0, 3);
  if (faces_.rows() == 0) faces_.resize(0, 3);
  for (Eigen::Index i = 0; i < vertices_.rows(); ++i) {
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(vertices_(i, c))) {
        std::ostringstream msg;
        msg << "TriangleMesh: vertex " << i << " has a non-finite coordinate (" << vertices_(i, 0)
            << ", " << vertices_(i, 1) << ", " << vertices_(i, 2) << ")";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  const Eigen::Index n = vertices_.rows();
  for (Eigen::Index f = 0; f < faces_.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      if (faces_(f, c) < 0 || faces_(f, c) >= n) {
        std::ostringstream msg;
        msg << "TriangleMesh: face " << f << " = (" << faces_(f, 0) << ", " << faces_(f, 1) << ", "
            << faces_(f, 2) << ") has an index outside [0, " << n << ")";
        throw std::invalid_argument(msg.str());
      }
    }
  }
}

}  // namespace gbc
