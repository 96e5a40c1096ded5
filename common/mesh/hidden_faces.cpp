#include "mesh/hidden_faces.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "mesh/box_tree.h"
#include "mesh/mesh_topology.h"
#include "mesh/triangle_box_tree.h"

namespace gbc {

namespace {

// Ray crossings against a TriangleBoxTree of some of the mesh's triangles.
class RayTree {
 public:
  RayTree(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
          std::vector<int> ids)
      : vertices_(vertices), faces_(faces), tree_(vertices, faces, std::move(ids)) {}

  Eigen::Vector3d centroid(int f) const {
    return (vertices_.row(faces_(f, 0)) + vertices_.row(faces_(f, 1)) + vertices_.row(faces_(f, 2))).transpose() /
           3.0;
  }

  // Calls hit(face) for every triangle the ray origin + t dir, t > 0, crosses.
  template <class Hit>
  void crossings(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, Hit&& hit) const {
    const std::vector<TriangleBoxTree::Node>& nodes = tree_.nodes();
    if (nodes.empty()) return;
    const Eigen::Vector3d inv = dir.cwiseInverse();
    int stack[128];  // the median split keeps the depth near log2(#F)
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const TriangleBoxTree::Node& node = nodes[static_cast<size_t>(stack[--top])];
      if (!box_hit(node, origin, inv)) continue;
      if (node.left < 0) {
        for (int k = node.first; k < node.first + node.count; ++k) {
          const int f = tree_.face(k);
          if (triangle_hit(f, origin, dir)) hit(f);
        }
        continue;
      }
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }

 private:
  static bool box_hit(const TriangleBoxTree::Node& n, const Eigen::Vector3d& o, const Eigen::Vector3d& inv) {
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      double near = (n.lo(a) - o(a)) * inv(a), far = (n.hi(a) - o(a)) * inv(a);
      if (near > far) std::swap(near, far);
      t0 = std::max(t0, near);
      t1 = std::min(t1, far);
      if (t0 > t1) return false;
    }
    return true;
  }

  // Moller-Trumbore; a crossing strictly beyond the origin.
  bool triangle_hit(int f, const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    const Eigen::Vector3d a = vertices_.row(faces_(f, 0)).transpose();
    const Eigen::Vector3d e1 = vertices_.row(faces_(f, 1)).transpose() - a;
    const Eigen::Vector3d e2 = vertices_.row(faces_(f, 2)).transpose() - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    const double scale = e1.norm() * e2.norm();
    if (!(std::abs(det) > 1e-12 * scale)) return false;  // parallel to the triangle
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) / det;
    if (u < 0.0 || u > 1.0) return false;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) return false;
    return e2.dot(q) / det > 1e-12 * std::sqrt(scale);
  }

  const Eigen::Ref<const Eigen::MatrixXd> vertices_;
  const Eigen::Ref<const Eigen::MatrixXi> faces_;
  TriangleBoxTree tree_;
};

// The other closed components whose bounding box holds a point, found through a BoxTree of
// the boxes (about log2(#boxes) checks, not one per component: an assembly of many small bodies).
class ComponentBoxes {
 public:
  // Item k is component ids[k], its box the rows k of lo and hi.
  ComponentBoxes(std::vector<int> ids, Eigen::MatrixXd lo, Eigen::MatrixXd hi)
      : ids_(std::move(ids)), lo_(std::move(lo)), hi_(std::move(hi)), tree_(lo_, hi_, 0.5 * (lo_ + hi_)) {}

  // True when a closed component other than `own` has a box that holds c strictly.
  bool any_other_holds(const Eigen::Vector3d& c, int own) const {
    const std::vector<BoxTree::Node>& nodes = tree_.nodes();
    if (nodes.empty()) return false;
    int stack[128];  // median split: depth about log2(#boxes)
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const BoxTree::Node& n = nodes[static_cast<size_t>(stack[--top])];
      if (!holds(n.lo, n.hi, c)) continue;
      if (n.left < 0) {
        for (int k = n.first; k < n.first + n.count; ++k) {
          const int i = tree_.item(k);
          if (ids_[static_cast<size_t>(i)] != own && holds(lo_.row(i).transpose(), hi_.row(i).transpose(), c)) return true;
        }
        continue;
      }
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
    return false;
  }

 private:
  static bool holds(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& c) {
    return (c.array() > lo.array()).all() && (c.array() < hi.array()).all();
  }
  std::vector<int> ids_;    // the closed components, by item
  Eigen::MatrixXd lo_, hi_;  // their boxes, by item
  BoxTree tree_;
};

