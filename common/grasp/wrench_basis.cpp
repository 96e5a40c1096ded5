#include "grasp/wrench_basis.h"

#include <Eigen/LU>
#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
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

// Precomputed index tables for k columns: every 6-combination, and for each the 20 ways to split
// its six positions into 3 + 3 with the sign of the generalised Laplace expansion along rows
// {0, 1, 2}: det B = sum sign * top(J) * bottom(J^c), where top / bottom are 3 x 3 minors of the
// force / torque rows indexed by the rank of the 3-combination. Built once per k.
struct LaplacePlan {
  int k = 0;
  std::vector<std::array<int, 3>> triples;   // rank -> 3-combination
  std::vector<std::array<int, 6>> sixes;     // 6-combinations, lexicographic
  std::vector<std::array<int, 20>> top;      // per six: rank of the top triple of term t
  std::vector<std::array<int, 20>> bottom;   // per six: rank of the complementary triple
  std::array<double, 20> sign{};             // sign of term t (depends on positions only)
};

LaplacePlan make_plan(int k) {
  LaplacePlan plan;
  plan.k = k;
  std::vector<int> rank(static_cast<std::size_t>(k) * k * k, -1);
  for (int a = 0; a < k; ++a)
    for (int b = a + 1; b < k; ++b)
      for (int c = b + 1; c < k; ++c) {
        rank[(static_cast<std::size_t>(a) * k + b) * k + c] = static_cast<int>(plan.triples.size());
        plan.triples.push_back({a, b, c});
      }
  std::array<std::array<int, 3>, 20> split_top{};
  std::array<std::array<int, 3>, 20> split_bottom{};
  int t = 0;
  for (int a = 0; a < 6; ++a)
    for (int b = a + 1; b < 6; ++b)
      for (int c = b + 1; c < 6; ++c) {
        split_top[static_cast<std::size_t>(t)] = {a, b, c};
        int q = 0;
        for (int x = 0; x < 6; ++x)
          if (x != a && x != b && x != c) split_bottom[static_cast<std::size_t>(t)][static_cast<std::size_t>(q++)] = x;
        // (-1)^(1-based rows 1+2+3 + 1-based columns a+b+c+3).
        plan.sign[static_cast<std::size_t>(t)] = ((a + b + c + 9) % 2 == 0) ? 1.0 : -1.0;
        ++t;
      }
  std::array<int, 6> c{0, 1, 2, 3, 4, 5};
  while (true) {
    plan.sixes.push_back(c);
    std::array<int, 20> tp{};
    std::array<int, 20> bt{};
    for (int u = 0; u < 20; ++u) {
      const auto& st = split_top[static_cast<std::size_t>(u)];
      const auto& sb = split_bottom[static_cast<std::size_t>(u)];
      tp[static_cast<std::size_t>(u)] = rank[(static_cast<std::size_t>(c[st[0]]) * k + c[st[1]]) * k + c[st[2]]];
      bt[static_cast<std::size_t>(u)] = rank[(static_cast<std::size_t>(c[sb[0]]) * k + c[sb[1]]) * k + c[sb[2]]];
    }
    plan.top.push_back(tp);
    plan.bottom.push_back(bt);
    int i = 5;
    while (i >= 0 && c[static_cast<std::size_t>(i)] == k - 6 + i) --i;
    if (i < 0) break;
    ++c[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < 6; ++j) c[static_cast<std::size_t>(j)] = c[static_cast<std::size_t>(j - 1)] + 1;
  }
  return plan;
}

const LaplacePlan& plan_for(int k) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<const LaplacePlan>> plans;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = plans[k];
  if (!slot) slot = std::make_unique<const LaplacePlan>(make_plan(k));
  return *slot;
}

double det3(const Eigen::Ref<const WrenchMatrix>& w, int row, int a, int b, int c) {
  const double a0 = w(row, a), a1 = w(row + 1, a), a2 = w(row + 2, a);
  const double b0 = w(row, b), b1 = w(row + 1, b), b2 = w(row + 2, b);
  const double c0 = w(row, c), c1 = w(row + 1, c), c2 = w(row + 2, c);
  return a0 * (b1 * c2 - b2 * c1) - b0 * (a1 * c2 - a2 * c1) + c0 * (a1 * b2 - a2 * b1);
}

// B^-1 by Gauss-Jordan elimination with partial pivoting on a fixed 6 x 12 array: ~430 flops
// with no dynamic-size machinery (Eigen's LU inverse goes through its blocked triangular solvers
// and costs ~5x more at this size). Only called on bases whose Hadamard ratio passed the rank test.
Eigen::Matrix<double, 6, 6> invert6(const Eigen::Matrix<double, 6, 6>& m) {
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

struct Scored {
  int six;  // index into plan.sixes
  double determinant;
  double hadamard_ratio;
  double simplex_volume;
  double quality;
};

}  // namespace

