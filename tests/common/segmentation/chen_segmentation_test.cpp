#include "segmentation/chen_segmentation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "classify/training_archetypes.h"
#include "classify/training_features.h"
#include "segmentation/segmentation_metrics.h"
#include "shapes/gaussian_noise.h"
#include "shapes/named_objects.h"
#include "shapes/synthetic_object.h"
#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

// Every part of the generator's ground truth, Rand index >= 0.95 against its vertex labels.
void expect_ground_truth(const std::string& what, const Eigen::MatrixXd& v, const Eigen::MatrixXi& f,
                         const SyntheticObject& o) {
  const MeshSegmentation s = segment_chen(v, f);
  EXPECT_EQ(s.num_parts(), static_cast<int>(o.part_names.size())) << what;
  EXPECT_GE(rand_index(s.vertex_labels, o.vertex_labels), 0.95) << what;
}

double diagonal(const Eigen::MatrixXd& v) {
  return (v.colwise().maxCoeff() - v.colwise().minCoeff()).norm();
}

TEST(ChenSegmentation, ThreeSpheresGiveThreePartsAtEveryResolution) {
  for (const char* name : {"three_spheres_2500", "three_spheres_5000", "three_spheres_19000"}) {
    const SyntheticObject o = make_named_object(name);
    const MeshSegmentation s = segment_chen(o.mesh.vertices(), o.mesh.faces());
    EXPECT_EQ(s.num_parts(), 3) << name;
    EXPECT_GE(rand_index(s.vertex_labels, o.vertex_labels), 0.95) << name;
  }
}

TEST(ChenSegmentation, EverySyntheticObjectGivesItsGroundTruthParts) {
  for (const std::string& name : list_named_objects()) {
    const SyntheticObject o = make_named_object(name);
    expect_ground_truth(name, o.mesh.vertices(), o.mesh.faces(), o);
  }
}

TEST(ChenSegmentation, UnchangedUnderRotationAndScaling) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (const std::string& name : list_named_objects()) {
    const SyntheticObject o = make_named_object(name);
    const Eigen::MatrixXd moved = (o.mesh.vertices() * r.transpose() * 1000.0).rowwise() +
                                  Eigen::RowVector3d(5.0, -2.0, 30.0);
    expect_ground_truth(name + " rotated, x1000", moved, o.mesh.faces(), o);
    expect_ground_truth(name + " x0.01", o.mesh.vertices() * 0.01, o.mesh.faces(), o);
  }
}

TEST(ChenSegmentation, UnchangedAtHalfAndDoubleResolution) {
  for (const std::string& name : list_named_objects()) {
    if (name == "sphere_762") continue;  // fixed UV sphere: resolution options do not apply
    const int n = make_named_object(name).mesh.num_vertices();
    for (double factor : {0.5, 2.0}) {
      const SyntheticObject o = make_named_object_at_resolution(name, factor);
      const std::string what = name + " x" + std::to_string(factor) + " resolution";
      ASSERT_NEAR(o.mesh.num_vertices(), factor * n, 0.15 * factor * n) << what << ": not remeshed";
      expect_ground_truth(what, o.mesh.vertices(), o.mesh.faces(), o);
    }
  }
}

// Issue 3 asks for the same parts under 0.5 % Gaussian noise, read as sigma = 0.5 % of the
// bounding-box diagonal along the normals (0.6-1.5 mm here, a third to half an edge length).
// The noise test fires on every object but the coarse UV sphere (whose own curvature dominates
// its roughness: one part either way), which are Taubin-smoothed before the radius patch.
// Seed 11 as drawn here; segmentation_bench --noise-only --seeds 10 prints the table over ten
// other draws (110 of 110 held when last measured).
TEST(ChenSegmentation, UnchangedUnderHalfPercentNoise) {
  for (const std::string& name : list_named_objects()) {
    const SyntheticObject o = make_named_object(name);
    const Eigen::MatrixXd noisy = add_gaussian_noise(
        o.mesh.vertices(), o.mesh.faces(), 0.005 * diagonal(o.mesh.vertices()), NoiseDirection::kNormal, 11);
    expect_ground_truth(name + " 0.5 % noise", noisy, o.mesh.faces(), o);
  }
}

