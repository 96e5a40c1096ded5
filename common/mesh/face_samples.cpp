#include "mesh/face_samples.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gbc {

FaceSamples sample_faces(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                         const std::vector<int>& face_ids, double spacing) {
  if (vertices.cols() != 3 || faces.cols() != 3) {
    std::ostringstream os;
    os << "sample_faces: expected #V x 3 vertices and #F x 3 faces, got " << vertices.rows() << " x " << vertices.cols()
       << " and " << faces.rows() << " x " << faces.cols();
    throw std::invalid_argument(os.str());
  }
  if (!(spacing > 0.0) || !std::isfinite(spacing)) {
    std::ostringstream os;
    os << "sample_faces: spacing must be > 0 and finite, got " << spacing;
    throw std::invalid_argument(os.str());
  }
  // R2 sequence: the plastic number's powers give the most even 2-D low-discrepancy steps.
  const double plastic = 1.32471795724474602596;
  const double step_u = 1.0 / plastic, step_v = 1.0 / (plastic * plastic);
  std::vector<Eigen::Vector3d> points, normals;
  FaceSamples out;
  for (const int f : face_ids) {
    if (f < 0 || f >= faces.rows()) {
      throw std::invalid_argument("sample_faces: face " + std::to_string(f) + " is outside [0, " +
                                  std::to_string(faces.rows()) + ")");
    }
    int corner[3];
    for (int k = 0; k < 3; ++k) {
      corner[k] = faces(f, k);
      if (corner[k] < 0 || corner[k] >= vertices.rows()) {
        throw std::invalid_argument("sample_faces: face " + std::to_string(f) + " has vertex " +
                                    std::to_string(corner[k]) + ", outside [0, " + std::to_string(vertices.rows()) + ")");
      }
    }
    const Eigen::Vector3d a = vertices.row(corner[0]).transpose();
    const Eigen::Vector3d ab = vertices.row(corner[1]).transpose() - a;
    const Eigen::Vector3d ac = vertices.row(corner[2]).transpose() - a;
    const Eigen::Vector3d cross = ab.cross(ac);
    const double area = 0.5 * cross.norm();
    if (!(area > 0.0)) continue;
    const long count = static_cast<long>(std::floor(area / (spacing * spacing)));
    const Eigen::Vector3d normal = cross.normalized();
    for (long k = 0; k < count; ++k) {
      double u = std::fmod(0.5 + static_cast<double>(k + 1) * step_u, 1.0);
      double v = std::fmod(0.5 + static_cast<double>(k + 1) * step_v, 1.0);
      if (u + v > 1.0) {  // fold the unit square's far half onto the triangle
        u = 1.0 - u;
        v = 1.0 - v;
      }
      points.push_back(a + u * ab + v * ac);
      normals.push_back(normal);
      out.faces.push_back(f);
    }
  }
  out.points.resize(static_cast<Eigen::Index>(points.size()), 3);
  out.normals.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) {
    out.points.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
    out.normals.row(static_cast<Eigen::Index>(i)) = normals[i].transpose();
  }
  return out;
}

}  // namespace gbc
