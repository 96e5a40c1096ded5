#include "grasp/new_force_closure.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gbc {

bool strictly_negative(const Wrench& beta, double tolerance) {
  // gamma - B beta = 0 is the zero combination (1, -beta) of the seven wrenches; normalised to
  // sum 1, its smallest coefficient is the margin the exact LP maximises (lp_force_closure).
  const double smallest = -beta.maxCoeff();
  return smallest > 0.0 && smallest > tolerance * (1.0 + beta.cwiseAbs().sum());
}

NewForceClosureTest::NewForceClosureTest(const Eigen::Ref<const WrenchMatrix>& first_wrenches,
                                         const NewForceClosureOptions& options)
    : options_(options) {
  if (!(options.tolerance >= 0.0) || !std::isfinite(options.tolerance)) {
    throw std::invalid_argument("NewForceClosureOptions: tolerance must be finite and >= 0, got " +
                                std::to_string(options.tolerance));
  }
  WrenchBasisOptions basis_options = options.basis;
  if (options.best_basis_only) basis_options.max_bases = 1;  // only Best_Basis is factorised
  bases_ = enumerate_wrench_bases(first_wrenches, basis_options);
}

NewForceClosureOutcome NewForceClosureTest::test(const Eigen::Ref<const WrenchMatrix>& gammas) const {
  NewForceClosureOutcome out;
  for (Eigen::Index g = 0; g < gammas.cols(); ++g) {
    const Wrench gamma = gammas.col(g);
    for (std::size_t b = 0; b < bases_.size(); ++b) {
      const Wrench beta = bases_[b].inverse * gamma;
      ++out.products;
      if (strictly_negative(beta, options_.tolerance)) {
        out.accepted = true;
        out.basis = static_cast<int>(b);
        out.gamma = static_cast<int>(g);
        out.coefficients = beta;
        return out;
      }
    }
  }
  return out;
}

WrenchMatrix nth_finger_wrenches(const Eigen::Ref<const WrenchMatrix>& edge_wrenches,
                                 const Wrench& normal_wrench, NthFingerWrenches which) {
  switch (which) {
    case NthFingerWrenches::kNormal:
      return normal_wrench;
    case NthFingerWrenches::kEdges:
      return edge_wrenches;
    case NthFingerWrenches::kNormalAndEdges: {
      WrenchMatrix w(6, edge_wrenches.cols() + 1);
      w.col(0) = normal_wrench;
      w.rightCols(edge_wrenches.cols()) = edge_wrenches;
      return w;
    }
  }
  throw std::logic_error("nth_finger_wrenches: unknown NthFingerWrenches value");
}

}  // namespace gbc
