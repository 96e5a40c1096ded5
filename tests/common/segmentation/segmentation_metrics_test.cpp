#include "segmentation/segmentation_metrics.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace gbc {
namespace {

Eigen::VectorXi labels(std::initializer_list<int> values) {
  Eigen::VectorXi v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (int x : values) v(i++) = x;
  return v;
}

// a = {0,0,1,1}, b = {0,0,0,1}, worked by hand over the 6 pairs and 4 elements:
// pairs agreeing: (0,1) same/same, (0,3) and (1,3) different/different: RI = 3/6.
// E(a,b,p) = 0, 0, 1/2, 1/2 (sum 1); E(b,a,p) = 1/3, 1/3, 2/3, 0 (sum 4/3):
// GCE = min(1, 4/3) / 4 = 0.25; LCE = (0 + 0 + 1/2 + 0) / 4 = 0.125.
// UE (segments a, truth b): part {0,1,2} meets {0,1} (min(2,0) = 0) and {2,3} (min(1,1) = 1);
// part {3} meets {2,3} (min(1,1) = 1): UE = 2/4.
TEST(SegmentationMetrics, HandComputedFourElements) {
  const Eigen::VectorXi a = labels({0, 0, 1, 1}), b = labels({0, 0, 0, 1});
  EXPECT_DOUBLE_EQ(rand_index(a, b), 0.5);
  EXPECT_DOUBLE_EQ(global_consistency_error(a, b), 0.25);
  EXPECT_DOUBLE_EQ(local_consistency_error(a, b), 0.125);
  EXPECT_DOUBLE_EQ(undersegmentation_error(a, b), 0.5);
  const SegmentationScores s = score_segmentation(a, b);
  EXPECT_DOUBLE_EQ(s.rand_index, 0.5);
  EXPECT_DOUBLE_EQ(s.global_consistency_error, 0.25);
  EXPECT_EQ(s.segments, 2);
  EXPECT_EQ(s.ground_truth_parts, 2);
}

TEST(SegmentationMetrics, SymmetricScoresAreSymmetric) {
  const Eigen::VectorXi a = labels({0, 0, 1, 1, 2, 2, 2}), b = labels({5, 5, 5, 7, 7, 9, 9});
  EXPECT_DOUBLE_EQ(rand_index(a, b), rand_index(b, a));
  EXPECT_DOUBLE_EQ(global_consistency_error(a, b), global_consistency_error(b, a));
  EXPECT_DOUBLE_EQ(local_consistency_error(a, b), local_consistency_error(b, a));
}

TEST(SegmentationMetrics, RelabelledIdenticalPartitionIsPerfect) {
  const Eigen::VectorXi a = labels({3, 3, -1, -1, 8}), b = labels({0, 0, 1, 1, 2});
  EXPECT_DOUBLE_EQ(rand_index(a, b), 1.0);
  EXPECT_DOUBLE_EQ(global_consistency_error(a, b), 0.0);
  EXPECT_DOUBLE_EQ(local_consistency_error(a, b), 0.0);
  EXPECT_DOUBLE_EQ(undersegmentation_error(a, b), 0.0);
}

TEST(SegmentationMetrics, GceAndUeRewardOverSegmentationButRandIndexDoesNot) {
  const Eigen::VectorXi truth = labels({0, 0, 0, 0, 1, 1, 1, 1});
  const Eigen::VectorXi singletons = labels({0, 1, 2, 3, 4, 5, 6, 7});
  EXPECT_DOUBLE_EQ(global_consistency_error(singletons, truth), 0.0);
  EXPECT_DOUBLE_EQ(undersegmentation_error(singletons, truth), 0.0);
  // 28 pairs, 12 "same part" pairs in truth all split: RI = 16/28.
  EXPECT_DOUBLE_EQ(rand_index(singletons, truth), 16.0 / 28.0);
  // One part: the 16 cross pairs are wrongly joined: RI = 12/28; UE = 2 * min(4, 4) / 8 = 1.
  const Eigen::VectorXi one = Eigen::VectorXi::Zero(8);
  EXPECT_DOUBLE_EQ(rand_index(one, truth), 12.0 / 28.0);
  EXPECT_DOUBLE_EQ(undersegmentation_error(one, truth), 1.0);
}

TEST(SegmentationMetrics, TinyInputs) {
  EXPECT_DOUBLE_EQ(rand_index(Eigen::VectorXi(0), Eigen::VectorXi(0)), 1.0);
  EXPECT_DOUBLE_EQ(rand_index(labels({4}), labels({2})), 1.0);
  EXPECT_DOUBLE_EQ(global_consistency_error(Eigen::VectorXi(0), Eigen::VectorXi(0)), 0.0);
}

TEST(SegmentationMetrics, SizeMismatchThrowsWithBothSizes) {
  try {
    rand_index(labels({0, 1, 2}), labels({0, 1}));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("3 and 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gbc
