#include "geometry/vertex_adjacency.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace gbc {

VertexAdjacency build_vertex_adjacency(const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                       int num_vertices) {
  if (num_vertices < 0) {
    std::ostringstream msg;
    msg << "build_vertex_adjacency: num_vertices must be >= 0, got " << num_vertices;
    throw std::invalid_argument(msg.str());
  }
  if (faces.cols() != 3 && faces.rows() != 0) {
    std::ostringstream msg;
    msg << "build_vertex_adjacency: faces must be #F x 3, got " << faces.rows() << " x "
        << faces.cols();
    throw std::invalid_argument(msg.str());
  }
  const int nf = static_cast<int>(faces.rows());
  const std::size_t nv = static_cast<std::size_t>(num_vertices);
  VertexAdjacency adj;
  adj.num_faces = nf;
  adj.vf_offsets.assign(nv + 1, 0);
  adj.boundary.assign(nv, 0);

  // Vertex -> face by counting sort: count, prefix-sum, scatter (faces stay ascending).
  for (int f = 0; f < nf; ++f) {
    for (int c = 0; c < 3; ++c) {
      const int v = faces(f, c);
      if (v < 0 || v >= num_vertices) {
        std::ostringstream msg;
        msg << "build_vertex_adjacency: face " << f << " = (" << faces(f, 0) << ", " << faces(f, 1)
            << ", " << faces(f, 2) << ") has an index outside [0, " << num_vertices << ")";
        throw std::invalid_argument(msg.str());
      }
      // A face listing v twice is still one incident face.
      if ((c == 1 && faces(f, 0) == v) || (c == 2 && (faces(f, 0) == v || faces(f, 1) == v)))
        continue;
      ++adj.vf_offsets[static_cast<std::size_t>(v) + 1];
    }
  }
  for (std::size_t v = 0; v < nv; ++v) adj.vf_offsets[v + 1] += adj.vf_offsets[v];
  adj.vf_indices.resize(static_cast<std::size_t>(adj.vf_offsets[nv]));
  {
    std::vector<int> cursor(adj.vf_offsets.begin(), adj.vf_offsets.end() - 1);
    for (int f = 0; f < nf; ++f) {
      for (int c = 0; c < 3; ++c) {
        const int v = faces(f, c);
        if ((c == 1 && faces(f, 0) == v) || (c == 2 && (faces(f, 0) == v || faces(f, 1) == v)))
          continue;
        adj.vf_indices[static_cast<std::size_t>(cursor[static_cast<std::size_t>(v)]++)] = f;
      }
    }
  }

  // Vertex -> vertex: each incident face names two edge neighbours; after sorting, a neighbour
  // seen once is across a boundary edge, twice an ordinary manifold edge, more a non-manifold one.
  adj.vv_offsets.assign(nv + 1, 0);
  adj.vv_indices.reserve(adj.vf_indices.size());
  std::vector<int> buffer;
  for (std::size_t v = 0; v < nv; ++v) {
    buffer.clear();
    const int vi = static_cast<int>(v);
    for (int k = adj.vf_offsets[v]; k < adj.vf_offsets[v + 1]; ++k) {
      const int f = adj.vf_indices[static_cast<std::size_t>(k)];
      for (int c = 0; c < 3; ++c) {
        if (faces(f, c) != vi) buffer.push_back(faces(f, c));
      }
    }
    if (adj.vf_offsets[v] == adj.vf_offsets[v + 1]) ++adj.num_isolated_vertices;
    std::sort(buffer.begin(), buffer.end());
    for (std::size_t i = 0; i < buffer.size();) {
      std::size_t j = i + 1;
      while (j < buffer.size() && buffer[j] == buffer[i]) ++j;
      const std::size_t uses = j - i;
      if (uses == 1) {
        adj.boundary[v] = 1;
        if (vi < buffer[i]) ++adj.num_boundary_edges;
      } else if (uses > 2 && vi < buffer[i]) {
        ++adj.num_non_manifold_edges;
      }
      adj.vv_indices.push_back(buffer[i]);
      i = j;
    }
    adj.vv_offsets[v + 1] = static_cast<int>(adj.vv_indices.size());
    if (adj.boundary[v]) ++adj.num_boundary_vertices;
  }
  return adj;
}

}  // namespace gbc
