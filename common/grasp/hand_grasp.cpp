#include "grasp/hand_grasp.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "grasp/contact_wrenches.h"

namespace gbc {

namespace {

Eigen::Vector3d unit_axis(const HandleAxis& axis) {
  const double length = axis.direction.norm();
  if (!axis.point.allFinite() || !axis.direction.allFinite() || !(length > 1e-12)) {
    std::ostringstream os;
    os << "HandleAxis: point must be finite and direction finite and non-zero, got point ("
       << axis.point.transpose() << "), direction (" << axis.direction.transpose() << ")";
    throw std::invalid_argument(os.str());
  }
  return axis.direction / length;
}

}  // namespace

PalmPlacement place_hand(const HandModel& hand, const HandleAxis& axis,
                         const Eigen::Ref<const Eigen::MatrixXd>& positions, double azimuth, bool flip,
                         const Eigen::Vector3d& toward) {
  check_hand_model(hand);
  const Eigen::Vector3d a = unit_axis(axis);
  // Reference approach: towards `toward` across the axis (any perpendicular when it is on the axis).
  Eigen::Vector3d u = toward - axis.point;
  u -= u.dot(a) * a;
  if (!(u.norm() > 1e-9)) u = tangent_frame(a).col(0);
  u.normalize();
  const Eigen::Vector3d v = a.cross(u);
  PalmPlacement p;
  p.azimuth = azimuth;
  const Eigen::Vector3d z = std::cos(azimuth) * u + std::sin(azimuth) * v;
  const Eigen::Vector3d x = flip ? Eigen::Vector3d(-a) : a;
  p.rotation.col(0) = x;
  p.rotation.col(1) = z.cross(x);
  p.rotation.col(2) = z;
  // Approach along z until the palm plane is palm_clearance from the nearest handle point.
  double nearest = 0.0;
  for (Eigen::Index i = 0; i < positions.rows(); ++i) {
    const double d = z.dot(positions.row(i).transpose() - axis.point);
    nearest = i == 0 ? d : std::min(nearest, d);
  }
  p.standoff = hand.palm_clearance - nearest;
  p.origin = axis.point - p.standoff * z;
  p.reachable.resize(hand.fingers.size());
  for (std::size_t f = 0; f < hand.fingers.size(); ++f) {
    const Eigen::Vector3d c = p.origin + p.rotation * hand.fingers[f].center;
    const double r2 = hand.fingers[f].reach * hand.fingers[f].reach;
    for (Eigen::Index i = 0; i < positions.rows(); ++i) {
      if ((positions.row(i).transpose() - c).squaredNorm() <= r2) p.reachable[f].push_back(static_cast<int>(i));
    }
  }
  return p;
}

HandGraspResult plan_hand_grasp(const GraspCandidates& candidates, const HandModel& hand,
                                const HandleAxis& axis, const HandGraspOptions& options) {
  check_hand_model(hand);
  unit_axis(axis);
  if (options.approach_directions < 1) {
    throw std::invalid_argument("HandGraspOptions: approach_directions must be >= 1, got " +
                                std::to_string(options.approach_directions));
  }
  if (options.min_reachable < 1) {
    throw std::invalid_argument("HandGraspOptions: min_reachable must be >= 1, got " +
                                std::to_string(options.min_reachable));
  }
  GraspPlannerOptions planner = options.planner;
  planner.fingers = static_cast<int>(hand.fingers.size());
  planner.min_spacing = std::max(planner.min_spacing, hand.finger_width);
  check_grasp_planner_options(planner);

  // Azimuths 0, +d, -d, +2d, ... (nearest to the centre-of-mass side first), each with x and -x.
  const int k = options.approach_directions;
  const double step = 2.0 * M_PI / k;
  std::vector<double> azimuths{0.0};
  for (int i = 1; static_cast<int>(azimuths.size()) < k; ++i) {
    azimuths.push_back(i * step);
    if (static_cast<int>(azimuths.size()) < k) azimuths.push_back(-i * step);
  }

  HandGraspResult result;
  int best_worst = -1;
  std::size_t best_finger = 0;
  for (const double azimuth : azimuths) {
    for (const bool flip : {false, true}) {
      PalmPlacement palm = place_hand(hand, axis, candidates.positions(), azimuth, flip,
                                      candidates.center_of_mass());
      ++result.placements_tried;
      std::size_t worst_finger = 0;
      for (std::size_t f = 1; f < palm.reachable.size(); ++f) {
        if (palm.reachable[f].size() < palm.reachable[worst_finger].size()) worst_finger = f;
      }
      const int worst = static_cast<int>(palm.reachable[worst_finger].size());
      const bool plannable = worst >= options.min_reachable;
      if (!plannable && worst <= best_worst) continue;
      if (!plannable) {
        best_worst = worst;
        best_finger = worst_finger;
        result.palm = std::move(palm);
        continue;
      }
      ++result.placements_planned;
      planner.finger_candidates = palm.reachable;
      GraspPlanResult plan = plan_grasp(candidates, planner);
      const bool found = plan.status == GraspStatus::kForceClosure;
      if (found || result.placements_planned == 1) {
        result.grasp = std::move(plan);
        result.palm = std::move(palm);
        best_worst = std::max(best_worst, worst);
      }
      if (found) {
        result.status = GraspStatus::kForceClosure;
        result.reason = NoGraspReason::kNone;
        result.why.clear();
        return result;
      }
    }
  }
  result.status = GraspStatus::kNoGrasp;
  std::ostringstream why;
  if (result.placements_planned == 0) {
    result.reason = NoGraspReason::kOutOfReach;
    why << "hand '" << hand.name << "' reaches the handle from none of " << result.placements_tried
        << " placements: at best finger '" << hand.fingers[best_finger].name << "' reaches "
        << std::max(best_worst, 0) << " candidate points (" << options.min_reachable
        << " needed); the hand is too small or too far for this handle";
  } else {
    result.reason = result.grasp.reason;
    why << "no force-closure grasp within reach at any of " << result.placements_planned
        << " reachable placements (first: " << result.grasp.why << ")";
  }
  result.why = why.str();
  return result;
}

}  // namespace gbc
