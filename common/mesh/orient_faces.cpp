#include "mesh/orient_faces.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace gbc {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Solid angle of triangle (a, b, c) seen from p (Van Oosterom & Strackee), signed by winding.
double solid_angle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   const Eigen::Vector3d& c) {
  const Eigen::Vector3d x = a - p, y = b - p, z = c - p;
  const double lx = x.norm(), ly = y.norm(), lz = z.norm();
  const double num = x.dot(y.cross(z));
  const double den = lx * ly * lz + x.dot(y) * lz + y.dot(z) * lx + z.dot(x) * ly;
  return 2.0 * std::atan2(num, den);
}

}  // namespace

OrientFacesResult orient_faces(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                               const Eigen::Ref<const Eigen::MatrixXi>& faces,
                               const OrientFacesOptions& options) {
  if ((vertices.rows() > 0 && vertices.cols() != 3) || (faces.rows() > 0 && faces.cols() != 3)) {
    std::ostringstream msg;
    msg << "orient_faces: expected #V x 3 vertices and #F x 3 faces, got " << vertices.rows()
        << " x " << vertices.cols() << " and " << faces.rows() << " x " << faces.cols();
    throw std::invalid_argument(msg.str());
  }
  const int nv = static_cast<int>(vertices.rows());
  const int nf = static_cast<int>(faces.rows());
  for (int f = 0; f < nf; ++f) {
    for (int c = 0; c < 3; ++c) {
      if (faces(f, c) < 0 || faces(f, c) >= nv) {
        std::ostringstream msg;
        msg << "orient_faces: face " << f << " = (" << faces(f, 0) << ", " << faces(f, 1) << ", "
            << faces(f, 2) << ") has an index outside [0, " << nv << ")";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  OrientFacesResult out;
  out.faces = faces;

  // Half-edges keyed by sorted vertex pair; the payload is corner id (3f + c) and direction.
  struct Half {
    std::uint64_t key;
    int corner;
    bool forward;
  };
  std::vector<Half> half;
  half.reserve(static_cast<size_t>(nf) * 3);
  for (int f = 0; f < nf; ++f) {
    for (int c = 0; c < 3; ++c) {
      const int a = faces(f, c), b = faces(f, (c + 1) % 3);
      if (a == b) continue;
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
                                static_cast<std::uint64_t>(std::max(a, b));
      half.push_back({key, 3 * f + c, a < b});
    }
  }
  std::sort(half.begin(), half.end(), [](const Half& l, const Half& r) {
    return l.key != r.key ? l.key < r.key : l.corner < r.corner;
  });
  // Across each manifold edge: the neighbouring face and whether both run the same way.
  std::vector<int> neighbour(static_cast<size_t>(nf) * 3, -1);
  std::vector<char> same_way(static_cast<size_t>(nf) * 3, 0);
  std::vector<char> open_corner(static_cast<size_t>(nf) * 3, 1);
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    while (j < half.size() && half[j].key == half[i].key) ++j;
    if (j - i == 2) {
      const Half& p = half[i];
      const Half& q = half[i + 1];
      neighbour[p.corner] = q.corner / 3;
      neighbour[q.corner] = p.corner / 3;
      same_way[p.corner] = same_way[q.corner] = (p.forward == q.forward);
      open_corner[p.corner] = open_corner[q.corner] = 0;
    }
    i = j;
  }

  // Breadth-first search per patch; flip[f] says whether face f must be reversed.
  std::vector<int> patch(static_cast<size_t>(nf), -1);
  std::vector<char> flip(static_cast<size_t>(nf), 0);
  std::vector<int> queue;
  queue.reserve(static_cast<size_t>(nf));
  std::vector<char> closed;
  for (int seed = 0; seed < nf; ++seed) {
    if (patch[seed] >= 0) continue;
    const int id = out.patches++;
    bool is_closed = true;
    patch[seed] = id;
    queue.clear();
    queue.push_back(seed);
    for (size_t head = 0; head < queue.size(); ++head) {
      const int f = queue[head];
      for (int c = 0; c < 3; ++c) {
        if (open_corner[3 * f + c]) is_closed = false;
        const int g = neighbour[3 * f + c];
        if (g < 0) continue;
        const char want = static_cast<char>(flip[f] ^ same_way[3 * f + c]);
        if (patch[g] < 0) {
          patch[g] = id;
          flip[g] = want;
          queue.push_back(g);
        } else if (flip[g] != want && f < g) {
          ++out.conflicting_edges;  // counted once, from the lower face id
        }
      }
    }
    closed.push_back(is_closed ? 1 : 0);
    if (is_closed) ++out.closed_patches;
  }
  for (int f = 0; f < nf; ++f) {
    if (flip[f]) std::swap(out.faces(f, 1), out.faces(f, 2));
  }

  if (options.outward && nf > 0) {
    const int np = out.patches;
    // Signed volume about a per-patch reference point (translation-invariant when closed).
    std::vector<Eigen::Vector3d> ref(np, Eigen::Vector3d::Zero());
    std::vector<double> weight(np, 0.0);
    for (int f = 0; f < nf; ++f) {
      for (int c = 0; c < 3; ++c) ref[patch[f]] += vertices.row(out.faces(f, c)).transpose();
      weight[patch[f]] += 3.0;
    }
    for (int p = 0; p < np; ++p) ref[p] /= weight[p];
    std::vector<double> volume(np, 0.0);
    std::vector<Eigen::Vector3d> lo(np, Eigen::Vector3d::Constant(INFINITY));
    std::vector<Eigen::Vector3d> hi(np, Eigen::Vector3d::Constant(-INFINITY));
    std::vector<long long> patch_faces(np, 0);
    for (int f = 0; f < nf; ++f) {
      const int p = patch[f];
      const Eigen::Vector3d a = vertices.row(out.faces(f, 0)).transpose() - ref[p];
      const Eigen::Vector3d b = vertices.row(out.faces(f, 1)).transpose() - ref[p];
      const Eigen::Vector3d c = vertices.row(out.faces(f, 2)).transpose() - ref[p];
      volume[p] += a.dot(b.cross(c)) / 6.0;
      lo[p] = lo[p].cwiseMin(a + ref[p]).cwiseMin(b + ref[p]).cwiseMin(c + ref[p]);
      hi[p] = hi[p].cwiseMax(a + ref[p]).cwiseMax(b + ref[p]).cwiseMax(c + ref[p]);
      ++patch_faces[p];
    }
    std::vector<char> reverse(np, 0);
    for (int p = 0; p < np; ++p) reverse[p] = volume[p] < 0.0 ? 1 : 0;

    if (options.detect_cavities && out.closed_patches > 1) {
      // Candidate pairs: closed P whose box lies inside closed Q's box.
      std::vector<std::pair<int, int>> pairs;
      long long work = 0;
      for (int p = 0; p < np; ++p) {
        if (!closed[p]) continue;
        for (int q = 0; q < np; ++q) {
          if (q == p || !closed[q]) continue;
          if ((lo[p].array() >= lo[q].array()).all() && (hi[p].array() <= hi[q].array()).all()) {
            pairs.emplace_back(p, q);
            work += patch_faces[q];
          }
        }
      }
      if (work > options.max_cavity_work) {
        out.cavity_detection_skipped = true;
      } else if (!pairs.empty()) {
        std::vector<int> first_face(np, -1);
        std::vector<std::vector<int>> faces_of(np);
        for (int f = 0; f < nf; ++f) {
          if (first_face[patch[f]] < 0) first_face[patch[f]] = f;
          faces_of[patch[f]].push_back(f);
        }
        std::vector<int> depth(np, 0);
        for (const auto& [p, q] : pairs) {
          const int f0 = first_face[p];
          const Eigen::Vector3d probe = (vertices.row(out.faces(f0, 0)) + vertices.row(out.faces(f0, 1)) +
                                         vertices.row(out.faces(f0, 2))).transpose() / 3.0;
          double omega = 0.0;
          for (int f : faces_of[q]) {
            omega += solid_angle(probe, vertices.row(out.faces(f, 0)).transpose(),
                                 vertices.row(out.faces(f, 1)).transpose(),
                                 vertices.row(out.faces(f, 2)).transpose());
          }
          if (std::abs(omega) > 2.0 * kPi) ++depth[p];  // |winding number| > 1/2: inside q
        }
        for (int p = 0; p < np; ++p) {
          if (closed[p] && depth[p] % 2 == 1) {
            reverse[p] = !reverse[p];
            ++out.cavity_patches;
          }
        }
      }
    }
    for (int f = 0; f < nf; ++f) {
      if (reverse[patch[f]]) {
        std::swap(out.faces(f, 1), out.faces(f, 2));
        flip[f] = !flip[f];
      }
    }
  }
  for (int f = 0; f < nf; ++f) out.flipped_faces += flip[f];
  return out;
}

}  // namespace gbc
