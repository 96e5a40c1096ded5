#include "grasp/new_force_closure.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "grasp/positive_dependency.h"

namespace gbc {

namespace {

// A determinant of six unit wrenches counts as zero for the facet search below this (far below
// any rank threshold: a wrong "zero" only weakens the facet screen).
constexpr double kFacetZero = 1e-12;
// Facet rejections need side * det[T, gamma] above this times sum |coefficients| max |y| (rounding
// margin: the screen must never reject a gamma that some basis accepts).
constexpr double kFacetSlack = 1e-9;

}  // namespace

bool strictly_negative(const Wrench& beta, double tolerance) {
  // gamma - B beta = 0 is the zero combination (1, -beta) of the seven wrenches; normalised to
  // sum 1, its smallest coefficient is the margin the exact LP maximises (lp_force_closure).
  const double smallest = -beta.maxCoeff();
  return smallest > 0.0 && smallest > tolerance * (1.0 + beta.cwiseAbs().sum());
}

NewForceClosureTest::NewForceClosureTest(const NewForceClosureOptions& options) : options_(options) {
  if (!(options.tolerance >= 0.0) || !std::isfinite(options.tolerance)) {
    throw std::invalid_argument("NewForceClosureOptions: tolerance must be finite and >= 0, got " +
                                std::to_string(options.tolerance));
  }
  if (!(options.basis.min_hadamard_ratio >= 0.0) || options.basis.max_bases < 0) {
    throw std::invalid_argument("WrenchBasisOptions: min_hadamard_ratio must be >= 0 (got " +
                                std::to_string(options.basis.min_hadamard_ratio) +
                                ") and max_bases >= 0 (got " + std::to_string(options.basis.max_bases) + ")");
  }
}

NewForceClosureTest::NewForceClosureTest(const Eigen::Ref<const WrenchMatrix>& first_wrenches,
                                         const NewForceClosureOptions& options)
    : NewForceClosureTest(options) {
  reset(first_wrenches);
}

void NewForceClosureTest::reset(const Eigen::Ref<const WrenchMatrix>& first_wrenches, double min_quality) {
  best_ = -1;
  quality_ = 0.0;
  below_min_quality_ = false;
  scores_current_ = false;
  scored_ = false;
  valid_.clear();
  facet_scan_ = 0;
  facets_.clear();
  six_sign_.clear();
  last_facet_ = 0;
  tested_ = 0;
  inverted_.clear();
  inverses_.clear();
  solved_ = -1;
  bases_ready_ = false;
  bases_.clear();
  if (first_wrenches.cols() < 6) {
    scored_ = true;
    return;
  }
  determinants_.reset(first_wrenches);
  if (!determinants_.full_rank()) {
    scored_ = true;
    return;
  }
  // Fast path (default measure, every basis allowed): the largest normalised volume is Best_Basis
  // as soon as it passes the rank test; ties need the column order. Below a quality threshold the
  // bound from the elimination, or the largest volume itself, ends the work.
  if (options_.basis.measure == BasisQuality::kNormalisedVolume) {
    if (min_quality > 0.0 && determinants_.volume_bound() < min_quality) {
      below_min_quality_ = true;
      quality_ = determinants_.volume_bound();
      scored_ = true;
      return;
    }
    if (min_quality > 0.0 && determinants_.max_volume() < min_quality) {
      below_min_quality_ = true;
      quality_ = determinants_.max_volume();
      scored_ = true;
      return;
    }
    const int six = determinants_.max_volume_six();
    const double volume = determinants_.max_volume();
    if (six >= 0 && determinants_.max_volume_ties() == 0 &&
        six_rank_ratio(determinants_, six) > options_.basis.min_hadamard_ratio) {
      best_ = six;
      quality_ = volume;
      return;
    }
  }
  score_all();
}

void NewForceClosureTest::score_all() const {
  scored_ = true;
  score_six_subsets(determinants_, options_.basis.measure, scores_);
  scores_current_ = true;
  const double min_ratio = options_.basis.min_hadamard_ratio;
  int best = -1;
  valid_.clear();
  for (std::size_t s = 0; s < scores_.quality.size(); ++s) {
    if (!(scores_.rank_ratio[s] > min_ratio)) continue;
    if (best < 0 || before(static_cast<int>(s), best)) best = static_cast<int>(s);
    if (!options_.best_basis_only) valid_.push_back(static_cast<int>(s));
  }
  best_ = best;
  quality_ = best >= 0 ? scores_.quality[static_cast<std::size_t>(best)] : 0.0;
  if (best < 0) {
    valid_.clear();
  } else if (options_.best_basis_only) {
    valid_.push_back(best);
  } else if (options_.basis.max_bases > 0 && static_cast<int>(valid_.size()) > options_.basis.max_bases) {
    // The max_bases best, in no particular order (the Cramer screen does not need one).
    std::nth_element(valid_.begin(), valid_.begin() + (options_.basis.max_bases - 1), valid_.end(),
                     [&](int a, int b) { return before(a, b); });
    valid_.resize(static_cast<std::size_t>(options_.basis.max_bases));
  }
}

int NewForceClosureTest::basis_count() const {
  if (!scored_) score_all();
  return static_cast<int>(valid_.size());
}

const std::vector<WrenchBasis>& NewForceClosureTest::bases() const {
  if (!bases_ready_) {
    if (!scored_) score_all();
    std::vector<int> order = valid_;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return before(a, b); });
    bases_.clear();
    bases_.reserve(order.size());
    for (const int s : order) bases_.push_back(make_wrench_basis(determinants_, scores_, s));
    bases_ready_ = true;
  }
  return bases_;
}

