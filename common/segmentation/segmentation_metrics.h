#pragma once

#include <Eigen/Core>

namespace gbc {

// Agreement between two segmentations of the same n elements (mesh faces, vertices or sample
// points), each given as one integer label per element. Labels are arbitrary integers (any
// value, not necessarily contiguous); the two labellings need not use the same label set.
// Every score counts elements equally.

/// Rand index: the fraction of unordered element pairs on which the two segmentations agree
/// about "same part or not" (Rand 1971; Chen, Golovinskiy, Funkhouser 2009, who report 1 - RI).
/// Punishes over- and under-segmentation alike. 1 for identical partitions; 1 when n < 2.
/// Computed from the contingency table in O(n log n):
///   1 - RI = (sum_i C(a_i,2) + sum_j C(b_j,2) - 2 sum_ij C(n_ij,2)) / C(n,2).
/// @param a, b  n labels each.
/// @throws std::invalid_argument if the sizes differ.
double rand_index(const Eigen::Ref<const Eigen::VectorXi>& a,
                  const Eigen::Ref<const Eigen::VectorXi>& b);

/// Global Consistency Error (Martin, Fowlkes, Tal, Malik 2001):
///   GCE = min(sum_p E(a,b,p), sum_p E(b,a,p)) / n,  E(a,b,p) = |R(a,p) \ R(b,p)| / |R(a,p)|
/// with R(a,p) the segment of `a` holding p. 0 when one is a refinement of the other, so it
/// rewards over-segmentation (all singletons score 0): never use it alone. 0 when n = 0.
/// @throws std::invalid_argument if the sizes differ.
double global_consistency_error(const Eigen::Ref<const Eigen::VectorXi>& a,
                                const Eigen::Ref<const Eigen::VectorXi>& b);

/// Local Consistency Error (Martin et al. 2001): sum_p min(E(a,b,p), E(b,a,p)) / n, <= GCE.
/// @throws std::invalid_argument if the sizes differ.
double local_consistency_error(const Eigen::Ref<const Eigen::VectorXi>& a,
                               const Eigen::Ref<const Eigen::VectorXi>& b);

/// Corrected under-segmentation error (Neubert and Protzel 2012, as the workshop-tools authors
/// use it): sum over ground-truth parts g and segments p meeting g of
/// min(|p and g|, |p minus g|), divided by n. A segment that straddles two parts pays for its
/// smaller side; over-segmentation costs nothing, so report it beside the Rand index.
/// @param segments      n segment labels (the result under test).
/// @param ground_truth  n ground-truth part labels.
/// @throws std::invalid_argument if the sizes differ.
double undersegmentation_error(const Eigen::Ref<const Eigen::VectorXi>& segments,
                               const Eigen::Ref<const Eigen::VectorXi>& ground_truth);

/// All four scores of `segments` against `ground_truth` in one contingency pass.
struct SegmentationScores {
  double rand_index = 1.0;                ///< in [0, 1], higher is better
  double global_consistency_error = 0.0;  ///< in [0, 1), lower is better
  double local_consistency_error = 0.0;   ///< in [0, 1), lower is better
  double undersegmentation_error = 0.0;   ///< in [0, 1), lower is better
  int segments = 0;                       ///< distinct labels in `segments`
  int ground_truth_parts = 0;             ///< distinct labels in `ground_truth`
};

/// @throws std::invalid_argument if the sizes differ.
SegmentationScores score_segmentation(const Eigen::Ref<const Eigen::VectorXi>& segments,
                                      const Eigen::Ref<const Eigen::VectorXi>& ground_truth);

}  // namespace gbc
