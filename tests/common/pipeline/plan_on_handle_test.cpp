// plan_on_handle: the planning stage on a chosen handle part.
#include "pipeline/plan_on_handle.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "mesh/vertex_normals.h"
#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

// An assembly of two interpenetrating closed bodies: a body ball and a "handle" ball pushed
// halfway into it. The handle's vertices inside the body are inside material: no contact there.
TEST(PlanOnHandle, HandlePointsInsideAnotherBodyAreNotCandidates) {
  const TriangleMesh body = make_uv_sphere(0.04, 20, 40);
  const TriangleMesh handle = make_uv_sphere(0.025, 16, 32);
  const Eigen::Vector3d handle_centre(0.045, 0.0, 0.0);
  const Eigen::Index nb = body.vertices().rows();
  Eigen::MatrixXd v(nb + handle.vertices().rows(), 3);
  v << body.vertices(), handle.vertices().rowwise() + handle_centre.transpose();
  Eigen::MatrixXi f(body.faces().rows() + handle.faces().rows(), 3);
  f << body.faces(), handle.faces().array() + static_cast<int>(nb);
  const Eigen::MatrixXd normals = compute_vertex_normals(v, f);
  std::vector<int> handle_vertices;
  int inside = 0;
  for (Eigen::Index i = nb; i < v.rows(); ++i) {
    handle_vertices.push_back(static_cast<int>(i));
    inside += v.row(i).norm() < 0.04 - 1e-4 ? 1 : 0;
  }
  ASSERT_GT(inside, 10);

  HandlePlanOptions options;
  options.planner.seed = 3;
  const HandlePlan plan = plan_on_handle(v, f, normals, 1, handle_vertices, Superquadric(), options);
  EXPECT_GE(plan.hidden_vertices, inside - 2);  // vertices on the intersection curve may go either way
  EXPECT_LE(plan.hidden_vertices, inside + 2);
  EXPECT_EQ(static_cast<size_t>(plan.vertex_candidates + plan.hidden_vertices), handle_vertices.size());
  EXPECT_GT(plan.hidden_samples, 0);
  ASSERT_EQ(plan.candidate_positions.rows(), static_cast<Eigen::Index>(plan.candidate_vertices.size()));
  for (Eigen::Index i = 0; i < plan.candidate_positions.rows(); ++i) {
    EXPECT_GT(plan.candidate_positions.row(i).norm(), 0.04 - 1e-3) << "candidate " << i << " is inside the body";
  }
  ASSERT_TRUE(plan.certified()) << plan.grasp.why;
  for (const Contact& c : plan.grasp.contacts) EXPECT_GT(c.position().norm(), 0.04 - 1e-3);

  // The same handle alone: every vertex is a candidate.
  const Eigen::MatrixXd alone = handle.vertices().rowwise() + handle_centre.transpose();
  std::vector<int> all(static_cast<size_t>(alone.rows()));
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const HandlePlan lone = plan_on_handle(alone, handle.faces(), compute_vertex_normals(alone, handle.faces()), 0, all,
                                         Superquadric(), options);
  EXPECT_EQ(lone.hidden_vertices, 0);
  EXPECT_EQ(lone.hidden_samples, 0);
  EXPECT_EQ(static_cast<size_t>(lone.vertex_candidates), all.size());
}