// The whole test; faces only when test_faces, vertices only those in query (every one when null).
// Points on faces to test besides (or instead of) the vertices: their flags go to `hidden`.
struct PointQuery {
  const Eigen::Ref<const Eigen::MatrixXd>* points = nullptr;
  const std::vector<int>* faces = nullptr;
  std::vector<bool>* hidden = nullptr;
};

HiddenFaces run_hidden(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                       const HiddenFacesOptions& options, bool test_faces, const std::vector<int>* query,
                       const PointQuery* point_query = nullptr) {
  if (options.rays < 1 || options.rays % 2 == 0) {
    throw std::invalid_argument("hidden_faces: rays must be odd and >= 1, got " + std::to_string(options.rays));
  }
  if (vertices.cols() != 3 || faces.cols() != 3) {
    throw std::invalid_argument("hidden_faces: expected #V x 3 vertices and #F x 3 faces, got " +
                                std::to_string(vertices.rows()) + " x " + std::to_string(vertices.cols()) + " and " +
                                std::to_string(faces.rows()) + " x " + std::to_string(faces.cols()));
  }
  if (faces.size() > 0 && (faces.minCoeff() < 0 || faces.maxCoeff() >= vertices.rows())) {
    throw std::invalid_argument("hidden_faces: a face index is outside [0, " + std::to_string(vertices.rows()) + ")");
  }
  const int nf = static_cast<int>(faces.rows());
  HiddenFaces out;
  out.hidden.assign(static_cast<size_t>(nf), false);
  out.hidden_vertex.assign(static_cast<size_t>(vertices.rows()), false);

  // Components and which of them enclose a volume.
  if (point_query) point_query->hidden->assign(point_query->faces->size(), false);
  const MeshTopology topology = analyze_topology(faces, static_cast<int>(vertices.rows()));
  out.components = topology.components;
  if (out.components < 2) return out;
  const Eigen::VectorXi& face_component = topology.face_component;
  const std::vector<bool>& closed = topology.component_closed;
  out.closed_components = static_cast<int>(std::count(closed.begin(), closed.end(), true));
  if (out.closed_components == 0) return out;

  // Bounding boxes of the closed components (row k: component closed_ids[k]); the ray tree
  // holds their faces.
  std::vector<int> item_of(static_cast<size_t>(out.components), -1), closed_ids;
  for (int b = 0; b < out.components; ++b) {
    if (!closed[static_cast<size_t>(b)]) continue;
    item_of[static_cast<size_t>(b)] = static_cast<int>(closed_ids.size());
    closed_ids.push_back(b);
  }
  Eigen::MatrixXd lo = Eigen::MatrixXd::Constant(out.closed_components, 3, std::numeric_limits<double>::infinity());
  Eigen::MatrixXd hi = -lo;
  std::vector<int> container_faces;
  for (int f = 0; f < nf; ++f) {
    const int k = item_of[static_cast<size_t>(face_component(f))];
    if (k < 0) continue;
    container_faces.push_back(f);
    for (int c = 0; c < 3; ++c) {
      lo.row(k) = lo.row(k).cwiseMin(vertices.row(faces(f, c)));
      hi.row(k) = hi.row(k).cwiseMax(vertices.row(faces(f, c)));
    }
  }
  const RayTree tree(vertices, faces, std::move(container_faces));
  const ComponentBoxes boxes(std::move(closed_ids), std::move(lo), std::move(hi));
  // Fixed generic directions (no axis, no symmetry of a CAD model's grid).
  const Eigen::Vector3d directions[] = {Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized(),
                                        Eigen::Vector3d(-0.8112, 0.3821, 0.4425).normalized(),
                                        Eigen::Vector3d(0.2231, -0.9042, 0.3643).normalized(),
                                        Eigen::Vector3d(0.4409, 0.2873, -0.8503).normalized(),
                                        Eigen::Vector3d(-0.3311, -0.6127, -0.7177).normalized()};
  const int directions_count = static_cast<int>(sizeof directions / sizeof directions[0]);
  std::vector<int> parity(static_cast<size_t>(out.components), 0);
  std::vector<int> touched;
  // Whether point c of component `own` lies inside another closed component (ray parity, majority).
  auto inside_other = [&](const Eigen::Vector3d& c, int own) {
    if (!boxes.any_other_holds(c, own)) return false;
    int inside_votes = 0, outside_votes = 0;
    const int majority = options.rays / 2 + 1;
    for (int r = 0; r < options.rays && inside_votes < majority && outside_votes < majority; ++r) {
      touched.clear();
      tree.crossings(c, directions[r % directions_count], [&](int g) {
        const int b = face_component(g);
        if (b == own) return;
        if (parity[static_cast<size_t>(b)]++ == 0) touched.push_back(b);
      });
      bool inside = false;
      for (int b : touched) {
        inside = inside || parity[static_cast<size_t>(b)] % 2 == 1;
        parity[static_cast<size_t>(b)] = 0;
      }
      ++(inside ? inside_votes : outside_votes);
    }
    return inside_votes >= majority;
  };
  for (int f = 0; f < nf && test_faces; ++f) {
    if (!inside_other(tree.centroid(f), face_component(f))) continue;
    out.hidden[static_cast<size_t>(f)] = true;
    ++out.hidden_count;
    const Eigen::Vector3d a = vertices.row(faces(f, 0)).transpose();
    const Eigen::Vector3d ab = vertices.row(faces(f, 1)).transpose() - a;
    const Eigen::Vector3d ac = vertices.row(faces(f, 2)).transpose() - a;
    out.hidden_area += 0.5 * ab.cross(ac).norm();
  }
  std::vector<int> vertex_component(static_cast<size_t>(vertices.rows()), -1);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) vertex_component[static_cast<size_t>(faces(f, k))] = face_component(f);
  }
  auto test_vertex = [&](int v) {
    const int own = vertex_component[static_cast<size_t>(v)];
    if (own >= 0 && !out.hidden_vertex[static_cast<size_t>(v)] && inside_other(vertices.row(v).transpose(), own)) {
      out.hidden_vertex[static_cast<size_t>(v)] = true;
      ++out.hidden_vertex_count;
    }
  };
  if (point_query) {
    for (std::size_t i = 0; i < point_query->faces->size(); ++i) {
      const Eigen::Vector3d p = point_query->points->row(static_cast<Eigen::Index>(i)).transpose();
      (*point_query->hidden)[i] = inside_other(p, face_component((*point_query->faces)[i]));
    }
    return out;
  }
  if (query) {
    for (int v : *query) test_vertex(v);
  } else {
    for (int v = 0; v < static_cast<int>(vertices.rows()); ++v) test_vertex(v);
  }
  return out;
}

}  // namespace

