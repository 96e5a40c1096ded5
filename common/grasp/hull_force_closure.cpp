#include "grasp/hull_force_closure.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace gbc {

namespace {

// qhull writes its diagnostics to a FILE*; they are summarised by the exit code instead.
FILE* null_stream() {
  static FILE* stream = std::fopen("/dev/null", "w");
  return stream;
}

}  // namespace

HullForceClosureResult hull_force_closure(const Eigen::Ref<const WrenchMatrix>& wrenches,
                                          const HullForceClosureOptions& options) {
  HullForceClosureResult result;
  const int n = static_cast<int>(wrenches.cols());
  result.rank = wrench_rank(wrenches, options.rank_tolerance);
  if (result.rank < 6 || n < 7) {
    result.status = HullForceClosureStatus::kRankDeficient;
    return result;
  }
  std::vector<coordT> points(static_cast<std::size_t>(6) * n);
  double scale = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < 6; ++d) points[static_cast<std::size_t>(6) * i + d] = wrenches(d, i);
    scale = std::max(scale, wrenches.col(i).norm());
  }

  qhT qh_storage;
  qhT* qh = &qh_storage;
  FILE* err = null_stream();
  qh_zero(qh, err);
  char command[] = "qhull Qt";
  const int exit_code = qh_new_qhull(qh, 6, n, points.data(), False, command, nullptr, err);
  result.qhull_exit_code = exit_code;
  if (exit_code == 0) {
    double min_distance = std::numeric_limits<double>::infinity();
    int facets = 0;
    facetT* facet;
    FORALLfacets {
      // Facet plane: normal . x + offset = 0, normal outward unit, inside has normal . x + offset < 0;
      // so the origin's signed distance to the inside is -offset.
      min_distance = std::min(min_distance, -facet->offset);
      ++facets;
    }
    result.facets = facets;
    result.quality = facets > 0 ? min_distance : 0.0;
    result.force_closure = facets > 0 && min_distance > options.tolerance * scale;
    result.status = result.force_closure ? HullForceClosureStatus::kForceClosure
                                         : HullForceClosureStatus::kNotForceClosure;
  } else {
    result.status = HullForceClosureStatus::kQhullError;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0;
  int totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return result;
}

}  // namespace gbc
