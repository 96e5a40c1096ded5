// hidden_faces: surface inside the volume of another closed component of an assembly.
#include "mesh/hidden_faces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

// Two UV spheres as one mesh (two components): the second one's vertices follow the first's.
struct TwoSpheres {
  Eigen::MatrixXd vertices;
  Eigen::MatrixXi faces;
  int first_vertices = 0;
  int first_faces = 0;
};

TwoSpheres two_spheres(double r0, const Eigen::Vector3d& c0, double r1, const Eigen::Vector3d& c1) {
  const TriangleMesh a = make_uv_sphere(r0, 24, 48);
  const TriangleMesh b = make_uv_sphere(r1, 20, 40);
  TwoSpheres t;
  t.first_vertices = static_cast<int>(a.vertices().rows());
  t.first_faces = static_cast<int>(a.faces().rows());
  t.vertices.resize(a.vertices().rows() + b.vertices().rows(), 3);
  t.vertices << a.vertices().rowwise() + c0.transpose(), b.vertices().rowwise() + c1.transpose();
  t.faces.resize(a.faces().rows() + b.faces().rows(), 3);
  t.faces << a.faces(), b.faces().array() + t.first_vertices;
  return t;
}

Eigen::Vector3d centroid(const TwoSpheres& t, int f) {
  return (t.vertices.row(t.faces(f, 0)) + t.vertices.row(t.faces(f, 1)) + t.vertices.row(t.faces(f, 2))).transpose() /
         3.0;
}

TEST(HiddenFaces, ABallInsideABallIsHiddenAndTheOuterOneIsNot) {
  const TwoSpheres t = two_spheres(0.05, Eigen::Vector3d::Zero(), 0.02, Eigen::Vector3d(0.01, -0.005, 0.002));
  const HiddenFaces h = hidden_faces(t.vertices, t.faces);
  EXPECT_EQ(h.components, 2);
  EXPECT_EQ(h.closed_components, 2);
  for (int f = 0; f < static_cast<int>(t.faces.rows()); ++f) {
    EXPECT_EQ(h.hidden[static_cast<size_t>(f)], f >= t.first_faces) << "face " << f;
  }
  EXPECT_EQ(h.hidden_count, static_cast<int>(t.faces.rows()) - t.first_faces);
  for (int v = 0; v < static_cast<int>(t.vertices.rows()); ++v) {
    EXPECT_EQ(h.hidden_vertex[static_cast<size_t>(v)], v >= t.first_vertices) << "vertex " << v;
  }
  EXPECT_NEAR(h.hidden_area, 4.0 * 3.14159265358979 * 0.02 * 0.02, 0.02 * 4.0 * 3.14159265358979 * 0.02 * 0.02);
}

// Interpenetrating bodies: a point is hidden exactly when it is inside the other ball (away
// from the intersection curve, where faceting decides).
TEST(HiddenFaces, OverlappingBallsHideWhatIsInsideTheOther) {
  const Eigen::Vector3d c0 = Eigen::Vector3d::Zero(), c1(0.06, 0.0, 0.0);
  const double r0 = 0.05, r1 = 0.03;
  const TwoSpheres t = two_spheres(r0, c0, r1, c1);
  const HiddenFaces h = hidden_faces(t.vertices, t.faces);
  int checked = 0;
  for (int f = 0; f < static_cast<int>(t.faces.rows()); ++f) {
    const bool first = f < t.first_faces;
    const Eigen::Vector3d c = centroid(t, f);
    const double depth = first ? r1 - (c - c1).norm() : r0 - (c - c0).norm();  // > 0: inside the other
    if (std::abs(depth) < 0.002) continue;
    ++checked;
    EXPECT_EQ(h.hidden[static_cast<size_t>(f)], depth > 0.0) << "face " << f << " depth " << depth;
  }
  EXPECT_GT(checked, static_cast<int>(t.faces.rows()) * 9 / 10);
  EXPECT_GT(h.hidden_count, 0);
  for (int v = 0; v < static_cast<int>(t.vertices.rows()); ++v) {
    const Eigen::Vector3d p = t.vertices.row(v).transpose();
    const bool first = v < t.first_vertices;
    const double depth = first ? r1 - (p - c1).norm() : r0 - (p - c0).norm();
    if (std::abs(depth) < 0.002) continue;
    EXPECT_EQ(h.hidden_vertex[static_cast<size_t>(v)], depth > 0.0) << "vertex " << v;
  }
}

