#include "mesh/clean_mesh.h"

#include <gtest/gtest.h>

#include "mesh_test_files.h"

namespace gbc {
namespace {

TEST(CleanMesh, WeldsTriangleSoupOfACube) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F);
  Eigen::MatrixXd soup(36, 3);
  Eigen::MatrixXi tris(12, 3);
  for (int f = 0; f < 12; ++f) {
    for (int c = 0; c < 3; ++c) {
      soup.row(3 * f + c) = V.row(F(f, c));
      tris(f, c) = 3 * f + c;
    }
  }
  const CleanMeshResult r = clean_mesh(soup, tris);
  EXPECT_EQ(r.vertices.rows(), 8);
  EXPECT_EQ(r.faces.rows(), 12);
  EXPECT_EQ(r.welded_vertices, 28);
  for (int i = 0; i < 36; ++i) EXPECT_EQ(r.vertices.row(r.vertex_map(i)), soup.row(i));
}

TEST(CleanMesh, NegativeZeroWeldsWithZero) {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, -0.0, 0, -0.0;
  Eigen::MatrixXi F(1, 3);
  F << 3, 1, 2;
  const CleanMeshResult r = clean_mesh(V, F);
  EXPECT_EQ(r.welded_vertices, 1);
  EXPECT_EQ(r.vertices.rows(), 3);
}

TEST(CleanMesh, DropsDegenerateDuplicateAndUnusedKeepingTheFirst) {
  Eigen::MatrixXd V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 7, 7, 7;
  Eigen::MatrixXi F(5, 3);
  F << 0, 1, 2,  // kept
      2, 1, 0,   // same set, opposite winding: duplicate
      0, 1, 3,   // collinear: zero area
      0, 0, 2,   // repeated index
      1, 2, 0;   // same set, same winding rotated: duplicate
  const CleanMeshResult r = clean_mesh(V, F);
  ASSERT_EQ(r.faces.rows(), 1);
  EXPECT_EQ(r.faces.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(r.duplicate_faces, 2);
  EXPECT_EQ(r.zero_area_faces, 1);
  EXPECT_EQ(r.repeated_index_faces, 1);
  EXPECT_EQ(r.unreferenced_vertices, 2);
  EXPECT_EQ(r.vertex_map(4), -1);
}

}  // namespace
}  // namespace gbc
