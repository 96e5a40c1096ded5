// plan_on_handle: the planning stage on a chosen handle part.
#include "pipeline/plan_on_handle.h"

#include <gtest/gtest.h>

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
  EXPECT_EQ(plan.candidate_vertices.size() + static_cast<size_t>(plan.hidden_vertices), handle_vertices.size());
  for (int c : plan.candidate_vertices) EXPECT_GT(v.row(c).norm(), 0.04 - 1e-3) << "candidate " << c << " is inside the body";
  ASSERT_TRUE(plan.certified()) << plan.grasp.why;
  for (int c : plan.contact_vertices) EXPECT_GT(v.row(c).norm(), 0.04 - 1e-3) << "contact " << c;

  // The same handle alone: every vertex is a candidate.
  const Eigen::MatrixXd alone = handle.vertices().rowwise() + handle_centre.transpose();
  std::vector<int> all(static_cast<size_t>(alone.rows()));
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const HandlePlan lone = plan_on_handle(alone, handle.faces(), compute_vertex_normals(alone, handle.faces()), 0, all,
                                         Superquadric(), options);
  EXPECT_EQ(lone.hidden_vertices, 0);
  EXPECT_EQ(lone.candidate_vertices.size(), all.size());
}

}  // namespace
}  // namespace gbc