TEST(HiddenFaces, ApartOrAloneNothingIsHidden) {
  const TwoSpheres apart = two_spheres(0.05, Eigen::Vector3d::Zero(), 0.02, Eigen::Vector3d(0.2, 0.0, 0.0));
  const HiddenFaces h = hidden_faces(apart.vertices, apart.faces);
  EXPECT_EQ(h.components, 2);
  EXPECT_EQ(h.hidden_count, 0);
  EXPECT_EQ(h.hidden_vertex_count, 0);
  const TriangleMesh one = make_uv_sphere(0.05, 12, 24);
  const HiddenFaces alone = hidden_faces(one.vertices(), one.faces());
  EXPECT_EQ(alone.components, 1);
  EXPECT_EQ(alone.hidden_count, 0);
  EXPECT_EQ(alone.hidden.size(), static_cast<size_t>(one.faces().rows()));
}

// An open shell encloses no volume: what it surrounds stays visible.
TEST(HiddenFaces, AnOpenShellHidesNothing) {
  TwoSpheres t = two_spheres(0.05, Eigen::Vector3d::Zero(), 0.02, Eigen::Vector3d::Zero());
  // Drop the outer sphere's first face: its component now has a boundary.
  Eigen::MatrixXi opened(t.faces.rows() - 1, 3);
  opened << t.faces.bottomRows(t.faces.rows() - 1);
  const HiddenFaces h = hidden_faces(t.vertices, opened);
  EXPECT_EQ(h.closed_components, 1);
  EXPECT_EQ(h.hidden_count, 0);
}

// The vertex-only query answers as the full test does, for the vertices asked about.
TEST(HiddenFaces, VertexQueryAgreesWithTheFullTest) {
  const TwoSpheres t = two_spheres(0.05, Eigen::Vector3d::Zero(), 0.03, Eigen::Vector3d(0.06, 0.0, 0.0));
  const HiddenFaces full = hidden_faces(t.vertices, t.faces);
  std::vector<int> query;
  for (int v = 0; v < static_cast<int>(t.vertices.rows()); v += 3) query.push_back(v);
  const std::vector<bool> some = hidden_vertices(t.vertices, t.faces, query);
  ASSERT_EQ(some.size(), query.size());
  int hidden = 0;
  for (size_t i = 0; i < query.size(); ++i) {
    EXPECT_EQ(some[i], full.hidden_vertex[static_cast<size_t>(query[i])]) << "vertex " << query[i];
    hidden += some[i] ? 1 : 0;
  }
  EXPECT_GT(hidden, 0);
  try {
    hidden_vertices(t.vertices, t.faces, {static_cast<int>(t.vertices.rows())});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(t.vertices.rows())), std::string::npos) << e.what();
  }
}

// Points on faces: the face centroids of overlapping balls agree with the face test (the same
// points), and a point is judged against the bodies other than its face's own.
TEST(HiddenFaces, PointQueryAgreesWithTheFaceTest) {
  const TwoSpheres t = two_spheres(0.05, Eigen::Vector3d::Zero(), 0.03, Eigen::Vector3d(0.06, 0.0, 0.0));
  const HiddenFaces full = hidden_faces(t.vertices, t.faces);
  const int nf = static_cast<int>(t.faces.rows());
  Eigen::MatrixXd points(nf, 3);
  std::vector<int> point_faces(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    points.row(f) = centroid(t, f).transpose();
    point_faces[static_cast<size_t>(f)] = f;
  }
  const std::vector<bool> hidden = hidden_points(t.vertices, t.faces, points, point_faces);
  ASSERT_EQ(hidden.size(), static_cast<size_t>(nf));
  int count = 0;
  for (int f = 0; f < nf; ++f) {
    EXPECT_EQ(hidden[static_cast<size_t>(f)], full.hidden[static_cast<size_t>(f)]) << "face " << f;
    count += hidden[static_cast<size_t>(f)];
  }
  EXPECT_GT(count, 0);
  // The first ball's centre, said to lie on one of its own faces: not inside another body; said
  // to lie on a face of the second ball: inside the first.
  const Eigen::MatrixXd centre = Eigen::RowVector3d(0.0, 0.0, 0.0);
  EXPECT_FALSE(hidden_points(t.vertices, t.faces, centre, {0})[0]);
  EXPECT_FALSE(hidden_points(t.vertices, t.faces, Eigen::MatrixXd(Eigen::RowVector3d(0.08, 0.0, 0.0)), {t.first_faces})[0]);
  const Eigen::MatrixXd inside_first = Eigen::RowVector3d(0.035, 0.0, 0.0);
  EXPECT_TRUE(hidden_points(t.vertices, t.faces, inside_first, {t.first_faces})[0]);
  try {
    hidden_points(t.vertices, t.faces, centre, {nf});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(nf)), std::string::npos) << e.what();
  }
}

