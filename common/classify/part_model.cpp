#include "classify/part_model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "superquadric/superquadric_shape.h"

namespace gbc {

Eigen::MatrixXd sample_triangles(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                 const Eigen::Ref<const Eigen::MatrixXi>& faces, const std::vector<int>& face_ids,
                                 int count, std::uint32_t seed) {
  std::vector<double> cumulative;
  cumulative.reserve(face_ids.size());
  double total = 0.0;
  for (int f : face_ids) {
    if (f < 0 || f >= faces.rows()) {
      throw std::invalid_argument("sample_triangles: face " + std::to_string(f) + " outside [0, " +
                                  std::to_string(faces.rows()) + ")");
    }
    for (int k = 0; k < 3; ++k) {
      if (faces(f, k) < 0 || faces(f, k) >= vertices.rows()) {
        throw std::invalid_argument("sample_triangles: face " + std::to_string(f) + " has vertex " +
                                    std::to_string(faces(f, k)) + " outside [0, " + std::to_string(vertices.rows()) +
                                    ")");
      }
    }
    const Eigen::Vector3d a = vertices.row(faces(f, 0)), b = vertices.row(faces(f, 1)), c = vertices.row(faces(f, 2));
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative.push_back(total);
  }
  if (count <= 0 || !(total > 0.0)) return Eigen::MatrixXd(0, 3);
  // Own uniform deviates from std::mt19937 (whose sequence the standard fixes): portable.
  std::mt19937 rng(seed);
  auto uniform = [&rng]() { return static_cast<double>(rng()) / 4294967296.0; };
  Eigen::MatrixXd points(count, 3);
  for (int i = 0; i < count; ++i) {
    const double u = uniform() * total;
    const size_t k = std::min(static_cast<size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), u) -
                                                  cumulative.begin()),
                              face_ids.size() - 1);
    const int f = face_ids[k];
    const Eigen::Vector3d a = vertices.row(faces(f, 0)), b = vertices.row(faces(f, 1)), c = vertices.row(faces(f, 2));
    // Uniform in the triangle: sqrt of the first deviate (Osada et al. 2002).
    const double r1 = std::sqrt(uniform()), r2 = uniform();
    points.row(i) = ((1.0 - r1) * a + r1 * (1.0 - r2) * b + r1 * r2 * c).transpose();
  }
  return points;
}

namespace {

// The box [lo, hi] of the points in the superquadric's canonical frame (points it cannot map
// skipped; lo > hi when none is left).
void canonical_extent(const Superquadric& superquadric, const Eigen::Ref<const Eigen::MatrixXd>& points,
                      Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Vector3d c = superquadric.world_to_canonical(points.row(i).transpose());
    if (!c.allFinite()) continue;
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
}

}  // namespace

Superquadric bound_to_points(const Superquadric& superquadric, const Eigen::Ref<const Eigen::MatrixXd>& points,
                             double size_bound, double open_end_factor) {
  if (points.rows() < 1 || points.cols() != 3 || !(size_bound > 0.0)) {
    throw std::invalid_argument("bound_to_points: need n x 3 points (n >= 1) and size_bound > 0, got " +
                                std::to_string(points.rows()) + " x " + std::to_string(points.cols()) +
                                ", size_bound " + std::to_string(size_bound));
  }
  Eigen::Vector3d lo, hi;
  canonical_extent(superquadric, points, lo, hi);
  if (!(hi.array() >= lo.array()).all()) return superquadric;  // no usable point
  SuperquadricParameters p = superquadric.parameters();
  // A half-range of zero (coplanar points along that axis) still leaves a positive size.
  const Eigen::Vector3d half = (0.5 * (hi - lo)).cwiseMax(1e-6 * p.size.maxCoeff());
  if (open_end_factor > 0.0 && p.size.z() > open_end_factor * half.z()) p.e1 = 0.1;
  p.size = p.size.cwiseMin(size_bound * half);
  return Superquadric(p);
}

