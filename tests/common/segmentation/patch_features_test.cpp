#include "segmentation/patch_features.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/face_geometry.h"
#include "geometry/vertex_adjacency.h"
#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

struct Prepared {
  FaceGeometry geometry;
  VertexAdjacency adjacency;
};

Prepared prepare(const TriangleMesh& m) {
  return {compute_face_geometry(m.vertices(), m.faces()),
          build_vertex_adjacency(m.faces(), m.num_vertices())};
}

TEST(PatchFeatures, SphereIsConvexWithCurvatureOneOverRadiusSquared) {
  const double r = 0.05;
  const TriangleMesh sphere = make_uv_sphere(r, 40, 80);
  const Prepared p = prepare(sphere);
  const Eigen::VectorXd radius = Eigen::VectorXd::Constant(sphere.num_vertices(), 0.3 * r);
  const PatchFeatures f =
      compute_patch_features(sphere.vertices(), sphere.faces(), p.adjacency, p.geometry, radius);
  ASSERT_EQ(f.curvature.size(), sphere.num_vertices());
  EXPECT_GT(f.num_samples, 1);
  EXPECT_LT(f.num_samples, sphere.num_vertices());
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    if (std::abs(sphere.vertices()(v, 2)) > 0.8 * r) continue;  // away from the UV poles
    EXPECT_LT(f.concaveness(v), 0.0) << v;
    EXPECT_NEAR(f.curvature(v) * r * r, 1.0, 0.1) << v;
    EXPECT_NEAR(f.fit_curvature(v) * r * r, 1.0, 0.2) << v;
    EXPECT_GT(f.coherence(v), 0.9) << v;
  }
}

TEST(PatchFeatures, EveryVertexTakesANearbySampleAndThreadsDoNotMatter) {
  const TriangleMesh sphere = make_uv_sphere(1.0, 20, 40);
  const Prepared p = prepare(sphere);
  const Eigen::VectorXd radius = Eigen::VectorXd::Constant(sphere.num_vertices(), 0.6);
  PatchFeaturesOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const PatchFeatures a = compute_patch_features(sphere.vertices(), sphere.faces(), p.adjacency, p.geometry, radius, one);
  const PatchFeatures b = compute_patch_features(sphere.vertices(), sphere.faces(), p.adjacency, p.geometry, radius, two);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    const int s = a.sample_of[static_cast<size_t>(v)];
    ASSERT_GE(s, 0);
    // Within the spacing (a third of the radius) along the edges, so closer in space.
    EXPECT_LE((sphere.vertices().row(s) - sphere.vertices().row(v)).norm(), 0.2 + 1e-12);
    EXPECT_EQ(a.concaveness(v), b.concaveness(v));
    EXPECT_EQ(a.fit_curvature(v), b.fit_curvature(v));
  }
}

TEST(PatchFeatures, ZeroRadiusIsTheOneRingStar) {
  const TriangleMesh sphere = make_uv_sphere(1.0, 10, 20);
  const Prepared p = prepare(sphere);
  const Eigen::VectorXd radius = Eigen::VectorXd::Zero(sphere.num_vertices());
  const PatchFeatures f = compute_patch_features(sphere.vertices(), sphere.faces(), p.adjacency, p.geometry, radius);
  EXPECT_EQ(f.num_samples, sphere.num_vertices());
  EXPECT_DOUBLE_EQ(f.mean_patch_vertices, 1.0);
}

TEST(PatchFeatures, BadArgumentsThrow) {
  const TriangleMesh sphere = make_uv_sphere(1.0, 6, 12);
  const Prepared p = prepare(sphere);
  Eigen::VectorXd radius = Eigen::VectorXd::Constant(sphere.num_vertices(), 0.1);
  PatchFeaturesOptions o;
  o.sample_spacing_fraction = 0.0;
  EXPECT_THROW(compute_patch_features(sphere.vertices(), sphere.faces(), p.adjacency, p.geometry, radius, o),
               std::invalid_argument);
  radius(3) = -1.0;
  EXPECT_THROW(compute_patch_features(sphere.vertices(), sphere.faces(), p.adjacency, p.geometry, radius),
               std::invalid_argument);
  EXPECT_THROW(compute_patch_features(sphere.vertices(), sphere.faces(), p.adjacency, p.geometry,
                                      Eigen::VectorXd::Zero(2)),
               std::invalid_argument);
}

}  // namespace
}  // namespace gbc
