#pragma once

#include "superquadric/superquadric.h"

namespace gbc {

/// Parameter errors of a fitted superquadric against the truth, taken over the equivalent
/// representations of the fit (below), so that a correct fit written differently scores 0.
/// Pose and alpha are not compared (they are representation-dependent); the Chamfer distance
/// judges placement.
struct SuperquadricParameterError {
  double size = 0.0;        ///< max_i |a_i - a_i*| / a_i*, relative
  double e1 = 0.0;          ///< |e1 - e1*|
  double e2 = 0.0;          ///< |e2 - e2*|
  double taper = 0.0;       ///< max(|kx - kx*|, |ky - ky*|)
  double bend_angle = 0.0;  ///< |gamma - gamma*|, rad (Superquadric::bend_angle)
};

/// The representations tried for `fit`: x <-> y swapped (a1 <-> a2, kx <-> ky); z flipped
/// ((kx, ky) -> -(kx, ky)); the e2-dual (e2 -> 2 - e2, a1 = a2 -> mean x 2^((1 - e2)/2); an
/// approximate equivalence, Liu et al. CVPR 2022); and, when both are undeformed and the truth has
/// |e1 - e2| <= 0.1 (all three axes alike), the cyclic relabelling of the axes. The one kept
/// minimises max(size / 0.01, |de1| / 0.02, |de2| / 0.02, taper / 0.02, bend / 0.02), the
/// acceptance thresholds of issue 4.
SuperquadricParameterError superquadric_parameter_error(const Superquadric& truth,
                                                        const Superquadric& fit);

}  // namespace gbc