CutEnds find_cut_ends(const Superquadric& superquadric, const Eigen::Ref<const Eigen::MatrixXd>& points,
                      const std::vector<Eigen::MatrixXd>& loops) {
  constexpr double kEndFraction = 0.5;          // a loop centred beyond this share of the half-range is at an end
  constexpr double kMaxGap = 2.0 * M_PI / 3.0;  // a ring around the axis leaves no larger gap
  CutEnds ends;
  if (points.cols() != 3) return ends;
  // The part's extent in the canonical frame: a fit whose surface runs far beyond the points
  // (an open tube) may be centred anywhere along it.
  Eigen::Vector3d lo, hi;
  canonical_extent(superquadric, points, lo, hi);
  if (!((hi - lo).array() > 0.0).all()) return ends;
  const Eigen::Vector3d mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  for (const Eigen::MatrixXd& loop : loops) {
    if (loop.rows() < 3 || loop.cols() != 3) continue;
    std::vector<Eigen::Vector3d> c;
    for (Eigen::Index i = 0; i < loop.rows(); ++i) {
      const Eigen::Vector3d q = superquadric.world_to_canonical(loop.row(i).transpose());
      if (q.allFinite()) c.push_back((q - mid).cwiseQuotient(half));
    }
    if (c.size() < 3) continue;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& q : c) centroid += q;
    centroid /= static_cast<double>(c.size());
    for (int axis = 0; axis < 3; ++axis) {
      if (std::abs(centroid(axis)) < kEndFraction) continue;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::vector<double> angles;
      for (const auto& q : c) angles.push_back(std::atan2(q(v), q(u)));
      std::sort(angles.begin(), angles.end());
      double gap = angles.front() + 2.0 * M_PI - angles.back();
      for (size_t k = 1; k < angles.size(); ++k) gap = std::max(gap, angles[k] - angles[k - 1]);
      if (gap > kMaxGap) continue;
      (centroid(axis) > 0.0 ? ends.plus : ends.minus)[static_cast<size_t>(axis)] = true;
    }
  }
  return ends;
}

namespace {

// The same rigid superquadric with its canonical axis `axis` (0 or 1) as z: a proper rotation
// of the local frame (x, y, z) -> (y, z, x) or (z, x, y) with the sizes following, and e1, e2
// exchanged. Exact for e1 = e2. Otherwise the part is long along `axis` (that is why it is
// turned: cut at both of its ends), and across it the section is the old e1's (the other
// in-plane axis meets old z through e1) while its ends are the old e2's: a stem fitted along x
// as e1 = 1, e2 = 0.1 (round across, flat ends) is e1 = 0.1, e2 = 1 along z, not a square bar.
Superquadric with_axis_as_z(const Superquadric& sq, int axis) {
  SuperquadricParameters p = sq.parameters();
  const Eigen::Matrix3d r = p.rotation;
  const Eigen::Vector3d s = p.size;
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // new x, y: a cyclic order keeps det +1
  p.rotation.col(0) = r.col(u);
  p.rotation.col(1) = r.col(v);
  p.rotation.col(2) = r.col(axis);
  p.size = Eigen::Vector3d(s(u), s(v), s(axis));
  std::swap(p.e1, p.e2);
  return Superquadric(p);
}

// The connected runs of a part's border vertices (edges of the part's faces joining two of
// them). `parent` is #V scratch, all -1 on entry and on return.
std::vector<std::vector<int>> border_loops(const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                           const std::vector<int>& part_faces, const std::vector<char>& on_border,
                                           std::vector<int>& parent) {
  auto up = [&parent](int x) -> int& { return parent[static_cast<size_t>(x)]; };
  auto root = [&up](int x) {
    while (up(x) != x) x = up(x) = up(up(x));  // path halving
    return x;
  };
  std::vector<int> members;  // the part's border vertices, once each
  for (int f : part_faces) {
    for (int k = 0; k < 3; ++k) {
      const int v = faces(f, k);
      if (on_border[static_cast<size_t>(v)] && up(v) < 0) {
        up(v) = v;
        members.push_back(v);
      }
    }
  }
  for (int f : part_faces) {
    for (int k = 0; k < 3; ++k) {
      const int v = faces(f, k), w = faces(f, (k + 1) % 3);
      if (up(v) >= 0 && up(w) >= 0) up(root(v)) = root(w);
    }
  }
  std::sort(members.begin(), members.end());
  std::map<int, std::vector<int>> runs;
  for (int v : members) runs[root(v)].push_back(v);
  for (int v : members) up(v) = -1;
  std::vector<std::vector<int>> loops;
  for (auto& [key, run] : runs) loops.push_back(std::move(run));
  return loops;
}

}  // namespace

