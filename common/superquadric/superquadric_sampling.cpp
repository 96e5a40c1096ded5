#include "superquadric/superquadric_sampling.h"

#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "superquadric/superquadric_mesh.h"

namespace gbc {

Eigen::MatrixXd sample_superquadric_surface(const Superquadric& sq, int count, std::uint32_t seed) {
  if (count < 0) {
    throw std::invalid_argument("sample_superquadric_surface: count must be >= 0; got " +
                                std::to_string(count));
  }
  const TriangleMesh mesh = make_superquadric_mesh(sq, 48, 96);
  const Eigen::MatrixXd& v = mesh.vertices();
  const Eigen::MatrixXi& f = mesh.faces();
  std::vector<double> cumulative(static_cast<size_t>(f.rows()));
  double total = 0.0;
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    const Eigen::Vector3d a = v.row(f(i, 0)).transpose();
    const Eigen::Vector3d b = v.row(f(i, 1)).transpose();
    const Eigen::Vector3d c = v.row(f(i, 2)).transpose();
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative[static_cast<size_t>(i)] = total;
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::MatrixXd points(count, 3);
  for (int n = 0; n < count; ++n) {
    const double pick = unit(rng) * total;
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), pick);
    const Eigen::Index i = std::min<Eigen::Index>(it - cumulative.begin(), f.rows() - 1);
    double s = unit(rng);
    double t = unit(rng);
    if (s + t > 1.0) {
      s = 1.0 - s;
      t = 1.0 - t;
    }
    const Eigen::Vector3d a = v.row(f(i, 0)).transpose();
    const Eigen::Vector3d b = v.row(f(i, 1)).transpose();
    const Eigen::Vector3d c = v.row(f(i, 2)).transpose();
    const Eigen::Vector3d p = a + s * (b - a) + t * (c - a);
    const Eigen::Vector3d canonical = sq.world_to_canonical(p);
    const double scale = sq.canonical_radial_scale(canonical);
    points.row(n) = (scale > 0.0 ? sq.canonical_to_world(canonical / scale) : p).transpose();
  }
  return points;
}

}  // namespace gbc
