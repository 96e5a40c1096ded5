#include "geometry/star_sums.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/concaveness.h"
#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(StarSums, WholeClosedSurfaceSumsToGaussBonnetAndCancellingNormals) {
  const TriangleMesh sphere = make_uv_sphere(0.3, 16, 32);
  const FaceGeometry g = compute_face_geometry(sphere.vertices(), sphere.faces());
  const VertexAdjacency a = build_vertex_adjacency(sphere.faces(), sphere.num_vertices());
  const std::vector<StarSums> terms = compute_star_sums(sphere.faces(), a, g, BoundaryCurvature::kZero);
  ASSERT_EQ(terms.size(), static_cast<size_t>(sphere.num_vertices()));
  StarSums all;
  for (const StarSums& t : terms) all.add(t);
  EXPECT_NEAR(all.deficit, 4.0 * kPi, 1e-9);           // 2 pi chi
  EXPECT_NEAR(all.cell_area, g.areas.sum(), 1e-12);     // the cells tile the surface
  EXPECT_NEAR(all.star_area, 3.0 * g.areas.sum(), 1e-12);  // every face in three stars
  EXPECT_LT(all.coherence(), 1e-9);                     // a closed surface's normals cancel
  EXPECT_NEAR(all.curvature() * all.cell_area, 4.0 * kPi, 1e-9);
}

TEST(StarSums, OneVertexConcavenessIsEquationThreePointFour) {
  const TriangleMesh sphere = make_uv_sphere(1.0, 8, 16);
  const FaceGeometry g = compute_face_geometry(sphere.vertices(), sphere.faces());
  const VertexAdjacency a = build_vertex_adjacency(sphere.faces(), sphere.num_vertices());
  const std::vector<StarSums> terms = compute_star_sums(sphere.faces(), a, g, BoundaryCurvature::kZero);
  const ConcavenessResult c = compute_concaveness(sphere.vertices(), a, g);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    Eigen::Vector3d normal;
    const double d = terms[static_cast<size_t>(v)].concaveness(sphere.vertices().row(v).transpose(), &normal);
    EXPECT_NEAR(d, c.signed_distance(v), 1e-14) << v;
    EXPECT_LT(d, 0.0) << v;  // convex
    EXPECT_NEAR((normal - c.plane_normals.row(v).transpose()).norm(), 0.0, 1e-12) << v;
  }
  StarSums empty;
  Eigen::Vector3d normal(1, 2, 3);
  EXPECT_EQ(empty.concaveness(Eigen::Vector3d::Zero(), &normal), 0.0);
  EXPECT_EQ(normal.norm(), 0.0);
  EXPECT_EQ(empty.curvature(), 0.0);
  EXPECT_EQ(empty.coherence(), 0.0);
}

}  // namespace
}  // namespace gbc