HiddenFaces hidden_faces(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                         const Eigen::Ref<const Eigen::MatrixXi>& faces, const HiddenFacesOptions& options) {
  return run_hidden(vertices, faces, options, true, nullptr);
}

std::vector<bool> hidden_vertices(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                  const Eigen::Ref<const Eigen::MatrixXi>& faces, const std::vector<int>& query,
                                  const HiddenFacesOptions& options) {
  for (int v : query) {
    if (v < 0 || v >= vertices.rows()) {
      throw std::invalid_argument("hidden_vertices: query vertex " + std::to_string(v) + " is outside [0, " +
                                  std::to_string(vertices.rows()) + ")");
    }
  }
  const HiddenFaces h = run_hidden(vertices, faces, options, false, &query);
  std::vector<bool> out(query.size());
  for (size_t i = 0; i < query.size(); ++i) out[i] = h.hidden_vertex[static_cast<size_t>(query[i])];
  return out;
}

std::vector<bool> hidden_points(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                const Eigen::Ref<const Eigen::MatrixXi>& faces, const Eigen::Ref<const Eigen::MatrixXd>& points,
                                const std::vector<int>& point_faces, const HiddenFacesOptions& options) {
  if (points.cols() != 3 || points.rows() != static_cast<Eigen::Index>(point_faces.size())) {
    throw std::invalid_argument("hidden_points: expected #P x 3 points and #P faces, got " + std::to_string(points.rows()) +
                                " x " + std::to_string(points.cols()) + " and " + std::to_string(point_faces.size()));
  }
  for (int f : point_faces) {
    if (f < 0 || f >= faces.rows()) {
      throw std::invalid_argument("hidden_points: face " + std::to_string(f) + " is outside [0, " +
                                  std::to_string(faces.rows()) + ")");
    }
  }
  std::vector<bool> hidden;
  const PointQuery query{&points, &point_faces, &hidden};
  const std::vector<int> no_vertices;
  run_hidden(vertices, faces, options, false, &no_vertices, &query);
  return hidden;
}

}  // namespace gbc
