#include "mesh/box_tree.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace gbc {

BoxTree::BoxTree(const Eigen::Ref<const Eigen::MatrixXd>& lo, const Eigen::Ref<const Eigen::MatrixXd>& hi,
                 const Eigen::Ref<const Eigen::MatrixXd>& centres)
    : order_(static_cast<size_t>(lo.rows())) {
  if (order_.empty()) return;
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(order_.size() / 2 + 2);
  build(lo, hi, centres, 0, static_cast<int>(order_.size()));
}

int BoxTree::build(const Eigen::Ref<const Eigen::MatrixXd>& lo, const Eigen::Ref<const Eigen::MatrixXd>& hi,
                   const Eigen::Ref<const Eigen::MatrixXd>& centres, int first, int count) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3d box_lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), box_hi = -box_lo;
  Eigen::Vector3d centre_lo = box_lo, centre_hi = box_hi;
  for (int k = first; k < first + count; ++k) {
    const int i = order_[static_cast<size_t>(k)];
    box_lo = box_lo.cwiseMin(lo.row(i).transpose());
    box_hi = box_hi.cwiseMax(hi.row(i).transpose());
    centre_lo = centre_lo.cwiseMin(centres.row(i).transpose());
    centre_hi = centre_hi.cwiseMax(centres.row(i).transpose());
  }
  nodes_[static_cast<size_t>(id)].lo = box_lo;
  nodes_[static_cast<size_t>(id)].hi = box_hi;
  if (count <= 4) {
    nodes_[static_cast<size_t>(id)].first = first;
    nodes_[static_cast<size_t>(id)].count = count;
    return id;
  }
  Eigen::Index axis = 0;
  (centre_hi - centre_lo).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](int x, int y) { return centres(x, axis) < centres(y, axis); });
  const int left = build(lo, hi, centres, first, half);
  const int right = build(lo, hi, centres, first + half, count - half);
  nodes_[static_cast<size_t>(id)].left = left;
  nodes_[static_cast<size_t>(id)].right = right;
  return id;
}

}  // namespace gbc