// A CAD handle: a 20 cm bar whose faces are long slivers from one end to the other, with
// vertices at its ends only. Points sampled on its faces put candidates along its whole length,
// each on its face with the face's outward normal, and the grasp may use them.
TEST(PlanOnHandle, PointsOnLongFacesAreCandidatesBetweenFarVertices) {
  const double half = 0.1, r = 0.015;
  Eigen::MatrixXd v(8, 3);
  v << -half, -r, -r, half, -r, -r, half, r, -r, -half, r, -r, -half, -r, r, half, -r, r, half, r, r, -half, r, r;
  Eigen::MatrixXi f(12, 3);
  f << 0, 3, 2, 0, 2, 1, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 2, 3, 7, 2, 7, 6, 1, 2, 6, 1, 6, 5, 0, 4, 7, 0, 7, 3;
  const Eigen::MatrixXd normals = compute_vertex_normals(v, f);
  const std::vector<int> all{0, 1, 2, 3, 4, 5, 6, 7};
  HandlePlanOptions options;
  options.planner.wrenches.torque_length = 0.1;
  const HandlePlan plan = plan_on_handle(v, f, normals, 0, all, Superquadric(), options);
  EXPECT_EQ(plan.vertex_candidates, 8);
  const int samples = static_cast<int>(plan.candidate_vertices.size()) - plan.vertex_candidates;
  EXPECT_GT(samples, options.surface_samples / 2);
  EXPECT_LE(samples, options.surface_samples);
  int middle = 0;
  for (int i = plan.vertex_candidates; i < static_cast<int>(plan.candidate_vertices.size()); ++i) {
    EXPECT_EQ(plan.candidate_vertices[static_cast<size_t>(i)], -1);
    const int face = plan.candidate_faces[static_cast<size_t>(i)];
    ASSERT_GE(face, 0);
    const Eigen::Vector3d p = plan.candidate_positions.row(i).transpose();
    const Eigen::Vector3d n = plan.candidate_normals.row(i).transpose();
    const Eigen::Vector3d a = v.row(f(face, 0)).transpose();
    const Eigen::Vector3d ab = v.row(f(face, 1)).transpose() - a;
    const Eigen::Vector3d ac = v.row(f(face, 2)).transpose() - a;
    const Eigen::Vector3d outward = ab.cross(ac).normalized();
    EXPECT_NEAR(n.dot(outward), 1.0, 1e-12) << i;
    EXPECT_NEAR((p - a).dot(outward), 0.0, 1e-12) << i;  // on the face's plane
    EXPECT_LE(p.cwiseAbs().maxCoeff(), half + 1e-12);
    middle += std::abs(p.x()) < half / 2;
  }
  EXPECT_GT(middle, samples / 3);
  ASSERT_TRUE(plan.certified()) << plan.grasp.why;
  ASSERT_EQ(plan.contact_vertices.size(), plan.grasp.contacts.size());
  ASSERT_EQ(plan.contact_faces.size(), plan.grasp.contacts.size());
  for (size_t i = 0; i < plan.contact_vertices.size(); ++i) {
    EXPECT_NE(plan.contact_vertices[i] < 0, plan.contact_faces[i] < 0) << "a contact is a vertex or a face point";
  }
  options.surface_samples = 0;
  EXPECT_EQ(plan_on_handle(v, f, normals, 0, all, Superquadric(), options).candidate_vertices.size(), 8u);
}

// The hand's approach axis: the fit's long axis (z when bent), through the fit's centre unless
// that lies off the handle's points.
TEST(PlanOnHandle, HandleAxisIsTheFitsLongAxisThroughTheHandle) {
  Eigen::MatrixXd points(4, 3);
  points << -0.1, 0, 0, 0.1, 0, 0, 0, 0.01, 0, 0, -0.01, 0.01;
  SuperquadricParameters p;
  p.size = Eigen::Vector3d(0.1, 0.01, 0.03);  // longest along local x
  p.rotation = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // local x -> world y
  p.translation = Eigen::Vector3d(0.01, 0.0, 0.0);
  HandleAxis axis = handle_axis_of(Superquadric(p), points);
  EXPECT_NEAR(std::abs(axis.direction.normalized().dot(Eigen::Vector3d::UnitY())), 1.0, 1e-12);
  EXPECT_TRUE(axis.point.isApprox(p.translation));
  p.k = 2.0;  // bent: the arc's axis z, whatever the sizes
  axis = handle_axis_of(Superquadric(p), points);
  EXPECT_NEAR(std::abs(axis.direction.normalized().dot(Eigen::Vector3d::UnitZ())), 1.0, 1e-12);
  p.k = 0.0;
  p.translation = Eigen::Vector3d(0.0, 0.33, 0.0);  // a poor fit, centred off the handle
  axis = handle_axis_of(Superquadric(p), points);
  EXPECT_TRUE(axis.point.isApprox(Eigen::Vector3d(points.colwise().mean().transpose())));
  EXPECT_TRUE(handle_axis_of(Superquadric(p), Eigen::MatrixXd(0, 3)).point.isApprox(p.translation));
}

}  // namespace
}  // namespace gbc
