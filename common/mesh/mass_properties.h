#pragma once

#include <Eigen/Core>

namespace gbc {

/// Surface and solid integrals of a triangle mesh, at uniform unit density.
struct MassProperties {
  double area = 0.0;                                      ///< surface area, m^2
  double volume = 0.0;                                    ///< signed enclosed volume, m^3 (> 0 when outward-wound)
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();     ///< volume centroid (centre of mass), m
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();   ///< second central moment of the solid, m^5
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();  ///< columns: unit axes, largest spread first, right-handed
  Eigen::Vector3d principal_extents = Eigen::Vector3d::Zero();   ///< sqrt of covariance eigenvalues / volume, m (same order)
};

/// Area, volume, centroid and principal axes of the solid a closed triangle mesh bounds,
/// by summing signed tetrahedra against the origin (divergence theorem).
///
/// @param vertices #V x 3 positions, metres.
/// @param faces    #F x 3 zero-based indices, counter-clockwise seen from outside.
/// Results other than `area` are meaningful only for a closed, consistently wound mesh; when
/// the volume is (near) zero the centroid falls back to the area-weighted surface centroid and
/// the axes to those of the surface.
MassProperties compute_mass_properties(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                       const Eigen::Ref<const Eigen::MatrixXi>& faces);

}  // namespace gbc
