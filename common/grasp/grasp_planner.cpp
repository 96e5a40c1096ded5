#include "grasp/grasp_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "grasp/force_cone.h"
#include "grasp/grasp_random.h"

namespace gbc {

namespace {

using Clock = std::chrono::steady_clock;

// Margin of the closed form's closure test (NewForceClosureTest::first_fingers_closure's).
constexpr double kClosureMargin = 1e-12;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void fail(const std::string& field, double value, const std::string& rule) {
  std::ostringstream os;
  os << "GraspPlannerOptions: " << field << " " << rule << ", got " << value;
  throw std::invalid_argument(os.str());
}

GraspPlanResult no_grasp(GraspPlanResult r, NoGraspReason reason, std::string why) {
  r.status = GraspStatus::kNoGrasp;
  r.reason = reason;
  r.why = std::move(why);
  return r;
}

}  // namespace

void check_grasp_planner_options(const GraspPlannerOptions& o) {
  check_wrench_options(o.wrenches);
  if (o.fingers < 4) fail("fingers", o.fingers, "must be >= 4");
  if (!(o.quality_threshold >= 0.0) || !std::isfinite(o.quality_threshold))
    fail("quality_threshold", o.quality_threshold, "must be finite and >= 0");
  if (!(o.quality_quantile >= 0.0 && o.quality_quantile < 1.0))
    fail("quality_quantile", o.quality_quantile, "must be in [0, 1)");
  if (o.quantile_samples < 1) fail("quantile_samples", o.quantile_samples, "must be >= 1");
  if (!(o.alpha >= 0.0 && o.alpha <= 1.0)) fail("alpha", o.alpha, "must be in [0, 1]");
  if (o.nmax < 0) fail("nmax", o.nmax, "must be >= 0");
  if (o.best_of < 1) fail("best_of", o.best_of, "must be >= 1");
  if (!(o.min_spacing >= 0.0) || !std::isfinite(o.min_spacing))
    fail("min_spacing", o.min_spacing, "must be finite and >= 0");
  if (!(o.alignment_tolerance >= 0.0 && o.alignment_tolerance < 1.0))
    fail("alignment_tolerance", o.alignment_tolerance, "must be in [0, 1)");
  if (o.max_nth_tests < 1) fail("max_nth_tests", static_cast<double>(o.max_nth_tests), "must be >= 1");
  if (o.max_first_draws < 1)
    fail("max_first_draws", static_cast<double>(o.max_first_draws), "must be >= 1");
  if (std::isnan(o.time_budget_ms)) fail("time_budget_ms", o.time_budget_ms, "must not be NaN");
}

bool non_aligned(const Eigen::Ref<const Eigen::MatrixXd>& points, double tolerance) {
  if (points.rows() < 3) return false;
  if (points.rows() == 3) {
    // The 4-finger draw, once per draw: line_spread's test without its square roots. The third
    // point's distance from the line through the farthest pair (a, b) exceeds tolerance * span
    // exactly when |(b - a) x (c - a)|^2 > tolerance^2 span^4.
    const Eigen::Vector3d p0 = points.row(0).transpose(), p1 = points.row(1).transpose(), p2 = points.row(2).transpose();
    const double d01 = (p1 - p0).squaredNorm(), d02 = (p2 - p0).squaredNorm(), d12 = (p2 - p1).squaredNorm();
    double span2 = d01;
    Eigen::Vector3d a = p0, b = p1, c = p2;
    if (d02 > span2) {
      span2 = d02;
      b = p2;
      c = p1;
    }
    if (d12 > span2) {
      span2 = d12;
      a = p1;
      b = p2;
      c = p0;
    }
    if (!(span2 > 0.0)) return false;
    return (b - a).cross(c - a).squaredNorm() > tolerance * tolerance * span2 * span2;
  }
  const LineSpread spread = line_spread(points);
  return spread.span > 0.0 && spread.max_distance > tolerance * spread.span;
}

GraspPlanResult plan_grasp(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                           const Eigen::Ref<const Eigen::MatrixXd>& normals,
                           const Eigen::Vector3d& center_of_mass, const GraspPlannerOptions& o) {
  check_grasp_planner_options(o);
  const Clock::time_point start = Clock::now();
  const GraspCandidates candidates(positions, normals, center_of_mass, o.wrenches, o.part);
  const double setup_ms = ms_since(start);
  GraspPlanResult r = plan_grasp(candidates, o);
  r.elapsed_ms += setup_ms;
  return r;
}

GraspPlanResult plan_grasp(const GraspCandidates& candidates, const GraspPlannerOptions& o) {
  check_grasp_planner_options(o);
  const WrenchOptions& w = candidates.wrench_options();
  if (w.mu != o.wrenches.mu || w.edges != o.wrenches.edges || w.torque_length != o.wrenches.torque_length) {
    std::ostringstream os;
    os << "plan_grasp: options.wrenches (mu " << o.wrenches.mu << ", edges " << o.wrenches.edges
       << ", torque_length " << o.wrenches.torque_length << ") differ from the candidates' (mu " << w.mu
       << ", edges " << w.edges << ", torque_length " << w.torque_length << ")";
    throw std::invalid_argument(os.str());
  }
  const Clock::time_point start = Clock::now();
  GraspPlanResult r;
  r.ferrari_canny = std::numeric_limits<double>::quiet_NaN();
  const Eigen::MatrixXd& positions = candidates.positions();
  const Eigen::MatrixXd& normals = candidates.normals();
  const WrenchMatrix& edge_w = candidates.edge_wrenches();
  const WrenchMatrix& normal_w = candidates.normal_wrenches();
  const int count = candidates.size();
  const int n = o.fingers;
  const int m = o.wrenches.edges;

  // Hand reach (5.3.2): finger k draws only from its own list; the nth finger from the last.
  const std::vector<std::vector<int>>& reach = o.finger_candidates;
  if (!reach.empty()) {
    if (static_cast<int>(reach.size()) != n) {
      throw std::invalid_argument("GraspPlannerOptions: finger_candidates must hold one list per finger (" +
                                  std::to_string(n) + "), got " + std::to_string(reach.size()));
    }
    for (std::size_t k = 0; k < reach.size(); ++k) {
      for (const int c : reach[k]) {
        if (c < 0 || c >= count) {
          throw std::invalid_argument("GraspPlannerOptions: finger_candidates[" + std::to_string(k) +
                                      "] holds row " + std::to_string(c) + ", outside [0, " +
                                      std::to_string(count) + ")");
        }
      }
      if (reach[k].empty()) {
        return no_grasp(r, NoGraspReason::kOutOfReach,
                        "finger " + std::to_string(k) + " reaches no candidate point");
      }
    }
  }
  // Rand_Finger within finger k's reach (every candidate without a hand model).
  auto draw = [&](GraspRandom& random, int finger) {
    if (reach.empty()) return static_cast<int>(random.index(static_cast<std::uint64_t>(count)));
    const std::vector<int>& own = reach[static_cast<std::size_t>(finger)];
    return own[static_cast<std::size_t>(random.index(static_cast<std::uint64_t>(own.size())))];
  };

  // Degenerate inputs: a status, not a long fruitless search.
  if (count < n) {
    return no_grasp(r, NoGraspReason::kTooFewCandidates,
                    "only " + std::to_string(count) + " candidate points for " + std::to_string(n) +
                        " fingers");
  }
  const LineSpread& spread = candidates.spread();  // non_aligned(positions), computed once per candidate set
  if (!(spread.span > 0.0 && spread.max_distance > o.alignment_tolerance * spread.span)) {
    return no_grasp(r, NoGraspReason::kAlignedCandidates,
                    "all candidate points lie on one line: no three non-aligned fingertips (prop. 18)");
  }
  {
    // If some direction d has d . l < 0 for every cone edge l of every candidate, no combination
    // of contact forces can push along d: force closure is impossible. The mean outward normal
    // is the natural d (flat patch, all normals parallel). With a hand, only the candidates some
    // finger reaches count (a hand spanning too little of a large handle).
    double most = candidates.cone_margin();
    if (!reach.empty()) {
      std::vector<char> used(static_cast<std::size_t>(count), 0);
      for (const std::vector<int>& own : reach)
        for (const int c : own) used[static_cast<std::size_t>(c)] = 1;
      most = cone_margin_along_mean_normal(candidates, &used);
    }
    if (most < 0.0) {
      return no_grasp(r, NoGraspReason::kOneSidedCones,
                      "every friction cone points away from the mean normal (all normals nearly "
                      "parallel, e.g. a flat handle): no force-closure grasp exists");
    }
  }

  GraspRandom rng(o.seed);
  const int nmax = o.nmax > 0 ? o.nmax
                 : reach.empty() ? count
                                 : static_cast<int>(reach.back().size());
  const double spacing2 = o.min_spacing * o.min_spacing;
  std::vector<int> first(static_cast<std::size_t>(n - 1));
  Eigen::MatrixXd first_points(n - 1, 3);
  WrenchMatrix first_w(6, (n - 1) * m);
  WrenchMatrix full_w(6, n * m);
  bool have_best = false;
  double best_quality = -std::numeric_limits<double>::infinity();
  bool done = false;
  bool out_of_time = false;
  auto spaced = [&](int candidate, int upto) {
    for (int k = 0; k < upto; ++k) {
      const int other = first[static_cast<std::size_t>(k)];
      if (other == candidate) return false;
      if (spacing2 > 0.0 && (positions.row(other) - positions.row(candidate)).squaredNorm() < spacing2)
        return false;
    }
    return true;
  };
  auto time_up = [&]() {
    if (o.time_budget_ms > 0.0 && ms_since(start) > o.time_budget_ms) out_of_time = true;
    return out_of_time;
  };

  // Rand_Na_Fingers (4.4): n-1 distinct, spaced candidates into `first`; false when the draw
  // fails (the draws stop at the first finger too close to the others). draw_first also asks
  // for non-aligned ones.
  auto draw_spaced = [&](GraspRandom& random) {
    for (int k = 0; k < n - 1; ++k) {
      const int c = draw(random, k);
      first[static_cast<std::size_t>(k)] = c;
      first_points.row(k) = positions.row(c);
      if (!spaced(c, k)) return false;
    }
    return true;
  };
  auto draw_first = [&](GraspRandom& random) {
    return draw_spaced(random) && non_aligned(first_points, o.alignment_tolerance);
  };
  // The primitive wrenches of the drawn n-1 fingers into first_w.
  auto load_first_wrenches = [&]() {
    for (int k = 0; k < n - 1; ++k) {
      first_w.middleCols(k * m, m) = edge_w.middleCols(first[static_cast<std::size_t>(k)] * m, m);
    }
  };
  const bool quality_by_volume = o.new_test.basis.measure == BasisQuality::kNormalisedVolume;
  const ThreeFingerVolumes* volumes = n == 4 && m == 3 && quality_by_volume ? candidates.three_finger_volumes() : nullptr;
  // quality(L) of the drawn n-1 fingers (in first); `scratch` for the elimination when the
  // closed form does not apply (other n or m, eq. 4.29, or a cone too narrow for it).
  auto first_quality = [&](NewForceClosureTest& scratch) {
    const double closed = volumes != nullptr ? volumes->max_volume(first[0], first[1], first[2]) : HUGE_VAL;
    if (std::isfinite(closed)) return closed;
    load_first_wrenches();
    scratch.reset(first_w);
    return scratch.has_bases() ? scratch.quality() : 0.0;
  };
  // The threshold chosen per object (5.2.1 picks Th0 < ... < Th4 empirically): a quantile of
  // quality(L) over draws of the first fingers made as the search makes them, from a stream of
  // their own so that the search's draws are those of the same seed without it.
  double threshold = o.quality_threshold;
  if (o.quality_quantile > 0.0) {
    NewForceClosureOptions sample_options = o.new_test;
    sample_options.best_basis_only = true;  // quality(L) only
    NewForceClosureTest sampler(sample_options);
    GraspRandom sample_rng(o.seed ^ 0x5851f42d4c957f2dULL);
    std::vector<double> qualities;
    qualities.reserve(static_cast<std::size_t>(o.quantile_samples));
    for (std::int64_t attempt = 0; attempt < 20 * static_cast<std::int64_t>(o.quantile_samples) &&
                                   static_cast<int>(qualities.size()) < o.quantile_samples;
         ++attempt) {
      if (draw_first(sample_rng)) qualities.push_back(first_quality(sampler));
    }
    if (!qualities.empty()) {
      const auto at = qualities.begin() +
                      static_cast<std::ptrdiff_t>(o.quality_quantile * static_cast<double>(qualities.size() - 1));
      std::nth_element(qualities.begin(), at, qualities.end());
      threshold = std::max(threshold, *at);
    }
  }
  r.quality_threshold = threshold;
  // One test object for the whole search: reset() per draw reuses its buffers.
  const bool need_bases = o.method == ForceClosureMethod::kNew || threshold > 0.0 || o.redraw_closed_first;
  NewForceClosureOptions test_options = o.new_test;
  if (o.method == ForceClosureMethod::kClassic) test_options.best_basis_only = true;  // quality(L) only
  NewForceClosureTest test(test_options);
  const bool closure_first = o.method == ForceClosureMethod::kClassic || !o.new_test.best_basis_only;
  // Three first fingers, three edges, a threshold on the normalised volume: the closed form
  // rejects most draws below it without the elimination. It is exact up to rounding; draws
  // within the margin of the threshold go on to the elimination, which decides them as before.
  const ThreeFingerVolumes* closed_form = o.closed_form_quality && threshold > 0.0 ? volumes : nullptr;
  const double closed_form_below = threshold * (1.0 - 1e-9);

  // The force-cone screen (kNew): set up the bases only for an nth finger it lets through. Every
  // draw the set-up would reject is still rejected (first fingers closed on their own positively
  // span the forces too, so the screen lets their first nth finger through), and each nth finger
  // is a fresh draw, so the grasps found follow the same distribution as with the set-up first.
  const bool lazy_bases = o.method == ForceClosureMethod::kNew && o.force_cone_screen;
  ForceCone forces;
  Eigen::Matrix3Xd inward(3, n - 1);
  const ThreeFingerVolumes* closure_volumes = o.closed_form_quality && n == 4 ? candidates.three_finger_volumes() : nullptr;
  // The closed form's verdict on the threshold (counted when it rejects).
  auto below_closed_form = [&]() {
    if (closed_form == nullptr || closed_form->max_volume(first[0], first[1], first[2]) >= closed_form_below) return false;
    ++r.rejected_threshold;
    return true;
  };
  // Find_Basis and quality(L_basis) (4.5.2) of the drawn n-1 fingers, then the quality threshold
  // and the re-draw of force-closure first fingers; false when the draw is rejected (counted).
  // The classic planner needs the determinants only for a threshold and the force-closure check
  // of the first fingers. Below the threshold reset stops as soon as a bound decides it (the same
  // for both methods).
  //
  // Force-closure first fingers are re-drawn: checked before the nth fingers when testing them
  // costs more than the check (qhull; every basis, where closed fingers pass many bases), and
  // only once a grasp is accepted with Best_Basis alone (one solve per nth finger; most draws
  // reject theirs and are re-drawn anyway, so the grasps found follow the same distribution,
  // from a different random stream). Three fingers of three edges: the closed form's null space
  // decides it before the elimination (a third of the sphere's draws are closed and need nothing
  // else); fingers whose forces lie in an open half-space (a pointed force cone) cannot be.
  auto set_up_bases = [&]() {
    const bool ask_closure = o.redraw_closed_first && closure_first && !(lazy_bases && forces.pointed());
    std::optional<bool> closed;
    if (ask_closure && closure_volumes != nullptr) {
      closed = closure_volumes->force_closure(first[0], first[1], first[2], kClosureMargin);
      if (closed.value_or(false)) {
        ++r.rejected_closed;
        return false;
      }
    }
    test.reset(first_w, threshold);
    if (test.below_min_quality()) {
      ++r.rejected_threshold;
      return false;
    }
    if (!test.has_bases() || test.quality() < threshold) {
      ++(!test.has_bases() ? r.rejected_geometry : r.rejected_threshold);
      return false;
    }
    if (ask_closure && !closed.has_value() && test.first_fingers_closure()) {
      ++r.rejected_closed;
      return false;
    }
    return true;
  };
  // True when no wrench the test would try for nth finger j can be proved: each one's negated
  // force part lies outside the cone of the first fingers' forces.
  auto forces_exclude = [&](int j) {
    const bool normal = o.new_test.nth_wrenches != NthFingerWrenches::kEdges;
    const bool edges = o.new_test.nth_wrenches != NthFingerWrenches::kNormal;
    if (normal && !forces.excludes(-normal_w.col(j).head<3>())) return false;
    if (edges) {
      for (int e = 0; e < m; ++e) {
        if (!forces.excludes(-edge_w.col(j * m + e).head<3>())) return false;
      }
    }
    return true;
  };

  // The clock is read every 64 draws (a rejected draw costs ~1 us, the read a few percent of that).
  while (!done && r.first_draws < o.max_first_draws && r.nth_tests < o.max_nth_tests &&
         !((r.first_draws & 63) == 0 && time_up()) && !out_of_time) {
    ++r.first_draws;
    // With the closed form, the threshold is asked before the alignment: it rejects most draws,
    // and aligned fingers have quality 0 (prop. 18), so the same draws are rejected (some counted
    // below the threshold instead of aligned) from the same random numbers.
    if (!draw_spaced(rng) || (closed_form == nullptr && !non_aligned(first_points, o.alignment_tolerance))) {
      ++r.rejected_geometry;
      continue;
    }
    if (below_closed_form()) continue;
    if (closed_form != nullptr && !non_aligned(first_points, o.alignment_tolerance)) {
      ++r.rejected_geometry;
      continue;
    }
    bool bases_ready = false;
    load_first_wrenches();
    if (!lazy_bases) {
      if (need_bases && !set_up_bases()) continue;
      bases_ready = true;
    } else {
      // The contact forces push inwards, around -normal: the smallest cap of those axes is the
      // direction the cones lie furthest on the positive side of.
      for (int k = 0; k < n - 1; ++k) inward.col(k) = -normals.row(first[static_cast<std::size_t>(k)]).transpose();
      forces.reset(first_w.topRows(3), smallest_cap_axis(inward));
    }
    // 5.2.2: x < alpha -> one nth finger then re-draw; otherwise up to nmax (ntry <= nmax, 4.4).
    const int tries = rng.uniform() < o.alpha ? 1 : nmax;
    for (int t = 0; t < tries && !done; ++t) {
      if (r.nth_tests >= o.max_nth_tests || ((r.nth_tests & 63) == 0 && time_up())) break;
      const int j = draw(rng, n - 1);  // Rand_Finger (within the nth finger's reach)
      if (!spaced(j, n - 1)) {
        ++r.rejected_nth_spacing;
        continue;
      }
      if (lazy_bases) {
        if (forces_exclude(j)) {
          ++r.nth_tests;
          ++r.rejected_nth_forces;
          continue;
        }
        if (!bases_ready) {
          if (!set_up_bases()) break;  // the draw is rejected (counted): re-draw
          bases_ready = true;
        }
      }
      ++r.nth_tests;
      bool fc = false;
      ForceClosureCertificate cert;
      double quality = std::numeric_limits<double>::quiet_NaN();
      if (o.method == ForceClosureMethod::kNew) {
        NewForceClosureOutcome out;
        int gamma_edge = WrenchId::kNormalWrench;
        const auto normal_col = normal_w.col(j);
        const auto edge_cols = edge_w.middleCols(j * m, m);
        switch (o.new_test.nth_wrenches) {
          case NthFingerWrenches::kNormal:
            out = test.test(normal_col);
            break;
          case NthFingerWrenches::kEdges:
            out = test.test(edge_cols);
            gamma_edge = out.gamma;
            break;
          case NthFingerWrenches::kNormalAndEdges:
            out = test.test(normal_col);
            if (!out.accepted) {
              out = test.test(edge_cols);
              gamma_edge = out.gamma;
            }
            break;
        }
        fc = out.accepted;
        if (fc) {
          for (int i = 0; i < 6; ++i) {
            const int col = out.columns[static_cast<std::size_t>(i)];
            cert.basis[static_cast<std::size_t>(i)] = WrenchId{col / m, col % m};
          }
          cert.gamma = WrenchId{n - 1, gamma_edge};
          cert.coefficients = out.coefficients;
        }
      } else {
        full_w.leftCols((n - 1) * m) = first_w;
        full_w.rightCols(m) = edge_w.middleCols(j * m, m);
        const HullForceClosureResult h = hull_force_closure(full_w, o.hull);
        fc = h.force_closure;
        quality = h.quality;
      }
      if (!fc) continue;
      if (o.redraw_closed_first && !closure_first && test.first_fingers_closure()) {
        ++r.rejected_closed;
        break;  // re-draw the first fingers
      }
      ++r.grasps_found;
      if (std::isnan(quality) && (o.compute_quality || o.best_of > 1)) {
        full_w.leftCols((n - 1) * m) = first_w;
        full_w.rightCols(m) = edge_w.middleCols(j * m, m);
        quality = hull_force_closure(full_w, o.hull).quality;
      }
      if (!have_best || (!std::isnan(quality) && quality > best_quality)) {
        have_best = true;
        best_quality = quality;
        r.candidate_indices.assign(first.begin(), first.end());
        r.candidate_indices.push_back(j);
        r.has_certificate = o.method == ForceClosureMethod::kNew;
        r.certificate = cert;
        r.ferrari_canny = quality;
        r.basis_quality = need_bases ? test.quality() : 0.0;
      }
      if (r.grasps_found >= o.best_of) done = true;
      break;  // a found grasp ends this draw of n-1 fingers
    }
  }
  r.elapsed_ms = ms_since(start);

  if (!have_best) {
    std::ostringstream why;
    why << "no force-closure grasp within the budget (" << r.first_draws << " draws of " << n - 1
        << " fingers: " << r.rejected_geometry << " too close or aligned, " << r.rejected_threshold
        << " below the quality threshold " << threshold << ", " << r.rejected_closed << " closed on their own; "
        << r.nth_tests << " nth-finger tests (" << r.rejected_nth_forces << " decided by the force cone), "
        << r.rejected_nth_spacing << " nth fingers too close to the others, "
        << r.elapsed_ms << " ms" << (out_of_time ? ", time budget reached" : "") << ")";
    return no_grasp(r, NoGraspReason::kBudgetExhausted, why.str());
  }
  r.status = GraspStatus::kForceClosure;
  r.reason = NoGraspReason::kNone;
  for (const int index : r.candidate_indices) {
    r.contacts.emplace_back(positions.row(index).transpose(), normals.row(index).transpose(),
                            candidates.part());
  }
  return r;
}

const char* to_string(GraspStatus status) {
  switch (status) {
    case GraspStatus::kForceClosure: return "FORCE_CLOSURE";
    case GraspStatus::kNoGrasp: return "NO_GRASP";
  }
  return "UNKNOWN";
}

const char* to_string(NoGraspReason reason) {
  switch (reason) {
    case NoGraspReason::kNone: return "NONE";
    case NoGraspReason::kTooFewCandidates: return "TOO_FEW_CANDIDATES";
    case NoGraspReason::kAlignedCandidates: return "ALIGNED_CANDIDATES";
    case NoGraspReason::kOneSidedCones: return "ONE_SIDED_CONES";
    case NoGraspReason::kBudgetExhausted: return "BUDGET_EXHAUSTED";
    case NoGraspReason::kOutOfReach: return "OUT_OF_REACH";
  }
  return "UNKNOWN";
}

}  // namespace gbc
