// How a mesh part becomes the superquadric the classifier codes: area-uniform samples, size bound.
#include "classify/part_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "classify/part_code.h"
#include "classify/training_archetypes.h"
#include "held_out_mesh.h"
#include "segmentation/chen_segmentation.h"
#include "shapes/synthetic_object.h"
#include "superquadric/superquadric_sampling.h"

namespace gbc {
namespace {

TEST(PartModel, SampleTrianglesIsUniformInArea) {
  // Two triangles in z = 0 of areas 0.5 and 1.5: a quarter of the points on the first.
  Eigen::MatrixXd v(5, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0, 3, 0, 0, 3, 1.5, 0;
  Eigen::MatrixXi f(2, 3);
  f << 0, 1, 2, 1, 3, 4;
  const Eigen::MatrixXd p = sample_triangles(v, f, {0, 1}, 4000, 7);
  ASSERT_EQ(p.rows(), 4000);
  int first = 0;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    EXPECT_EQ(p(i, 2), 0.0);
    if (p(i, 0) + p(i, 1) <= 1.0 + 1e-12 && p(i, 0) <= 1.0) ++first;
  }
  EXPECT_NEAR(first / 4000.0, 0.25, 0.03);
  EXPECT_EQ(p, sample_triangles(v, f, {0, 1}, 4000, 7));  // deterministic in the seed
  EXPECT_EQ(sample_triangles(v, f, {}, 10, 7).rows(), 0);
  EXPECT_THROW(sample_triangles(v, f, {2}, 10, 7), std::invalid_argument);
}

TEST(PartModel, BoundToPointsKeepsTheSizesThePointsSpan) {
  SuperquadricParameters q;
  q.size = Eigen::Vector3d(0.02, 0.015, 0.06);
  q.e1 = 0.2;
  q.kx = 0.3;
  q.k = 5.0;
  q.translation = Eigen::Vector3d(0.1, 0.0, 0.2);
  const Superquadric s(q);
  const Eigen::MatrixXd points = sample_superquadric_surface(s, 3000, 3);
  const Superquadric b = bound_to_points(s, points, 1.1);
  EXPECT_EQ(b.size(), s.size());
  EXPECT_EQ(b.kx(), s.kx());
  EXPECT_EQ(b.k(), s.k());
}

TEST(PartModel, BoundToPointsShrinksSizesThePointsDoNotShow) {
  // A flat cap of 1 cm radius matched by a superquadric 40 times wider (its top face passes
  // through the cap): the coded part is the cap's size.
  SuperquadricParameters q;
  q.size = Eigen::Vector3d(0.4, 0.4, 0.002);
  q.e1 = 0.1;
  const Superquadric wide(q);
  Eigen::MatrixXd cap(400, 3);
  for (int i = 0; i < 400; ++i) {
    const double r = 0.01 * std::sqrt((i % 20 + 0.5) / 20.0), t = 2.0 * M_PI * (i / 20) / 20.0;
    cap.row(i) << r * std::cos(t), r * std::sin(t), (i % 2 ? 0.002 : -0.002);
  }
  const Superquadric b = bound_to_points(wide, cap, 1.1);
  EXPECT_LE(b.size().x(), 1.1 * 0.01 + 1e-12);
  EXPECT_LE(b.size().y(), 1.1 * 0.01 + 1e-12);
  EXPECT_GT(b.size().x(), 0.009);
  EXPECT_DOUBLE_EQ(b.size().z(), 0.002);
  EXPECT_THROW(bound_to_points(wide, Eigen::MatrixXd(0, 3), 1.1), std::invalid_argument);
  EXPECT_THROW(bound_to_points(wide, cap, 0.0), std::invalid_argument);
}

TEST(PartModel, BoundToPointsCodesAnOpenTubeWithFlatEnds) {
  // A tube of 5 mm radius and 12 cm shown by points, fitted by a round-ended body 20 times as
  // long (its ends far outside the points: e1 unseen): coded as a cylinder, length in a3.
  SuperquadricParameters q;
  q.size = Eigen::Vector3d(0.005, 0.005, 1.2);
  q.e1 = 1.4;
  const Superquadric fitted(q);
  Eigen::MatrixXd tube(400, 3);
  for (int i = 0; i < 400; ++i) {
    const double t = 2.0 * M_PI * (i % 20) / 20.0, z = -0.06 + 0.12 * (i / 20) / 19.0;
    tube.row(i) << 0.005 * std::cos(t), 0.005 * std::sin(t), z;
  }
  const Superquadric open = bound_to_points(fitted, tube, 1.1, 2.0);
  EXPECT_EQ(open.e1(), 0.1);
  EXPECT_LE(open.size().z(), 1.1 * 0.06 + 1e-12);
  EXPECT_EQ(classify_shape(open), SuperquadricShape::kCylinder);
  const Eigen::MatrixXd code = code_parts({open});
  EXPECT_EQ(code(kCodeA3, 0), 1.0);  // the length stays the z size
  // Off (factor 0, the default of the function), or a fit whose ends the points nearly reach
  // (a3 1.5 x their half-range < 2 x): e1 as fitted.
  EXPECT_EQ(bound_to_points(fitted, tube, 1.1).e1(), 1.4);
  q.size.z() = 0.09;
  EXPECT_EQ(bound_to_points(Superquadric(q), tube, 1.1, 2.0).e1(), 1.4);
}

// n points on a circle of radius r about the z axis at height z, from angle `from` to `to`.
Eigen::MatrixXd arc_points(int n, double r, double z, double from = 0.0, double to = 2.0 * M_PI) {
  Eigen::MatrixXd p(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = from + (to - from) * i / (to - from >= 2.0 * M_PI - 1e-9 ? n : n - 1);
    p.row(i) << r * std::cos(t), r * std::sin(t), z;
  }
  return p;
}

TEST(PartModel, FindCutEndsSeesRingsAcrossThePartNotPatchesOnItsSide) {
  // A stem of 5 mm radius from z = -6 cm to +6 cm, shown by rings every 6 mm.
  Eigen::MatrixXd stem(21 * 16, 3);
  for (int k = 0; k <= 20; ++k) stem.middleRows(16 * k, 16) = arc_points(16, 0.005, -0.06 + 0.006 * k);
  SuperquadricParameters q;
  q.size = Eigen::Vector3d(0.005, 0.005, 0.066);
  q.e1 = 0.1;
  const Superquadric fitted(q);
  const CutEnds both = find_cut_ends(fitted, stem, {arc_points(16, 0.005, 0.06), arc_points(16, 0.005, -0.06)});
  EXPECT_TRUE(both.both(2));
  EXPECT_FALSE(both.plus[0] || both.minus[0] || both.plus[1] || both.minus[1]);
  // One ring: one end. A ring in the middle (a part split there) is no end.
  const CutEnds one = find_cut_ends(fitted, stem, {arc_points(16, 0.005, 0.06), arc_points(16, 0.005, 0.0)});
  EXPECT_TRUE(one.plus[2]);
  EXPECT_FALSE(one.minus[2]);
  // Where a handle joins a body's side near its top: a patch spanning 40 degrees, no ring.
  const CutEnds side = find_cut_ends(fitted, stem, {arc_points(8, 0.005, 0.05, -0.35, 0.35)});
  EXPECT_FALSE(side.plus[2]);
  // A fit of the open stem 20 times as long and centred 40 cm off (its surface passes through
  // the same points): the ends are found on the points' extent, not on the fit's.
  q.size.z() = 1.2;
  q.translation = Eigen::Vector3d(0.0, 0.0, 0.4);
  EXPECT_TRUE(
      find_cut_ends(Superquadric(q), stem, {arc_points(16, 0.005, 0.06), arc_points(16, 0.005, -0.06)}).both(2));
  // Loops of fewer than 3 points and points spanning no volume give no cut.
  EXPECT_FALSE(find_cut_ends(fitted, stem, {arc_points(2, 0.005, 0.06)}).plus[2]);
  EXPECT_FALSE(find_cut_ends(fitted, arc_points(16, 0.005, 0.0), {arc_points(16, 0.005, 0.0)}).plus[2]);
}

TEST(PartModel, AStemCutAtBothEndsIsCodedFlatAlongItsLength) {
  // The held-out wine glass (bowl, stem, foot) with the generator's labels: the stem meets the
  // bowl and the foot across its whole section, the foot and the bowl meet it on one side.
  const LabelledObjectSpec spec = make_held_out_object("wine_glass", 0, 1);
  ASSERT_EQ(spec.part_names, (std::vector<std::string>{"bowl", "stem", "foot"}));
  const SyntheticObject o = gbc_test::mesh_as_trained(spec);
  const std::vector<PartModel> m =
      model_mesh_parts(o.mesh.vertices(), o.mesh.faces(), o.vertex_labels, o.face_labels, 3);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_TRUE(m[1].cut_ends.both(2));
  EXPECT_EQ(m[1].coded.e1(), 0.1);
  // z runs along the stem (half-length 4 cm), however the fitter laid its frame.
  EXPECT_NEAR(m[1].coded.size().z(), spec.parts[1].size().z(), 0.15 * spec.parts[1].size().z());
  EXPECT_LT(m[1].coded.size().head<2>().maxCoeff(), 0.25 * m[1].coded.size().z());
  for (int p : {0, 2}) {
    EXPECT_FALSE(m[p].cut_ends.both(0) || m[p].cut_ends.both(1) || m[p].cut_ends.both(2)) << spec.part_names[p];
  }
  // Off: the stem's e1 as fitted.
  PartModelOptions as_fitted;
  as_fitted.flat_when_cut_at_both_ends = false;
  const std::vector<PartModel> f =
      model_mesh_parts(o.mesh.vertices(), o.mesh.faces(), o.vertex_labels, o.face_labels, 3, as_fitted);
  EXPECT_EQ(f[1].coded.e1(), f[1].fit.superquadric.e1());
}

// Held-out champagne flute 3 as the pipeline segments it: the fitter lays the stem's length on
// its x axis (e1 1, e2 0.1: round across, flat ends); turned to z for its cut ends, the stem keeps
// its round section (e1 and e2 exchange) instead of becoming a square bar.
TEST(PartModel, AStemFittedAcrossKeepsItsRoundSectionWhenTurned) {
  const LabelledObjectSpec spec = make_held_out_object("champagne_flute", 3, 2024);
  const SyntheticObject o = gbc_test::mesh_as_trained(spec);
  const MeshSegmentation seg = segment_chen(o.mesh.vertices(), o.mesh.faces());
  ASSERT_EQ(seg.num_parts(), 3);
  const std::vector<int> label = gbc_test::majority_labels(seg.vertex_labels, o.vertex_labels, 3);
  const int stem = static_cast<int>(std::find(label.begin(), label.end(), 1) - label.begin());
  ASSERT_LT(stem, 3) << "no segmented part is mostly the stem";
  const std::vector<PartModel> m =
      model_mesh_parts(o.mesh.vertices(), o.mesh.faces(), seg.vertex_labels, seg.face_labels, 3);
  const Superquadric& fit = m[static_cast<size_t>(stem)].fit.superquadric;
  const Superquadric& coded = m[static_cast<size_t>(stem)].coded;
  // The case this test is about: the fit's longest axis is not z.
  ASSERT_LT(fit.size().z(), fit.size().head<2>().maxCoeff()) << "the fitter now lays the stem along z";
  EXPECT_EQ(coded.e1(), 0.1);
  EXPECT_GT(std::min(coded.e2(), 2.0 - coded.e2()), 0.6) << "the stem's section is not round: e2 " << coded.e2();
  EXPECT_NEAR(coded.size().x(), spec.parts[1].size().x(), 0.25 * spec.parts[1].size().x());
  EXPECT_NEAR(coded.size().z(), spec.parts[1].size().z(), 0.15 * spec.parts[1].size().z());
}

TEST(PartModel, ModelsEveryPartOfALabelledMesh) {
  const LabelledObjectSpec spec = make_training_object("screwdriver", 0, 1);
  const SyntheticObject o = gbc_test::mesh_as_trained(spec);
  const std::vector<PartModel> m =
      model_mesh_parts(o.mesh.vertices(), o.mesh.faces(), o.vertex_labels, o.face_labels, 2);
  ASSERT_EQ(m.size(), 2u);
  for (size_t p = 0; p < 2; ++p) {
    EXPECT_EQ(m[p].fit.status, SuperquadricFitStatus::kOk) << p;
    EXPECT_EQ(m[p].points, PartModelOptions{}.surface_samples) << p;
    // The largest size of each part (the handle's and the shaft's half-length) within 15 %.
    EXPECT_NEAR(m[p].coded.size().maxCoeff(), spec.parts[p].size().maxCoeff(),
                0.15 * spec.parts[p].size().maxCoeff())
        << p;
  }
  // Without samples the vertices are fitted.
  PartModelOptions vertices_only;
  vertices_only.surface_samples = 0;
  const std::vector<PartModel> mv = model_mesh_parts(o.mesh.vertices(), o.mesh.faces(), o.vertex_labels,
                                                     o.face_labels, 2, vertices_only);
  EXPECT_EQ(mv[0].points, (o.vertex_labels.array() == 0).count());
  Eigen::VectorXi bad = o.vertex_labels;
  bad(0) = 2;
  EXPECT_THROW(model_mesh_parts(o.mesh.vertices(), o.mesh.faces(), bad, o.face_labels, 2), std::invalid_argument);
  EXPECT_THROW(model_mesh_parts(o.mesh.vertices(), o.mesh.faces(), o.vertex_labels, o.face_labels.head(3), 2),
               std::invalid_argument);
}

}  // namespace
}  // namespace gbc