const Eigen::Matrix<double, 6, 6>& NewForceClosureTest::inverse_of(int six) const {
  for (std::size_t i = 0; i < inverted_.size(); ++i) {
    if (inverted_[i] == six) return inverses_[i];
  }
  const std::array<int, 6> c = determinants_.six_columns(six);
  Eigen::Matrix<double, 6, 6> b;
  for (int i = 0; i < 6; ++i) b.col(i) = determinants_.wrenches().col(c[static_cast<std::size_t>(i)]);
  inverted_.push_back(six);
  inverses_.push_back(invert_basis(b));
  return inverses_.back();
}

bool NewForceClosureTest::scan_facets(bool stop_at_first) const {
  const WrenchCombinations& t = determinants_.tables();
  if (six_sign_.empty()) {
    // Sign of every six, 0 when numerically singular (relative to the normalised volume).
    six_sign_.resize(t.sixes.size());
    for (std::size_t s = 0; s < t.sixes.size(); ++s) {
      const double d = determinants_.determinant(static_cast<int>(s));
      six_sign_[s] = std::abs(d) > kFacetZero ? (d > 0.0) - (d < 0.0) : 0;
    }
  }
  const std::size_t others = static_cast<std::size_t>(t.k - 5);
  bool found = false;
  // Per five, branch-free: do the other wrenches all lie on one side of its hyperplane (and at
  // least one off it)?
  while (facet_scan_ < t.fives.size() && !(found && stop_at_first)) {
    const std::size_t f = facet_scan_++;
    int positive = 0, negative = 0;
    for (std::size_t j = 0; j < others; ++j) {
      const int v = six_sign_[static_cast<std::size_t>(t.five_neighbour_six[f * others + j])] *
                    (t.five_neighbour_sign[f * others + j] > 0.0 ? 1 : -1);
      positive |= v > 0;
      negative |= v < 0;
    }
    if (positive != negative) {
      Facet facet;
      facet.five = static_cast<int>(f);
      facet.side = positive ? 1.0 : -1.0;
      facets_.push_back(facet);
      found = true;
    }
  }
  return found;
}

