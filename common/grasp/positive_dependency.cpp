#include "grasp/positive_dependency.h"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gbc {

bool has_strictly_positive_dependency(const Eigen::Ref<const Eigen::Matrix<double, 6, 3>>& m, double margin) {
  if (!(margin >= 0.0) || !std::isfinite(margin)) {
    std::ostringstream os;
    os << "has_strictly_positive_dependency: margin must be finite and >= 0, got " << margin;
    throw std::invalid_argument(os.str());
  }
  if (!m.allFinite()) throw std::invalid_argument("has_strictly_positive_dependency: m holds a non-finite value");
  // A convex polygon gains at most one vertex per clip: 3 + 6.
  std::array<Eigen::Vector3d, 9> polygon, clipped;
  polygon[0] = Eigen::Vector3d::UnitX();
  polygon[1] = Eigen::Vector3d::UnitY();
  polygon[2] = Eigen::Vector3d::UnitZ();
  int count = 3;
  for (int i = 0; i < 6; ++i) {
    const Eigen::RowVector3d h = m.row(i);
    int kept = 0;
    for (int v = 0; v < count; ++v) {
      const Eigen::Vector3d& p = polygon[static_cast<std::size_t>(v)];
      const Eigen::Vector3d& q = polygon[static_cast<std::size_t>((v + 1) % count)];
      const double hp = h.dot(p), hq = h.dot(q);
      if (hp <= 0.0) clipped[static_cast<std::size_t>(kept++)] = p;
      if ((hp < 0.0 && hq > 0.0) || (hp > 0.0 && hq < 0.0)) {
        clipped[static_cast<std::size_t>(kept++)] = p + (hp / (hp - hq)) * (q - p);
      }
    }
    count = kept;
    if (count == 0) return false;
    polygon.swap(clipped);
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int v = 0; v < count; ++v) centroid += polygon[static_cast<std::size_t>(v)];
  centroid /= count;
  const double scale = 1.0 + m.cwiseAbs().maxCoeff();
  return centroid.minCoeff() > margin && (m * centroid).maxCoeff() < -margin * scale;
}

}  // namespace gbc