std::vector<WrenchBasis> enumerate_wrench_bases(const Eigen::Ref<const WrenchMatrix>& wrenches,
                                                const WrenchBasisOptions& options) {
  if (!(options.min_hadamard_ratio >= 0.0) || options.max_bases < 0) {
    throw std::invalid_argument("WrenchBasisOptions: min_hadamard_ratio must be >= 0 (got " +
                                std::to_string(options.min_hadamard_ratio) +
                                ") and max_bases >= 0 (got " + std::to_string(options.max_bases) + ")");
  }
  std::vector<WrenchBasis> bases;
  const int k = static_cast<int>(wrenches.cols());
  if (k < 6) return bases;
  // All C(k, 6) determinants from the 2 C(k, 3) minors of the force and torque rows, 20 products
  // each (~4,000 flops for k = 9, a few microseconds) instead of 84 LU factorisations.
  const LaplacePlan& plan = plan_for(k);
  const std::size_t nt = plan.triples.size();
  std::vector<double> top(nt), bottom(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tr = plan.triples[t];
    top[t] = det3(wrenches, 0, tr[0], tr[1], tr[2]);
    bottom[t] = det3(wrenches, 3, tr[0], tr[1], tr[2]);
  }
  std::vector<double> norm(static_cast<std::size_t>(k));
  std::vector<double> dist2(static_cast<std::size_t>(k) * k);  // squared simplex edge lengths
  for (int a = 0; a < k; ++a) {
    norm[static_cast<std::size_t>(a)] = wrenches.col(a).norm();
    for (int b = a + 1; b < k; ++b) {
      const double d = (wrenches.col(a) - wrenches.col(b)).squaredNorm();
      dist2[static_cast<std::size_t>(a) * k + b] = d;
      dist2[static_cast<std::size_t>(b) * k + a] = d;
    }
  }
  const double beta = 8.0 / std::sqrt(7.0);
  const bool best_only = options.max_bases == 1;
  std::vector<Scored> kept;
  Scored best{-1, 0.0, 0.0, 0.0, -1.0};
  for (std::size_t s = 0; s < plan.sixes.size(); ++s) {
    const auto& c = plan.sixes[s];
    double norm_product = 1.0;
    for (int i = 0; i < 6; ++i) norm_product *= norm[static_cast<std::size_t>(c[i])];
    if (!(norm_product > 0.0)) continue;
    const auto& tp = plan.top[s];
    const auto& bt = plan.bottom[s];
    double det = 0.0;
    for (int u = 0; u < 20; ++u) {
      det += plan.sign[static_cast<std::size_t>(u)] * top[static_cast<std::size_t>(tp[u])] *
             bottom[static_cast<std::size_t>(bt[u])];
    }
    const double ratio = std::abs(det) / norm_product;
    if (!(ratio > options.min_hadamard_ratio)) continue;
    double h2 = 0.0;
    for (int i = 0; i < 6; ++i) {
      const std::size_t ci = static_cast<std::size_t>(c[i]);
      h2 = std::max(h2, norm[ci] * norm[ci]);
      for (int j = i + 1; j < 6; ++j) h2 = std::max(h2, dist2[ci * k + static_cast<std::size_t>(c[j])]);
    }
    const double simplex_volume = std::abs(det) * beta / (h2 * h2 * h2);
    const Scored scored{static_cast<int>(s), det, ratio, simplex_volume,
                        options.measure == BasisQuality::kSimplexVolume ? simplex_volume : ratio};
    if (best_only) {
      if (scored.quality > best.quality) best = scored;
    } else {
      kept.push_back(scored);
    }
  }
  if (best_only) {
    if (best.six >= 0) kept.push_back(best);
  } else {
    std::stable_sort(kept.begin(), kept.end(),
                     [](const Scored& a, const Scored& b) { return a.quality > b.quality; });
    if (options.max_bases > 0 && static_cast<int>(kept.size()) > options.max_bases) {
      kept.resize(static_cast<std::size_t>(options.max_bases));
    }
  }
  // Factorise only the bases that are kept (one inverse for Best_Basis).
  bases.resize(kept.size());
  for (std::size_t b = 0; b < kept.size(); ++b) {
    WrenchBasis& basis = bases[b];
    basis.columns = plan.sixes[static_cast<std::size_t>(kept[b].six)];
    for (int i = 0; i < 6; ++i) basis.matrix.col(i) = wrenches.col(basis.columns[static_cast<std::size_t>(i)]);
    basis.inverse = invert6(basis.matrix);
    basis.determinant = kept[b].determinant;
    basis.hadamard_ratio = kept[b].hadamard_ratio;
    basis.simplex_volume = kept[b].simplex_volume;
    basis.quality = kept[b].quality;
  }
  return bases;
}

double basis_set_quality(const std::vector<WrenchBasis>& bases) {
  return bases.empty() ? 0.0 : bases.front().quality;
}

}  // namespace gbc
