#include "grasp/force_closure_certificate.h"

#include <Eigen/LU>
#include <cmath>
#include <string>

namespace gbc {

namespace {

bool id_in_range(const WrenchId& id, int fingers, int edges) {
  return id.finger >= 0 && id.finger < fingers &&
         (id.edge == WrenchId::kNormalWrench || (id.edge >= 0 && id.edge < edges));
}

Wrench wrench_of(const WrenchId& id, const std::vector<Contact>& contacts,
                 const Eigen::Vector3d& c, const WrenchOptions& options) {
  const Contact& contact = contacts[static_cast<std::size_t>(id.finger)];
  if (id.edge == WrenchId::kNormalWrench) return normal_wrench(contact, c, options);
  return contact_wrenches(contact, c, options).col(id.edge);
}

std::string name(const WrenchId& id) {
  return "(finger " + std::to_string(id.finger) + ", edge " + std::to_string(id.edge) + ")";
}

}  // namespace

CertificateCheck verify_certificate(const std::vector<Contact>& contacts,
                                    const Eigen::Vector3d& center_of_mass,
                                    const WrenchOptions& wrenches,
                                    const ForceClosureCertificate& certificate,
                                    const CertificateCheckOptions& options) {
  check_wrench_options(wrenches);
  CertificateCheck check;
  const int fingers = static_cast<int>(contacts.size());
  if (!center_of_mass.allFinite()) {
    check.reason = "centre of mass is not finite";
    return check;
  }
  for (const WrenchId& id : certificate.basis) {
    if (!id_in_range(id, fingers, wrenches.edges)) {
      check.reason = "basis wrench " + name(id) + " is not a wrench of this grasp";
      return check;
    }
  }
  if (!id_in_range(certificate.gamma, fingers, wrenches.edges)) {
    check.reason = "gamma " + name(certificate.gamma) + " is not a wrench of this grasp";
    return check;
  }
  if (!certificate.coefficients.allFinite()) {
    check.reason = "coefficients are not finite";
    return check;
  }
  Eigen::Matrix<double, 6, 6> b;
  double norm_product = 1.0;
  for (int i = 0; i < 6; ++i) {
    b.col(i) = wrench_of(certificate.basis[static_cast<std::size_t>(i)], contacts, center_of_mass,
                         wrenches);
    norm_product *= b.col(i).norm();
  }
  const Wrench gamma = wrench_of(certificate.gamma, contacts, center_of_mass, wrenches);

  // 1. The stored coefficients reproduce gamma (36 flops).
  check.residual = (b * certificate.coefficients - gamma).norm() / gamma.norm();
  if (!(check.residual <= options.coefficient_tolerance)) {
    check.reason = "the coefficients do not reproduce gamma (relative residual " +
                   std::to_string(check.residual) + ")";
    return check;
  }
  // 2. B has rank 6 (well conditioned), so beta is unique (prop. 15 needs uniqueness).
  const Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu(b);
  check.hadamard_ratio = norm_product > 0.0 ? std::abs(lu.determinant()) / norm_product : 0.0;
  if (!(check.hadamard_ratio > options.min_hadamard_ratio)) {
    check.reason = "the basis is not of rank 6 (|det| / prod |b_i| = " +
                   std::to_string(check.hadamard_ratio) + ")";
    return check;
  }
  // 3. The unique beta is strictly negative.
  const Wrench beta = lu.solve(gamma);
  check.max_coefficient = beta.maxCoeff();
  const double scale = beta.cwiseAbs().maxCoeff();
  if (!(scale > 0.0 && beta.maxCoeff() < -options.negativity * scale)) {
    check.reason = "a coefficient is not strictly negative (max " +
                   std::to_string(check.max_coefficient) + ")";
    return check;
  }
  check.valid = true;
  return check;
}

}  // namespace gbc
