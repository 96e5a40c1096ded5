#include "segmentation/taubin_smoothing.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace gbc {

Eigen::MatrixXd taubin_smooth(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                              const VertexAdjacency& adjacency, const TaubinSmoothingOptions& options) {
  if (vertices.rows() != adjacency.num_vertices() || vertices.cols() != 3) {
    throw std::invalid_argument("taubin_smooth: " + std::to_string(vertices.rows()) + " x " +
                                std::to_string(vertices.cols()) + " vertices for an adjacency of " +
                                std::to_string(adjacency.num_vertices()) + " vertices");
  }
  if (options.iterations < 0 || !(options.lambda > 0.0 && options.lambda <= 1.0) ||
      !(options.mu < -options.lambda)) {
    throw std::invalid_argument("taubin_smooth: need iterations >= 0, lambda in (0, 1] and mu < -lambda, got " +
                                std::to_string(options.iterations) + ", " + std::to_string(options.lambda) +
                                ", " + std::to_string(options.mu));
  }
  const std::size_t n = static_cast<std::size_t>(vertices.rows());
  std::vector<double> x(3 * n), y(3 * n);  // packed rows: the neighbour loop reads them at random
  for (std::size_t v = 0; v < n; ++v) {
    for (std::size_t c = 0; c < 3; ++c) x[3 * v + c] = vertices(static_cast<Eigen::Index>(v), static_cast<Eigen::Index>(c));
  }
  for (int step = 0; step < 2 * options.iterations; ++step) {
    const double f = step % 2 == 0 ? options.lambda : options.mu;
    for (std::size_t v = 0; v < n; ++v) {
      const IndexSpan nb = adjacency.neighbours(static_cast<int>(v));
      double c[3] = {0.0, 0.0, 0.0};
      for (int u : nb) {
        for (std::size_t k = 0; k < 3; ++k) c[k] += x[3 * static_cast<std::size_t>(u) + k];
      }
      const double inv = nb.size() > 0 ? 1.0 / static_cast<double>(nb.size()) : 0.0;
      for (std::size_t k = 0; k < 3; ++k) {
        y[3 * v + k] = nb.size() > 0 ? x[3 * v + k] + f * (c[k] * inv - x[3 * v + k]) : x[3 * v + k];
      }
    }
    x.swap(y);
  }
  Eigen::MatrixXd out(vertices.rows(), 3);
  for (std::size_t v = 0; v < n; ++v) {
    for (std::size_t c = 0; c < 3; ++c) out(static_cast<Eigen::Index>(v), static_cast<Eigen::Index>(c)) = x[3 * v + c];
  }
  return out;
}

}  // namespace gbc
