#include "geometry/k_ring.h"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace gbc {

KRingWalker::KRingWalker(const VertexAdjacency& adjacency)
    : adjacency_(&adjacency),
      vertex_stamp_(static_cast<std::size_t>(adjacency.num_vertices()), 0u) {
  face_stamp_.assign(static_cast<std::size_t>(adjacency.num_faces), 0u);
}

void KRingWalker::next_stamp() {
  if (stamp_ == std::numeric_limits<unsigned>::max()) {
    // Wrapped after ~4e9 walks: clear once so old stamps cannot alias the new one.
    std::fill(vertex_stamp_.begin(), vertex_stamp_.end(), 0u);
    std::fill(face_stamp_.begin(), face_stamp_.end(), 0u);
    stamp_ = 0;
  }
  ++stamp_;
}

void KRingWalker::walk(int vertex, int k, const char* caller) {
  if (vertex < 0 || vertex >= adjacency_->num_vertices() || k < 0) {
    std::ostringstream msg;
    msg << caller << ": need vertex in [0, " << adjacency_->num_vertices()
        << ") and k >= 0, got vertex " << vertex << ", k " << k;
    throw std::invalid_argument(msg.str());
  }
  next_stamp();
  level_offsets_.clear();
  level_offsets_.push_back(0);
  level_offsets_.push_back(1);
  const int* vv_offsets = adjacency_->vv_offsets.data();
  const int* vv = adjacency_->vv_indices.data();
  unsigned* stamps = vertex_stamp_.data();
  const unsigned stamp = stamp_;
  // The hot loop of every ring pass: write through a raw pointer, growing the buffer once per
  // expanded vertex (by its degree) instead of checking capacity on every push.
  if (ring_.size() < 64) ring_.resize(64);
  int size = 1;
  ring_[0] = vertex;
  stamps[vertex] = stamp;
  for (int d = 1; d <= k; ++d) {
    const int begin = level_offsets_[static_cast<std::size_t>(d) - 1];
    const int end = level_offsets_[static_cast<std::size_t>(d)];
    for (int i = begin; i < end; ++i) {
      const int u = ring_[static_cast<std::size_t>(i)];
      const int first = vv_offsets[u], last = vv_offsets[u + 1];
      if (static_cast<std::size_t>(size + last - first) > ring_.size()) {
        ring_.resize(2 * ring_.size() + static_cast<std::size_t>(last - first));
      }
      int* out = ring_.data();
      for (int j = first; j < last; ++j) {
        const int w = vv[j];
        if (stamps[w] != stamp) {
          stamps[w] = stamp;
          out[size++] = w;
        }
      }
    }
    if (size == end) break;  // component exhausted
    level_offsets_.push_back(size);
  }
  ring_size_ = size;
}

IndexSpan KRingWalker::collect(int vertex, int k) {
  walk(vertex, k, "KRingWalker::collect");
  return vertices();
}

IndexSpan KRingWalker::collect_patch(int vertex, int k) {
  faces_.clear();
  if (k == 0) {
    walk(vertex, 0, "KRingWalker::collect_patch");
    return faces();
  }
  walk(vertex, k - 1, "KRingWalker::collect_patch");
  const int* vf_offsets = adjacency_->vf_offsets.data();
  const int* vf = adjacency_->vf_indices.data();
  for (int u : vertices()) {
    for (int j = vf_offsets[u]; j < vf_offsets[u + 1]; ++j) {
      const int f = vf[j];
      if (face_stamp_[static_cast<std::size_t>(f)] != stamp_) {
        face_stamp_[static_cast<std::size_t>(f)] = stamp_;
        faces_.push_back(f);
      }
    }
  }
  return faces();
}

std::vector<int> k_ring(const VertexAdjacency& adjacency, int vertex, int k) {
  KRingWalker walker(adjacency);
  const IndexSpan ring = walker.collect(vertex, k);
  return std::vector<int>(ring.begin(), ring.end());
}

KRings compute_k_rings(const VertexAdjacency& adjacency, int k) {
  if (k < 0) {
    std::ostringstream msg;
    msg << "compute_k_rings: k must be >= 0, got " << k;
    throw std::invalid_argument(msg.str());
  }
  KRings rings;
  const int nv = adjacency.num_vertices();
  rings.offsets.reserve(static_cast<std::size_t>(nv) + 1);
  rings.offsets.push_back(0);
  KRingWalker walker(adjacency);
  for (int v = 0; v < nv; ++v) {
    const IndexSpan ring = walker.collect(v, k);
    rings.indices.insert(rings.indices.end(), ring.begin(), ring.end());
    rings.offsets.push_back(static_cast<int>(rings.indices.size()));
  }
  return rings;
}

}  // namespace gbc
