#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "grasp/contact.h"
#include "grasp/contact_wrenches.h"
#include "grasp/force_closure_certificate.h"
#include "grasp/grasp_candidates.h"
#include "grasp/hull_force_closure.h"
#include "grasp/new_force_closure.h"

namespace gbc {

/// Which force-closure test decides whether an nth finger completes the grasp.
enum class ForceClosureMethod {
  kNew,      ///< prop. 21 on the bases of the first n-1 fingers (sufficient, certified)
  kClassic,  ///< origin strictly inside the qhull hull of all n m primitive wrenches (complete)
};

/// Options of plan_grasp: the algorithms of thesis 4.4 (random n-1 fingers, ntry / nmax),
/// 4.5.2 (threshold on the basis quality of the n-1 fingers, new_test.basis.measure) and 5.2.2 (alpha).
struct GraspPlannerOptions {
  int fingers = 4;                              ///< n (>= 4, thesis 4.3.2)
  WrenchOptions wrenches;                       ///< mu, cone edges m, torque scale
  ForceClosureMethod method = ForceClosureMethod::kNew;  ///< test of the nth finger
  NewForceClosureOptions new_test;              ///< nth-finger wrenches, bases, tolerance (kNew)
  HullForceClosureOptions hull;                 ///< tolerances of the classic test and of the reported quality
  double quality_threshold = 0.0;               ///< Th: re-draw the n-1 fingers while their quality(L) (new_test.basis.measure) is below (0: no constraint, Th0)
  double quality_quantile = 0.75;               ///< in [0, 1): also re-draw the n-1 fingers below this quantile of quality(L) over quantile_samples draws of them (spaced, non-aligned; their own random stream), the thesis' threshold chosen per object (5.2.1; 0.9 ~ Th4, its best on the sphere, 5.2.2); the larger of that and quality_threshold applies; 0: off (algorithm 4.4 as printed). 0.75 (~Th3): over 30 seeds the mean Ferrari-Canny quality rose on five of the six workshop tools against 0 (+4 to +71 %; Rubber_Mallet -1 %), where 0.9 lost 4-7 % on two of them
  int quantile_samples = 200;                   ///< draws of the n-1 fingers sampled for quality_quantile (>= 1)
  bool closed_form_quality = true;              ///< 4 fingers, 3 edges: reject first fingers below quality_threshold (normalised volume) and first fingers closed on their own by the closed form (ThreeFingerVolumes, ~250 flops each) before the elimination; the same draws are rejected, so the same grasp is found (false: the elimination decides every draw, to compare)
  bool force_cone_screen = true;                ///< kNew: an nth finger whose wrenches' force parts (negated) lie outside the cone of the n-1 fingers' contact forces is rejected before the 6-D test (ForceCone, a necessary condition of prop. 21), and the n-1 fingers' bases are set up only for the first nth finger that passes; draws of n-1 fingers are rejected as before, so the grasps found follow the same distribution, from a different random stream (false: set up every draw, test every nth finger, to compare)
  bool redraw_closed_first = true;              ///< re-draw the n-1 fingers when their own wrenches are already force closure (5.2.1 and 5.2.2 draw first fingers "not in force-closure"): any nth finger would do, so the new test accepts every one and brings no quality (about a third of the draws on the sphere); both methods use the same check

