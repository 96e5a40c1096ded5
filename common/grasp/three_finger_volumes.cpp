#include "grasp/three_finger_volumes.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "grasp/positive_dependency.h"

namespace gbc {

ThreeFingerVolumes::ThreeFingerVolumes(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                       const Eigen::Ref<const WrenchMatrix>& edge_wrenches,
                                       const WrenchOptions& options) {
  if (options.edges != 3 || positions.cols() != 3 || edge_wrenches.cols() != 3 * positions.rows()) {
    std::ostringstream os;
    os << "ThreeFingerVolumes: needs 3 cone edges and 3 wrench columns per #C x 3 position, got edges "
       << options.edges << ", positions " << positions.rows() << " x " << positions.cols() << ", wrenches 6 x "
       << edge_wrenches.cols();
    throw std::invalid_argument(os.str());
  }
  const double length = options.torque_length > 0.0 ? options.torque_length : 1.0;
  const Eigen::Index count = positions.rows();
  factors_.resize(13, count);
  for (Eigen::Index i = 0; i < count; ++i) {
    const Eigen::Matrix3d edges = edge_wrenches.block<3, 3>(0, 3 * i);
    double norms = 1.0;
    Eigen::Vector3d norm;
    for (int j = 0; j < 3; ++j) {
      norm(j) = edge_wrenches.col(3 * i + j).norm();
      norms *= norm(j);
    }
    const double det = edges.determinant();
    const bool narrow = !(std::abs(det) >= kMinEdgeDeterminant) || !(norms > 0.0);
    const Eigen::Matrix3d factor = narrow ? Eigen::Matrix3d::Zero() : Eigen::Matrix3d(norm.asDiagonal() * edges.inverse());
    factors_.col(i).head<3>() = positions.row(i).transpose();
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q) factors_(3 + 3 * r + q, i) = factor(r, q);
    factors_(12, i) = narrow ? std::numeric_limits<double>::infinity() : std::abs(det) / norms / length;  // the product of three is s_a s_b s_c / L^3
  }
}

namespace {

// y = F x for the row-major 3 x 3 factor stored at f.
inline void apply(const double* f, const double* x, double* y) {
  y[0] = f[0] * x[0] + f[1] * x[1] + f[2] * x[2];
  y[1] = f[3] * x[0] + f[4] * x[1] + f[5] * x[2];
  y[2] = f[6] * x[0] + f[7] * x[1] + f[8] * x[2];
}

inline double largest_abs(const double* v) { return std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])}); }

// Largest |2 x 2 minor| of the 2 x 3 block with rows u and v.
inline double largest_pair_minor(const double* u, const double* v) {
  return std::max({std::abs(u[0] * v[1] - u[1] * v[0]), std::abs(u[0] * v[2] - u[2] * v[0]),
                   std::abs(u[1] * v[2] - u[2] * v[1])});
}

// The blocks of K for candidates a, b, c: row 0 is squeeze a-b, row 1 b-c, row 2 c-a, and
// K = [alpha0 -beta0 0; 0 beta1 -gamma1; -alpha2 0 gamma2] (blocks a, b, c of 3 columns): finger
// a's edge coefficients under squeezes t are alpha0 t0 - alpha2 t2, and so on.
struct SqueezeBlocks {
  double alpha0[3], beta0[3], beta1[3], gamma1[3], gamma2[3], alpha2[3];
};

void squeeze_blocks(const double* fa, const double* fb, const double* fc, SqueezeBlocks& k) {
  // The squeezes: d between a and b, e between b and c, g between c and a.
  const double d[3] = {fb[0] - fa[0], fb[1] - fa[1], fb[2] - fa[2]};
  const double e[3] = {fc[0] - fb[0], fc[1] - fb[1], fc[2] - fb[2]};
  const double g[3] = {fa[0] - fc[0], fa[1] - fc[1], fa[2] - fc[2]};
  apply(fa + 3, d, k.alpha0);
  apply(fb + 3, d, k.beta0);
  apply(fb + 3, e, k.beta1);
  apply(fc + 3, e, k.gamma1);
  apply(fc + 3, g, k.gamma2);
  apply(fa + 3, g, k.alpha2);
}

}  // namespace

