#include "mesh/mesh_topology.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace gbc {
namespace {

// Unit cube, 8 vertices, 12 triangles wound counter-clockwise seen from outside.
Eigen::MatrixXi cube_faces() {
  Eigen::MatrixXi f(12, 3);
  f << 0, 2, 1, 0, 3, 2,  // z = 0
      4, 5, 6, 4, 6, 7,   // z = 1
      0, 1, 5, 0, 5, 4,   // y = 0
      2, 3, 7, 2, 7, 6,   // y = 1
      1, 2, 6, 1, 6, 5,   // x = 1
      0, 4, 7, 0, 7, 3;   // x = 0
  return f;
}

TEST(MeshTopology, ClosedCubeIsWatertight) {
  const MeshTopology t = analyze_topology(cube_faces(), 8);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.edges, 18);
  EXPECT_EQ(t.boundary_edges, 0);
  EXPECT_EQ(t.non_manifold_edges, 0);
  EXPECT_EQ(t.inconsistently_oriented_edges, 0);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_TRUE(t.closed);
  EXPECT_TRUE(t.watertight);
  EXPECT_EQ(t.used_vertices, 8);
}

TEST(MeshTopology, RemovedFaceLeavesThreeBoundaryEdges) {
  const Eigen::MatrixXi f = cube_faces().topRows(11);
  const MeshTopology t = analyze_topology(f, 8);
  EXPECT_EQ(t.boundary_edges, 3);
  EXPECT_FALSE(t.closed);
  EXPECT_FALSE(t.watertight);
}

TEST(MeshTopology, FlippedFaceCountsInconsistentEdges) {
  Eigen::MatrixXi f = cube_faces();
  std::swap(f(3, 1), f(3, 2));
  const MeshTopology t = analyze_topology(f, 8);
  EXPECT_EQ(t.inconsistently_oriented_edges, 3);
  EXPECT_TRUE(t.closed);
  EXPECT_FALSE(t.consistently_oriented);
  EXPECT_FALSE(t.watertight);
}

TEST(MeshTopology, FinWithThreeFacesIsNonManifold) {
  Eigen::MatrixXi f(3, 3);
  f << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const MeshTopology t = analyze_topology(f, 5);
  EXPECT_EQ(t.non_manifold_edges, 1);
  EXPECT_EQ(t.boundary_edges, 6);
  EXPECT_EQ(t.components, 1);
  EXPECT_FALSE(t.closed);
}

TEST(MeshTopology, CountsComponentsAndIgnoresUnusedVertices) {
  Eigen::MatrixXi one = cube_faces();
  Eigen::MatrixXi f(24 + 1, 3);
  f.topRows(12) = one;
  f.middleRows(12, 12) = one.array() + 8;
  f.row(24) << 20, 21, 22;  // a lone triangle, third component
  const MeshTopology t = analyze_topology(f, 30);  // vertices 16..19 and 23..29 unused
  EXPECT_EQ(t.components, 3);
  EXPECT_EQ(t.used_vertices, 19);
  EXPECT_EQ(t.face_component(0), t.face_component(11));
  EXPECT_NE(t.face_component(0), t.face_component(12));
  EXPECT_NE(t.face_component(12), t.face_component(24));
  EXPECT_EQ(t.face_component.maxCoeff(), 2);
  // The two cubes are closed, the lone triangle is not.
  ASSERT_EQ(t.component_closed.size(), 3u);
  EXPECT_TRUE(t.component_closed[static_cast<size_t>(t.face_component(0))]);
  EXPECT_TRUE(t.component_closed[static_cast<size_t>(t.face_component(12))]);
  EXPECT_FALSE(t.component_closed[static_cast<size_t>(t.face_component(24))]);
}

TEST(MeshTopology, VertexSharingTrianglesFormOneComponent) {
  Eigen::MatrixXi f(2, 3);
  f << 0, 1, 2, 2, 3, 4;
  EXPECT_EQ(analyze_topology(f, 5).components, 1);
}

TEST(MeshTopology, DegenerateFaceIsCountedAndItsEdgeIgnored) {
  Eigen::MatrixXi f(2, 3);
  f << 0, 1, 2, 0, 0, 1;
  const MeshTopology t = analyze_topology(f, 3);
  EXPECT_EQ(t.degenerate_faces, 1);
  EXPECT_EQ(t.edges, 3);
}

TEST(MeshTopology, EmptyMeshHasNothing) {
  const MeshTopology t = analyze_topology(Eigen::MatrixXi(0, 3), 4);
  EXPECT_EQ(t.components, 0);
  EXPECT_EQ(t.edges, 0);
  EXPECT_FALSE(t.closed);
  EXPECT_FALSE(t.watertight);
}

TEST(MeshTopology, RejectsOutOfRangeIndex) {
  Eigen::MatrixXi f(1, 3);
  f << 0, 1, 7;
  EXPECT_THROW(analyze_topology(f, 3), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