  double alpha = 0.9;                           ///< after drawing n-1 fingers: with probability alpha try ONE nth finger, otherwise up to nmax (5.2.2; 0.9 was the thesis' best at Th0)
  int nmax = 0;                                 ///< nth fingers tried with the same n-1 fingers in the "many" branch (ntry <= nmax, 4.4; Npoints in 5.2.2); 0: the number of candidates
  int best_of = 1;                              ///< K: 1 returns the first force-closure grasp; K > 1 the best of the first K by Ferrari-Canny quality
  double min_spacing = 0.0;                     ///< minimum distance between fingertips, m (finger width)
  double alignment_tolerance = 0.05;            ///< n-1 fingers count as aligned when every one lies within this fraction of the span from the line through the farthest pair (prop. 18)
  std::int64_t max_nth_tests = 1000000;         ///< attempt budget: nth-finger tests in total
  std::int64_t max_first_draws = 1000000;       ///< attempt budget: draws of the n-1 fingers
  double time_budget_ms = 2000.0;               ///< wall-clock budget, ms (<= 0: none)
  std::uint64_t seed = 1;                       ///< same seed, same candidates, same options: same grasp
  bool compute_quality = true;                  ///< compute the Ferrari-Canny quality of the result (one qhull call; always done when best_of > 1)
  int part = -1;                                ///< part label written into the contacts (the matrix overload only)
  std::vector<std::vector<int>> finger_candidates;  ///< hand reach (5.3.2): per finger, nth last, the candidate rows it may touch; empty: every finger may touch every candidate
};

/// Outcome of plan_grasp. Expected failures are a status with a reason, never an exception.
enum class GraspStatus {
  kForceClosure,  ///< a force-closure grasp was found
  kNoGrasp,       ///< none: see why / reason
};

/// Why there is no grasp.
enum class NoGraspReason {
  kNone,                ///< there is a grasp
  kTooFewCandidates,    ///< fewer candidate points than fingers (after spacing)
  kAlignedCandidates,   ///< all candidates (nearly) on one line: no three non-aligned fingers (prop. 18)
  kOneSidedCones,       ///< every friction cone lies in one open half-space (all normals nearly parallel, e.g. a flat handle): force closure impossible
  kBudgetExhausted,     ///< attempts or time ran out before a force-closure grasp
  kOutOfReach,          ///< some finger's reach (finger_candidates, hand model) holds no candidate, or no placement of the hand reaches the handle
};

/// Result of plan_grasp, with diagnostics.
struct GraspPlanResult {
  GraspStatus status = GraspStatus::kNoGrasp;   ///< found or not
  NoGraspReason reason = NoGraspReason::kNone;  ///< why not
  std::string why;                              ///< one human sentence (empty on success)
  std::vector<int> candidate_indices;           ///< rows of the candidate arrays used, nth finger last
  std::vector<Contact> contacts;                ///< the fingertips, same order
  bool has_certificate = false;                 ///< true for kNew grasps
  ForceClosureCertificate certificate;          ///< prop. 21 proof (finger ids index `contacts`)
  double ferrari_canny = 0.0;                   ///< largest-ball quality of all n m primitive wrenches (NaN when not computed)
  double basis_quality = 0.0;                   ///< quality(L) of the first n-1 fingers (new_test.basis.measure)
  double quality_threshold = 0.0;               ///< the threshold the search applied: quality_threshold, or the quality_quantile's value when larger
  // Diagnostics.
  std::int64_t first_draws = 0;          ///< n-1 finger sets drawn (including rejected ones)
  std::int64_t rejected_geometry = 0;    ///< draws rejected for spacing or alignment (with closed_form_quality and a threshold, aligned draws below it count in rejected_threshold)
  std::int64_t rejected_threshold = 0;   ///< draws rejected by the quality threshold
  std::int64_t rejected_closed = 0;      ///< draws re-drawn because the n-1 fingers were force closure already (redraw_closed_first)
  std::int64_t nth_tests = 0;            ///< force-closure tests of an nth finger
  std::int64_t rejected_nth_spacing = 0; ///< nth-finger candidates not tested: the same point as, or within min_spacing of, a first finger
  std::int64_t rejected_nth_forces = 0;  ///< nth-finger tests (counted in nth_tests) decided by force_cone_screen without the 6-D test
  int grasps_found = 0;                  ///< force-closure grasps seen (<= best_of)
  double elapsed_ms = 0.0;               ///< wall-clock time of the search
};

/// Plans an n-finger force-closure grasp on candidate contact points (e.g. the vertices of the
/// handle part with their outward normals), by the randomised search of thesis 4.4 / 4.5.2 / 5.2.2:
///  1. draw n-1 distinct candidates uniformly, spaced by min_spacing and non-aligned;
///  2. enumerate their rank-6 wrench bases; re-draw while quality(L) < quality_threshold (or the
///     quality_quantile of sampled draws, when larger), and
///     (redraw_closed_first) while the n-1 fingers are force closure on their own, as the
///     thesis' experiments draw them;
///  3. with probability alpha test one random nth finger, otherwise up to nmax of them (kNew with
///     force_cone_screen: an nth finger whose force cannot be balanced by the first fingers' is
///     rejected before the 6-D test, and step 2's bases are set up at the first one that passes);
///  4. stop at the first force-closure grasp (or keep the best of best_of by Ferrari-Canny).
///
/// @param positions      #C x 3 candidate points, metres, object frame.
/// @param normals        #C x 3 outward normals (any positive length).
/// @param center_of_mass torque reference, metres (volume centroid of the whole object).
/// @param options        see GraspPlannerOptions.
/// @throws std::invalid_argument on mismatched or non-finite arrays, zero normals, or invalid
///         options (the message names the field and value); and, when a draw of n-1 fingers needs
///         its bases (method kNew or a quality threshold), if (n-1) m exceeds 24 (kMaxBasisColumns:
///         C(k, 6) bases would not fit in memory).
GraspPlanResult plan_grasp(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                           const Eigen::Ref<const Eigen::MatrixXd>& normals,
                           const Eigen::Vector3d& center_of_mass,
                           const GraspPlannerOptions& options = {});

/// The same search on candidates whose wrenches are already computed (what a benchmark or a
/// service planning many grasps on one part should call: the per-candidate set-up is not repeated).
/// @param candidates candidate points, normals and wrenches; their wrench options and part label
///                   are used, and options.wrenches must equal them.
/// @throws std::invalid_argument on invalid options or when options.wrenches differs from
///         candidates.wrench_options().
GraspPlanResult plan_grasp(const GraspCandidates& candidates, const GraspPlannerOptions& options = {});

/// Throws std::invalid_argument naming the field for invalid planner options.
void check_grasp_planner_options(const GraspPlannerOptions& options);

/// True when the points are not all within tolerance * span of the line through their two
/// farthest points (non-aligned in the sense of prop. 20, with a tolerance). Beyond 16 points the
/// line runs from the first point to the point farthest from it (O(k) instead of O(k^2)).
/// @param points k x 3, metres; @param tolerance fraction of the span.
bool non_aligned(const Eigen::Ref<const Eigen::MatrixXd>& points, double tolerance);

const char* to_string(GraspStatus status);
const char* to_string(NoGraspReason reason);

}  // namespace gbc
