#include "mesh/clean_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace gbc {

CleanMeshResult clean_mesh(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                           const Eigen::Ref<const Eigen::MatrixXi>& faces) {
  if ((vertices.rows() > 0 && vertices.cols() != 3) || (faces.rows() > 0 && faces.cols() != 3)) {
    std::ostringstream msg;
    msg << "clean_mesh: expected #V x 3 vertices and #F x 3 faces, got " << vertices.rows() << " x "
        << vertices.cols() << " and " << faces.rows() << " x " << faces.cols();
    throw std::invalid_argument(msg.str());
  }
  const int nv = static_cast<int>(vertices.rows());
  const int nf = static_cast<int>(faces.rows());
  for (int f = 0; f < nf; ++f) {
    for (int c = 0; c < 3; ++c) {
      if (faces(f, c) < 0 || faces(f, c) >= nv) {
        std::ostringstream msg;
        msg << "clean_mesh: face " << f << " = (" << faces(f, 0) << ", " << faces(f, 1) << ", "
            << faces(f, 2) << ") has an index outside [0, " << nv << ")";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  CleanMeshResult out;

  // Weld: sort vertex ids by position, map each run of equal positions to its first id.
  // Adding 0.0 turns -0.0 into +0.0 so they compare (and sort) as equal.
  std::vector<std::array<double, 3>> pos(static_cast<size_t>(nv));
  for (int i = 0; i < nv; ++i) pos[i] = {vertices(i, 0) + 0.0, vertices(i, 1) + 0.0, vertices(i, 2) + 0.0};
  std::vector<int> order(static_cast<size_t>(nv));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const auto& p = pos[a];
    const auto& q = pos[b];
    if (p[0] != q[0]) return p[0] < q[0];
    if (p[1] != q[1]) return p[1] < q[1];
    if (p[2] != q[2]) return p[2] < q[2];
    return a < b;
  });
  std::vector<int> weld(static_cast<size_t>(nv));
  for (size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    if (k > 0 && pos[order[k - 1]] == pos[i]) {
      weld[i] = weld[order[k - 1]];  // the lowest id of the run (sorted ties by id)
      ++out.welded_vertices;
    } else {
      weld[i] = i;
    }
  }

  // Degenerate faces.
  std::vector<std::array<int, 3>> kept;
  kept.reserve(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const std::array<int, 3> t = {weld[faces(f, 0)], weld[faces(f, 1)], weld[faces(f, 2)]};
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++out.repeated_index_faces;
      continue;
    }
    const Eigen::Vector3d a = vertices.row(t[0]).transpose();
    const Eigen::Vector3d b = vertices.row(t[1]).transpose();
    const Eigen::Vector3d c = vertices.row(t[2]).transpose();
    if ((b - a).cross(c - a).squaredNorm() == 0.0) {
      ++out.zero_area_faces;
      continue;
    }
    kept.push_back(t);
  }

  // Duplicates: sort face ids by their sorted vertex triple, keep the first of each run.
  // Key: (smallest, middle) packed in 64 bits, then (largest, face id) packed in 64 bits.
  struct FaceKey {
    std::uint64_t lo;
    std::uint64_t hi;
  };
  std::vector<FaceKey> keys(kept.size());
  for (size_t f = 0; f < kept.size(); ++f) {
    std::array<int, 3> t = kept[f];
    std::sort(t.begin(), t.end());
    keys[f] = {(static_cast<std::uint64_t>(t[0]) << 32) | static_cast<std::uint32_t>(t[1]),
               (static_cast<std::uint64_t>(t[2]) << 32) | static_cast<std::uint32_t>(f)};
  }
  std::sort(keys.begin(), keys.end(), [](const FaceKey& a, const FaceKey& b) {
    return a.lo != b.lo ? a.lo < b.lo : a.hi < b.hi;
  });
  std::vector<int> forder(kept.size());
  for (size_t k = 0; k < keys.size(); ++k) forder[k] = static_cast<int>(keys[k].hi & 0xffffffffu);
  auto same_set = [&](size_t k) {
    return keys[k].lo == keys[k - 1].lo && (keys[k].hi >> 32) == (keys[k - 1].hi >> 32);
  };
  std::vector<char> keep(kept.size(), 1);
  for (size_t k = 1; k < forder.size(); ++k) {
    if (same_set(k)) {
      keep[forder[k]] = 0;
      ++out.duplicate_faces;
    }
  }

  // Compact: new vertex ids in order of first appearance by input id (stable, deterministic).
  std::vector<char> used(static_cast<size_t>(nv), 0);
  int nfaces = 0;
  for (size_t f = 0; f < kept.size(); ++f) {
    if (!keep[f]) continue;
    ++nfaces;
    for (int c = 0; c < 3; ++c) used[kept[f][c]] = 1;
  }
  std::vector<int> new_id(static_cast<size_t>(nv), -1);
  int count = 0;
  for (int i = 0; i < nv; ++i) {
    if (used[i]) new_id[i] = count++;
  }
  out.unreferenced_vertices = nv - out.welded_vertices - count;
  out.vertices.resize(count, 3);
  for (int i = 0; i < nv; ++i) {
    if (new_id[i] >= 0) out.vertices.row(new_id[i]) = vertices.row(i);
  }
  out.faces.resize(nfaces, 3);
  int row = 0;
  for (size_t f = 0; f < kept.size(); ++f) {
    if (!keep[f]) continue;
    for (int c = 0; c < 3; ++c) out.faces(row, c) = new_id[kept[f][c]];
    ++row;
  }
  out.vertex_map.resize(nv);
  for (int i = 0; i < nv; ++i) out.vertex_map(i) = new_id[weld[i]];
  return out;
}

}  // namespace gbc
