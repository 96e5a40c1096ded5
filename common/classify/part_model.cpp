#include "classify/part_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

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

Superquadric bound_to_points(const Superquadric& superquadric, const Eigen::Ref<const Eigen::MatrixXd>& points,
                             double size_bound, double open_end_factor) {
  if (points.rows() < 1 || points.cols() != 3 || !(size_bound > 0.0)) {
    throw std::invalid_argument("bound_to_points: need n x 3 points (n >= 1) and size_bound > 0, got " +
                                std::to_string(points.rows()) + " x " + std::to_string(points.cols()) +
                                ", size_bound " + std::to_string(size_bound));
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Vector3d c = superquadric.world_to_canonical(points.row(i).transpose());
    if (!c.allFinite()) continue;
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  if (!(hi.array() >= lo.array()).all()) return superquadric;  // no usable point
  SuperquadricParameters p = superquadric.parameters();
  // A half-range of zero (coplanar points along that axis) still leaves a positive size.
  const Eigen::Vector3d half = (0.5 * (hi - lo)).cwiseMax(1e-6 * p.size.maxCoeff());
  if (open_end_factor > 0.0 && p.size.z() > open_end_factor * half.z()) p.e1 = 0.1;
  p.size = p.size.cwiseMin(size_bound * half);
  return Superquadric(p);
}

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
    models.push_back(std::move(m));
  }
  return models;
}

}  // namespace gbc