TEST(ChenSegmentation, NoisyMugIsSmoothedBeforeItsFeatures) {
  const SyntheticObject o = make_named_object("mug");
  const Eigen::MatrixXd noisy = add_gaussian_noise(
      o.mesh.vertices(), o.mesh.faces(), 0.005 * diagonal(o.mesh.vertices()), NoiseDirection::kNormal, 11);
  const MeshSegmentation s = segment_chen(noisy, o.mesh.faces());
  EXPECT_TRUE(s.diagnostics.noisy);
  EXPECT_LT(s.diagnostics.roughness_ratio, ChenSegmentationOptions().noise_roughness_ratio);
  EXPECT_EQ(s.diagnostics.denoise_iterations, ChenSegmentationOptions().denoise_iterations);
  EXPECT_EQ(s.diagnostics.rings, 0);
  EXPECT_EQ(s.num_parts(), 2);
  EXPECT_GE(rand_index(s.vertex_labels, o.vertex_labels), 0.95);
  // Unsmoothed, the same patch sees noise as concavities and saddles everywhere and shatters.
  ChenSegmentationOptions raw;
  raw.denoise_iterations = 0;
  const MeshSegmentation r = segment_chen(noisy, o.mesh.faces(), raw);
  EXPECT_FALSE(r.diagnostics.noisy);
  EXPECT_GT(r.diagnostics.boundary_area_fraction, 0.3);
  EXPECT_GT(r.num_parts(), 2);
  // The clean mug is not taken for noisy: smoothing barely changes its roughness.
  const MeshSegmentation c = segment_chen(o.mesh.vertices(), o.mesh.faces());
  EXPECT_FALSE(c.diagnostics.noisy);
  EXPECT_GT(c.diagnostics.roughness_ratio, 0.9);
}

TEST(ChenSegmentation, RingsFromDensityGiveEverySyntheticObjectItsParts) {
  ChenSegmentationOptions options;
  options.neighbourhood = ChenNeighbourhood::kRingsFromDensity;
  for (const std::string& name : list_named_objects()) {
    const SyntheticObject o = make_named_object(name);
    const MeshSegmentation s = segment_chen(o.mesh.vertices(), o.mesh.faces(), options);
    EXPECT_EQ(s.diagnostics.rings, ring_count_for_density(o.mesh.num_vertices())) << name;
    EXPECT_EQ(s.num_parts(), static_cast<int>(o.part_names.size())) << name;
    EXPECT_GE(rand_index(s.vertex_labels, o.vertex_labels), 0.95) << name;
  }
}

// The synthetic objects are uniform tessellations (edge spread about 2): the automatic rule
// takes the radius patch; the thesis' density rule gives the 19k-vertex spheres 2 rings.
TEST(ChenSegmentation, UniformMeshesTakeTheRadiusPatch) {
  const SyntheticObject o = make_named_object("three_spheres_19000");
  const MeshSegmentation s = segment_chen(o.mesh.vertices(), o.mesh.faces());
  EXPECT_EQ(s.diagnostics.rings, 0);
  EXPECT_FALSE(s.diagnostics.noisy);
  EXPECT_GT(s.diagnostics.edge_spread, 1.0);
  EXPECT_LT(s.diagnostics.edge_spread, ChenSegmentationOptions().adaptive_edge_spread);
  EXPECT_GT(s.diagnostics.patch_radius, 0.0);
  EXPECT_LT(s.diagnostics.boundary_area_fraction, 0.5);
  ChenSegmentationOptions density;
  density.neighbourhood = ChenNeighbourhood::kRingsFromDensity;
  const MeshSegmentation r = segment_chen(o.mesh.vertices(), o.mesh.faces(), density);
  EXPECT_EQ(r.diagnostics.rings, 2);
  EXPECT_EQ(r.diagnostics.rings_narrowed, 0);
  EXPECT_EQ(r.num_parts(), 3);
}

