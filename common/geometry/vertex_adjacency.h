#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace gbc {

/// A read-only run of indices inside a compact (CSR) array; C++17 has no std::span.
struct IndexSpan {
  const int* first = nullptr;
  const int* last = nullptr;
  const int* begin() const { return first; }
  const int* end() const { return last; }
  int size() const { return static_cast<int>(last - first); }
  bool empty() const { return first == last; }
  int operator[](int i) const { return first[i]; }
  int front() const { return *first; }
};

/// Vertex-to-vertex and vertex-to-face adjacency of a triangle mesh in compressed sparse row
/// form: two flat arrays per relation instead of a vector per vertex, so that ring walks touch
/// contiguous memory and building it allocates a handful of arrays, not #V of them.
struct VertexAdjacency {
  std::vector<int> vv_offsets;  ///< #V + 1; neighbours of v are vv_indices[vv_offsets[v], vv_offsets[v+1])
  std::vector<int> vv_indices;  ///< edge neighbours, ascending per vertex, no duplicates, never v itself
  std::vector<int> vf_offsets;  ///< #V + 1; faces of v are vf_indices[vf_offsets[v], vf_offsets[v+1])
  std::vector<int> vf_indices;  ///< incident faces, ascending face index per vertex
  std::vector<unsigned char> boundary;  ///< #V; 1 when v is an end of an edge used by exactly one face
  int num_faces = 0;               ///< #F of the faces it was built from
  int num_boundary_vertices = 0;   ///< vertices flagged in `boundary`
  int num_boundary_edges = 0;      ///< edges used by exactly one face (0 on a closed mesh)
  int num_non_manifold_edges = 0;  ///< edges used by three or more faces
  int num_isolated_vertices = 0;   ///< vertices in no face

  int num_vertices() const { return static_cast<int>(boundary.size()); }
  IndexSpan neighbours(int v) const {
    return {vv_indices.data() + vv_offsets[static_cast<std::size_t>(v)],
            vv_indices.data() + vv_offsets[static_cast<std::size_t>(v) + 1]};
  }
  IndexSpan faces(int v) const {
    return {vf_indices.data() + vf_offsets[static_cast<std::size_t>(v)],
            vf_indices.data() + vf_offsets[static_cast<std::size_t>(v) + 1]};
  }
  bool is_boundary(int v) const { return boundary[static_cast<std::size_t>(v)] != 0; }
};

/// Builds both adjacency relations in O(F) plus a sort of each vertex's few neighbours
/// (O(F log valence)).
///
/// @param faces         #F x 3 zero-based vertex indices (winding irrelevant here).
/// @param num_vertices  #V, the number of vertex rows the indices refer to (>= 0).
/// @throws std::invalid_argument if `faces` does not have 3 columns, `num_vertices` is negative
///         or an index lies outside [0, num_vertices); the message names the first offender.
/// A face that repeats a vertex contributes no self-edge; such faces are the intake's to drop.
VertexAdjacency build_vertex_adjacency(const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                       int num_vertices);

}  // namespace gbc