bool NewForceClosureTest::first_fingers_closure() const {
  if (!has_bases()) return false;
  // Three fingers of three edges (the default 4-finger grasp): a 2-D clipping in pivot
  // coordinates decides it in ~150 flops, where the facet search must examine all 126 fives of
  // a closed draw to find none. A draw that is not closed still gets its first facet: it is the
  // screen that rejects most nth-finger wrenches in test().
  if (determinants_.columns() == 9) {
    if (has_strictly_positive_dependency(determinants_.pivot_complement(), kFacetZero)) return true;
    if (facets_.empty()) scan_facets(true);
    return false;
  }
  if (!facets_.empty()) return false;
  return !scan_facets(true);
}

bool NewForceClosureTest::facet_rejects(const Wrench& y, NewForceClosureOutcome& out) const {
  const std::size_t count = facets_.size();
  if (count == 0) return false;
  const double y_max = y.cwiseAbs().maxCoeff();
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t index = (last_facet_ + i) % count;
    Facet& facet = facets_[index];
    if (facet.terms < 0) {
      facet.terms = determinants_.five_coefficients(facet.five, facet.rows, facet.coefficients);
      facet.scale = 0.0;
      for (int t = 0; t < facet.terms; ++t) {
        facet.coefficients[static_cast<std::size_t>(t)] *= facet.side;
        facet.scale += std::abs(facet.coefficients[static_cast<std::size_t>(t)]);
      }
    }
    double value = 0.0;
    for (int t = 0; t < facet.terms; ++t) {
      value += facet.coefficients[static_cast<std::size_t>(t)] * y(facet.rows[static_cast<std::size_t>(t)]);
    }
    // -gamma must be strictly inside the cone: side * det[T, -gamma] > 0.
    if (value > kFacetSlack * facet.scale * y_max) {
      last_facet_ = index;
      ++out.facet_rejections;
      return true;
    }
  }
  return false;
}

namespace {

// beta = B^-1 gamma by Gaussian elimination with partial pivoting (~150 flops, a third of an
// inverse): for a basis used once.
Wrench solve_basis(Eigen::Matrix<double, 6, 6> b, Wrench g) {
  for (int c = 0; c < 6; ++c) {
    int p = c;
    for (int r = c + 1; r < 6; ++r)
      if (std::abs(b(r, c)) > std::abs(b(p, c))) p = r;
    if (p != c) {
      b.row(c).swap(b.row(p));
      std::swap(g(c), g(p));
    }
    const double inv = 1.0 / b(c, c);
    for (int r = c + 1; r < 6; ++r) {
      const double f = b(r, c) * inv;
      if (f == 0.0) continue;
      for (int j = c + 1; j < 6; ++j) b(r, j) -= f * b(c, j);
      g(r) -= f * g(c);
    }
  }
  Wrench x;
  for (int r = 5; r >= 0; --r) {
    double v = g(r);
    for (int j = r + 1; j < 6; ++j) v -= b(r, j) * x(j);
    x(r) = v / b(r, r);
  }
  return x;
}

}  // namespace

bool NewForceClosureTest::try_basis(int six, const Wrench& gamma, int g, NewForceClosureOutcome& out) const {
  Wrench beta;
  bool cached = false;
  for (const int s : inverted_) cached = cached || s == six;
  if (cached || solved_ == six) {
    beta = inverse_of(six) * gamma;  // a basis used again: inverted once, then one product per wrench
  } else {
    const std::array<int, 6> c = determinants_.six_columns(six);
    Eigen::Matrix<double, 6, 6> b;
    for (int i = 0; i < 6; ++i) b.col(i) = determinants_.wrenches().col(c[static_cast<std::size_t>(i)]);
    beta = solve_basis(b, gamma);
    solved_ = six;
  }
  ++out.products;
  if (!strictly_negative(beta, options_.tolerance)) return false;
  out.accepted = true;
  // Index in bases(): the number of the test's bases that come before it.
  if (!scored_) score_all();
  int rank = 0;
  for (const int other : valid_) rank += other != six && before(other, six);
  out.basis = rank;
  out.columns = determinants_.six_columns(six);
  out.gamma = g;
  out.coefficients = beta;
  return true;
}

