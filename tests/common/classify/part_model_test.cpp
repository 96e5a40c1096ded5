// How a mesh part becomes the superquadric the classifier codes: area-uniform samples, size bound.
#include "classify/part_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "classify/part_code.h"
#include "classify/training_archetypes.h"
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

TEST(PartModel, ModelsEveryPartOfALabelledMesh) {
  const LabelledObjectSpec spec = make_training_object("screwdriver", 0, 1);
  SyntheticObjectOptions gen;
  gen.target_vertices = 3000;
  const SyntheticObject o = make_superquadric_assembly(spec.category, spec.parts, spec.part_names, gen);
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
