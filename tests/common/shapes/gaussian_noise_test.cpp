#include "shapes/gaussian_noise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/vertex_normals.h"
#include "shapes/named_objects.h"

namespace gbc {
namespace {

TEST(GaussianNoise, MovesVerticesAlongNormalsBySigmaDeterministically) {
  const SyntheticObject clean = make_named_object("three_spheres_5000");
  SyntheticObjectOptions options;
  options.noise_sigma = 0.001;
  options.seed = 42;
  const SyntheticObject noisy = make_named_object("three_spheres_5000", options);
  const SyntheticObject again = make_named_object("three_spheres_5000", options);
  EXPECT_EQ(noisy.mesh.vertices(), again.mesh.vertices()) << "same seed, same mesh";
  EXPECT_EQ(noisy.mesh.faces(), clean.mesh.faces());
  EXPECT_EQ(noisy.vertex_labels, clean.vertex_labels);
  options.seed = 43;
  EXPECT_NE(make_named_object("three_spheres_5000", options).mesh.vertices(), noisy.mesh.vertices());

  const Eigen::MatrixXd normals = compute_vertex_normals(clean.mesh.vertices(), clean.mesh.faces());
  const Eigen::MatrixXd delta = noisy.mesh.vertices() - clean.mesh.vertices();
  double sum = 0.0, sum_squares = 0.0;
  for (int v = 0; v < delta.rows(); ++v) {
    const double along = delta.row(v).dot(normals.row(v));
    ASSERT_LT((delta.row(v) - along * normals.row(v)).norm(), 1e-12) << "displacement is along the normal";
    sum += along;
    sum_squares += along * along;
  }
  const double n = static_cast<double>(delta.rows());
  // ~5,000 samples: the standard deviation is within a few percent, the mean near zero.
  EXPECT_NEAR(std::sqrt(sum_squares / n) / options.noise_sigma, 1.0, 0.05);
  EXPECT_NEAR(sum / n, 0.0, 4.0 * options.noise_sigma / std::sqrt(n));
}

TEST(GaussianNoise, IsotropicNoiseHasSigmaPerCoordinate) {
  const SyntheticObject clean = make_named_object("sphere_762");
  const Eigen::MatrixXd noisy =
      add_gaussian_noise(clean.mesh.vertices(), clean.mesh.faces(), 0.002, NoiseDirection::kIsotropic, 7);
  const Eigen::MatrixXd delta = noisy - clean.mesh.vertices();
  const double rms = std::sqrt(delta.squaredNorm() / delta.size());
  EXPECT_NEAR(rms / 0.002, 1.0, 0.06);
  EXPECT_EQ(add_gaussian_noise(clean.mesh.vertices(), clean.mesh.faces(), 0.0, NoiseDirection::kNormal, 7),
            clean.mesh.vertices());
}

TEST(GaussianNoise, RejectsNegativeSigma) {
  const SyntheticObject clean = make_named_object("sphere_762");
  try {
    add_gaussian_noise(clean.mesh.vertices(), clean.mesh.faces(), -0.5, NoiseDirection::kNormal, 1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sigma = -0.5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gbc
