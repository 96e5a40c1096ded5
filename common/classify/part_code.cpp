#include "classify/part_code.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "superquadric/superquadric_shape.h"

namespace gbc {

namespace {

// The canonical code of one part before size normalisation (thesis 3.6.1; see the header).
PartCode raw_code(const Superquadric& part) {
  Eigen::Vector3d a = part.size();
  double e2 = part.e2();
  if (e2 > 1.0) {
    const double s = std::pow(2.0, (1.0 - e2) / 2.0);
    a.x() *= s;
    a.y() *= s;
    e2 = 2.0 - e2;
  }
  double kx = std::abs(part.kx());
  double ky = std::abs(part.ky());
  if (a.y() > a.x()) {
    std::swap(a.x(), a.y());
    std::swap(kx, ky);
  }
  const SuperquadricShape shape = classify_shape(part);
  if (shape == SuperquadricShape::kCuboid || shape == SuperquadricShape::kEllipsoid) {
    // No distinguished z axis: z becomes the odd one out of the three sizes, as on a body of
    // revolution, so that an untapered rigid bowl or handle reads like its tapered twin (whose
    // z the fitter puts on the symmetry axis): the longest size when the part is elongated
    // (s0 / s1 >= s1 / s2), the shortest when it is flat.
    std::array<double, 3> s{a.x(), a.y(), a.z()};
    std::sort(s.begin(), s.end(), std::greater<double>());
    const bool elongated = s[0] * s[2] >= s[1] * s[1];
    const Eigen::Vector3d canonical = elongated ? Eigen::Vector3d(s[1], s[2], s[0]) : Eigen::Vector3d(s[0], s[1], s[2]);
    if (canonical.z() != a.z()) kx = ky = 0.0;  // a taper along another axis has no place in the code
    a = canonical;
  }
  PartCode code;
  code << part.e1(), e2, a.x(), a.y(), a.z(), kx, ky, part.bend_angle();
  return code;
}

}  // namespace

Eigen::MatrixXd code_parts(const std::vector<Superquadric>& parts) {
  if (parts.empty()) throw std::invalid_argument("code_parts: an object needs at least one part, got none");
  Eigen::MatrixXd codes(kPartCodeSize, static_cast<Eigen::Index>(parts.size()));
  for (size_t i = 0; i < parts.size(); ++i) codes.col(static_cast<Eigen::Index>(i)) = raw_code(parts[i]);
  // Scale invariance: every size over the largest size of the whole object (thesis 3.6.1).
  const double largest = codes.block(kCodeA1, 0, 3, codes.cols()).maxCoeff();
  codes.block(kCodeA1, 0, 3, codes.cols()) /= largest;
  return codes;
}

PairCode pair_code(const Eigen::Ref<const PartCode>& first, const Eigen::Ref<const PartCode>& second) {
  PairCode code;
  code << first, second;
  return code;
}

}  // namespace gbc