// An assembly of many bodies (the component boxes are searched through a tree): a large ball
// with a 5 x 5 x 5 grid of small balls, those within 0.6 of its radius from its centre inside it, the
// others out in the open beside it. Exactly the inner small balls are hidden, every face of them.
TEST(HiddenFaces, AmongManyBodiesExactlyThoseInsideAnotherAreHidden) {
  const TriangleMesh big = make_uv_sphere(0.1, 24, 48);
  const TriangleMesh small = make_uv_sphere(0.004, 6, 12);
  std::vector<Eigen::Vector3d> centres;
  std::vector<bool> inside;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      for (int k = 0; k < 5; ++k) {
        const Eigen::Vector3d offset(0.025 * (i - 2), 0.025 * (j - 2), 0.025 * (k - 2));
        const bool in = offset.norm() < 0.06;
        centres.push_back(in ? offset : offset + Eigen::Vector3d(0.3, 0.0, 0.0));
        inside.push_back(in);
      }
    }
  }
  const Eigen::Index bv = big.vertices().rows(), bf = big.faces().rows();
  const Eigen::Index sv = small.vertices().rows(), sf = small.faces().rows();
  const Eigen::Index n = static_cast<Eigen::Index>(centres.size());
  Eigen::MatrixXd vertices(bv + n * sv, 3);
  Eigen::MatrixXi faces(bf + n * sf, 3);
  vertices.topRows(bv) = big.vertices();
  faces.topRows(bf) = big.faces();
  for (Eigen::Index b = 0; b < n; ++b) {
    vertices.middleRows(bv + b * sv, sv) = small.vertices().rowwise() + centres[static_cast<size_t>(b)].transpose();
    faces.middleRows(bf + b * sf, sf) = small.faces().array() + static_cast<int>(bv + b * sv);
  }
  const HiddenFaces h = hidden_faces(vertices, faces);
  EXPECT_EQ(h.components, 1 + n);
  EXPECT_EQ(h.closed_components, 1 + n);
  const int inner = static_cast<int>(std::count(inside.begin(), inside.end(), true));
  ASSERT_GT(inner, 10);
  ASSERT_LT(inner, n - 10);
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const bool expected = f >= bf && inside[static_cast<size_t>((f - bf) / sf)];
    ASSERT_EQ(h.hidden[static_cast<size_t>(f)], expected) << "face " << f;
  }
  EXPECT_EQ(h.hidden_count, inner * static_cast<int>(sf));
  EXPECT_EQ(h.hidden_vertex_count, inner * static_cast<int>(sv));
}

TEST(HiddenFaces, BadInputThrowsWithTheValue) {
  const TriangleMesh s = make_uv_sphere(0.05, 6, 12);
  HiddenFacesOptions even;
  even.rays = 2;
  try {
    hidden_faces(s.vertices(), s.faces(), even);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("got 2"), std::string::npos) << e.what();
  }
  Eigen::MatrixXi bad = s.faces();
  bad(0, 1) = 100000;
  EXPECT_THROW(hidden_faces(s.vertices(), bad), std::invalid_argument);
  EXPECT_THROW(hidden_faces(s.vertices().leftCols(2), s.faces()), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
