#include "mesh/mass_properties.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace gbc {
namespace {

// Unit axes of a symmetric second moment, largest eigenvalue first, made right-handed.
void principal_axes_of(const Eigen::Matrix3d& moment, double measure, MassProperties& out) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(moment);
  const Eigen::Vector3d values = solver.eigenvalues();  // ascending
  const Eigen::Matrix3d vectors = solver.eigenvectors();
  for (int i = 0; i < 3; ++i) {
    out.principal_axes.col(i) = vectors.col(2 - i);
    const double v = measure > 0.0 ? values(2 - i) / measure : 0.0;
    out.principal_extents(i) = std::sqrt(std::max(0.0, v));
  }
  if (out.principal_axes.determinant() < 0.0) out.principal_axes.col(2) *= -1.0;
}

}  // namespace

MassProperties compute_mass_properties(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                       const Eigen::Ref<const Eigen::MatrixXi>& faces) {
  MassProperties out;
  double volume = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();
  double area = 0.0;
  Eigen::Vector3d surface_first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d surface_second = Eigen::Matrix3d::Zero();

  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector3d a = vertices.row(faces(f, 0)).transpose();
    const Eigen::Vector3d b = vertices.row(faces(f, 1)).transpose();
    const Eigen::Vector3d c = vertices.row(faces(f, 2)).transpose();
    const Eigen::Vector3d sum = a + b + c;
    const Eigen::Matrix3d outer = a * a.transpose() + b * b.transpose() + c * c.transpose();

    // Signed tetrahedron (origin, a, b, c): V = det/6, int x dV = V (a+b+c)/4,
    // int x x^T dV = V/20 (sum v v^T + s s^T).
    const double det = a.dot(b.cross(c));
    volume += det / 6.0;
    first_moment += det / 24.0 * sum;
    second_moment += det / 120.0 * (outer + sum * sum.transpose());

    // Triangle: A, int x dA = A s/3, int x x^T dA = A/12 (sum v v^T + s s^T).
    const double tri_area = 0.5 * (b - a).cross(c - a).norm();
    area += tri_area;
    surface_first += tri_area / 3.0 * sum;
    surface_second += tri_area / 12.0 * (outer + sum * sum.transpose());
  }

  out.area = area;
  out.volume = volume;
  // A solid whose volume is tiny against its area^(3/2) (an open or flat mesh) has no
  // trustworthy volume moments: fall back to the surface.
  const bool solid = area > 0.0 && std::abs(volume) > 1e-9 * std::pow(area, 1.5);
  if (solid) {
    out.centroid = first_moment / volume;
    // An inward-wound mesh has all moments negated; the axes are the same.
    const double orientation = volume < 0.0 ? -1.0 : 1.0;
    out.covariance =
        orientation * (second_moment - volume * out.centroid * out.centroid.transpose());
    principal_axes_of(out.covariance, orientation * volume, out);
  } else if (area > 0.0) {
    out.centroid = surface_first / area;
    out.covariance = surface_second - area * out.centroid * out.centroid.transpose();
    principal_axes_of(out.covariance, area, out);
  }
  return out;
}

}  // namespace gbc
