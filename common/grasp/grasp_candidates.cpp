#include "grasp/grasp_candidates.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gbc {

LineSpread line_spread(const Eigen::Ref<const Eigen::MatrixXd>& points) {
  LineSpread out;
  const Eigen::Index k = points.rows();
  if (k < 2) return out;
  Eigen::Index a = 0;
  Eigen::Index b = 0;
  double span2 = 0.0;
  if (k <= 16) {
    for (Eigen::Index i = 0; i < k; ++i) {
      for (Eigen::Index j = i + 1; j < k; ++j) {
        const double d2 = (points.row(i) - points.row(j)).squaredNorm();
        if (d2 > span2) {
          span2 = d2;
          a = i;
          b = j;
        }
      }
    }
  } else {
    // Large sets (all candidates): the line through a point and the point farthest from it,
    // whose length is at least half the diameter.
    for (Eigen::Index j = 1; j < k; ++j) {
      const double d2 = (points.row(j) - points.row(0)).squaredNorm();
      if (d2 > span2) {
        span2 = d2;
        b = j;
      }
    }
  }
  if (!(span2 > 0.0)) return out;
  out.span = std::sqrt(span2);
  const Eigen::Vector3d origin = points.row(a).transpose();
  const Eigen::Vector3d axis = (points.row(b).transpose() - origin) / out.span;
  for (Eigen::Index i = 0; i < k; ++i) {
    const Eigen::Vector3d v = points.row(i).transpose() - origin;
    out.max_distance = std::max(out.max_distance, (v - v.dot(axis) * axis).norm());
  }
  return out;
}

double cone_margin_along_mean_normal(const GraspCandidates& candidates, const std::vector<char>* used) {
  const int count = candidates.size();
  const int m = candidates.wrench_options().edges;
  const Eigen::MatrixXd& normals = candidates.normals();
  const WrenchMatrix& edges = candidates.edge_wrenches();
  auto is_used = [&](int i) { return used == nullptr || (*used)[static_cast<std::size_t>(i)] != 0; };
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int used_count = 0;
  for (int i = 0; i < count; ++i) {
    if (!is_used(i)) continue;
    mean += normals.row(i).transpose();
    ++used_count;
  }
  if (!(mean.norm() > 1e-9 * used_count)) return std::numeric_limits<double>::infinity();
  mean.normalize();
  double most = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) {
    if (!is_used(i)) continue;
    most = std::max(most, (mean.transpose() * edges.block(0, i * m, 3, m)).maxCoeff());
  }
  return most;
}

GraspCandidates::GraspCandidates(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                 const Eigen::Ref<const Eigen::MatrixXd>& normals,
                                 const Eigen::Vector3d& center_of_mass, const WrenchOptions& wrenches,
                                 int part)
    : positions_(positions), normals_(normals), center_of_mass_(center_of_mass), wrenches_(wrenches),
      part_(part) {
  // Validates shapes, finiteness, normals and options.
  candidate_wrenches(positions_, normals_, center_of_mass_, wrenches_, edge_wrenches_, normal_wrenches_);
  normals_.rowwise().normalize();
  spread_ = line_spread(positions_);
  cone_margin_ = cone_margin_along_mean_normal(*this, nullptr);
  if (wrenches_.edges == 3) three_finger_volumes_.emplace(positions_, edge_wrenches_, wrenches_);
}

}  // namespace gbc
