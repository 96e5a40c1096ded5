#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "grasp/contact_wrenches.h"
#include "grasp/three_finger_volumes.h"

namespace gbc {

/// How far points stray from a line: the line runs through the two farthest points (beyond 16
/// points: from the first point to the point farthest from it, O(k) instead of O(k^2)).
struct LineSpread {
  double span = 0.0;          ///< length of that line segment, m
  double max_distance = 0.0;  ///< largest distance of a point from the line, m
};

/// @param points k x 3, m. @return span 0 for fewer than 2 distinct points.
LineSpread line_spread(const Eigen::Ref<const Eigen::MatrixXd>& points);

class GraspCandidates;

/// Largest component, along the mean outward normal of the used candidates, of any of their
/// friction-cone edges. Negative: every cone points away from that direction (all normals nearly
/// parallel, e.g. a flat patch), so no combination of contact forces pushes along it and force
/// closure is impossible. +infinity when the mean normal (nearly) vanishes.
/// @param used one flag per candidate, or nullptr for all.
double cone_margin_along_mean_normal(const GraspCandidates& candidates, const std::vector<char>* used);

/// Candidate fingertip locations with their primitive and normal wrenches computed once (the
/// thesis' "wrenches associated to each of its vertices are firstly computed", 4.4), so that a
/// search, or many searches, only index into them.
///
/// Invariants: positions and normals are #C x 3 and finite, normals unit; edge_wrenches() is
/// 6 x (#C m) with column i m + j = edge j of candidate i; normal_wrenches() is 6 x #C.
class GraspCandidates {
 public:
  /// @param positions      #C x 3 points, metres, object frame (e.g. the handle's vertices).
  /// @param normals        #C x 3 outward normals, any positive length (normalised here).
  /// @param center_of_mass torque reference, metres (volume centroid of the whole object).
  /// @param wrenches       friction model and torque scale.
  /// @param part           part label given to the contacts built from these candidates (-1: unknown).
  /// @throws std::invalid_argument on mismatched shapes, non-finite values, a zero normal (the
  ///         message names the row) or invalid wrench options.
  explicit GraspCandidates(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                           const Eigen::Ref<const Eigen::MatrixXd>& normals,
                           const Eigen::Vector3d& center_of_mass, const WrenchOptions& wrenches,
                           int part = -1);

  int size() const { return static_cast<int>(positions_.rows()); }
  const Eigen::MatrixXd& positions() const { return positions_; }
  const Eigen::MatrixXd& normals() const { return normals_; }
  const Eigen::Vector3d& center_of_mass() const { return center_of_mass_; }
  const WrenchOptions& wrench_options() const { return wrenches_; }
  int part() const { return part_; }
  const WrenchMatrix& edge_wrenches() const { return edge_wrenches_; }
  const WrenchMatrix& normal_wrenches() const { return normal_wrenches_; }
  /// line_spread of all positions, computed once (the planner's alignment check).
  const LineSpread& spread() const { return spread_; }
  /// cone_margin_along_mean_normal of all candidates, computed once (the planner's one-sided check).
  double cone_margin() const { return cone_margin_; }
  /// The closed-form quality(L) of three fingers (ThreeFingerVolumes) over these candidates, or
  /// nullptr unless the cones have 3 edges.
  const ThreeFingerVolumes* three_finger_volumes() const { return three_finger_volumes_ ? &*three_finger_volumes_ : nullptr; }

 private:
  Eigen::MatrixXd positions_;
  Eigen::MatrixXd normals_;
  Eigen::Vector3d center_of_mass_;
  WrenchOptions wrenches_;
  int part_;
  WrenchMatrix edge_wrenches_;
  WrenchMatrix normal_wrenches_;
  LineSpread spread_;
  double cone_margin_ = 0.0;
  std::optional<ThreeFingerVolumes> three_finger_volumes_;
};

}  // namespace gbc
