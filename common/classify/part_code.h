#pragma once

#include <Eigen/Core>
#include <vector>

#include "superquadric/superquadric.h"

namespace gbc {

/// Numbers per part in the classifier's code (thesis 3.6.1).
constexpr int kPartCodeSize = 8;
/// Inputs of the pair classifier: the codes of two parts, first part first (thesis 3.6.3).
constexpr int kPairCodeSize = 2 * kPartCodeSize;

/// The code of one part: (e1, e2, a1, a2, a3, kx, ky, gamma), sizes dimensionless.
using PartCode = Eigen::Matrix<double, kPartCodeSize, 1>;
/// The code of an ordered pair: (code of the first part, code of the second).
using PairCode = Eigen::Matrix<double, kPairCodeSize, 1>;

/// Indices of the fields of a PartCode.
enum PartCodeField { kCodeE1 = 0, kCodeE2, kCodeA1, kCodeA2, kCodeA3, kCodeKx, kCodeKy, kCodeGamma };

/// Codes the parts of one object by the 8 numbers of thesis 3.6.1: e1, e2, a1, a2, a3, kx, ky
/// and the bending angle gamma = k a3 (Superquadric::bend_angle). Pose (6 numbers) is left
/// out, so the code is invariant to rigid motions; the sizes are divided by the largest size
/// (a_i) over all parts of the object, so it is invariant to scale.
///
/// The fitter's parametrisation is not unique, and the code removes the ambiguities a rigid
/// motion of the frame would otherwise expose:
///  - e2 > 1 is the e2-dual of a square turned 45 degrees (Liu et al., CVPR 2022):
///    e2 -> 2 - e2, a1 and a2 scaled by 2^((1 - e2) / 2) (the fitter's own switching rule);
///  - the local x and y axes are interchangeable: a1 >= a2, kx and ky swapped with them;
///  - turning the part end over (z -> -z) flips the tapering sign: |kx|, |ky|;
///  - a rigid cuboid or ellipsoid (classify_shape) has no distinguished z axis: z becomes its
///    odd size, as on a body of revolution - the longest when the part is elongated (sorted
///    sizes s0 >= s1 >= s2 with s0 s2 >= s1^2), else the shortest - and a1 >= a2; its (small)
///    tapering is kept when z stays the fitted z, else set to 0. So an untapered bowl or handle
///    codes like its slightly tapered twin, whose z the fitter puts on the symmetry axis.
///
/// @param parts  the object's superquadrics (at least one), any frame and unit.
/// @return 8 x S codes, column i for parts[i]: e1, e2 in [0.1, 1.9] / [0.1, 1]; sizes in
///         (0, 1] (the largest of them over the object is 1); |kx|, |ky| in [0, 1]; gamma, rad.
/// @throws std::invalid_argument if parts is empty.
Eigen::MatrixXd code_parts(const std::vector<Superquadric>& parts);

/// The 16 inputs of the pair classifier: the code of `first` above the code of `second`.
PairCode pair_code(const Eigen::Ref<const PartCode>& first, const Eigen::Ref<const PartCode>& second);

}  // namespace gbc
