#include "geometry/mean_edge_length.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/face_geometry.h"
#include "test_meshes.h"

namespace gbc {
namespace {

TEST(MeanEdgeLength, GridCountsEachEdgeOnce) {
  // n x n grid of spacing h: (n-1) n horizontal + vertical edges of length h, (n-1)^2 diagonals
  // of length h sqrt(2).
  const int n = 5;
  const double h = 2.0 / (n - 1);
  const TriangleMesh grid = test::make_flat_grid(n, 1.0);
  const double straight = 2.0 * n * (n - 1), diagonal = (n - 1) * (n - 1);
  const double expected = h * (straight + diagonal * std::sqrt(2.0)) / (straight + diagonal);
  EXPECT_NEAR(mean_edge_length(grid.vertices(), grid.faces()), expected, 1e-12);
}

TEST(MeanEdgeLength, ZeroWithoutEdges) {
  EXPECT_EQ(mean_edge_length(Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXi(0, 3)), 0.0);
}

TEST(FaceGeometry, RightTriangle) {
  Eigen::MatrixXd v(3, 3);
  v << 0, 0, 0, 2, 0, 0, 0, 2, 0;
  Eigen::MatrixXi f(1, 3);
  f << 0, 1, 2;
  const FaceGeometry g = compute_face_geometry(v, f);
  EXPECT_DOUBLE_EQ(g.areas(0), 2.0);
  EXPECT_TRUE(g.normals.row(0).isApprox(Eigen::RowVector3d(0, 0, 1)));
  EXPECT_NEAR(g.corner_angles(0, 0), M_PI / 2, 1e-15);
  EXPECT_NEAR(g.corner_angles(0, 1), M_PI / 4, 1e-15);
  EXPECT_NEAR(g.corner_angles.sum(), M_PI, 1e-15);
  EXPECT_TRUE(g.centroids.row(0).isApprox(Eigen::RowVector3d(2.0 / 3, 2.0 / 3, 0)));
  EXPECT_EQ(g.num_degenerate_faces, 0);
}

}  // namespace
}  // namespace gbc
