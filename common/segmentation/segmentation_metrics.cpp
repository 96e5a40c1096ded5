#include "segmentation/segmentation_metrics.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gbc {
namespace {

// The contingency table of two labellings: compact ids per side, the size of every class on
// each side and the size of every non-empty cell (i, j).
struct Contingency {
  std::vector<double> a_sizes, b_sizes;
  struct Cell {
    int i, j;
    double count;
  };
  std::vector<Cell> cells;
  double n = 0.0;
};

std::vector<int> compact(const Eigen::Ref<const Eigen::VectorXi>& labels, int& count) {
  std::vector<int> sorted(labels.data(), labels.data() + labels.size());
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  std::vector<int> ids(static_cast<size_t>(labels.size()));
  for (Eigen::Index k = 0; k < labels.size(); ++k) {
    ids[static_cast<size_t>(k)] = static_cast<int>(
        std::lower_bound(sorted.begin(), sorted.end(), labels(k)) - sorted.begin());
  }
  count = static_cast<int>(sorted.size());
  return ids;
}

Contingency contingency(const char* caller, const Eigen::Ref<const Eigen::VectorXi>& a,
                        const Eigen::Ref<const Eigen::VectorXi>& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument(std::string(caller) + ": the labellings have " +
                                std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                                " elements; they must label the same elements");
  }
  Contingency t;
  int na = 0, nb = 0;
  const std::vector<int> ia = compact(a, na), ib = compact(b, nb);
  t.a_sizes.assign(static_cast<size_t>(na), 0.0);
  t.b_sizes.assign(static_cast<size_t>(nb), 0.0);
  std::vector<std::int64_t> keys(ia.size());
  for (size_t k = 0; k < ia.size(); ++k) {
    t.a_sizes[static_cast<size_t>(ia[k])] += 1.0;
    t.b_sizes[static_cast<size_t>(ib[k])] += 1.0;
    keys[k] = static_cast<std::int64_t>(ia[k]) * nb + ib[k];
  }
  std::sort(keys.begin(), keys.end());
  for (size_t k = 0; k < keys.size();) {
    size_t e = k;
    while (e < keys.size() && keys[e] == keys[k]) ++e;
    t.cells.push_back({static_cast<int>(keys[k] / nb), static_cast<int>(keys[k] % nb),
                       static_cast<double>(e - k)});
    k = e;
  }
  t.n = static_cast<double>(a.size());
  return t;
}

double pairs(double m) { return 0.5 * m * (m - 1.0); }

SegmentationScores scores_from(const Contingency& t) {
  SegmentationScores s;
  s.segments = static_cast<int>(t.a_sizes.size());
  s.ground_truth_parts = static_cast<int>(t.b_sizes.size());
  if (t.n < 1.0) return s;
  if (t.n >= 2.0) {
    double sum_a = 0.0, sum_b = 0.0, sum_ab = 0.0;
    for (double m : t.a_sizes) sum_a += pairs(m);
    for (double m : t.b_sizes) sum_b += pairs(m);
    for (const auto& c : t.cells) sum_ab += pairs(c.count);
    s.rand_index = 1.0 - (sum_a + sum_b - 2.0 * sum_ab) / pairs(t.n);
  }
  // Every element of cell (i, j) has E(a,b) = (a_i - n_ij) / a_i and E(b,a) = (b_j - n_ij) / b_j.
  double e_ab = 0.0, e_ba = 0.0, local = 0.0, ue = 0.0;
  for (const auto& c : t.cells) {
    const double ai = t.a_sizes[static_cast<size_t>(c.i)];
    const double bj = t.b_sizes[static_cast<size_t>(c.j)];
    const double lab = (ai - c.count) / ai, lba = (bj - c.count) / bj;
    e_ab += c.count * lab;
    e_ba += c.count * lba;
    local += c.count * std::min(lab, lba);
    ue += std::min(c.count, ai - c.count);  // segment i meets part j: min(|p and g|, |p \ g|)
  }
  s.global_consistency_error = std::min(e_ab, e_ba) / t.n;
  s.local_consistency_error = local / t.n;
  s.undersegmentation_error = ue / t.n;
  return s;
}

}  // namespace

double rand_index(const Eigen::Ref<const Eigen::VectorXi>& a,
                  const Eigen::Ref<const Eigen::VectorXi>& b) {
  return scores_from(contingency("rand_index", a, b)).rand_index;
}

double global_consistency_error(const Eigen::Ref<const Eigen::VectorXi>& a,
                                const Eigen::Ref<const Eigen::VectorXi>& b) {
  return scores_from(contingency("global_consistency_error", a, b)).global_consistency_error;
}

double local_consistency_error(const Eigen::Ref<const Eigen::VectorXi>& a,
                               const Eigen::Ref<const Eigen::VectorXi>& b) {
  return scores_from(contingency("local_consistency_error", a, b)).local_consistency_error;
}

double undersegmentation_error(const Eigen::Ref<const Eigen::VectorXi>& segments,
                               const Eigen::Ref<const Eigen::VectorXi>& ground_truth) {
  return scores_from(contingency("undersegmentation_error", segments, ground_truth))
      .undersegmentation_error;
}

SegmentationScores score_segmentation(const Eigen::Ref<const Eigen::VectorXi>& segments,
                                      const Eigen::Ref<const Eigen::VectorXi>& ground_truth) {
  return scores_from(contingency("score_segmentation", segments, ground_truth));
}

}  // namespace gbc
