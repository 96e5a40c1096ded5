#include "grasp/wrench_determinants.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <stdexcept>
#include <string>

namespace gbc {

namespace {

// Lexicographic rank of an increasing r-combination of {0..k-1} (combinatorial number system).
class CombinationRanker {
 public:
  explicit CombinationRanker(int k) : k_(k), binom_(static_cast<std::size_t>(k + 1) * 7, 0) {
    for (int n = 0; n <= k; ++n) {
      binom(n, 0) = 1;
      for (int r = 1; r <= 6 && r <= n; ++r) binom(n, r) = (n == r ? 1 : binom(n - 1, r - 1) + binom(n - 1, r));
    }
  }
  template <std::size_t R>
  int rank(const std::array<int, R>& c) const {
    long long value = 0;
    int previous = -1;
    for (std::size_t i = 0; i < R; ++i) {
      for (int v = previous + 1; v < c[i]; ++v) value += get(k_ - 1 - v, static_cast<int>(R - 1 - i));
      previous = c[i];
    }
    return static_cast<int>(value);
  }

 private:
  long long& binom(int n, int r) { return binom_[static_cast<std::size_t>(n) * 7 + static_cast<std::size_t>(r)]; }
  long long get(int n, int r) const { return n < 0 ? 0 : binom_[static_cast<std::size_t>(n) * 7 + static_cast<std::size_t>(r)]; }
  int k_;
  std::vector<long long> binom_;
};

template <std::size_t R, class F>
void combinations(int k, F&& visit) {
  if (k < static_cast<int>(R)) return;
  std::array<int, R> c{};
  for (std::size_t i = 0; i < R; ++i) c[i] = static_cast<int>(i);
  while (true) {
    visit(c);
    int i = static_cast<int>(R) - 1;
    while (i >= 0 && c[static_cast<std::size_t>(i)] == k - static_cast<int>(R) + i) --i;
    if (i < 0) return;
    ++c[static_cast<std::size_t>(i)];
    for (std::size_t j = static_cast<std::size_t>(i) + 1; j < R; ++j) c[j] = c[j - 1] + 1;
  }
}

WrenchCombinations make_tables(int k) {
  WrenchCombinations t;
  t.k = k;
  const int c = k - 6;  // columns of M
  const CombinationRanker ranker(k);
  // Minors of the 6 x c matrix M, by size, keyed by (row mask | column mask << 6).
  std::unordered_map<std::size_t, int> minor_index;
  auto key = [](int rows, int cols) { return static_cast<std::size_t>(rows) | (static_cast<std::size_t>(cols) << 6); };
  auto bits = [](int mask) {
    std::vector<int> out;
    for (int b = 0; mask >> b; ++b)
      if ((mask >> b) & 1) out.push_back(b);
    return out;
  };
  t.minor_term_begin.push_back(0);
  minor_index[key(0, 0)] = 0;
  t.minor_term_begin.push_back(0);  // the empty minor has no terms (value 1)
  int minors = 1;
  t.minors_of_size[0] = 0;
  t.minors_of_size[1] = 1;
  for (int size = 1; size <= std::min(6, c); ++size) {
    for (int rows = 0; rows < 64; ++rows) {
      if (__builtin_popcount(static_cast<unsigned>(rows)) != size) continue;
      for (int cols = 0; cols < (1 << c); ++cols) {
        if (__builtin_popcount(static_cast<unsigned>(cols)) != size) continue;
        minor_index[key(rows, cols)] = minors++;
        // Expansion along the first row d0: sum_j (-1)^j M(d0, e_j) minor(D \ d0, E \ e_j).
        const int d0 = bits(rows).front();
        const std::vector<int> e = bits(cols);
        for (std::size_t j = 0; j < e.size(); ++j) {
          WrenchCombinations::MinorTerm term;
          term.entry = d0 * c + e[j];
          term.sub = minor_index[key(rows & ~(1 << d0), cols & ~(1 << e[j]))];
          term.sign = j % 2 == 0 ? 1.0 : -1.0;
          t.minor_terms.push_back(term);
        }
        t.minor_term_begin.push_back(static_cast<int>(t.minor_terms.size()));
      }
    }
    t.minors_of_size[static_cast<std::size_t>(size + 1)] = minors;
  }
  for (int size = std::min(6, c) + 2; size < 8; ++size) t.minors_of_size[static_cast<std::size_t>(size)] = minors;
  // Position subset -> (pivot rows kept A, missing pivot rows D, M columns E) and the sign
  // (-1)^(#pairs d in D, a in A, d < a) of moving the kept pivot rows above the missing ones.
  struct Split {
    int kept = 0, missing = 0, cols = 0;
    double sign = 1.0;
  };
  auto split = [&](const int* positions, int count) {
    Split sp;
    for (int i = 0; i < count; ++i) {
      if (positions[i] < 6) sp.kept |= 1 << positions[i];
      else sp.cols |= 1 << (positions[i] - 6);
    }
    sp.missing = 63 & ~sp.kept;
    int inversions = 0;
    for (const int d : bits(sp.missing))
      for (const int a : bits(sp.kept)) inversions += d < a;
    sp.sign = inversions % 2 == 0 ? 1.0 : -1.0;
    return sp;
  };
  combinations<6>(k, [&](const std::array<int, 6>& s) {
    t.sixes.push_back(s);
    std::array<int, 6> faces{};
    for (std::size_t i = 0; i < 6; ++i) {
      std::array<int, 5> f{};
      std::size_t q = 0;
      for (std::size_t x = 0; x < 6; ++x)
        if (x != i) f[q++] = s[x];
      faces[i] = ranker.rank(f);
    }
    t.six_faces.push_back(faces);
    const Split sp = split(s.data(), 6);
    t.six_sign.push_back(sp.sign);
    t.six_minor.push_back(minor_index[key(sp.missing, sp.cols)]);
  });
  t.minor_six.assign(static_cast<std::size_t>(minors), -1);
  for (std::size_t q = 0; q < t.six_minor.size(); ++q) t.minor_six[static_cast<std::size_t>(t.six_minor[q])] = static_cast<int>(q);
  t.five_term_begin.push_back(0);
  combinations<5>(k, [&](const std::array<int, 5>& f) {
    t.fives.push_back(f);
    for (int j = 0; j < k; ++j) {
      int p = 0;
      bool inside = false;
      for (const int x : f) {
        if (x == j) inside = true;
        if (x < j) ++p;
      }
      if (inside) continue;
      std::array<int, 6> s{};
      std::size_t q = 0;
      for (std::size_t x = 0; x < 5; ++x) {
        if (static_cast<int>(q) == p) s[q++] = j;
        s[q++] = f[x];
      }
      if (p == 5) s[5] = j;
      t.five_neighbour_six.push_back(ranker.rank(s));
      // Moving w_j from the last position to position p takes 5 - p transpositions.
      t.five_neighbour_sign.push_back((5 - p) % 2 == 0 ? 1.0 : -1.0);
    }
    // det[T, x] = det(A) * sign * det([M y][D, E + y]); expanding along the y column (last of
    // t' = |D| columns): sum_i (-1)^(i + t' - 1) y(d_i) det(M[D \ d_i, E]).
    const Split sp = split(f.data(), 5);
    const std::vector<int> d = bits(sp.missing);
    const int size = static_cast<int>(d.size());
    for (int i = 0; i < size; ++i) {
      WrenchCombinations::FiveTerm term;
      term.row = d[static_cast<std::size_t>(i)];
      term.minor = minor_index[key(sp.missing & ~(1 << d[static_cast<std::size_t>(i)]), sp.cols)];
      term.sign = sp.sign * (((i + size - 1) % 2 == 0) ? 1.0 : -1.0);
      t.five_terms.push_back(term);
    }
    t.five_term_begin.push_back(static_cast<int>(t.five_terms.size()));
  });
  return t;
}

}  // namespace

const WrenchCombinations& wrench_combinations(int k) {
  if (k < 6 || k > kMaxBasisColumns) {
    throw std::invalid_argument("wrench_combinations: the wrenches of the first n-1 fingers must number 6 to " +
                                std::to_string(kMaxBasisColumns) + " columns ((n-1) x edges), got " +
                                std::to_string(k));
  }
  static std::mutex mutex;
  static std::array<std::unique_ptr<const WrenchCombinations>, kMaxBasisColumns + 1> tables;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = tables[static_cast<std::size_t>(k)];
  if (!slot) slot = std::make_unique<const WrenchCombinations>(make_tables(k));
  return *slot;
}

namespace {

// Gauss-Jordan elimination of the 6 x k row-major array U with column pivoting: at step r the
// remaining column of largest norm (over rows r..5) is swapped to column r, then the largest
// entry of that column is the row pivot (QR-style column pivoting: the pivot columns are well
// conditioned and M = A^-1 U_rest stays small; fewer unpredictable branches than a search of
// every entry). Afterwards columns 0..5 of `a` are the pivots (unit vectors) and 6..k-1 are M, in
// position order; `perm` receives the column of each position. A^-1 is not formed here (only
// draws that pass the quality threshold need it). Returns det(A), 0 on a zero remaining column
// (rank < 6). K > 0 fixes k at compile time (unrolled, vectorised).
template <int K>
double eliminate(double* a, int k_runtime, int* perm, RowOperations& ops) {
  const int k = K > 0 ? K : k_runtime;
  for (int j = 0; j < k; ++j) perm[j] = j;
  double det = 1.0;
  std::array<double, kMaxBasisColumns> norm2{}, prow{};
  for (int r = 0; r < 6; ++r) {
    // Step 0: every column is a unit vector, any one will do. Later: the largest remaining norm
    // (selects written so that they compile to conditional moves, not branches).
    int pj = r;
    if (r > 0) {
      for (int j = 0; j < k; ++j) norm2[static_cast<std::size_t>(j)] = 0.0;
      for (int i = r; i < 6; ++i) {
        const double* row = a + i * k;
        for (int j = 0; j < k; ++j) norm2[static_cast<std::size_t>(j)] += row[j] * row[j];
      }
      double best = norm2[static_cast<std::size_t>(r)];
      for (int j = r + 1; j < k; ++j) {
        const bool better = norm2[static_cast<std::size_t>(j)] > best;
        best = better ? norm2[static_cast<std::size_t>(j)] : best;
        pj = better ? j : pj;
      }
      if (!(best > 0.0)) return 0.0;
    }
    if (pj != r) {
      for (int i = 0; i < 6; ++i) std::swap(a[i * k + r], a[i * k + pj]);
      std::swap(perm[r], perm[pj]);
    }
    int pi = r;
    double largest = std::abs(a[r * k + r]);
    for (int i = r + 1; i < 6; ++i) {
      const double v = std::abs(a[i * k + r]);
      const bool better = v > largest;
      largest = better ? v : largest;
      pi = better ? i : pi;
    }
    if (!(largest > 0.0)) return 0.0;
    ops.swap[static_cast<std::size_t>(r)] = pi;
    if (pi != r) {
      for (int j = 0; j < k; ++j) std::swap(a[r * k + j], a[pi * k + j]);
      det = -det;
    }
    const double pivot = a[r * k + r];
    det *= pivot;
    const double inv = 1.0 / pivot;
    // The step's row operations, to apply them to other vectors later (pivot_coordinates).
    for (int i = 0; i < 6; ++i) ops.factor[static_cast<std::size_t>(6 * r + i)] = i == r ? inv : a[i * k + r];
    // A local copy of the scaled pivot row: the updates below cannot alias it, so they vectorise.
    for (int j = 0; j < k; ++j) prow[static_cast<std::size_t>(j)] = a[r * k + j] * inv;
    for (int j = 0; j < k; ++j) a[r * k + j] = prow[static_cast<std::size_t>(j)];
    for (int i = 0; i < 6; ++i) {
      if (i == r) continue;
      double* row = a + i * k;
      const double f = row[r];
      for (int j = 0; j < k; ++j) row[j] -= f * prow[static_cast<std::size_t>(j)];
    }
  }
  return det;
}

// Minors [first, last) of size T, each sum_j sign_j M(entry_j) minor(sub_j) with exactly T terms
// stored contiguously: a fixed-length inner loop lets independent minors overlap.
template <int T>
void expand_minors(const WrenchCombinations& t, int first, int last, const double* m, double* minors) {
  const WrenchCombinations::MinorTerm* term = t.minor_terms.data() + t.minor_term_begin[static_cast<std::size_t>(first)];
  for (int q = first; q < last; ++q, term += T) {
    double v = 0.0;
    for (int j = 0; j < T; ++j) v += term[j].sign * m[term[j].entry] * minors[term[j].sub];
    minors[q] = v;
  }
}

// Applies the row operations of an elimination to the columns of y, in order.
template <int C>
void apply_row_operations(const RowOperations& ops, Eigen::Matrix<double, 6, C>& y) {
  for (int r = 0; r < 6; ++r) {
    const int pi = ops.swap[static_cast<std::size_t>(r)];
    if (pi != r) y.row(r).swap(y.row(pi));
    const double* f = ops.factor.data() + 6 * r;
    y.row(r) *= f[r];
    for (int i = 0; i < 6; ++i) {
      if (i != r) y.row(i) -= f[i] * y.row(r);
    }
  }
}

}  // namespace

void WrenchDeterminants::reset(const Eigen::Ref<const WrenchMatrix>& wrenches) {
  const int k = static_cast<int>(wrenches.cols());
  if (!tables_ || tables_->k != k) {
    tables_ = &wrench_combinations(k);
    order_.resize(static_cast<std::size_t>(k));
    norm_.resize(static_cast<std::size_t>(k));
    rank_factor_.resize(static_cast<std::size_t>(k));
    work_.resize(static_cast<std::size_t>(6 * k));
    m_.resize(static_cast<std::size_t>(6 * (k - 6)));
    minors_.resize(tables_->minor_term_begin.size() - 1);
    det_.resize(tables_->sixes.size());
  }
  w_ = wrenches;
  double* a = work_.data();  // U, the wrenches normalised to unit columns, row-major
  full_rank_ = true;
  for (int j = 0; j < k; ++j) {
    const double n = w_.col(j).norm();
    norm_[static_cast<std::size_t>(j)] = n;
    if (!(n > 0.0) || !std::isfinite(n)) full_rank_ = false;
    const double inv = n > 0.0 ? 1.0 / n : 0.0;
    for (int r = 0; r < 6; ++r) a[r * k + j] = w_(r, j) * inv;
  }
  pivot_det_ = full_rank_ ? (k == 9 ? eliminate<9>(a, k, order_.data(), ops_) : eliminate<0>(a, k, order_.data(), ops_)) : 0.0;
  full_rank_ = pivot_det_ != 0.0;
  minors_ready_ = false;
  determinants_ready_ = false;
  rank_factors_ready_ = false;
  inverse_ready_ = false;
  coordinate_calls_ = 0;
  max_volume_ = 0.0;
  max_volume_six_ = -1;
  max_volume_ties_ = 0;
  volume_bound_ = 0.0;
  if (!full_rank_) {
    for (int p = 0; p < k; ++p) order_[static_cast<std::size_t>(p)] = p;
    std::fill(det_.begin(), det_.end(), 0.0);
    std::fill(minors_.begin(), minors_.end(), 0.0);
    minors_ready_ = true;
    determinants_ready_ = true;
    return;
  }
  const int c = k - 6;
  // Every six's volume is |det A| |det M[D, E]| and |det M[D, E]| <= prod_{e in E} |m_e| (Hadamard
  // on the columns of M), so |det A| prod_e max(1, |m_e|) bounds them all.
  volume_bound_ = std::abs(pivot_det_);
  for (int j = 0; j < c; ++j) {
    double n2 = 0.0;
    for (int r = 0; r < 6; ++r) {
      const double v = a[r * k + 6 + j];
      m_[static_cast<std::size_t>(r * c + j)] = v;
      n2 += v * v;
    }
    if (n2 > 1.0) volume_bound_ *= std::sqrt(n2);
  }
  volume_bound_ *= 1.0 + 1e-12;  // rounding: the bound must not fall below a computed volume
}

Wrench WrenchDeterminants::pivot_coordinates(const Wrench& x) const {
  if (!full_rank_) return Wrench::Zero();
  if (inverse_ready_) return inverse_ * x;
  // The elimination's row operations turned the pivot columns A into I: applied to x they give
  // A^-1 x in ~40 flops (a chain of dependent steps). A draw testing one nth finger needs no
  // more; from the second vector on A^-1 is formed from the same operations (~220 flops), and a
  // product with it is independent rows.
  if (++coordinate_calls_ >= 2) {
    inverse_.setIdentity();
    apply_row_operations(ops_, inverse_);
    inverse_ready_ = true;
    return inverse_ * x;
  }
  Wrench y = x;
  apply_row_operations(ops_, y);
  return y;
}

void WrenchDeterminants::compute_rank_factors() const {
  const int k = columns();
  force_scale_ = 0.0;
  torque_scale_ = 0.0;
  for (int j = 0; j < k; ++j) {
    force_scale_ = std::max(force_scale_, w_.col(j).head<3>().squaredNorm());
    torque_scale_ = std::max(torque_scale_, w_.col(j).tail<3>().squaredNorm());
  }
  force_scale_ = std::sqrt(force_scale_);
  torque_scale_ = std::sqrt(torque_scale_);
  const bool scaled = force_scale_ > 0.0 && torque_scale_ > 0.0;
  for (int j = 0; j < k; ++j) {
    const double e = scaled ? std::sqrt(w_.col(j).head<3>().squaredNorm() / (force_scale_ * force_scale_) +
                                        w_.col(j).tail<3>().squaredNorm() / (torque_scale_ * torque_scale_))
                            : 0.0;
    rank_factor_[static_cast<std::size_t>(j)] = e > 0.0 ? norm_[static_cast<std::size_t>(j)] / e : 0.0;
  }
  rank_factors_ready_ = true;
}

void WrenchDeterminants::compute_minors() const {
  const WrenchCombinations& t = *tables_;
  const int c = t.k - 6;
  minors_[0] = 1.0;
  for (int size = 1; size <= std::min(6, c); ++size) {
    const int first = t.minors_of_size[static_cast<std::size_t>(size)], last = t.minors_of_size[static_cast<std::size_t>(size + 1)];
    switch (size) {
      case 1: expand_minors<1>(t, first, last, m_.data(), minors_.data()); break;
      case 2: expand_minors<2>(t, first, last, m_.data(), minors_.data()); break;
      case 3: expand_minors<3>(t, first, last, m_.data(), minors_.data()); break;
      case 4: expand_minors<4>(t, first, last, m_.data(), minors_.data()); break;
      case 5: expand_minors<5>(t, first, last, m_.data(), minors_.data()); break;
      default: expand_minors<6>(t, first, last, m_.data(), minors_.data()); break;
    }
  }
  // The largest volume is |det A| times the largest |minor| (one minor per six).
  double largest = 0.0;
  int at = -1, ties = 0;
  for (std::size_t q = 0; q < minors_.size(); ++q) {
    const double v = std::abs(minors_[q]);
    if (v >= largest) {
      ties = v == largest ? ties + 1 : 0;
      if (v > largest) {
        largest = v;
        at = static_cast<int>(q);
      }
    }
  }
  max_volume_ = std::abs(pivot_det_) * largest;
  max_volume_six_ = at >= 0 ? t.minor_six[static_cast<std::size_t>(at)] : -1;
  max_volume_ties_ = ties;
  minors_ready_ = true;
}

void WrenchDeterminants::compute_determinants() const {
  if (!minors_ready_) compute_minors();
  const WrenchCombinations& t = *tables_;
  for (std::size_t s = 0; s < det_.size(); ++s) {
    det_[s] = pivot_det_ * t.six_sign[s] * minors_[static_cast<std::size_t>(t.six_minor[s])];
  }
  determinants_ready_ = true;
}

std::array<int, 6> WrenchDeterminants::six_columns(int s, double* sign) const {
  std::array<int, 6> cols{};
  const auto& positions = tables_->sixes[static_cast<std::size_t>(s)];
  for (std::size_t i = 0; i < 6; ++i) cols[i] = column_index(positions[i]);
  int inversions = 0;
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = i + 1; j < 6; ++j) inversions += cols[i] > cols[j];
  std::sort(cols.begin(), cols.end());
  if (sign) *sign = inversions % 2 == 0 ? 1.0 : -1.0;
  return cols;
}

