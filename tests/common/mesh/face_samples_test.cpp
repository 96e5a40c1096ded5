// sample_faces: points spread over long faces.
#include "mesh/face_samples.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

// Barycentric coordinates of p in the triangle (a, b, c), p on its plane.
Eigen::Vector3d barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area = n.squaredNorm();
  const double u = (c - b).cross(p - b).dot(n) / area;
  const double v = (a - c).cross(p - c).dot(n) / area;
  return Eigen::Vector3d(u, v, 1.0 - u - v);
}

// A sliver 20 cm long and 1 mm wide: floor(area / spacing^2) points, all inside it, spread along
// its whole length, with the winding's normal.
TEST(SampleFaces, ASliverGetsItsShareOfPointsAlongItsLength) {
  Eigen::MatrixXd v(3, 3);
  v << 0, 0, 0, 0.2, 0, 0, 0.2, 0.001, 0;
  Eigen::MatrixXi f(1, 3);
  f << 0, 1, 2;
  const double spacing = 0.0015;
  const FaceSamples s = sample_faces(v, f, {0}, spacing);
  const long expected = static_cast<long>(std::floor(0.5 * 0.2 * 0.001 / (spacing * spacing)));
  ASSERT_EQ(s.points.rows(), expected);
  ASSERT_EQ(static_cast<long>(s.faces.size()), expected);
  int first_half = 0;
  for (Eigen::Index i = 0; i < s.points.rows(); ++i) {
    const Eigen::Vector3d b = barycentric(s.points.row(i).transpose(), v.row(0).transpose(), v.row(1).transpose(),
                                          v.row(2).transpose());
    EXPECT_GE(b.minCoeff(), -1e-12) << i;
    EXPECT_NEAR(s.points(i, 2), 0.0, 1e-15);
    EXPECT_NEAR(s.normals.row(i).dot(Eigen::RowVector3d(0, 0, 1)), 1.0, 1e-12);
    first_half += s.points(i, 0) < 0.1;
  }
  // Area below x = 0.1 is a quarter of the triangle's; even points put about a quarter there.
  EXPECT_NEAR(static_cast<double>(first_half) / expected, 0.25, 0.05);
  // Deterministic, and a face smaller than spacing^2 gets none.
  const FaceSamples again = sample_faces(v, f, {0}, spacing);
  EXPECT_EQ(again.points, s.points);
  EXPECT_EQ(sample_faces(v, f, {0}, 0.2).points.rows(), 0);
}

TEST(SampleFaces, DenseMeshesGainFewAndEveryPointIsOnItsFace) {
  const TriangleMesh ball = make_uv_sphere(0.05, 20, 40);
  std::vector<int> all(static_cast<size_t>(ball.faces().rows()));
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const double area = 4.0 * M_PI * 0.05 * 0.05;
  const FaceSamples s = sample_faces(ball.vertices(), ball.faces(), all, std::sqrt(area / 1000.0));
  EXPECT_LT(s.points.rows(), 1000);  // 1520 faces, most smaller than area / 1000
  for (Eigen::Index i = 0; i < s.points.rows(); ++i) {
    const int face = s.faces[static_cast<size_t>(i)];
    const Eigen::Vector3d a = ball.vertices().row(ball.faces()(face, 0)).transpose();
    const Eigen::Vector3d b = ball.vertices().row(ball.faces()(face, 1)).transpose();
    const Eigen::Vector3d c = ball.vertices().row(ball.faces()(face, 2)).transpose();
    const Eigen::Vector3d p = s.points.row(i).transpose();
    EXPECT_NEAR((p - a).dot(s.normals.row(i).transpose()), 0.0, 1e-12);
    EXPECT_GE(barycentric(p, a, b, c).minCoeff(), -1e-9);
    EXPECT_GT(s.normals.row(i).dot(p.transpose()), 0.0);  // outward on the ball
  }
}

TEST(SampleFaces, BadInputThrowsWithTheValue) {
  Eigen::MatrixXd v(3, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Eigen::MatrixXi f(1, 3);
  f << 0, 1, 2;
  auto message = [&](const std::vector<int>& ids, double spacing) {
    try {
      sample_faces(v, f, ids, spacing);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_NE(message({0}, 0.0).find("spacing must be > 0 and finite, got 0"), std::string::npos);
  EXPECT_NE(message({0}, -1.0).find("got -1"), std::string::npos);
  EXPECT_NE(message({3}, 0.1).find("face 3 is outside [0, 1)"), std::string::npos);
  Eigen::MatrixXi bad(1, 3);
  bad << 0, 1, 7;
  try {
    sample_faces(v, bad, {0}, 0.1);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 7"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gbc
