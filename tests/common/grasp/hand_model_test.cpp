// Hand model (thesis 5.3.2): YAML reading with documented defaults and field-naming errors, the
// shipped hands, and reach-limited planning on a synthetic handle.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>
#include <string>

#include "grasp/force_closure_certificate.h"
#include "grasp/grasp_candidates.h"
#include "grasp/hand_grasp.h"
#include "grasp/hand_model.h"

namespace gbc {
namespace {

// Points and outward normals of a closed cylinder's side, axis x, centred at the origin.
struct Handle {
  Eigen::MatrixXd positions, normals;
};

Handle cylinder(double radius, double length, int around, int along) {
  Handle h;
  h.positions.resize(around * along, 3);
  h.normals.resize(around * along, 3);
  for (int j = 0; j < along; ++j) {
    for (int i = 0; i < around; ++i) {
      const double t = 2.0 * M_PI * i / around;
      const int r = j * around + i;
      const double x = -0.5 * length + length * j / (along - 1);
      h.positions.row(r) << x, radius * std::cos(t), radius * std::sin(t);
      h.normals.row(r) << 0.0, std::cos(t), std::sin(t);
    }
  }
  return h;
}

std::string expect_throw_message(const std::string& yaml) {
  try {
    parse_hand_model(yaml, "test.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception for:\n" << yaml;
  return "";
}

const char* kFourFingers =
    "fingers:\n"
    "  - {base: [0, 0.03, 0], reach: 0.05}\n"
    "  - {base: [0.03, 0.03, 0], reach: 0.05}\n"
    "  - {base: [-0.03, 0.03, 0], reach: 0.05}\n"
    "  - {base: [0, -0.03, 0], reach: 0.05}\n";

TEST(HandModelTest, AbsentFieldsKeepDocumentedDefaults) {
  const HandModel hand = parse_hand_model(kFourFingers);
  const HandModel defaults;
  EXPECT_EQ(hand.name, "hand");
  EXPECT_DOUBLE_EQ(hand.finger_width, 0.015);
  EXPECT_DOUBLE_EQ(hand.palm_clearance, 0.01);
  EXPECT_EQ(hand.finger_width, defaults.finger_width);
  EXPECT_EQ(hand.palm_clearance, defaults.palm_clearance);
  ASSERT_EQ(hand.fingers.size(), 4u);
  EXPECT_EQ(hand.fingers[2].name, "finger2");
  EXPECT_EQ(hand.fingers[1].center, hand.fingers[1].base);  // center defaults to base
  EXPECT_DOUBLE_EQ(hand.fingers[3].reach, 0.05);
  EXPECT_DOUBLE_EQ(hand.fingers[3].base.y(), -0.03);
}

TEST(HandModelTest, BadYamlThrowsNamingTheField) {
  std::string m;
  m = expect_throw_message(std::string(kFourFingers) + "  - {base: [0, 0, 0], reach: -0.01}\n");
  EXPECT_NE(m.find("fingers[4].reach"), std::string::npos) << m;
  EXPECT_NE(m.find("-0.01"), std::string::npos) << m;
  m = expect_throw_message("fingers:\n  - {base: [0, 0.03], reach: 0.05}\n");
  EXPECT_NE(m.find("fingers[0].base"), std::string::npos) << m;
  m = expect_throw_message(std::string(kFourFingers) + "  - {base: [0, 0, 0], reech: 0.05}\n");
  EXPECT_NE(m.find("fingers[4].reech"), std::string::npos) << m;
  m = expect_throw_message("fingers:\n  - {base: [0, 0, 0]}\n");
  EXPECT_NE(m.find("fingers[0].reach is required"), std::string::npos) << m;
  m = expect_throw_message(std::string("finger_width: wide\n") + kFourFingers);
  EXPECT_NE(m.find("finger_width"), std::string::npos) << m;
  EXPECT_NE(m.find("wide"), std::string::npos) << m;
  m = expect_throw_message("name: three\nfingers:\n  - {base: [0, 0, 0], reach: 0.05}\n  - {base: [0, 1, 0], reach: 0.05}\n  - {base: [1, 0, 0], reach: 0.05}\n");
  EXPECT_NE(m.find("at least 4 fingers, got 3"), std::string::npos) << m;
  m = expect_throw_message("name: none\n");
  EXPECT_NE(m.find("fingers is required"), std::string::npos) << m;
  m = expect_throw_message("fingers: [ {base: [0, 0, 0], reach: 0.05\n");
  EXPECT_NE(m.find("not valid YAML"), std::string::npos) << m;
  m = expect_throw_message(std::string("palm_clearance: .nan\n") + kFourFingers);
  EXPECT_NE(m.find("palm_clearance"), std::string::npos) << m;
  EXPECT_THROW(load_hand_model("/nonexistent/hand.yaml"), std::invalid_argument);
}

TEST(HandModelTest, ShippedHandsLoad) {
  const HandModel dlr = load_hand_model(std::string(GBC_SOURCE_DIR) + "/deploy/hands/dlr4.yaml");
  EXPECT_EQ(dlr.name, "dlr4");
  ASSERT_EQ(dlr.fingers.size(), 4u);
  EXPECT_EQ(dlr.fingers.back().name, "thumb");  // the nth finger is last
  const HandModel human = load_hand_model(std::string(GBC_SOURCE_DIR) + "/deploy/hands/human5.yaml");
  ASSERT_EQ(human.fingers.size(), 5u);
  EXPECT_EQ(human.fingers.back().name, "thumb");
  for (const HandModel* h : {&dlr, &human}) {
    for (const FingerModel& f : h->fingers) {
      EXPECT_GT(f.reach, 0.0);
      EXPECT_GT(f.center.z(), 0.0);  // reach spheres in front of the palm
    }
  }
}

// Every contact lies in its own finger's sphere at the returned palm placement, the palm keeps its
// clearance from the handle, fingertips keep the finger width apart, and the certificate holds.
void expect_reachable_grasp(const HandModel& hand, std::uint64_t seed) {
  const Handle h = cylinder(0.015, 0.14, 24, 15);
  const Eigen::Vector3d com(0.0, 0.0, -0.06);  // the object's body lies on -z of the handle
  WrenchOptions w;
  w.torque_length = 0.07;
  const GraspCandidates candidates(h.positions, h.normals, com, w);
  HandGraspOptions o;
  o.planner.wrenches = w;
  o.planner.seed = seed;
  o.planner.time_budget_ms = 0.0;  // attempt budgets only: deterministic
  o.planner.max_first_draws = 200000;
  const HandleAxis axis{Eigen::Vector3d::Zero(), Eigen::Vector3d(2.0, 0.0, 0.0)};
  const HandGraspResult r = plan_hand_grasp(candidates, hand, axis, o);
  ASSERT_EQ(r.status, GraspStatus::kForceClosure) << r.why;
  ASSERT_EQ(r.grasp.contacts.size(), hand.fingers.size());
  // Palm frame: x along the axis, z perpendicular (approach), right-handed.
  EXPECT_NEAR(std::abs(r.palm.rotation.col(0).dot(Eigen::Vector3d::UnitX())), 1.0, 1e-12);
  EXPECT_NEAR(r.palm.rotation.col(2).dot(Eigen::Vector3d::UnitX()), 0.0, 1e-12);
  EXPECT_NEAR(r.palm.rotation.determinant(), 1.0, 1e-12);
  for (Eigen::Index i = 0; i < h.positions.rows(); ++i) {
    const Eigen::Vector3d local = r.palm.rotation.transpose() * (h.positions.row(i).transpose() - r.palm.origin);
    EXPECT_GE(local.z(), hand.palm_clearance - 1e-12);
  }
  for (std::size_t f = 0; f < hand.fingers.size(); ++f) {
    const Eigen::Vector3d c = r.palm.origin + r.palm.rotation * hand.fingers[f].center;
    EXPECT_LE((r.grasp.contacts[f].position() - c).norm(), hand.fingers[f].reach + 1e-12)
        << "finger " << hand.fingers[f].name;
    for (std::size_t g = f + 1; g < hand.fingers.size(); ++g) {
      EXPECT_GE((r.grasp.contacts[f].position() - r.grasp.contacts[g].position()).norm(), hand.finger_width);
    }
  }
  ASSERT_TRUE(r.grasp.has_certificate);
  const CertificateCheck check = verify_certificate(r.grasp.contacts, com, w, r.grasp.certificate);
  EXPECT_TRUE(check.valid) << check.reason;
}

TEST(HandGraspTest, DlrHandRespectsReachLimits) {
  const HandModel hand = load_hand_model(std::string(GBC_SOURCE_DIR) + "/deploy/hands/dlr4.yaml");
  for (std::uint64_t seed = 1; seed <= 3; ++seed) expect_reachable_grasp(hand, seed);
}

TEST(HandGraspTest, FiveFingerHandRespectsReachLimits) {
  const HandModel hand = load_hand_model(std::string(GBC_SOURCE_DIR) + "/deploy/hands/human5.yaml");
  expect_reachable_grasp(hand, 5);
}

TEST(HandGraspTest, PlannerDrawsEachFingerInsideItsList) {
  const Handle h = cylinder(0.015, 0.14, 24, 15);
  const GraspCandidates candidates(h.positions, h.normals, Eigen::Vector3d::Zero(), WrenchOptions{});
  GraspPlannerOptions o;
  o.time_budget_ms = 0.0;
  // Finger k may touch only the ring j = 3 k + 1 (0..14 along x) and its neighbours' halves.
  o.finger_candidates.resize(4);
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 24; ++i) o.finger_candidates[static_cast<std::size_t>(k)].push_back((3 * k + 1) * 24 + i);
  const GraspPlanResult r = plan_grasp(candidates, o);
  ASSERT_EQ(r.status, GraspStatus::kForceClosure) << r.why;
  for (int k = 0; k < 4; ++k) EXPECT_EQ(r.candidate_indices[static_cast<std::size_t>(k)] / 24, 3 * k + 1);
  // An empty list is a status; a row out of range or a wrong count throws.
  o.finger_candidates[2].clear();
  EXPECT_EQ(plan_grasp(candidates, o).reason, NoGraspReason::kOutOfReach);
  o.finger_candidates[2].push_back(100000);
  EXPECT_THROW(plan_grasp(candidates, o), std::invalid_argument);
  o.finger_candidates.resize(3);
  EXPECT_THROW(plan_grasp(candidates, o), std::invalid_argument);
}

TEST(HandGraspTest, HandTooSmallGivesAStatus) {
  const Handle h = cylinder(0.01, 0.14, 24, 15);
  const GraspCandidates candidates(h.positions, h.normals, Eigen::Vector3d(0, 0, -0.05), WrenchOptions{});
  HandModel tiny = parse_hand_model(
      "name: tiny\n"
      "fingers:\n"
      "  - {base: [-0.01, 0.01, 0], center: [-0.01, 0.01, 0.05], reach: 0.004}\n"
      "  - {base: [0.0, 0.01, 0], center: [0.0, 0.01, 0.05], reach: 0.004}\n"
      "  - {base: [0.01, 0.01, 0], center: [0.01, 0.01, 0.05], reach: 0.004}\n"
      "  - {base: [0.0, -0.01, 0], center: [0.0, -0.01, 0.05], reach: 0.004}\n");
  const HandleAxis axis{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  const HandGraspResult r = plan_hand_grasp(candidates, tiny, axis);
  EXPECT_EQ(r.status, GraspStatus::kNoGrasp);
  EXPECT_EQ(r.reason, NoGraspReason::kOutOfReach);
  EXPECT_EQ(r.placements_planned, 0);
  EXPECT_EQ(r.placements_tried, 16);
  EXPECT_NE(r.why.find("tiny"), std::string::npos) << r.why;

  // A real hand on a drum 0.6 m across spans only a nearly flat patch: a status, quickly.
  const HandModel dlr = load_hand_model(std::string(GBC_SOURCE_DIR) + "/deploy/hands/dlr4.yaml");
  const Handle drum = cylinder(0.3, 0.14, 360, 15);
  const GraspCandidates big(drum.positions, drum.normals, Eigen::Vector3d::Zero(), WrenchOptions{});
  HandGraspOptions o;
  o.planner.time_budget_ms = 0.0;
  o.planner.max_first_draws = 2000;
  const HandGraspResult d = plan_hand_grasp(big, dlr, axis, o);
  EXPECT_EQ(d.status, GraspStatus::kNoGrasp);
  EXPECT_EQ(d.reason, NoGraspReason::kOneSidedCones) << d.why;
  EXPECT_GT(d.placements_planned, 0);
}

TEST(HandGraspTest, BadAxisThrows) {
  const Handle h = cylinder(0.015, 0.14, 24, 15);
  const GraspCandidates candidates(h.positions, h.normals, Eigen::Vector3d::Zero(), WrenchOptions{});
  const HandModel hand = parse_hand_model(kFourFingers);
  const HandleAxis zero{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  EXPECT_THROW(plan_hand_grasp(candidates, hand, zero), std::invalid_argument);
  HandGraspOptions o;
  o.approach_directions = 0;
  EXPECT_THROW(plan_hand_grasp(candidates, hand, HandleAxis{}, o), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