double ThreeFingerVolumes::max_volume(int a, int b, int c) const {
  const double* fa = factors_.col(a).data();
  const double* fb = factors_.col(b).data();
  const double* fc = factors_.col(c).data();
  const double scale = fa[12] * fb[12] * fc[12];
  if (!std::isfinite(scale)) return std::numeric_limits<double>::infinity();
  // The signs of K's entries within a row matter, the sign of a whole row does not (|minors|).
  SqueezeBlocks k;
  squeeze_blocks(fa, fb, fc, k);
  const auto& [alpha0, beta0, beta1, gamma1, gamma2, alpha2] = k;
  // Two columns in one block: that block's 2 x 2 minor over its two non-zero rows times the one
  // entry of the third column in the remaining row (row 1 for a, row 2 for b, row 0 for c).
  const double row0 = std::max(largest_abs(alpha0), largest_abs(beta0));
  const double row1 = std::max(largest_abs(beta1), largest_abs(gamma1));
  const double row2 = std::max(largest_abs(alpha2), largest_abs(gamma2));
  double best = std::max({largest_pair_minor(alpha0, alpha2) * row1, largest_pair_minor(beta0, beta1) * row2,
                          largest_pair_minor(gamma1, gamma2) * row0});
  // One column per block: det [alpha0_i, -beta0_j, 0; 0, beta1_j, -gamma1_l; -alpha2_i, 0, gamma2_l]
  //   = alpha0_i beta1_j gamma2_l - beta0_j gamma1_l alpha2_i.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double u = alpha0[i] * beta1[j];
      const double v = alpha2[i] * beta0[j];
      for (int l = 0; l < 3; ++l) best = std::max(best, std::abs(u * gamma2[l] - v * gamma1[l]));
    }
  }
  return best * scale;
}

std::optional<bool> ThreeFingerVolumes::force_closure(int a, int b, int c, double margin) const {
  const double* fa = factors_.col(a).data();
  const double* fb = factors_.col(b).data();
  const double* fc = factors_.col(c).data();
  if (!std::isfinite(fa[12] * fb[12] * fc[12])) return std::nullopt;
  SqueezeBlocks k;
  squeeze_blocks(fa, fb, fc, k);
  // The 9 columns of K (in R^3, the squeeze magnitudes t): lambda = K^T t are the edge coefficients.
  Eigen::Matrix<double, 3, 9> columns;
  for (int j = 0; j < 3; ++j) {
    columns.col(j) << k.alpha0[j], 0.0, -k.alpha2[j];
    columns.col(3 + j) << -k.beta0[j], k.beta1[j], 0.0;
    columns.col(6 + j) << 0.0, -k.gamma1[j], k.gamma2[j];
  }
  // Free coefficients: one column per finger, the best-conditioned such triple.
  double best = 0.0;
  int fi = 0, fj = 0, fl = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int l = 0; l < 3; ++l) {
        const double det = std::abs(k.alpha0[i] * k.beta1[j] * k.gamma2[l] - k.alpha2[i] * k.beta0[j] * k.gamma1[l]);
        if (det > best) {
          best = det;
          fi = i;
          fj = j;
          fl = l;
        }
      }
    }
  }
  Eigen::Matrix3d free;
  free << columns.col(fi), columns.col(3 + fj), columns.col(6 + fl);
  // Relative to the columns' sizes: (nearly) aligned points or a degenerate choice go to the elimination.
  const double size = free.colwise().norm().prod();
  if (!(best > 1e-9 * size)) return std::nullopt;
  const Eigen::Matrix3d inverse = free.inverse();
  // With lambda_F = free^T t as the free coefficients, lambda_p = (free^-1 k_p)^T lambda_F: the
  // bound columns are -M lambda_F with M's rows -(free^-1 k_p)^T, the [I | M] form of
  // has_strictly_positive_dependency.
  Eigen::Matrix<double, 6, 3> m;
  int row = 0;
  for (int q = 0; q < 9; ++q) {
    if (q == fi || q == 3 + fj || q == 6 + fl) continue;
    m.row(row++) = -(inverse * columns.col(q)).transpose();
  }
  return has_strictly_positive_dependency(m, margin);
}

}  // namespace gbc
