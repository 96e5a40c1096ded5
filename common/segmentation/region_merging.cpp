#include "segmentation/region_merging.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "segmentation/region_boundaries.h"

namespace gbc {

RegionMergingResult merge_small_regions(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                        const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                        const Eigen::Ref<const Eigen::VectorXd>& vertex_area,
                                        Eigen::Ref<Eigen::VectorXi> labels,
                                        const RegionMergingOptions& options) {
  const Eigen::Index n = vertices.rows();
  if (labels.size() != n || vertex_area.size() != n || vertices.cols() != 3 ||
      faces.cols() != 3) {
    throw std::invalid_argument(
        "merge_small_regions: expected #V x 3 vertices, #F x 3 faces and #V labels and areas; got " +
        std::to_string(vertices.rows()) + " x " + std::to_string(vertices.cols()) +
        " vertices, " + std::to_string(faces.cols()) + " face columns, " +
        std::to_string(labels.size()) + " labels, " + std::to_string(vertex_area.size()) +
        " areas");
  }
  if (!(options.min_area_fraction >= 0.0 && options.min_area_fraction < 1.0)) {
    throw std::invalid_argument("merge_small_regions: min_area_fraction must be in [0, 1), got " +
                                std::to_string(options.min_area_fraction));
  }
  RegionMergingResult result;
  std::unordered_map<int, double> area;
  double total_area = 0.0;
  for (Eigen::Index v = 0; v < n; ++v) {
    if (labels(v) < 0) {
      throw std::invalid_argument("merge_small_regions: vertex " + std::to_string(v) +
                                  " has negative label " + std::to_string(labels(v)));
    }
    area[labels(v)] += vertex_area(v);
    total_area += vertex_area(v);
  }
  result.regions_before = static_cast<int>(area.size());
  result.regions_after = result.regions_before;
  if (area.size() < 2) return result;

  std::unordered_map<int, std::map<int, double>> boundary;  // region -> neighbour -> length
  segmentation_detail::for_each_cut_segment(vertices, faces, labels.data(),
                                            [&](int a, int b, double length) {
                                              boundary[a][b] += length;
                                              boundary[b][a] += length;
                                            });
  const double limit = options.min_area_fraction * total_area;
  std::set<std::pair<double, int>> small;  // (area, id) of regions below the limit
  for (const auto& [id, a] : area) {
    if (a < limit) small.insert({a, id});
  }
  std::unordered_map<int, int> merged_into;
  while (!small.empty()) {
    const auto [a_small, id] = *small.begin();
    small.erase(small.begin());
    auto& nbrs = boundary[id];
    if (nbrs.empty()) continue;  // alone on its component: it stays a part
    // The neighbour sharing the longest boundary; ties go to the larger neighbour.
    int target = -1;
    double best = -1.0;
    for (const auto& [other, length] : nbrs) {
      if (length > best || (length == best && area[other] > area[target])) {
        best = length;
        target = other;
      }
    }
    // Move id's boundary onto target.
    auto& target_nbrs = boundary[target];
    target_nbrs.erase(id);
    for (const auto& [other, length] : nbrs) {
      if (other == target) continue;
      target_nbrs[other] += length;
      auto& other_nbrs = boundary[other];
      other_nbrs.erase(id);
      other_nbrs[target] += length;
    }
    boundary.erase(id);
    const double old_target_area = area[target];
    area[target] += a_small;
    area.erase(id);
    if (small.erase({old_target_area, target}) != 0 && area[target] < limit) {
      small.insert({area[target], target});
    }
    merged_into[id] = target;
    ++result.merges;
  }
  result.regions_after = static_cast<int>(area.size());
  if (result.merges == 0) return result;
  auto find = [&](int id) {
    for (auto it = merged_into.find(id); it != merged_into.end(); it = merged_into.find(id)) {
      id = it->second;
    }
    return id;
  };
  std::unordered_map<int, int> final_id;
  for (Eigen::Index v = 0; v < n; ++v) {
    auto it = final_id.find(labels(v));
    if (it == final_id.end()) it = final_id.emplace(labels(v), find(labels(v))).first;
    labels(v) = it->second;
  }
  return result;
}

}  // namespace gbc
