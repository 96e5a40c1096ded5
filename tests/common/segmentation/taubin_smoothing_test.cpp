#include "segmentation/taubin_smoothing.h"

#include <gtest/gtest.h>

#include <string>

#include "shapes/gaussian_noise.h"
#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

TEST(TaubinSmoothing, RemovesVertexNoiseWithoutShrinking) {
  const double r = 0.05;
  const TriangleMesh sphere = make_uv_sphere(r, 40, 80);
  const VertexAdjacency a = build_vertex_adjacency(sphere.faces(), sphere.num_vertices());
  const Eigen::MatrixXd noisy = add_gaussian_noise(sphere.vertices(), sphere.faces(), 0.02 * r, NoiseDirection::kNormal, 3);
  // The noise left: the smoothed noisy sphere against the smoothed clean one (the uniform weights
  // also slide the UV grid's vertices a little; that is not noise).
  const Eigen::MatrixXd clean = taubin_smooth(sphere.vertices(), a);
  const Eigen::MatrixXd smoothed = taubin_smooth(noisy, a);
  const double before = std::sqrt((noisy - sphere.vertices()).rowwise().squaredNorm().mean());
  const double after = std::sqrt((smoothed - clean).rowwise().squaredNorm().mean());
  EXPECT_LT(after, 0.4 * before);  // 0.32: what is left are wavelengths of several edges, which pass
  // lambda/mu: no Laplacian shrinkage of the shape itself.
  EXPECT_NEAR(clean.rowwise().norm().mean(), r, 0.005 * r);
}

TEST(TaubinSmoothing, ZeroIterationsIsTheInputAndScaleDoesNotMatter) {
  const TriangleMesh sphere = make_uv_sphere(1.0, 8, 16);
  const VertexAdjacency a = build_vertex_adjacency(sphere.faces(), sphere.num_vertices());
  TaubinSmoothingOptions none;
  none.iterations = 0;
  EXPECT_EQ(taubin_smooth(sphere.vertices(), a, none), sphere.vertices());
  const Eigen::MatrixXd once = taubin_smooth(sphere.vertices(), a);
  const Eigen::MatrixXd scaled = taubin_smooth(sphere.vertices() * 1000.0, a);
  EXPECT_LT((scaled / 1000.0 - once).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TaubinSmoothing, BadArgumentsThrowWithTheValues) {
  const TriangleMesh sphere = make_uv_sphere(1.0, 6, 12);
  const VertexAdjacency a = build_vertex_adjacency(sphere.faces(), sphere.num_vertices());
  TaubinSmoothingOptions o;
  o.mu = -0.4;  // not below -lambda: this would shrink
  try {
    taubin_smooth(sphere.vertices(), a, o);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-0.4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(taubin_smooth(Eigen::MatrixXd::Zero(3, 3), a), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
