#include "lp_force_closure.h"

#include <glpk.h>

#include <vector>

namespace gbc {

LpForceClosureResult lp_force_closure(const Eigen::Ref<const WrenchMatrix>& wrenches,
                                      const LpForceClosureOptions& options) {
  LpForceClosureResult result;
  const int n = static_cast<int>(wrenches.cols());
  result.rank = wrench_rank(wrenches, options.rank_tolerance);
  if (result.rank < 6) return result;

  glp_term_out(GLP_OFF);
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  // Rows 1..6: W lambda = 0; row 7: sum lambda = 1; rows 8..7+n: lambda_i - t >= 0.
  glp_add_rows(lp, 7 + n);
  for (int r = 1; r <= 6; ++r) glp_set_row_bnds(lp, r, GLP_FX, 0.0, 0.0);
  glp_set_row_bnds(lp, 7, GLP_FX, 1.0, 1.0);
  for (int i = 0; i < n; ++i) glp_set_row_bnds(lp, 8 + i, GLP_LO, 0.0, 0.0);
  // Columns 1..n: lambda_i >= 0; column n+1: t (free), the objective.
  glp_add_cols(lp, n + 1);
  for (int i = 1; i <= n; ++i) glp_set_col_bnds(lp, i, GLP_LO, 0.0, 0.0);
  glp_set_col_bnds(lp, n + 1, GLP_FR, 0.0, 0.0);
  glp_set_obj_coef(lp, n + 1, 1.0);

  std::vector<int> ia(1);
  std::vector<int> ja(1);
  std::vector<double> ar(1);
  auto put = [&](int row, int col, double value) {
    ia.push_back(row);
    ja.push_back(col);
    ar.push_back(value);
  };
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < 6; ++d) put(d + 1, i + 1, wrenches(d, i));
    put(7, i + 1, 1.0);
    put(8 + i, i + 1, 1.0);
    put(8 + i, n + 1, -1.0);
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());

  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  const int rc = glp_simplex(lp, &parm);
  if (rc == 0) {
    result.glpk_status = glp_get_status(lp);
    if (result.glpk_status == GLP_OPT) {
      result.margin = glp_get_obj_val(lp);
      // Check the simplex solution itself: GLPK solves to a 1e-7 feasibility tolerance, so the
      // combination must really vanish, to within residual_tolerance plus a thousandth of the
      // margin (a small residual is absorbed by moving lambda much less than its margin).
      Eigen::VectorXd lambda(n);
      for (int i = 0; i < n; ++i) lambda(i) = glp_get_col_prim(lp, i + 1);
      result.residual = (wrenches * lambda).cwiseAbs().maxCoeff();
      result.force_closure = result.margin > options.margin_tolerance &&
                             lambda.minCoeff() > options.margin_tolerance &&
                             result.residual <= options.residual_tolerance + 1e-3 * result.margin;
    }
  }
  glp_delete_prob(lp);
  return result;
}

}  // namespace gbc
