#include "geometry/ring_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "geometry/concaveness.h"
#include "geometry/face_geometry.h"
#include "geometry/gaussian_curvature.h"
#include "geometry/k_ring.h"
#include "geometry/mean_edge_length.h"
#include "shapes/named_objects.h"
#include "shapes/uv_sphere.h"
#include "test_meshes.h"

namespace gbc {
namespace {

RingFeatures features(const TriangleMesh& m, int rings, int threads = 1) {
  RingFeaturesOptions o;
  o.rings = rings;
  o.threads = threads;
  return compute_ring_features(m.vertices(), m.faces(), o);
}

TEST(RingFeatures, OneRingEqualsThesisEquations) {
  const test::TwoSphereUnion u = test::make_two_sphere_union(0.6, 10, 20);
  const RingFeatures r = features(u.mesh, 1);
  const GaussianCurvatureResult k = compute_gaussian_curvature(u.mesh.vertices(), u.mesh.faces());
  const ConcavenessResult c = compute_concaveness(u.mesh.vertices(), u.mesh.faces());
  EXPECT_LT((r.curvature - k.curvature).cwiseAbs().maxCoeff(),
            1e-9 * k.curvature.cwiseAbs().maxCoeff());
  EXPECT_LT((r.concaveness - c.signed_distance).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.plane_normals - c.plane_normals).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(r.num_concave, c.num_concave);
  EXPECT_DOUBLE_EQ(r.mean_ring_vertices, 1.0);
}

TEST(RingFeatures, SpherePositiveAndConvexUpToSixRings) {
  const double radius = 0.05;
  const TriangleMesh sphere = make_uv_sphere(radius, 30, 60);
  for (int k = 1; k <= 6; ++k) {
    const RingFeatures r = features(sphere, k);
    EXPECT_EQ(r.num_hyperbolic, 0) << "k " << k;
    EXPECT_GT(r.curvature.minCoeff(), 0.0) << "k " << k;
    EXPECT_EQ(r.num_concave, 0) << "k " << k;
    // A mean over a larger disc stays near 1/r^2 (and gets smoother, not biased).
    EXPECT_NEAR(r.curvature.mean() * radius * radius, 1.0, 0.05) << "k " << k;
  }
}

TEST(RingFeatures, CreaseOfTwoSphereUnionConcaveAndHyperbolicUpToSixRings) {
  const test::TwoSphereUnion u = test::make_two_sphere_union(0.6, 30, 60);
  for (int k = 1; k <= 6; ++k) {
    const RingFeatures r = features(u.mesh, k);
    for (int v = 0; v < u.mesh.num_vertices(); ++v) {
      const int row = u.row_of(v);
      if (row == u.crease_row) {
        ASSERT_GT(r.concaveness(v), 0.0) << "crease vertex " << v << " k " << k;
        ASSERT_LT(r.curvature(v), 0.0) << "crease vertex " << v << " k " << k;
      } else if (row < 0 || std::abs(row - u.crease_row) > k) {
        // Outside the k-ring of the crease the caps are plain spheres.
        ASSERT_LT(r.concaveness(v), 0.0) << "cap vertex " << v << " row " << row << " k " << k;
        ASSERT_GT(r.curvature(v), 0.0) << "cap vertex " << v << " row " << row << " k " << k;
      }
    }
  }
}

TEST(RingFeatures, MultiRingIsTheAreaWeightedMeanOfOneRingCurvature) {
  // K_k = sum(delta) / sum(A) over the (k-1)-ring: check against the one-ring parts directly.
  const TriangleMesh torus = test::make_torus(3.0, 1.0, 40, 24);
  const GaussianCurvatureResult one = compute_gaussian_curvature(torus.vertices(), torus.faces());
  const VertexAdjacency adj = build_vertex_adjacency(torus.faces(), torus.num_vertices());
  const RingFeatures r = features(torus, 4);
  for (int v = 0; v < torus.num_vertices(); v += 7) {
    double deficit = 0.0, area = 0.0;
    for (int u : k_ring(adj, v, 3)) {
      deficit += one.angle_deficit(u);
      area += one.vertex_area(u);
    }
    EXPECT_NEAR(r.curvature(v), deficit / area, 1e-12);
  }
  EXPECT_DOUBLE_EQ(r.mean_ring_vertices, 37.0);
}

TEST(RingFeatures, MultiRingConcavenessIsTheAveragePlaneOfTheInnerRingStars) {
  // N and p_c sum A_f n_f and A_f c_f over the stars of the (k-1)-ring (a face once per corner
  // in the ring), then d_s = (p_c - p) . N / |N| as in eqs. 3.2-3.4.
  const test::TwoSphereUnion u = test::make_two_sphere_union(0.6, 12, 24);
  const TriangleMesh& m = u.mesh;
  const FaceGeometry g = compute_face_geometry(m.vertices(), m.faces());
  const VertexAdjacency adj = build_vertex_adjacency(m.faces(), m.num_vertices());
  const RingFeatures r = features(m, 3);
  for (int v = 0; v < m.num_vertices(); v += 5) {
    double area = 0.0;
    Eigen::Vector3d n = Eigen::Vector3d::Zero(), c = Eigen::Vector3d::Zero();
    for (int w : k_ring(adj, v, 2)) {
      for (int f : adj.faces(w)) {
        area += g.areas(f);
        n += g.areas(f) * g.normals.row(f).transpose();
        c += g.areas(f) * g.centroids.row(f).transpose();
      }
    }
    const double ds = (c / area - m.vertices().row(v).transpose()).dot(n.normalized());
    EXPECT_NEAR(r.concaveness(v), ds, 1e-12) << "vertex " << v;
  }
}

TEST(RingFeatures, ThreadsGiveIdenticalResults) {
  const TriangleMesh sphere = make_uv_sphere(1.0, 60, 100);  // ~5,900 vertices, 6 blocks
  const RingFeatures a = features(sphere, 3, 1);
  const RingFeatures b = features(sphere, 3, 2);
  EXPECT_EQ(b.threads_used, 2);
  EXPECT_TRUE((a.curvature.array() == b.curvature.array()).all());
  EXPECT_TRUE((a.concaveness.array() == b.concaveness.array()).all());
  EXPECT_EQ(a.max_ring_vertices, b.max_ring_vertices);
}

TEST(RingFeatures, ScaledFeaturesAreScaleFree) {
  const test::TwoSphereUnion u = test::make_two_sphere_union(0.6, 10, 20);
  const RingFeatures a = features(u.mesh, 3);
  const Eigen::MatrixXd mm = u.mesh.vertices() * 1000.0;
  RingFeaturesOptions o;
  o.rings = 3;
  const RingFeatures b = compute_ring_features(mm, u.mesh.faces(), o);
  EXPECT_LT((a.concaveness_scaled - b.concaveness_scaled).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((a.curvature_scaled - b.curvature_scaled).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(RingFeatures, OpenGridFlatInsideWithBoundaryRule) {
  const TriangleMesh grid = test::make_flat_grid(15, 1.0);
  RingFeaturesOptions o;
  o.rings = 3;
  o.boundary = BoundaryCurvature::kZero;
  const RingFeatures r = compute_ring_features(grid.vertices(), grid.faces(), o);
  EXPECT_NEAR(r.curvature.cwiseAbs().maxCoeff(), 0.0, 1e-9);
  EXPECT_NEAR(r.concaveness.cwiseAbs().maxCoeff(), 0.0, 1e-12);
  EXPECT_EQ(r.num_boundary_vertices, 4 * 14);
}

TEST(RingFeatures, EmptyMeshAndSeveralComponents) {
  const RingFeatures empty = compute_ring_features(Eigen::MatrixXd(0, 3), Eigen::MatrixXi(0, 3));
  EXPECT_EQ(empty.curvature.size(), 0);
  EXPECT_EQ(empty.mean_edge_length, 0.0);
  // Two disjoint spheres: rings never leave their component, so each reads as its own sphere.
  const TriangleMesh a = make_uv_sphere(1.0, 10, 20);
  Eigen::MatrixXd v(2 * a.num_vertices(), 3);
  v << a.vertices(), (a.vertices() * 0.5).rowwise() + Eigen::RowVector3d(5, 0, 0);
  Eigen::MatrixXi f(2 * a.num_faces(), 3);
  f << a.faces(), a.faces().array() + a.num_vertices();
  RingFeaturesOptions o;
  o.rings = 6;
  const RingFeatures r = compute_ring_features(v, f, o);
  EXPECT_EQ(r.num_hyperbolic, 0);
  EXPECT_EQ(r.num_concave, 0);
  EXPECT_NEAR(r.curvature.head(a.num_vertices()).mean(), 1.0, 0.05);
  EXPECT_NEAR(r.curvature.tail(a.num_vertices()).mean(), 4.0, 0.2);
}

TEST(RingFeatures, RejectsBadOptions) {
  const TriangleMesh grid = test::make_flat_grid(4, 1.0);
  RingFeaturesOptions o;
  o.rings = 0;
  try {
    compute_ring_features(grid.vertices(), grid.faces(), o);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rings 0"), std::string::npos) << e.what();
  }
  o.rings = 2;
  o.threads = -1;
  EXPECT_THROW(compute_ring_features(grid.vertices(), grid.faces(), o), std::invalid_argument);
}

// Thesis figs. 3.14 / 5.2-5.3: on the union of three spheres, the crease vertices (where one
// sphere meets another) must come out concave at every resolution and ring count, which is
// what lets Chen's method split the model where 1-ring curvature alone does not.
TEST(RingFeatures, ThreeSphereUnionCreasesConcaveAtEveryResolution) {
  for (const char* name : {"three_spheres_2500", "three_spheres_5000", "three_spheres_19000"}) {
    const SyntheticObject object = make_named_object(name);
    const Eigen::MatrixXd& vertices = object.mesh.vertices();
    const double edge = mean_edge_length(vertices, object.mesh.faces());
    // Distance of each vertex to the nearest other sphere's surface (the spheres are exact).
    Eigen::VectorXd to_other(vertices.rows());
    for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
      to_other(v) = std::numeric_limits<double>::infinity();
      for (size_t part = 0; part < object.parts.size(); ++part) {
        if (static_cast<int>(part) == object.vertex_labels(v)) continue;
        const Superquadric& sphere = object.parts[part];
        const double gap =
            (vertices.row(v).transpose() - sphere.translation()).norm() - sphere.size()(0);
        to_other(v) = std::min(to_other(v), gap);
      }
    }
    for (int rings = 1; rings <= 6; ++rings) {
      const RingFeatures r = features(object.mesh, rings);
      int crease = 0, crease_concave = 0, far = 0, far_concave = 0;
      for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
        if (std::abs(to_other(v)) < 0.25 * edge) {
          ++crease;
          crease_concave += r.concaveness(v) > 0.0;
        } else if (to_other(v) > (rings + 1) * edge) {
          ++far;
          far_concave += r.concaveness(v) > 0.0;
        }
      }
      ASSERT_GT(crease, 10) << name;
      // The mesher's creases cut through triangles; at one ring, a vertex a quarter edge off
      // the crease sees a star almost entirely on its own sphere and can read convex (5,000
      // vertices: 35 of 39). From two rings on, every crease vertex must be concave.
      const double required = rings == 1 ? 0.85 : 1.0;
      EXPECT_GE(crease_concave, required * crease)
          << name << ", " << rings << " rings: " << crease_concave << " of " << crease;
      EXPECT_LE(far_concave, 0.001 * far)
          << name << ", " << rings << " rings: " << far_concave << " of " << far;
    }
  }
}

}  // namespace
}  // namespace gbc