// A CAD-like tessellation: a bent sheet of two flat faces meeting at a concave fold, each face
// one fan of long slivers from a corner, beside a fine strip along the fold (edge spread > 6).
// The automatic rule takes the rings; the fold separates the two faces.
TEST(ChenSegmentation, AdaptiveTessellationTakesTheRings) {
  // A closed box-like solid would be more CAD-like; an open L-shaped sheet keeps it small.
  const int strip = 40;  // fine vertices along the fold
  std::vector<Eigen::RowVector3d> points;
  std::vector<Eigen::RowVector3i> triangles;
  // Fold along x in [0, 1] at y = z = 0; face A in the plane z = 0 (y in [0, 1]), face B rising
  // in the plane y = 0 (z in [0, 1]) and bent towards +y: concave seen from +y +z.
  for (int i = 0; i <= strip; ++i) points.emplace_back(static_cast<double>(i) / strip, 0.0, 0.0);
  for (int i = 0; i <= strip; ++i) points.emplace_back(static_cast<double>(i) / strip, 0.01, 0.0);
  for (int i = 0; i <= strip; ++i) points.emplace_back(static_cast<double>(i) / strip, 0.0, 0.01);
  const int far_a = static_cast<int>(points.size());
  points.emplace_back(0.0, 1.0, 0.0);
  points.emplace_back(1.0, 1.0, 0.0);
  const int far_b = static_cast<int>(points.size());
  points.emplace_back(0.0, 0.0, 1.0);
  points.emplace_back(1.0, 0.0, 1.0);
  auto row = [&](int r, int i) { return r * (strip + 1) + i; };
  for (int i = 0; i < strip; ++i) {
    // fine strips on both sides of the fold (row 0 is the fold line)
    triangles.emplace_back(row(0, i), row(0, i + 1), row(1, i + 1));
    triangles.emplace_back(row(0, i), row(1, i + 1), row(1, i));
    triangles.emplace_back(row(0, i), row(2, i), row(2, i + 1));
    triangles.emplace_back(row(0, i), row(2, i + 1), row(0, i + 1));
    // fans of slivers to the far edges
    triangles.emplace_back(row(1, i), row(1, i + 1), far_a + (i < strip / 2 ? 0 : 1));
    triangles.emplace_back(row(2, i + 1), row(2, i), far_b + (i < strip / 2 ? 0 : 1));
  }
  triangles.emplace_back(row(1, strip / 2), far_a + 1, far_a);
  triangles.emplace_back(row(2, strip / 2), far_b, far_b + 1);
  Eigen::MatrixXd v(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) v.row(static_cast<Eigen::Index>(i)) = points[i];
  Eigen::MatrixXi f(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t i = 0; i < triangles.size(); ++i) f.row(static_cast<Eigen::Index>(i)) = triangles[i];
  const MeshSegmentation s = segment_chen(v, f);
  EXPECT_GT(s.diagnostics.edge_spread, ChenSegmentationOptions().adaptive_edge_spread);
  EXPECT_EQ(s.diagnostics.rings, 1);
  EXPECT_FALSE(s.diagnostics.noisy);
  EXPECT_EQ(s.num_parts(), 2);
  EXPECT_NE(s.vertex_labels(far_a), s.vertex_labels(far_b));
}

TEST(ChenSegmentation, DenseMugAndBottleStillGiveTwoParts) {
  for (const char* name : {"mug", "bottle"}) {
    SyntheticObjectOptions options;
    options.target_vertices = 200000;
    const SyntheticObject o = make_named_object(name, options);
    const MeshSegmentation s = segment_chen(o.mesh.vertices(), o.mesh.faces());
    EXPECT_EQ(s.diagnostics.rings, 0) << name;  // uniform: the radius patch (the thesis' rule would take 6 rings)
    EXPECT_FALSE(s.diagnostics.noisy) << name;
    EXPECT_EQ(s.num_parts(), 2) << name;
    EXPECT_GE(rand_index(s.vertex_labels, o.vertex_labels), 0.95) << name;
  }
}

