#pragma once

// Exact force-closure reference by linear programming (GLPK). Tests and benchmarks only: never
// linked into gbc_common (DESIGN.md: GLPK is a benchmark peer).

#include <Eigen/Core>

#include "grasp/contact_wrenches.h"

namespace gbc {

/// Options of lp_force_closure.
struct LpForceClosureOptions {
  double rank_tolerance = 1e-9;  ///< singular values below this times the largest count as zero
  double margin_tolerance = 1e-9;   ///< force closure iff the LP optimum t* and every lambda_i of the returned solution exceed this
  double residual_tolerance = 1e-9;   ///< ... and |sum lambda_i w_i|_inf of that solution is at most this + 1e-3 t* (GLPK's own feasibility tolerance is 1e-7, so small margins are re-checked)
};

/// Result of lp_force_closure.
struct LpForceClosureResult {
  bool force_closure = false;  ///< rank 6 and t* > margin_tolerance
  double margin = 0.0;         ///< t*: the largest lower bound on every lambda_i (see below)
  double residual = 0.0;       ///< |W lambda|_inf of the returned solution
  int rank = 0;                ///< numerical rank of the wrenches
  int glpk_status = 0;         ///< glp_get_status (GLP_OPT = 5 on success), 0 when not solved
};

/// Force closure iff the wrenches positively span R^6 (prop. 1), iff they span R^6 linearly AND
/// some strictly positive combination vanishes (Goldman-Tucker). The second part is the LP
///     max t  s.t.  sum_i lambda_i w_i = 0,  sum_i lambda_i = 1,  lambda_i >= t,  lambda >= 0,
/// whose optimum t* is > 0 iff the origin is in the relative interior of conv{w_i}; with rank 6
/// that interior is the interior, i.e. the origin is strictly inside the hull. t* <= 1/N.
/// Solved with GLPK's primal simplex, messages off, a fresh problem per call.
///
/// @param wrenches 6 x N primitive wrenches.
LpForceClosureResult lp_force_closure(const Eigen::Ref<const WrenchMatrix>& wrenches,
                                      const LpForceClosureOptions& options = {});

}  // namespace gbc
