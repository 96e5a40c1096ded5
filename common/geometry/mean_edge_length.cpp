#include "geometry/mean_edge_length.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "geometry/input_checks.h"

namespace gbc {

double mean_edge_length(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                        const VertexAdjacency& adjacency) {
  if (vertices.rows() != adjacency.num_vertices() ||
      (vertices.cols() != 3 && vertices.rows() != 0)) {
    std::ostringstream msg;
    msg << "mean_edge_length: vertices are " << vertices.rows() << " x " << vertices.cols()
        << " but the adjacency has " << adjacency.num_vertices() << " vertices";
    throw std::invalid_argument(msg.str());
  }
  double sum = 0.0;
  long long count = 0;
  for (int v = 0; v < adjacency.num_vertices(); ++v) {
    for (int u : adjacency.neighbours(v)) {
      if (u <= v) continue;  // each undirected edge once
      sum += (vertices.row(u) - vertices.row(v)).norm();
      ++count;
    }
  }
  if (!std::isfinite(sum)) {
    throw std::invalid_argument("mean_edge_length: non-finite vertex coordinates");
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

double mean_edge_length(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                        const Eigen::Ref<const Eigen::MatrixXi>& faces) {
  geometry_detail::check_mesh_arrays("mean_edge_length", vertices, faces);
  return mean_edge_length(vertices,
                          build_vertex_adjacency(faces, static_cast<int>(vertices.rows())));
}

}  // namespace gbc