void WrenchDeterminants::numerators_from(const Wrench& y, std::vector<double>& out) const {
  if (!minors_ready_) compute_minors();
  const WrenchCombinations& t = *tables_;
  out.resize(t.fives.size());
  for (std::size_t f = 0; f < t.fives.size(); ++f) {
    double g = 0.0;
    for (int u = t.five_term_begin[f]; u < t.five_term_begin[f + 1]; ++u) {
      const WrenchCombinations::FiveTerm& term = t.five_terms[static_cast<std::size_t>(u)];
      g += term.sign * y(term.row) * minors_[static_cast<std::size_t>(term.minor)];
    }
    out[f] = pivot_det_ * g;
  }
}

int WrenchDeterminants::five_coefficients(int five, std::array<int, 6>& rows, std::array<double, 6>& coefficients) const {
  if (!minors_ready_) compute_minors();
  const WrenchCombinations& t = *tables_;
  const std::size_t f = static_cast<std::size_t>(five);
  int n = 0;
  for (int u = t.five_term_begin[f]; u < t.five_term_begin[f + 1]; ++u, ++n) {
    const WrenchCombinations::FiveTerm& term = t.five_terms[static_cast<std::size_t>(u)];
    rows[static_cast<std::size_t>(n)] = term.row;
    coefficients[static_cast<std::size_t>(n)] = pivot_det_ * term.sign * minors_[static_cast<std::size_t>(term.minor)];
  }
  return n;
}

}  // namespace gbc
