#include "mesh/mesh_topology.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace gbc {
namespace {

int find_root(std::vector<int>& parent, int v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];  // path halving keeps the trees shallow
    v = parent[v];
  }
  return v;
}

}  // namespace

MeshTopology analyze_topology(const Eigen::Ref<const Eigen::MatrixXi>& faces, int num_vertices) {
  if (faces.rows() > 0 && faces.cols() != 3) {
    std::ostringstream msg;
    msg << "analyze_topology: faces must be #F x 3, got " << faces.rows() << " x " << faces.cols();
    throw std::invalid_argument(msg.str());
  }
  if (num_vertices < 0) throw std::invalid_argument("analyze_topology: num_vertices < 0");
  const int nf = static_cast<int>(faces.rows());
  for (int f = 0; f < nf; ++f) {
    for (int c = 0; c < 3; ++c) {
      if (faces(f, c) < 0 || faces(f, c) >= num_vertices) {
        std::ostringstream msg;
        msg << "analyze_topology: face " << f << " = (" << faces(f, 0) << ", " << faces(f, 1)
            << ", " << faces(f, 2) << ") has an index outside [0, " << num_vertices << ")";
        throw std::invalid_argument(msg.str());
      }
    }
  }

  MeshTopology t;
  t.num_vertices = num_vertices;
  t.num_faces = nf;

  // Components: union-find over vertices joined by faces.
  std::vector<int> parent(static_cast<size_t>(num_vertices));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> used(static_cast<size_t>(num_vertices), 0);
  for (int f = 0; f < nf; ++f) {
    const int a = faces(f, 0), b = faces(f, 1), c = faces(f, 2);
    used[a] = used[b] = used[c] = 1;
    const int ra = find_root(parent, a);
    const int rb = find_root(parent, b);
    if (rb != ra) parent[rb] = ra;
    const int rc = find_root(parent, c);
    if (rc != ra) parent[rc] = ra;
    if (a == b || b == c || c == a) ++t.degenerate_faces;
  }
  std::vector<int> label(static_cast<size_t>(num_vertices), -1);
  for (int v = 0; v < num_vertices; ++v) {
    if (!used[v]) continue;
    ++t.used_vertices;
    const int r = find_root(parent, v);
    if (label[r] < 0) label[r] = t.components++;
  }
  t.face_component.resize(nf);
  for (int f = 0; f < nf; ++f) t.face_component(f) = label[find_root(parent, faces(f, 0))];

  // Edges: (sorted key, forward flag) per directed half-edge, sorted so equal keys are adjacent.
  std::vector<std::uint64_t> half;
  half.reserve(static_cast<size_t>(nf) * 3);
  for (int f = 0; f < nf; ++f) {
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t a = static_cast<std::uint32_t>(faces(f, c));
      const std::uint32_t b = static_cast<std::uint32_t>(faces(f, (c + 1) % 3));
      if (a == b) continue;
      const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
      // 31 bits per index (indices are non-negative ints) leaves the low bit for direction.
      half.push_back((static_cast<std::uint64_t>(lo) << 32) | (static_cast<std::uint64_t>(hi) << 1) |
                     (a < b ? 1u : 0u));
    }
  }
  std::sort(half.begin(), half.end());
  t.component_closed.assign(static_cast<size_t>(t.components), true);
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    int forward = 0;
    while (j < half.size() && (half[j] >> 1) == (half[i] >> 1)) {
      forward += static_cast<int>(half[j] & 1u);
      ++j;
    }
    const int uses = static_cast<int>(j - i);
    ++t.edges;
    if (uses != 2) {  // the edge's first vertex is in its faces' component
      t.component_closed[static_cast<size_t>(label[find_root(parent, static_cast<int>(half[i] >> 32))])] = false;
    }
    if (uses == 1) {
      ++t.boundary_edges;
    } else if (uses == 2) {
      if (forward != 1) ++t.inconsistently_oriented_edges;
    } else {
      ++t.non_manifold_edges;
    }
    i = j;
  }

  t.euler_characteristic = t.used_vertices - t.edges + nf;
  t.closed = nf > 0 && t.boundary_edges == 0 && t.non_manifold_edges == 0;
  t.consistently_oriented = t.inconsistently_oriented_edges == 0;
  t.watertight = t.closed && t.consistently_oriented;
  return t;
}

}  // namespace gbc