std::vector<PartModel> model_mesh_parts(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                        const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                        const Eigen::Ref<const Eigen::VectorXi>& vertex_labels,
                                        const Eigen::Ref<const Eigen::VectorXi>& face_labels, int parts,
                                        const PartModelOptions& options, const SuperquadricFitOptions& fit) {
  if (vertices.cols() != 3 || faces.cols() != 3 || vertex_labels.size() != vertices.rows() ||
      face_labels.size() != faces.rows() || parts < 1) {
    throw std::invalid_argument("model_mesh_parts: need #V x 3 vertices, #F x 3 faces, #V vertex labels, #F face "
                                "labels and parts >= 1, got " +
                                std::to_string(vertices.rows()) + " x " + std::to_string(vertices.cols()) + ", " +
                                std::to_string(faces.rows()) + " x " + std::to_string(faces.cols()) + ", " +
                                std::to_string(vertex_labels.size()) + ", " + std::to_string(face_labels.size()) +
                                ", " + std::to_string(parts));
  }
  std::vector<std::vector<int>> part_vertices(static_cast<size_t>(parts)), part_faces(static_cast<size_t>(parts));
  auto check = [parts](int label, const char* what, Eigen::Index i) {
    if (label < 0 || label >= parts) {
      throw std::invalid_argument(std::string("model_mesh_parts: ") + what + " " + std::to_string(i) +
                                  " has label " + std::to_string(label) + " outside [0, " + std::to_string(parts) +
                                  ")");
    }
  };
  for (Eigen::Index i = 0; i < vertex_labels.size(); ++i) {
    check(vertex_labels(i), "vertex", i);
    part_vertices[static_cast<size_t>(vertex_labels(i))].push_back(static_cast<int>(i));
  }
  for (Eigen::Index i = 0; i < face_labels.size(); ++i) {
    check(face_labels(i), "face", i);
    part_faces[static_cast<size_t>(face_labels(i))].push_back(static_cast<int>(i));
  }
  // The vertices each part's faces share with another part's faces: its border.
  std::vector<int> first_label(static_cast<size_t>(vertices.rows()), -1);
  std::vector<char> shared(static_cast<size_t>(vertices.rows()), 0);
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = faces(f, k);
      if (v < 0 || v >= vertices.rows()) {
        throw std::invalid_argument("model_mesh_parts: face " + std::to_string(f) + " has vertex " + std::to_string(v) +
                                    " outside [0, " + std::to_string(vertices.rows()) + ")");
      }
      int& label = first_label[static_cast<size_t>(v)];
      if (label < 0) label = face_labels(f);
      else if (label != face_labels(f)) shared[static_cast<size_t>(v)] = 1;
    }
  }
  std::vector<int> loop_scratch(static_cast<size_t>(vertices.rows()), -1);
  std::vector<PartModel> models;
  for (int p = 0; p < parts; ++p) {
    Eigen::MatrixXd points =
        sample_triangles(vertices, faces, part_faces[static_cast<size_t>(p)], options.surface_samples,
                         options.seed * 2654435761u + static_cast<std::uint32_t>(p));
    if (points.rows() == 0) {
      const std::vector<int>& vs = part_vertices[static_cast<size_t>(p)];
      points.resize(static_cast<Eigen::Index>(vs.size()), 3);
      for (size_t k = 0; k < vs.size(); ++k) points.row(static_cast<Eigen::Index>(k)) = vertices.row(vs[k]);
    }
    PartModel m;
    m.points = static_cast<int>(points.rows());
    m.fit = fit_superquadric(points, fit);
    m.coded = m.fit.status == SuperquadricFitStatus::kOk && options.size_bound > 0.0 && points.rows() > 0
                  ? bound_to_points(m.fit.superquadric, points, options.size_bound, options.open_end_factor)
                  : m.fit.superquadric;
    std::vector<Eigen::MatrixXd> loops;
    for (const std::vector<int>& run : border_loops(faces, part_faces[static_cast<size_t>(p)], shared, loop_scratch)) {
      Eigen::MatrixXd loop(static_cast<Eigen::Index>(run.size()), 3);
      for (size_t k = 0; k < run.size(); ++k) loop.row(static_cast<Eigen::Index>(k)) = vertices.row(run[k]);
      loops.push_back(std::move(loop));
    }
    m.cut_ends = find_cut_ends(m.coded, points, loops);
    if (options.flat_when_cut_at_both_ends) {
      const SuperquadricShape shape = classify_shape(m.coded);
      const bool rigid = shape == SuperquadricShape::kEllipsoid || shape == SuperquadricShape::kCuboid;
      for (int axis = 0; axis < 2; ++axis) {
        if (!rigid || m.cut_ends.both(2) || !m.cut_ends.both(axis)) continue;
        m.coded = with_axis_as_z(m.coded, axis);
        m.cut_ends = find_cut_ends(m.coded, points, loops);
      }
      if (m.cut_ends.both(2)) {
        SuperquadricParameters flat = m.coded.parameters();
        flat.e1 = 0.1;
        m.coded = Superquadric(flat);
      }
    }
    models.push_back(std::move(m));
  }
  return models;
}

}  // namespace gbc