TEST(ChenSegmentation, ConvexSphereIsOnePart) {
  const TriangleMesh sphere = make_uv_sphere(0.05, 20, 40);
  const MeshSegmentation s = segment_chen(sphere.vertices(), sphere.faces());
  EXPECT_EQ(s.num_parts(), 1);
  EXPECT_EQ(s.diagnostics.boundary_vertices, 0);
  EXPECT_EQ(s.diagnostics.patch_narrowed, 0);  // no band to leak: one part is the answer, not narrowed
  EXPECT_TRUE(s.adjacency.empty());
}

// Held-out tapered mug 9 and knife with bolster 7 (the classifier's test objects, meshed as the
// training set is): at a tenth of sqrt(area) the boundary band around the thin handle leaks and
// the mesh ends as one part; narrowing the patch separates the handle.
TEST(ChenSegmentation, ALeakingBandIsNarrowedUntilThePartSeparates) {
  for (const auto& [name, variant] : {std::pair<const char*, int>{"tapered_mug", 9}, {"knife_with_bolster", 7}}) {
    const LabelledObjectSpec spec = make_held_out_object(name, variant, 2024);
    SyntheticObjectOptions gen;
    gen.target_vertices = TrainingFeatureOptions{}.target_vertices;
    const SyntheticObject o = make_superquadric_assembly(spec.category, spec.parts, spec.part_names, gen);
    ChenSegmentationOptions fixed;
    fixed.min_patch_radius_fraction = fixed.patch_radius_fraction;  // never narrowed
    const MeshSegmentation before = segment_chen(o.mesh.vertices(), o.mesh.faces(), fixed);
    EXPECT_EQ(before.num_parts(), 1) << name;
    EXPECT_GE(before.diagnostics.boundary_area_fraction, fixed.leaking_boundary_fraction) << name;
    EXPECT_EQ(before.diagnostics.patch_narrowed, 0) << name;
    const MeshSegmentation after = segment_chen(o.mesh.vertices(), o.mesh.faces());
    EXPECT_GE(after.diagnostics.patch_narrowed, 1) << name;
    EXPECT_LT(after.diagnostics.patch_radius, before.diagnostics.patch_radius) << name;
    ASSERT_GE(after.num_parts(), 2) << name;
    EXPECT_GE(rand_index(after.vertex_labels, o.vertex_labels), 0.9) << name;
  }
}

TEST(ChenSegmentation, OpenMeshGivesOnePartForAnOpenCap) {
  // A sphere with its northern cap cut away: the rim must not read as a part boundary.
  const TriangleMesh sphere = make_uv_sphere(0.05, 30, 60);
  std::vector<int> kept;
  for (int f = 0; f < sphere.num_faces(); ++f) {
    double z = 0;
    for (int c = 0; c < 3; ++c) z += sphere.vertices()(sphere.faces()(f, c), 2);
    if (z / 3 < 0.03) kept.push_back(f);
  }
  Eigen::MatrixXi faces(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t i = 0; i < kept.size(); ++i) faces.row(static_cast<Eigen::Index>(i)) = sphere.faces().row(kept[i]);
  const MeshSegmentation s = segment_chen(sphere.vertices(), faces);
  // The removed cap's pole and ring vertices are isolated: each is its own component.
  const int isolated = s.diagnostics.components - 1;
  EXPECT_EQ(s.num_parts(), 1 + isolated);
  EXPECT_GT(s.parts[0].faces.size(), static_cast<size_t>(faces.rows()) * 99 / 100);
}

