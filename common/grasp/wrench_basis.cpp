#include "grasp/wrench_basis.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gbc {

double simplex_quality(const Eigen::Matrix<double, 6, 6>& basis) {
  double h2 = 0.0;
  for (int i = 0; i < 6; ++i) {
    h2 = std::max(h2, basis.col(i).squaredNorm());
    for (int j = i + 1; j < 6; ++j) h2 = std::max(h2, (basis.col(i) - basis.col(j)).squaredNorm());
  }
  if (!(h2 > 0.0)) return 0.0;
  const double beta = 8.0 / std::sqrt(7.0);
  return std::abs(basis.determinant()) * beta / (h2 * h2 * h2);
}

namespace {

constexpr double kSimplexBeta = 2.0 * 1.5118578920369088;  // 8 / sqrt(7): a regular simplex scores 1

// Eq. 4.29 of six `six` of d, given |det W_S| (not normalised).
double simplex_volume_of(const WrenchDeterminants& d, int six, double determinant) {
  const auto& c = d.tables().sixes[static_cast<std::size_t>(six)];
  double h2 = 0.0;
  for (int i = 0; i < 6; ++i) {
    const Wrench a = d.column(c[static_cast<std::size_t>(i)]);
    h2 = std::max(h2, a.squaredNorm());
    for (int j = i + 1; j < 6; ++j) h2 = std::max(h2, (a - d.column(c[static_cast<std::size_t>(j)])).squaredNorm());
  }
  return h2 > 0.0 ? std::abs(determinant) * kSimplexBeta / (h2 * h2 * h2) : 0.0;
}

}  // namespace

WrenchRowScales wrench_row_scales(const Eigen::Ref<const WrenchMatrix>& wrenches) {
  WrenchRowScales s;
  for (Eigen::Index i = 0; i < wrenches.cols(); ++i) {
    s.force = std::max(s.force, wrenches.col(i).head<3>().norm());
    s.torque = std::max(s.torque, wrenches.col(i).tail<3>().norm());
  }
  return s;
}

double relative_hadamard_ratio(const Eigen::Matrix<double, 6, 6>& basis, const WrenchRowScales& scales) {
  if (!(scales.force > 0.0) || !(scales.torque > 0.0)) return 0.0;
  Eigen::Matrix<double, 6, 6> b = basis;
  b.topRows<3>() /= scales.force;
  b.bottomRows<3>() /= scales.torque;
  double norms = 1.0;
  for (int i = 0; i < 6; ++i) norms *= b.col(i).norm();
  return norms > 0.0 ? std::abs(b.determinant()) / norms : 0.0;
}

void score_six_subsets(const WrenchDeterminants& d, BasisQuality measure, SixSubsetScores& out) {
  const WrenchCombinations& t = d.tables();
  const int k = t.k;
  out.scales = WrenchRowScales{d.force_scale(), d.torque_scale()};
  const std::size_t count = t.sixes.size();
  out.rank_ratio.resize(count);
  out.hadamard.resize(count);
  out.quality.resize(count);
  // determinant(s) is det of the unit columns, |det W_S| / prod |w_i| with its sign. The rank
  // ratio of the rows rescaled by (F, T): det(D W_S) / prod |D w_i| = det U_S * prod (|w_i| / |D w_i|) / (F^3 T^3).
  std::array<double, kMaxBasisColumns> factor{};
  for (int p = 0; p < k; ++p) factor[static_cast<std::size_t>(p)] = d.rank_factor(p);
  const double f = out.scales.force, tq = out.scales.torque;
  const double unit = f > 0.0 && tq > 0.0 ? 1.0 / (f * f * f * tq * tq * tq) : 0.0;
  for (std::size_t s = 0; s < count; ++s) {
    const auto& c = t.sixes[s];
    double product = unit;
    for (int i = 0; i < 6; ++i) product *= factor[static_cast<std::size_t>(c[static_cast<std::size_t>(i)])];
    const double volume = std::abs(d.determinant(static_cast<int>(s)));
    out.hadamard[s] = volume;
    out.rank_ratio[s] = volume * product;
    if (measure == BasisQuality::kSimplexVolume) {
      double norms = 1.0;
      for (int i = 0; i < 6; ++i) norms *= d.norm(c[static_cast<std::size_t>(i)]);
      out.quality[s] = simplex_volume_of(d, static_cast<int>(s), volume * norms);
    } else {
      out.quality[s] = volume;
    }
  }
}

