#pragma once

#include <Eigen/Core>

#include "grasp/contact_wrenches.h"

namespace gbc {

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

 private:
  Eigen::MatrixXd positions_;
  Eigen::MatrixXd normals_;
  Eigen::Vector3d center_of_mass_;
  WrenchOptions wrenches_;
  int part_;
  WrenchMatrix edge_wrenches_;
  WrenchMatrix normal_wrenches_;
};

}  // namespace gbc
