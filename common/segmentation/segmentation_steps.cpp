#include "segmentation/segmentation_steps.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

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

}  // namespace segmentation_detail
}  // namespace gbc