double six_rank_ratio(const WrenchDeterminants& d, int six) {
  const double f = d.force_scale(), tq = d.torque_scale();
  if (!(f > 0.0) || !(tq > 0.0)) return 0.0;
  double product = 1.0 / (f * f * f * tq * tq * tq);
  for (const int p : d.tables().sixes[static_cast<std::size_t>(six)]) product *= d.rank_factor(p);
  return std::abs(d.determinant(six)) * product;
}

Eigen::Matrix<double, 6, 6> invert_basis(const Eigen::Matrix<double, 6, 6>& m) {
  double a[6][12];
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      a[r][c] = m(r, c);
      a[r][c + 6] = r == c ? 1.0 : 0.0;
    }
  }
  for (int col = 0; col < 6; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 6; ++r)
      if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
    if (pivot != col)
      for (int c = 0; c < 12; ++c) std::swap(a[col][c], a[pivot][c]);
    const double inv = 1.0 / a[col][col];
    for (int c = col; c < 12; ++c) a[col][c] *= inv;
    for (int r = 0; r < 6; ++r) {
      if (r == col) continue;
      const double f = a[r][col];
      if (f == 0.0) continue;
      for (int c = col; c < 12; ++c) a[r][c] -= f * a[col][c];
    }
  }
  Eigen::Matrix<double, 6, 6> out;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) out(r, c) = a[r][c + 6];
  return out;
}

WrenchBasis make_wrench_basis(const WrenchDeterminants& d, const SixSubsetScores& scores, int six) {
  WrenchBasis basis;
  const std::size_t s = static_cast<std::size_t>(six);
  double sign = 1.0;
  basis.columns = d.six_columns(six, &sign);
  double norms = 1.0;
  for (int i = 0; i < 6; ++i) {
    basis.matrix.col(i) = d.wrenches().col(basis.columns[static_cast<std::size_t>(i)]);
    norms *= basis.matrix.col(i).norm();
  }
  basis.inverse = invert_basis(basis.matrix);
  basis.determinant = sign * norms * d.determinant(six);
  basis.hadamard_ratio = scores.hadamard[s];
  basis.rank_ratio = scores.rank_ratio[s];
  basis.simplex_volume = simplex_volume_of(d, six, basis.determinant);
  basis.quality = scores.quality[s];
  return basis;
}

std::vector<WrenchBasis> enumerate_wrench_bases(const Eigen::Ref<const WrenchMatrix>& wrenches,
                                                const WrenchBasisOptions& options) {
  if (!(options.min_hadamard_ratio >= 0.0) || options.max_bases < 0) {
    throw std::invalid_argument("WrenchBasisOptions: min_hadamard_ratio must be >= 0 (got " +
                                std::to_string(options.min_hadamard_ratio) +
                                ") and max_bases >= 0 (got " + std::to_string(options.max_bases) + ")");
  }
  std::vector<WrenchBasis> bases;
  if (wrenches.cols() < 6) return bases;
  WrenchDeterminants d;
  d.reset(wrenches);
  SixSubsetScores scores;
  score_six_subsets(d, options.measure, scores);
  std::vector<int> kept;
  for (std::size_t s = 0; s < scores.quality.size(); ++s) {
    if (scores.rank_ratio[s] > options.min_hadamard_ratio) kept.push_back(static_cast<int>(s));
  }
  // Decreasing quality, ties in lexicographic column order.
  std::sort(kept.begin(), kept.end(), [&](int a, int b) {
    const double qa = scores.quality[static_cast<std::size_t>(a)], qb = scores.quality[static_cast<std::size_t>(b)];
    return qa != qb ? qa > qb : d.six_columns(a) < d.six_columns(b);
  });
  if (options.max_bases > 0 && static_cast<int>(kept.size()) > options.max_bases) {
    kept.resize(static_cast<std::size_t>(options.max_bases));
  }
  bases.reserve(kept.size());
  for (const int s : kept) bases.push_back(make_wrench_basis(d, scores, s));
  return bases;
}


double basis_set_quality(const std::vector<WrenchBasis>& bases) {
  return bases.empty() ? 0.0 : bases.front().quality;
}

}  // namespace gbc