TEST(ChenSegmentation, SeveralComponentsGiveAtLeastOnePartEach) {
  const SyntheticObject mug = make_named_object("mug");
  const TriangleMesh ball = make_uv_sphere(0.02, 16, 32);
  const Eigen::Index nm = mug.mesh.num_vertices();
  Eigen::MatrixXd v(nm + ball.num_vertices(), 3);
  v << mug.mesh.vertices(), (ball.vertices().rowwise() + Eigen::RowVector3d(0.3, 0, 0));
  Eigen::MatrixXi f(mug.mesh.num_faces() + ball.num_faces(), 3);
  f << mug.mesh.faces(), (ball.faces().array() + static_cast<int>(nm)).matrix();
  const MeshSegmentation s = segment_chen(v, f);
  EXPECT_EQ(s.diagnostics.components, 2);
  EXPECT_EQ(s.num_parts(), 3);  // body, handle, ball
  const std::set<int> ball_labels(s.vertex_labels.data() + nm, s.vertex_labels.data() + v.rows());
  ASSERT_EQ(ball_labels.size(), 1u);
  for (Eigen::Index i = 0; i < nm; ++i) ASSERT_NE(s.vertex_labels(i), *ball_labels.begin());
  EXPECT_GE(rand_index(s.vertex_labels.head(nm), mug.vertex_labels), 0.95);
}

TEST(ChenSegmentation, ResultIsConsistent) {
  const SyntheticObject o = make_named_object("wine_glass");
  const MeshSegmentation s = segment_chen(o.mesh.vertices(), o.mesh.faces());
  size_t vertices = 0, faces = 0;
  for (int p = 0; p < s.num_parts(); ++p) {
    vertices += s.parts[static_cast<size_t>(p)].vertices.size();
    faces += s.parts[static_cast<size_t>(p)].faces.size();
    if (p > 0) {
      EXPECT_LE(s.parts[static_cast<size_t>(p)].area, s.parts[static_cast<size_t>(p) - 1].area);
    }
  }
  EXPECT_EQ(vertices, static_cast<size_t>(o.mesh.num_vertices()));
  EXPECT_EQ(faces, static_cast<size_t>(o.mesh.num_faces()));
  // bowl-stem and stem-foot touch; bowl and foot do not.
  EXPECT_EQ(s.adjacency.size(), 2u);
  for (const PartAdjacency& a : s.adjacency) EXPECT_GT(a.boundary_length, 0.0);
  EXPECT_GE(s.diagnostics.regions_before_merging, s.diagnostics.regions_after_merging);
  EXPECT_EQ(s.diagnostics.regions_after_merging, 3);
  EXPECT_GT(s.diagnostics.seconds_total, 0.0);
}

TEST(ChenSegmentation, BadInputThrowsWithTheValue) {
  const TriangleMesh sphere = make_uv_sphere(0.05, 6, 12);
  EXPECT_THROW(segment_chen(Eigen::MatrixXd(0, 3), Eigen::MatrixXi(0, 3)), std::invalid_argument);
  ChenSegmentationOptions o;
  o.concaveness_threshold = -1;
  try {
    segment_chen(sphere.vertices(), sphere.faces(), o);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
  for (const double narrowing : {0.0, 1.0}) {
    ChenSegmentationOptions n;
    n.patch_narrowing = narrowing;
    try {
      segment_chen(sphere.vertices(), sphere.faces(), n);
      FAIL() << "no throw for patch_narrowing " << narrowing;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("patch_narrowing"), std::string::npos) << e.what();
    }
  }
  Eigen::MatrixXi bad = sphere.faces();
  bad(0, 0) = 100000;
  EXPECT_THROW(segment_chen(sphere.vertices(), bad), std::invalid_argument);
}

TEST(ChenSegmentation, RingCountFromDensity) {
  EXPECT_EQ(ring_count_for_density(762), 1);
  EXPECT_EQ(ring_count_for_density(6000), 1);
  EXPECT_EQ(ring_count_for_density(19000), 2);
  EXPECT_EQ(ring_count_for_density(183534), 6);
  EXPECT_EQ(ring_count_for_density(5000000), 6);
}

}  // namespace
}  // namespace gbc
