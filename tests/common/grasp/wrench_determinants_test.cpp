// The pivot-coordinate determinants behind the new test: every 6 x 6 determinant, every Cramer
// numerator det[T, x] (and its sparse coefficients) equal the direct LU values.
#include "grasp/wrench_determinants.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace gbc {
namespace {

WrenchMatrix random_wrenches(int k, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  WrenchMatrix w(6, k);
  for (int c = 0; c < k; ++c)
    for (int r = 0; r < 6; ++r) w(r, c) = g(rng);
  return w;
}

// det of the unit columns at the positions of `five` (position order), then x or the unit
// column at position `sixth`.
double direct_det(const WrenchMatrix& w, const WrenchDeterminants& d, const std::array<int, 5>& five, const Wrench* x,
                  int sixth) {
  Eigen::Matrix<double, 6, 6> m;
  for (int i = 0; i < 5; ++i) m.col(i) = w.col(d.column_index(five[static_cast<std::size_t>(i)])).normalized();
  m.col(5) = x ? *x : Wrench(w.col(d.column_index(sixth)).normalized());
  return m.determinant();
}

TEST(WrenchDeterminantsTest, EveryDeterminantAndNumeratorMatchesLu) {
  for (const int k : {6, 7, 9, 12}) {
    const WrenchMatrix w = random_wrenches(k, static_cast<std::uint64_t>(k));
    WrenchDeterminants d;
    d.reset(w);
    const WrenchCombinations& t = d.tables();
    ASSERT_EQ(t.k, k);
    double largest = 0.0;
    for (const double det : d.determinants()) largest = std::max(largest, std::abs(det));
    EXPECT_EQ(d.max_volume(), largest);
    EXPECT_EQ(std::abs(d.determinant(d.max_volume_six())), largest);
    EXPECT_LE(largest, 1.0 + 1e-12);  // Hadamard: unit columns
    EXPECT_GE(d.volume_bound(), largest);
    // Positions are a permutation of the columns.
    std::vector<int> seen(static_cast<std::size_t>(k), 0);
    for (int p = 0; p < k; ++p) ++seen[static_cast<std::size_t>(d.column_index(p))];
    EXPECT_EQ(seen, std::vector<int>(static_cast<std::size_t>(k), 1));
    for (std::size_t s = 0; s < t.sixes.size(); ++s) {
      Eigen::Matrix<double, 6, 6> m;
      double norms = 1.0;
      for (int i = 0; i < 6; ++i) {
        m.col(i) = w.col(d.column_index(t.sixes[s][static_cast<std::size_t>(i)]));
        norms *= m.col(i).norm();
      }
      EXPECT_NEAR(d.determinant(static_cast<int>(s)) * norms, m.determinant(), 1e-11) << "k " << k << " six " << s;
      // In increasing column order the determinant changes by the sign six_columns reports.
      double sign = 0.0;
      const std::array<int, 6> cols = d.six_columns(static_cast<int>(s), &sign);
      Eigen::Matrix<double, 6, 6> sorted;
      for (int i = 0; i < 6; ++i) {
        sorted.col(i) = w.col(cols[static_cast<std::size_t>(i)]);
        if (i > 0) {
          EXPECT_LT(cols[static_cast<std::size_t>(i - 1)], cols[static_cast<std::size_t>(i)]);
        }
      }
      EXPECT_NEAR(sign * norms * d.determinant(static_cast<int>(s)), sorted.determinant(), 1e-11);
      // Faces: the six without position i is the five whose rank is stored.
      for (std::size_t i = 0; i < 6; ++i) {
        const auto& f = t.fives[static_cast<std::size_t>(t.six_faces[s][i])];
        std::size_t q = 0;
        for (std::size_t x = 0; x < 6; ++x) {
          if (x == i) continue;
          EXPECT_EQ(f[q++], t.sixes[s][x]);
        }
      }
    }
    const Wrench x = random_wrenches(1, 99).col(0);
    std::vector<double> g;
    d.numerators(x, g);
    ASSERT_EQ(g.size(), t.fives.size());
    const std::size_t others = static_cast<std::size_t>(k - 5);
    const Wrench y = d.pivot_coordinates(x);
    for (std::size_t f = 0; f < t.fives.size(); ++f) {
      const double direct = direct_det(w, d, t.fives[f], &x, -1);
      EXPECT_NEAR(g[f], direct, 1e-11) << "k " << k << " five " << f;
      std::array<int, 6> rows{};
      std::array<double, 6> coefficients{};
      const int terms = d.five_coefficients(static_cast<int>(f), rows, coefficients);
      EXPECT_LE(terms, std::min(6, k - 4));
      double sum = 0.0;
      for (int i = 0; i < terms; ++i) sum += coefficients[static_cast<std::size_t>(i)] * y(rows[static_cast<std::size_t>(i)]);
      EXPECT_NEAR(sum, direct, 1e-11);
      // det[T, w_j] = sign * det(T u {j}) for every j outside T.
      for (std::size_t j = 0; j < others; ++j) {
        const int six = t.five_neighbour_six[f * others + j];
        int outside = -1;
        for (const int c : t.sixes[static_cast<std::size_t>(six)]) {
          bool in_five = false;
          for (const int e : t.fives[f]) in_five = in_five || e == c;
          if (!in_five) outside = c;
        }
        ASSERT_GE(outside, 0);
        EXPECT_NEAR(t.five_neighbour_sign[f * others + j] * d.determinant(six), direct_det(w, d, t.fives[f], nullptr, outside),
                    1e-11);
      }
    }
  }
}

TEST(WrenchDeterminantsTest, RankDeficientWrenchesHaveZeroDeterminants) {
  WrenchMatrix w = random_wrenches(9, 5);
  w.row(4).setZero();  // no wrench has a y-torque: rank 5
  WrenchDeterminants d;
  d.reset(w);
  EXPECT_FALSE(d.full_rank());
  for (const double det : d.determinants()) EXPECT_EQ(det, 0.0);
  d.reset(random_wrenches(9, 6));
  EXPECT_TRUE(d.full_rank());
}

TEST(WrenchDeterminantsTest, ResetToOtherWrenchesGivesTheirDeterminants) {
  WrenchDeterminants d;
  d.reset(random_wrenches(9, 1));
  const WrenchMatrix w = random_wrenches(9, 2);
  d.reset(w);
  WrenchDeterminants fresh;
  fresh.reset(w);
  EXPECT_EQ(d.determinants(), fresh.determinants());
  // A different k switches tables.
  d.reset(random_wrenches(12, 3));
  EXPECT_EQ(d.columns(), 12);
  EXPECT_EQ(d.determinants().size(), 924u);
}

TEST(WrenchDeterminantsTest, TooManyOrTooFewColumnsThrowNamingTheCount) {
  for (const int k : {5, 25}) {
    try {
      wrench_combinations(k);
      FAIL() << "k " << k << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                "wrench_combinations: the wrenches of the first n-1 fingers must number 6 to 24 columns "
                "((n-1) x edges), got " + std::to_string(k));
    }
  }
}

}  // namespace
}  // namespace gbc
