#include "mesh/vertex_normals.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "mesh_test_files.h"

namespace gbc {
namespace {

TEST(VertexNormals, CubeCornersPointAlongTheirDiagonal) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F, Eigen::Vector3d::Zero());
  const Eigen::MatrixXd N = compute_vertex_normals(V, F);
  ASSERT_EQ(N.rows(), 8);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d diag = (V.row(i).transpose() - Eigen::Vector3d::Constant(0.5)).normalized();
    EXPECT_NEAR(N.row(i).norm(), 1.0, 1e-12);
    // Outward, though not exactly diagonal: a corner touches 1 or 2 triangles per side.
    EXPECT_GT(N.row(i).dot(diag), 0.9) << "vertex " << i;
  }
}

TEST(VertexNormals, AreaWeightingFavoursLargeFaces) {
  // A vertex shared by a large triangle in z=0 and a small one in x=0.
  Eigen::MatrixXd V(5, 3);
  V << 0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, -1, 0, 1, 0;
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 0, 4, 3;  // normals +z (area 50) and -x (area 0.5)
  const Eigen::MatrixXd N = compute_vertex_normals(V, F);
  const Eigen::Vector3d expected = Eigen::Vector3d(-0.5, 0, 50).normalized();
  EXPECT_NEAR((N.row(0).transpose() - expected).norm(), 0.0, 1e-12);
}

TEST(VertexNormals, IsolatedAndDegenerateVerticesGetZero) {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 5, 5, 5;
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 2;  // collinear
  const Eigen::MatrixXd N = compute_vertex_normals(V, F);
  EXPECT_EQ(N.rows(), 4);
  EXPECT_TRUE(N.isZero(0.0));
  EXPECT_TRUE(compute_face_normals(V, F).isZero(0.0));
}

TEST(VertexNormals, FollowWinding) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F, Eigen::Vector3d::Zero());
  Eigen::MatrixXi inward = F;
  inward.col(1).swap(inward.col(2));
  EXPECT_NEAR((compute_vertex_normals(V, inward) + compute_vertex_normals(V, F)).norm(), 0.0, 1e-12);
  const Eigen::MatrixXd fn = compute_face_normals(V, F);
  EXPECT_NEAR((fn.row(0) - Eigen::RowVector3d(0, 0, -1)).norm(), 0.0, 1e-12);
}

TEST(VertexNormals, RejectsBadIndices) {
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(3, 3);
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 3;
  EXPECT_THROW(compute_vertex_normals(V, F), std::invalid_argument);
  EXPECT_THROW(compute_face_normals(V, F), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
