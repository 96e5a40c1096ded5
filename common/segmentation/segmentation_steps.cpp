#include "segmentation/segmentation_steps.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

#include "geometry/concaveness.h"
#include "segmentation/region_merging.h"

namespace gbc {
namespace segmentation_detail {

Eigen::VectorXd one_ring_radius(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                const VertexAdjacency& adjacency, const FaceGeometry& geometry) {
  const int n = adjacency.num_vertices();
  Eigen::VectorXd radius = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < n; ++v) {
    double weighted = 0.0, total = 0.0;
    for (int f : adjacency.faces(v)) {
      const double a = geometry.areas(f);
      weighted += a * (geometry.centroids.row(f) - vertices.row(v)).norm();
      total += a;
    }
    radius(v) = total > 0.0 ? weighted / total : 0.0;
  }
  return radius;
}

int label_components(const VertexAdjacency& adjacency, std::vector<int>& component) {
  const int n = adjacency.num_vertices();
  component.assign(static_cast<size_t>(n), -1);
  int count = 0;
  std::vector<int> stack;
  for (int s = 0; s < n; ++s) {
    if (component[static_cast<size_t>(s)] >= 0) continue;
    component[static_cast<size_t>(s)] = count;
    stack.push_back(s);
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int u : adjacency.neighbours(v)) {
        if (component[static_cast<size_t>(u)] < 0) {
          component[static_cast<size_t>(u)] = count;
          stack.push_back(u);
        }
      }
    }
    ++count;
  }
  return count;
}

int label_basins(const VertexAdjacency& adjacency, const std::vector<unsigned char>& is_boundary,
                 std::vector<int>& labels) {
  const int n = adjacency.num_vertices();
  labels.assign(static_cast<size_t>(n), -1);
  int count = 0;
  std::vector<int> stack;
  for (int s = 0; s < n; ++s) {
    if (is_boundary[static_cast<size_t>(s)] || labels[static_cast<size_t>(s)] >= 0) continue;
    labels[static_cast<size_t>(s)] = count;
    stack.push_back(s);
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int u : adjacency.neighbours(v)) {
        if (!is_boundary[static_cast<size_t>(u)] && labels[static_cast<size_t>(u)] < 0) {
          labels[static_cast<size_t>(u)] = count;
          stack.push_back(u);
        }
      }
    }
    ++count;
  }
  return count;
}

int erode_plateaus(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                   const VertexAdjacency& adjacency, std::vector<int>& labels, int next_label) {
  const int n = adjacency.num_vertices();
  std::vector<double> distance(static_cast<size_t>(n), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  // Seed with basin vertices that touch a plateau (inner basin vertices never relax anything).
  for (int v = 0; v < n; ++v) {
    if (labels[static_cast<size_t>(v)] < 0) continue;
    distance[static_cast<size_t>(v)] = 0.0;
    for (int u : adjacency.neighbours(v)) {
      if (labels[static_cast<size_t>(u)] < 0) {
        queue.push({0.0, v});
        break;
      }
    }
  }
  auto run = [&]() {
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > distance[static_cast<size_t>(v)]) continue;
      for (int u : adjacency.neighbours(v)) {
        const double du = d + (vertices.row(u) - vertices.row(v)).norm();
        if (du < distance[static_cast<size_t>(u)]) {
          distance[static_cast<size_t>(u)] = du;
          labels[static_cast<size_t>(u)] = labels[static_cast<size_t>(v)];
          queue.push({du, u});
        }
      }
    }
  };
  run();
  // Components without a basin: each becomes one region.
  int created = 0;
  for (int v = 0; v < n; ++v) {
    if (labels[static_cast<size_t>(v)] >= 0) continue;
    labels[static_cast<size_t>(v)] = next_label + created++;
    distance[static_cast<size_t>(v)] = 0.0;
    queue.push({0.0, v});
    run();
  }
  return created;
}

double median_absolute_deviation(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() == 0) return 0.0;
  std::vector<double> values(x.data(), x.data() + x.size());
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double median = values[mid];
  for (double& value : values) value = std::abs(value - median);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  return values[mid];
}

Eigen::VectorXd vertex_cell_areas(const VertexAdjacency& adjacency, const FaceGeometry& geometry) {
  const int n = adjacency.num_vertices();
  Eigen::VectorXd area = Eigen::VectorXd::Zero(n);
  for (int v = 0; v < n; ++v) {
    for (int f : adjacency.faces(v)) area(v) += geometry.areas(f) / 3.0;
  }
  return area;
}

double edge_length_spread(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const VertexAdjacency& adjacency) {
  std::vector<double> lengths;
  lengths.reserve(adjacency.vv_indices.size() / 2);
  for (int v = 0; v < adjacency.num_vertices(); ++v) {
    for (int u : adjacency.neighbours(v)) {
      if (u > v) lengths.push_back((vertices.row(u) - vertices.row(v)).norm());
    }
  }
  if (lengths.empty()) return 1.0;
  const auto at = [&](double q) {
    const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(lengths.size() - 1));
    std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(k), lengths.end());
    return lengths[k];
  };
  const double low = at(0.1), high = at(0.9);
  if (low > 0.0) return high / low;
  return high > 0.0 ? std::numeric_limits<double>::infinity() : 1.0;
}

double one_ring_roughness(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const VertexAdjacency& adjacency,
                          const FaceGeometry& geometry) {
  const ConcavenessResult c = compute_concaveness(vertices, adjacency, geometry);
  const Eigen::VectorXd radius = one_ring_radius(vertices, adjacency, geometry);
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(radius.size()));
  for (Eigen::Index v = 0; v < radius.size(); ++v) {
    if (radius(v) > 0.0) values.push_back(std::abs(c.signed_distance(v)) / radius(v));
  }
  if (values.empty()) return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  return values[mid];
}

void require_non_empty(const char* who, const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                       const Eigen::Ref<const Eigen::MatrixXi>& faces) {
  if (faces.rows() == 0 || vertices.rows() == 0) {
    throw std::invalid_argument(std::string(who) + ": the mesh is empty (" + std::to_string(vertices.rows()) +
                                " vertices, " + std::to_string(faces.rows()) + " faces)");
  }
}

MeshSegmentation merge_and_build(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                 const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                 const Eigen::Ref<const Eigen::VectorXd>& cell_area, const std::vector<int>& labels,
                                 double min_part_area_fraction, SegmentationDiagnostics d,
                                 std::chrono::steady_clock::time_point start) {
  const auto merge_start = std::chrono::steady_clock::now();
  Eigen::VectorXi region = Eigen::Map<const Eigen::VectorXi>(labels.data(), static_cast<Eigen::Index>(labels.size()));
  if (min_part_area_fraction > 0.0) {
    RegionMergingOptions merging;
    merging.min_area_fraction = min_part_area_fraction;
    d.merges = merge_small_regions(vertices, faces, cell_area, region, merging).merges;
  }
  MeshSegmentation result = build_mesh_segmentation(vertices, faces, region);
  d.regions_after_merging = result.num_parts();
  d.seconds_merging = seconds_since(merge_start);
  d.seconds_total = seconds_since(start);
  result.diagnostics = d;
  return result;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace segmentation_detail
}  // namespace gbc
