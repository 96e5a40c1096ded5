#pragma once

#include <Eigen/Core>
#include <vector>

#include "classify/handle_classifier.h"
#include "gbc/HandleChoice.h"
#include "gbc/PartModels.h"
#include "superquadric/superquadric.h"
#include "superquadric/superquadric_fit_result.h"

namespace gbc::dds {

/// Euler angles z-y-z (phi about z, theta about the new y, psi about the new z; Solina & Bajcsy)
/// of a rotation, theta in [0, pi]; at theta = 0 or pi psi is 0.
/// @param rotation proper orthonormal 3 x 3.
Eigen::Vector3d euler_zyz(const Eigen::Matrix3d& rotation);

/// R = Rz(phi) Ry(theta) Rz(psi).
Eigen::Matrix3d rotation_from_euler_zyz(double phi, double theta, double psi);

/// The wire form of one part's fit.
gbc::msg::PartModel to_part_model(const SuperquadricFitResult& fit, int part_id);

/// The superquadric a PartModel carries.
/// @throws std::invalid_argument when its parameters break Superquadric's invariants.
Superquadric superquadric_from(const gbc::msg::SuperquadricParameters& parameters);

/// The classifier's choice on the wire: handle, per-part scores and tournament wins, the model
/// version and the parts themselves. Identity fields and the trace are the caller's; status OK.
void fill_handle_choice(const HandleChoice& choice, const std::vector<gbc::msg::PartModel>& parts,
                        gbc::msg::HandleChoice& out);

}  // namespace gbc::dds