NewForceClosureOutcome NewForceClosureTest::test(const Eigen::Ref<const WrenchMatrix>& gammas) const {
  NewForceClosureOutcome out;
  if (!has_bases()) return out;
  if (options_.best_basis_only) {
    for (Eigen::Index g = 0; g < gammas.cols(); ++g) {
      ++out.bases_checked;
      if (try_basis(best_, gammas.col(g), static_cast<int>(g), out)) return out;
    }
    return out;
  }
  const bool lazy = lazy_validity();
  if (!lazy && !scored_) score_all();
  if (!lazy && valid_.size() == 1) {
    for (Eigen::Index g = 0; g < gammas.cols(); ++g) {
      ++out.bases_checked;
      if (try_basis(valid_.front(), gammas.col(g), static_cast<int>(g), out)) return out;
    }
    return out;
  }
  // The facet search pays off from the second candidate wrench on (alpha < 1, or several wrenches
  // per finger); one wrench alone goes straight to the Cramer screen, with the facets found so far.
  tested_ += static_cast<int>(gammas.cols());
  if (tested_ > 1) scan_facets(false);
  else if (facets_.empty()) scan_facets(true);
  const WrenchCombinations& t = determinants_.tables();
  const std::vector<double>& dets = determinants_.determinants();
  const int sixes = static_cast<int>(t.sixes.size());
  const std::size_t candidates = lazy ? static_cast<std::size_t>(sixes) : valid_.size();
  for (Eigen::Index g = 0; g < gammas.cols(); ++g) {
    const Wrench gamma = gammas.col(g);
    const Wrench y = determinants_.pivot_coordinates(gamma);
    if (facet_rejects(y, out)) continue;
    determinants_.numerators_from(y, numerators_);
    passed_.clear();
    for (std::size_t v = 0; v < candidates; ++v) {
      const int six = lazy ? static_cast<int>(v) : valid_[v];
      const double det = dets[static_cast<std::size_t>(six)];
      if (det == 0.0) continue;
      ++out.bases_checked;
      const auto& faces = t.six_faces[static_cast<std::size_t>(six)];
      // Cramer: beta_i = (-1)^(5-i) det[B without b_i, gamma] / det B; all must be negative.
      bool negative = true;
      for (std::size_t i = 0; i < 6 && negative; ++i) {
        const double value = numerators_[static_cast<std::size_t>(faces[i])] * det;
        negative = (i % 2 == 1) ? value < 0.0 : value > 0.0;
      }
      // Lazily, only the bases that passed are checked for rank.
      if (negative && (!lazy || six_rank_ratio(determinants_, six) > options_.basis.min_hadamard_ratio)) {
        passed_.push_back(six);
      }
    }
    // The exact check in best-first order: the outcome of trying every basis in that order.
    std::sort(passed_.begin(), passed_.end(), [&](int a, int b) { return before(a, b); });
    for (const int six : passed_) {
      if (try_basis(six, gamma, static_cast<int>(g), out)) return out;
    }
  }
  return out;
}

WrenchMatrix nth_finger_wrenches(const Eigen::Ref<const WrenchMatrix>& edge_wrenches,
                                 const Wrench& normal_wrench, NthFingerWrenches which) {
  switch (which) {
    case NthFingerWrenches::kNormal:
      return normal_wrench;
    case NthFingerWrenches::kEdges:
      return edge_wrenches;
    case NthFingerWrenches::kNormalAndEdges: {
      WrenchMatrix w(6, edge_wrenches.cols() + 1);
      w.col(0) = normal_wrench;
      w.rightCols(edge_wrenches.cols()) = edge_wrenches;
      return w;
    }
  }
  throw std::logic_error("nth_finger_wrenches: unknown NthFingerWrenches value");
}

}  // namespace gbc
