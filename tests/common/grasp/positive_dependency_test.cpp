// has_strictly_positive_dependency: [I | M] positively spans R^6 iff some lambda > 0 has M lambda < 0.
#include "grasp/positive_dependency.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <stdexcept>

namespace gbc {
namespace {

using Matrix63 = Eigen::Matrix<double, 6, 3>;

TEST(PositiveDependency, NegativeColumnSumSpans) {
  // Every row of M negative: lambda = (1, 1, 1) works.
  Matrix63 m = -Matrix63::Ones();
  m(2, 1) = 0.5;  // one positive entry does not matter while the row sum stays negative
  EXPECT_TRUE(has_strictly_positive_dependency(m, 1e-12));
}

TEST(PositiveDependency, RowThatIsNonNegativeBlocksEveryLambda) {
  Matrix63 m = -Matrix63::Ones();
  m.row(4) << 0.0, 0.2, 1.0;  // (M lambda)_4 >= 0 for every lambda >= 0
  EXPECT_FALSE(has_strictly_positive_dependency(m, 1e-12));
}

TEST(PositiveDependency, OnlyAMixtureOfTheColumnsWorks) {
  // Row 0 needs lambda_1 large, row 1 lambda_2 large: only mixtures near (1, 1, 0)/2 pass; no
  // vertex of the triangle nor its centroid alone decides it.
  Matrix63 m = Matrix63::Constant(-1.0);
  m.row(0) << -1.0, 0.8, 3.0;
  m.row(1) << 0.8, -1.0, 3.0;
  EXPECT_TRUE(has_strictly_positive_dependency(m, 1e-12));
  m.row(1) << 1.3, -1.0, 3.0;  // lambda_1 > 0.8 lambda_2 and lambda_2 > 1.3 lambda_1 contradict
  EXPECT_FALSE(has_strictly_positive_dependency(m, 1e-12));
}

TEST(PositiveDependency, TouchingIsNotStrict) {
  // The feasible set is the single point lambda = (1, 1, 0)/2 on the triangle's border: lambda_3 = 0.
  Matrix63 m = Matrix63::Constant(-1.0);
  m.row(0) << -1.0, 1.0, 5.0;
  m.row(1) << 1.0, -1.0, 5.0;
  EXPECT_FALSE(has_strictly_positive_dependency(m, 1e-12));
}

// Brute force over a fine grid of the simplex agrees wherever the grid is decisive.
TEST(PositiveDependency, AgreesWithAGridSearchOnRandomMatrices) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(-0.4, 1.0);
  int spanning = 0, not_spanning = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Matrix63 m;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = normal(rng);
    double best = -1e300;  // the largest min slack over the grid
    const int steps = 120;
    for (int a = 0; a <= steps; ++a) {
      for (int b = 0; a + b <= steps; ++b) {
        const Eigen::Vector3d l(a, b, steps - a - b);
        const Eigen::Vector3d lambda = l / steps;
        best = std::max(best, std::min(lambda.minCoeff(), -(m * lambda).maxCoeff()));
      }
    }
    const bool exact = has_strictly_positive_dependency(m, 1e-12);
    // A grid point with positive slack is a witness; no point of the simplex is farther than
    // 2 / steps (l1) from the grid and the slack is Lipschitz with max(1, max |m|) in l1.
    const double reach = 2.0 * std::max(1.0, m.cwiseAbs().maxCoeff()) / steps;
    if (best > 1e-6) {
      EXPECT_TRUE(exact) << m;
      ++spanning;
    } else if (best + reach < 0.0) {
      EXPECT_FALSE(exact) << m;
      ++not_spanning;
    }
  }
  EXPECT_GT(spanning, 20);
  EXPECT_GT(not_spanning, 20);
}

TEST(PositiveDependency, BadMarginOrValuesThrow) {
  const Matrix63 m = -Matrix63::Ones();
  try {
    has_strictly_positive_dependency(m, -1.0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("margin must be finite and >= 0, got -1"), std::string::npos) << e.what();
  }
  Matrix63 bad = m;
  bad(3, 2) = std::nan("");
  EXPECT_THROW(has_strictly_positive_dependency(bad, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
