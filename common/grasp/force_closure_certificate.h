#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "grasp/contact.h"
#include "grasp/contact_wrenches.h"

namespace gbc {

/// Names one wrench of a grasp: edge `edge` of finger `finger`'s linearised cone, or its normal
/// wrench when edge == kNormalWrench (conventions in contact_wrenches.h).
struct WrenchId {
  static constexpr int kNormalWrench = -1;
  int finger = 0;  ///< index into the grasp's contacts
  int edge = 0;    ///< cone edge in [0, m), or kNormalWrench
};

/// Proof that a grasp is force closure (prop. 21): six wrenches B = [b_1..b_6] of rank 6 and a
/// seventh wrench gamma with gamma = B beta, beta strictly negative, so {gamma, b_1..b_6}
/// positively span R^6 (prop. 15). A receiver re-derives the seven wrenches from the contacts,
/// mu, m, the centre of mass and the torque scale, and re-checks without any hull.
struct ForceClosureCertificate {
  std::array<WrenchId, 6> basis{};       ///< the basis wrenches (from the first n-1 fingers)
  WrenchId gamma{};                      ///< the nth finger's wrench
  Wrench coefficients = Wrench::Zero();  ///< beta: gamma = B beta, every entry < 0
};

/// Tolerances of verify_certificate.
struct CertificateCheckOptions {
  double min_hadamard_ratio = 1e-9;  ///< |det B| / prod |b_i| must exceed this (rank 6, not ill-conditioned)
  double negativity = 1e-9;          ///< every beta_i < -negativity * max |beta_i|
  double coefficient_tolerance = 1e-6;  ///< |B beta_stored - gamma| <= this * |gamma| (the stored coefficients must prove it)
};

/// Result of verify_certificate.
struct CertificateCheck {
  bool valid = false;        ///< the certificate proves force closure of these contacts
  std::string reason;        ///< why not (empty when valid)
  double hadamard_ratio = 0.0;  ///< conditioning of B
  double max_coefficient = 0.0;  ///< largest recomputed beta_i (negative when valid)
  double residual = 0.0;     ///< |B beta_stored - gamma| / |gamma|
};

/// Re-checks a certificate from first principles in a few hundred flops: recomputes the 7
/// wrenches, checks the stored coefficients reproduce gamma (36 flops), that B has rank 6 (one
/// 6x6 LU) and that the freshly solved beta is strictly negative. Nothing about how the grasp was
/// found is trusted.
///
/// @param contacts       the grasp's contacts (metres, outward normals), as sent.
/// @param center_of_mass metres, same frame.
/// @param wrenches       mu, m and torque scale the grasp was planned with.
/// @param certificate    the claim.
/// @param options        tolerances.
/// @return valid or the reason it is not; malformed ids (finger or edge out of range, repeated
///         basis wrenches) are reported as invalid, not thrown.
/// @throws std::invalid_argument on invalid wrench options.
CertificateCheck verify_certificate(const std::vector<Contact>& contacts,
                                    const Eigen::Vector3d& center_of_mass,
                                    const WrenchOptions& wrenches,
                                    const ForceClosureCertificate& certificate,
                                    const CertificateCheckOptions& options = {});

}  // namespace gbc
