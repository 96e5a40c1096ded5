#pragma once

#include <vector>

#include "geometry/vertex_adjacency.h"

namespace gbc {

/// Breadth-first walker over k-ring neighbourhoods with reusable buffers: a visit stamp per
/// vertex and per face replaces clearing a visited set, so a pass over all #V vertices does no
/// per-vertex allocation once the buffers have grown. Not thread-safe; use one per thread.
///
/// The k-ring of p is every vertex within k edges of p (graph distance <= k): the 0-ring is
/// {p}, the 1-ring adds p's edge neighbours, and so on with no upper limit on k.
/// The k-ring *patch* of p is the set of faces spanned by it: the faces with a corner at
/// distance <= k - 1 (the union of the stars of the (k-1)-ring). For k = 1 it is the N triangles
/// around p of thesis eq. 3.1-3.2; its vertices are exactly the k-ring.
class KRingWalker {
 public:
  /// @param adjacency  kept by reference; must outlive the walker.
  explicit KRingWalker(const VertexAdjacency& adjacency);

  /// Collects the k-ring of `vertex`: `vertex` first, then by increasing distance (ascending
  /// index order is not promised inside a level). Returns a view of the internal buffer, valid
  /// until the next call.
  /// @throws std::invalid_argument if `vertex` is outside [0, #V) or `k` < 0.
  IndexSpan collect(int vertex, int k);

  /// Collects the (k-1)-ring into vertices() and the faces of the k-ring patch into faces(),
  /// each face once, in first-visit order. k = 0 gives {vertex} and no faces.
  /// @throws std::invalid_argument if `vertex` is outside [0, #V) or `k` < 0.
  IndexSpan collect_patch(int vertex, int k);

  /// Vertices of the last collect() (or the (k-1)-ring of the last collect_patch()).
  IndexSpan vertices() const { return {ring_.data(), ring_.data() + ring_size_}; }
  /// Faces of the last collect_patch().
  IndexSpan faces() const { return {faces_.data(), faces_.data() + faces_.size()}; }
  /// Distance levels reached by the last walk (<= k + 1; fewer when the component is exhausted).
  int levels() const { return static_cast<int>(level_offsets_.size()) - 1; }
  /// vertices()[level_begin(d), level_begin(d + 1)) are the vertices at exactly distance d.
  int level_begin(int d) const { return level_offsets_[static_cast<std::size_t>(d)]; }
  /// Whether `v` belongs to the last collected ring, in O(1).
  bool contains(int v) const {
    return stamp_ != 0 && vertex_stamp_[static_cast<std::size_t>(v)] == stamp_;
  }

 private:
  void walk(int vertex, int k, const char* caller);
  void next_stamp();

  const VertexAdjacency* adjacency_;
  std::vector<unsigned> vertex_stamp_;
  std::vector<unsigned> face_stamp_;
  unsigned stamp_ = 0;
  std::vector<int> ring_;  // grown, never shrunk; the ring is its first ring_size_ entries
  int ring_size_ = 0;
  std::vector<int> level_offsets_;
  std::vector<int> faces_;
};

/// The k-ring of one vertex (see KRingWalker), `vertex` first then by increasing distance.
/// Allocates; use a KRingWalker for many vertices.
/// @param adjacency  from build_vertex_adjacency().
/// @param vertex     index in [0, #V).
/// @param k          ring count, >= 0.
/// @throws std::invalid_argument on a vertex out of range or a negative k.
std::vector<int> k_ring(const VertexAdjacency& adjacency, int vertex, int k);

/// The k-rings of all vertices in one compact array.
struct KRings {
  std::vector<int> offsets;  ///< #V + 1
  std::vector<int> indices;  ///< ring of v at [offsets[v], offsets[v+1]), v first
  IndexSpan ring(int v) const {
    return {indices.data() + offsets[static_cast<std::size_t>(v)],
            indices.data() + offsets[static_cast<std::size_t>(v) + 1]};
  }
};

/// The k-ring of every vertex (one BFS each with a reused walker). Memory is the sum of the
/// ring sizes, about #V * (1 + 3k(k+1)) ints on a valence-6 mesh: mind it for large k.
/// @throws std::invalid_argument if `k` < 0.
KRings compute_k_rings(const VertexAdjacency& adjacency, int k);

}  // namespace gbc
