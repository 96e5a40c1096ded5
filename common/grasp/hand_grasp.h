#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "grasp/grasp_candidates.h"
#include "grasp/grasp_planner.h"
#include "grasp/hand_model.h"

namespace gbc {

/// The handle's axis, from its fitted superquadric (its z axis: point = the superquadric's centre,
/// direction = its third rotation column), object frame, metres. Taken as an input so that
/// gbc/grasp does not depend on gbc/superquadric.
struct HandleAxis {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();      ///< a point on the axis (the handle's centre)
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ(); ///< axis direction, any positive length
};

/// Where the palm is put, and what each finger reaches from there.
struct PalmPlacement {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< palm axes x, y, z (columns) in the object frame: x along the axis, z the approach
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();        ///< palm centre, object frame, m
  double azimuth = 0.0;     ///< approach direction's angle about the axis, rad (0: towards the centre of mass)
  double standoff = 0.0;    ///< distance from the axis point back to the palm centre along -z, m
  std::vector<std::vector<int>> reachable;  ///< per finger (hand order), candidate rows inside its reach sphere
};

/// Options of plan_hand_grasp.
struct HandGraspOptions {
  GraspPlannerOptions planner;    ///< search options; fingers is set to the hand's, min_spacing to at least finger_width, finger_candidates to each placement's reach; budgets apply per placement
  int approach_directions = 8;    ///< azimuths about the axis tried (each with the hand as is and turned over, x -> -x), nearest to "towards the centre of mass" first
  int min_reachable = 3;          ///< a placement is planned only if every finger reaches at least this many candidates
};

/// Outcome of plan_hand_grasp, with diagnostics.
struct HandGraspResult {
  GraspStatus status = GraspStatus::kNoGrasp;   ///< found or not
  NoGraspReason reason = NoGraspReason::kNone;  ///< kOutOfReach: no placement lets every finger reach the handle
  std::string why;                              ///< one human sentence (empty on success)
  GraspPlanResult grasp;                        ///< the plan at the returned placement; contact i is finger i
  PalmPlacement palm;                           ///< placement of the grasp (on failure: the one whose worst finger reached most)
  int placements_tried = 0;                     ///< placements examined
  int placements_planned = 0;                   ///< of them, placements where every finger reached min_reachable candidates
};

/// Places the palm for one approach (5.3.2: "move the hand towards the handle until this object
/// sub-part is reachable"): palm x along the axis (turned over when flip), palm z perpendicular
/// to it at `azimuth` about the axis from the direction towards `toward` (the object's centre of
/// mass, so the hand comes from outside the handle), and the palm moved along z from far away
/// until its plane is palm_clearance from the nearest handle point. Then lists, per finger, the
/// candidates inside its reach sphere. Collisions with the rest of the object and between fingers
/// are not modelled.
/// @param positions #C x 3 handle candidate points, object frame.
/// @throws std::invalid_argument for an invalid hand or a zero / non-finite axis.
PalmPlacement place_hand(const HandModel& hand, const HandleAxis& axis,
                         const Eigen::Ref<const Eigen::MatrixXd>& positions, double azimuth, bool flip,
                         const Eigen::Vector3d& toward);

/// Plans an n-finger force-closure grasp reachable by a hand (thesis 5.3.2, the RLG adaptation):
/// for each placement (place_hand, approach_directions x 2, nearest to the centre-of-mass side
/// first), finger i draws only handle points inside its reach sphere and the nth finger is
/// solved inside its own (plan_grasp with finger_candidates); the first force-closure grasp wins.
/// A hand that reaches the handle from no placement is a status (kOutOfReach), not an exception.
/// @throws std::invalid_argument for an invalid hand, axis or options.
HandGraspResult plan_hand_grasp(const GraspCandidates& candidates, const HandModel& hand,
                                const HandleAxis& axis, const HandGraspOptions& options = {});

}  // namespace gbc
