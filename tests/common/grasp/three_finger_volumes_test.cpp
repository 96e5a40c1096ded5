#include "grasp/three_finger_volumes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "contact_fixture_shapes.h"
#include "grasp/grasp_candidates.h"
#include "grasp/grasp_random.h"
#include "grasp/new_force_closure.h"
#include "grasp/wrench_determinants.h"
#include "mesh/vertex_normals.h"
#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

using Shape = ContactFixtureShape;

// Compares the closed form with the elimination's largest normalised volume on random triples.
void expect_equals_elimination(const Shape& s, const WrenchOptions& w, const Eigen::Vector3d& com, int triples) {
  const GraspCandidates candidates(s.positions, s.normals, com, w);
  ASSERT_NE(candidates.three_finger_volumes(), nullptr);
  const ThreeFingerVolumes& closed = *candidates.three_finger_volumes();
  const WrenchMatrix& edges = candidates.edge_wrenches();
  GraspRandom rng(7);
  WrenchDeterminants d;
  WrenchMatrix first(6, 9);
  int compared = 0;
  for (int t = 0; t < triples; ++t) {
    const auto count = static_cast<std::uint64_t>(candidates.size());
    const int a = static_cast<int>(rng.index(count)), b = static_cast<int>(rng.index(count)), c = static_cast<int>(rng.index(count));
    if (a == b || b == c || a == c) continue;
    first << edges.middleCols(3 * a, 3), edges.middleCols(3 * b, 3), edges.middleCols(3 * c, 3);
    d.reset(first);
    const double exact = d.full_rank() ? d.max_volume() : 0.0;
    const double fast = closed.max_volume(a, b, c);
    ASSERT_NEAR(fast, exact, 1e-11 * std::max(exact, 1e-3))
        << s.name << " mu " << w.mu << " torque_length " << w.torque_length << " fingers " << a << " " << b << " " << c;
    ++compared;
  }
  EXPECT_GT(compared, triples / 2) << s.name;
}

TEST(ThreeFingerVolumes, EqualsTheEliminationsLargestNormalisedVolumeOnEveryFixtureShape) {
  for (const Shape& s : contact_fixture_shapes()) {
    for (const double mu : {0.2, 0.5, 1.5}) {
      for (const double length : {0.0, 0.05, 0.3}) {
        WrenchOptions w;
        w.mu = mu;
        w.torque_length = length;
        expect_equals_elimination(s, w, s.com, 300);
      }
    }
    // Neither the torque reference nor the scale enters the null space: any centre works.
    WrenchOptions w;
    w.torque_length = 0.07;
    expect_equals_elimination(s, w, s.com + Eigen::Vector3d(0.03, -0.02, 0.05), 300);
  }
}

// force_closure decides what the elimination's positive-dependency test decides, on random
// triples of every fixture shape, narrow to wide cones, and leaves few draws undecided.
TEST(ThreeFingerVolumes, ForceClosureAgreesWithTheElimination) {
  for (const Shape& s : contact_fixture_shapes()) {
    for (const double mu : {0.2, 0.5, 1.5}) {
      WrenchOptions w;
      w.mu = mu;
      w.torque_length = 0.05;
      const GraspCandidates candidates(s.positions, s.normals, s.com, w);
      const ThreeFingerVolumes& closed_form = *candidates.three_finger_volumes();
      const WrenchMatrix& edges = candidates.edge_wrenches();
      NewForceClosureTest test;
      WrenchMatrix first(6, 9);
      GraspRandom rng(5);
      const auto count = static_cast<std::uint64_t>(candidates.size());
      int decided = 0, undecided = 0, closed = 0;
      for (int t = 0; t < 1500; ++t) {
        const int a = static_cast<int>(rng.index(count)), b = static_cast<int>(rng.index(count)), c = static_cast<int>(rng.index(count));
        if (a == b || b == c || a == c) continue;
        first << edges.middleCols(3 * a, 3), edges.middleCols(3 * b, 3), edges.middleCols(3 * c, 3);
        test.reset(first);
        if (!test.has_bases()) continue;
        const std::optional<bool> fast = closed_form.force_closure(a, b, c, 1e-12);
        if (!fast.has_value()) {
          ++undecided;
          continue;
        }
        ++decided;
        closed += *fast;
        ASSERT_EQ(*fast, test.first_fingers_closure()) << s.name << " mu " << mu << " fingers " << a << " " << b << " " << c;
      }
      EXPECT_LT(undecided, decided / 100 + 1) << s.name << " mu " << mu;
      if (s.name == "sphere") {
        EXPECT_GT(closed, decided / 10) << "mu " << mu << ": " << closed << " of " << decided << " closed";
      }
    }
  }
}

TEST(ThreeFingerVolumes, AlignedFingersHaveNoVolume) {
  // Prop. 18: three contacts on one line never give rank 6, whatever their normals.
  Eigen::MatrixXd positions(3, 3), normals(3, 3);
  positions << 0, 0, 0, 0.01, 0.02, 0.03, 0.02, 0.04, 0.06;
  normals << 1, 0, 0, 0, 1, 0, 0.3, -0.2, 1;
  WrenchOptions w;
  w.torque_length = 0.05;
  const GraspCandidates candidates(positions, normals, Eigen::Vector3d(0.01, 0.0, 0.02), w);
  EXPECT_NEAR(candidates.three_finger_volumes()->max_volume(0, 1, 2), 0.0, 1e-12);
}

TEST(ThreeFingerVolumes, NarrowConesAreLeftToTheElimination) {
  const TriangleMesh sphere = make_uv_sphere(0.05, 6, 8);
  const Eigen::MatrixXd normals = compute_vertex_normals(sphere.vertices(), sphere.faces());
  WrenchOptions w;
  w.mu = 1e-6;  // |det| of the unit edges ~2.6 mu^2, below kMinEdgeDeterminant
  const GraspCandidates candidates(sphere.vertices(), normals, Eigen::Vector3d::Zero(), w);
  EXPECT_EQ(candidates.three_finger_volumes()->max_volume(0, 5, 9), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(candidates.three_finger_volumes()->force_closure(0, 5, 9, 1e-12).has_value());
}

TEST(ThreeFingerVolumes, NeedsThreeConeEdges) {
  const TriangleMesh sphere = make_uv_sphere(0.05, 6, 8);
  const Eigen::MatrixXd normals = compute_vertex_normals(sphere.vertices(), sphere.faces());
  WrenchOptions w;
  w.edges = 4;
  const GraspCandidates candidates(sphere.vertices(), normals, Eigen::Vector3d::Zero(), w);
  EXPECT_EQ(candidates.three_finger_volumes(), nullptr);
  try {
    ThreeFingerVolumes(candidates.positions(), candidates.edge_wrenches(), w);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("edges 4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gbc
