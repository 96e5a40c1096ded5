#include "geometry/input_checks.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gbc {
namespace geometry_detail {

void check_mesh_arrays(const char* caller, const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                       const Eigen::Ref<const Eigen::MatrixXi>& faces) {
  if (vertices.cols() != 3 && vertices.rows() != 0) {
    std::ostringstream msg;
    msg << caller << ": vertices must be #V x 3, got " << vertices.rows() << " x "
        << vertices.cols();
    throw std::invalid_argument(msg.str());
  }
  if (faces.cols() != 3 && faces.rows() != 0) {
    std::ostringstream msg;
    msg << caller << ": faces must be #F x 3, got " << faces.rows() << " x " << faces.cols();
    throw std::invalid_argument(msg.str());
  }
  if (vertices.rows() > 0) {
    for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
      if (!std::isfinite(vertices(i, 0)) || !std::isfinite(vertices(i, 1)) ||
          !std::isfinite(vertices(i, 2))) {
        std::ostringstream msg;
        msg << caller << ": vertex " << i << " has a non-finite coordinate (" << vertices(i, 0)
            << ", " << vertices(i, 1) << ", " << vertices(i, 2) << ")";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  const Eigen::Index n = vertices.rows();
  if (faces.rows() > 0) {
    for (Eigen::Index f = 0; f < faces.rows(); ++f) {
      for (int c = 0; c < 3; ++c) {
        if (faces(f, c) < 0 || faces(f, c) >= n) {
          std::ostringstream msg;
          msg << caller << ": face " << f << " = (" << faces(f, 0) << ", " << faces(f, 1) << ", "
              << faces(f, 2) << ") has an index outside [0, " << n << ")";
          throw std::invalid_argument(msg.str());
        }
      }
    }
  }
}

void require(bool condition, const char* what) {
  if (!condition) throw std::logic_error(what);
}

}  // namespace geometry_detail
}  // namespace gbc
