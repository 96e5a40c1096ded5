#pragma once

#include <Eigen/Core>

#include "grasp/contact_wrenches.h"

namespace gbc {

/// Options of the classic convex-hull test.
struct HullForceClosureOptions {
  double rank_tolerance = 1e-9;  ///< singular values below this times the largest count as zero (rank check before qhull)
  double tolerance = 1e-9;       ///< force closure iff every facet is farther than tolerance * max |w_i| from the origin (strictly inside)
};

/// Verdict of the classic test.
enum class HullForceClosureStatus {
  kForceClosure,     ///< the origin is strictly inside the hull of the primitive wrenches
  kNotForceClosure,  ///< it is outside or on the boundary
  kRankDeficient,    ///< the wrenches span fewer than 6 dimensions: never force closure (hull is flat)
  kQhullError,       ///< qhull failed (precision); treated as not force closure, exit code kept
};

/// Result of hull_force_closure, with diagnostics.
struct HullForceClosureResult {
  HullForceClosureStatus status = HullForceClosureStatus::kRankDeficient;  ///< verdict
  bool force_closure = false;  ///< status == kForceClosure
  double quality = 0.0;        ///< Ferrari-Canny largest ball: min over facets of the origin's signed distance to the facet (> 0 iff inside), wrench units
  int rank = 0;                ///< numerical rank of the wrench matrix
  int facets = 0;              ///< hull facets
  int qhull_exit_code = 0;     ///< qh_new_qhull's return, 0 on success
};

/// Classic complete test (prop. 1; Miller et al.): is the origin strictly inside the convex
/// hull of the primitive wrenches? Uses reentrant qhull (libqhull_r) on a qhT owned by this call
/// (no global state, safe from several threads). The rank is checked first because qhull
/// rejects flat input (QH6154); precision errors become kQhullError, never an exception.
///
/// @param wrenches 6 x N primitive wrenches (N >= 7 for any chance of force closure).
/// @param options  tolerances.
HullForceClosureResult hull_force_closure(const Eigen::Ref<const WrenchMatrix>& wrenches,
                                          const HullForceClosureOptions& options = {});

}  // namespace gbc
