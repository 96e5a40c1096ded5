// bench_fc: the thesis' experiments of 5.2 (tables 5.4-5.7) on the 762-vertex UV sphere, the mug's
// handle and workshop tools' handles, in one run, with the same contacts for every method: per-test
// times and soundness against the exact LP, completeness, time per force-closure grasp and the
// quality of the grasps found. Prints markdown tables; not a ctest.
//
//   bench_fc [--sphere-triples N] [--mug-triples N] [--tool-triples N] [--runs R] [--seed S]
//            [--tools-dir DIR] [--tools A,B] [--max-fourth K]
//
// Conventions: mu = 0.5, m = 3, n = 4; torques scaled by the object's characteristic length
// (sphere radius; otherwise the enclosing radius about the centre of mass), so qualities compare
// with the thesis' unit-scale numbers. Workshop tools (default Hammer, Screwdriver from
// ../shared/data/workshop-tools) are segmented, fitted and classified as `gbc plan` does, and their
// handle part's vertices are the candidates; a missing tool is skipped with a message. Completeness
// tries every candidate as 4th finger, or a fixed seeded subset of --max-fourth of them (default
// 800) on larger handles, the same subset for every method. Times per force-closure grasp are the
// planner call's thread CPU time (the machine is shared: wall times are printed beside the ratios).
// Both planners run the thesis' synthesis (5.2.2) with the planner's defaults: first fingers
// non-aligned and not force closure (redraw_closed_first), the same seeds, candidates and options;
// only the nth-finger test differs.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "classify/handle_classifier.h"
#include "grasp/contact_wrenches.h"
#include "grasp/force_cone.h"
#include "grasp/grasp_planner.h"
#include "grasp/grasp_random.h"
#include "grasp/hull_force_closure.h"
#include "grasp/new_force_closure.h"
#include "lp_force_closure.h"
#include "mesh/load_mesh.h"
#include "mesh/mass_properties.h"
#include "mesh/vertex_normals.h"
#include "pipeline/plan_object.h"
#include "shapes/named_objects.h"
#include "shapes/uv_sphere.h"

namespace {

using namespace gbc;
using Clock = std::chrono::steady_clock;

double us_since(Clock::time_point t) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t).count();
}

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

struct Stats {
  double mean = 0, median = 0, p95 = 0;
  std::size_t count = 0;
};

Stats stats(std::vector<double> v) {
  Stats s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  s.median = v[v.size() / 2];
  s.p95 = v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(v.size())))];
  return s;
}

struct Object {
  std::string name;
  Eigen::MatrixXd positions, normals;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  double length = 0;
  WrenchOptions wrenches;
  WrenchMatrix edges, normal;
  std::vector<int> fourth;         // candidates tried as 4th finger in the completeness test
  std::vector<double> thresholds;  // Th0..Th4
  std::unique_ptr<GraspCandidates> candidates;  // the same wrenches, for the planner
};

Object make_sphere() {
  Object o;
  o.name = "sphere_762";
  const TriangleMesh mesh = make_uv_sphere(0.05, 20, 40);
  o.positions = mesh.vertices();
  o.normals = compute_vertex_normals(mesh.vertices(), mesh.faces());
  o.com = compute_mass_properties(mesh.vertices(), mesh.faces()).centroid;
  o.length = 0.05;
  std::printf("sphere: %d vertices, radius 0.05 m\n", static_cast<int>(mesh.vertices().rows()));
  return o;
}

void take_rows(Object& o, const Eigen::MatrixXd& v, const Eigen::MatrixXd& n, const std::vector<int>& rows) {
  o.positions.resize(static_cast<Eigen::Index>(rows.size()), 3);
  o.normals.resize(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    o.positions.row(static_cast<Eigen::Index>(k)) = v.row(rows[k]);
    o.normals.row(static_cast<Eigen::Index>(k)) = n.row(rows[k]);
  }
}

Object make_mug_handle() {
  Object o;
  o.name = "mug_handle";
  const SyntheticObject mug = make_named_object("mug");
  const Eigen::MatrixXd& v = mug.mesh.vertices();
  const Eigen::MatrixXd n = compute_vertex_normals(v, mug.mesh.faces());
  std::vector<int> rows;
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    if (mug.vertex_labels(i) == 1) rows.push_back(static_cast<int>(i));
  }
  take_rows(o, v, n, rows);
  o.com = compute_mass_properties(v, mug.mesh.faces()).centroid;
  o.length = characteristic_length(v, o.com);
  std::printf("mug: %d vertices, handle (generator label) %zu vertices, characteristic length %.4f m\n",
              static_cast<int>(v.rows()), rows.size(), o.length);
  return o;
}

// The tool's handle as `gbc plan` finds it: default segmentation, fits and the committed model.
bool make_tool_handle(const std::string& dir, const std::string& tool, const HandleClassifier& model, Object& o) {
  const std::string path = dir + "/" + tool + "/mesh.ply";
  if (!std::filesystem::exists(path)) {
    std::printf("%s: skipped, %s not found\n", tool.c_str(), path.c_str());
    return false;
  }
  const LoadedMesh loaded = load_mesh(path);
  const Eigen::MatrixXd& v = loaded.mesh.vertices();
  const Clock::time_point t0 = Clock::now();
  PlanObjectOptions options;
  options.planner.wrenches.torque_length = (v.colwise().maxCoeff() - v.colwise().minCoeff()).norm();  // as gbc plan
  const PlanObjectResult r = plan_object(v, loaded.mesh.faces(), loaded.normals, model, options);
  if (r.handle.choice.handle < 0 || r.candidate_vertices.size() < 4) {
    std::printf("%s: skipped, no handle part found\n", tool.c_str());
    return false;
  }
  o.name = tool + "_handle";
  o.positions = r.candidate_positions;
  o.normals = r.candidate_normals;
  o.com = r.center_of_mass;
  o.length = characteristic_length(v, o.com);
  std::printf("%s: %d vertices (%s), handle part %d with %zu candidates (%d vertices, %zu points on its faces), "
              "characteristic length %.4f m; gbc plan's pipeline %s in %.0f ms\n",
              tool.c_str(), static_cast<int>(v.rows()), to_string(loaded.report.unit), r.handle.choice.handle,
              r.candidate_vertices.size(), r.vertex_candidates, r.candidate_vertices.size() - r.vertex_candidates, o.length, r.certified() ? "certified a grasp" : "found NO certified grasp",
              std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  return true;
}

void prepare(Object& o, int max_fourth, std::uint64_t seed) {
  o.wrenches.torque_length = o.length;
  candidate_wrenches(o.positions, o.normals, o.com, o.wrenches, o.edges, o.normal);
  o.candidates = std::make_unique<GraspCandidates>(o.positions, o.normals, o.com, o.wrenches);
  const int count = static_cast<int>(o.positions.rows());
  o.fourth.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) o.fourth[static_cast<std::size_t>(i)] = i;
  if (count > max_fourth) {
    // Seeded partial Fisher-Yates: the same subset for every method and every 3-finger location.
    GraspRandom rng(seed ^ 0x5eedULL);
    for (int i = 0; i < max_fourth; ++i) {
      const int j = i + static_cast<int>(rng.index(static_cast<std::uint64_t>(count - i)));
      std::swap(o.fourth[static_cast<std::size_t>(i)], o.fourth[static_cast<std::size_t>(j)]);
    }
    o.fourth.resize(static_cast<std::size_t>(max_fourth));
    std::sort(o.fourth.begin(), o.fourth.end());
  }
}

struct Totals {
  long candidates = 0;
  long new_not_lp = 0, edges_not_lp = 0, best_not_lp = 0;
  long hull_lp_disagree = 0, hull_errors = 0;
  long screened = 0, screened_but_accepted = 0;  // ForceCone: 4th fingers excluded; of them accepted by a new test
  double worst_disagreement_quality = 0, worst_disagreement_margin = 0;
  std::vector<std::string> notes;  // every new-accepted, LP-rejected candidate and every qhull/LP disagreement
};

// Table 5.4 (completeness) and per-test times and soundness, on sampled 3-finger locations.
void completeness(Object& o, int triples, std::uint64_t seed, bool print_simplex, Totals& totals) {
  const int count = static_cast<int>(o.positions.rows());
  const int tried = static_cast<int>(o.fourth.size());
  GraspRandom rng(seed);
  struct Row {
    double q, q_simplex;  // quality(L): normalised volume (default) and eq. 4.29 as printed
    int classic, lp, fresh, edges, best, best_simplex, tried, screened;
  };
  std::vector<Row> rows;
  std::vector<double> t_hull, t_lp, t_new, t_edges, t_best, t_setup, t_bound, t_cone, t_screen;
  NewForceClosureOptions all_options;
  NewForceClosureOptions best_options;
  best_options.best_basis_only = true;
  NewForceClosureOptions best_simplex_options = best_options;
  best_simplex_options.basis.measure = BasisQuality::kSimplexVolume;
  NewForceClosureTest test(all_options), best(best_options), best_simplex(best_simplex_options);
  WrenchMatrix first(6, 9), all(6, 12), gammas(6, 4);
  std::vector<char> fresh(static_cast<std::size_t>(tried)), edges(fresh.size()), bst(fresh.size()), screened(fresh.size());
  ForceCone cone;
  Eigen::Matrix3Xd inward(3, 3);
  int attempts = 0;
  while (static_cast<int>(rows.size()) < triples && attempts < 100 * triples) {
    ++attempts;
    int f[3];
    for (int& x : f) x = static_cast<int>(rng.index(static_cast<std::uint64_t>(count)));
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
    Eigen::MatrixXd pts(3, 3);
    for (int k = 0; k < 3; ++k) pts.row(k) = o.positions.row(f[k]);
    if (!non_aligned(pts, 0.05)) continue;
    for (int k = 0; k < 3; ++k) first.middleCols(3 * k, 3) = o.edges.middleCols(3 * f[k], 3);
    if (hull_force_closure(first).force_closure) continue;  // "not in force closure" (5.2.1)
    Clock::time_point t = Clock::now();
    test.reset(first);
    t_setup.push_back(us_since(t));
    t = Clock::now();
    const bool closed = test.first_fingers_closure();
    t_bound.push_back(us_since(t));
    // The planner's force-cone screen (force_cone_screen): its set-up per draw and its verdict
    // on every 4th finger (the normal wrench's force part).
    t = Clock::now();
    for (int k = 0; k < 3; ++k) inward.col(k) = -o.normals.row(f[k]).transpose();
    cone.reset(first.topRows(3), smallest_cap_axis(inward));
    t_cone.push_back(us_since(t));
    t = Clock::now();
    for (int i = 0; i < tried; ++i) {
      screened[static_cast<std::size_t>(i)] = cone.excludes(-o.normal.col(o.fourth[static_cast<std::size_t>(i)]).head<3>());
    }
    t_screen.push_back(us_since(t) / tried);
    if (closed) {  // qhull said not force closure: the facet search should agree
      char note[200];
      std::snprintf(note, sizeof note, "facet search: force closure, qhull: not: %s fingers %d %d %d", o.name.c_str(), f[0], f[1], f[2]);
      totals.notes.push_back(note);
    }
    if (test.basis_count() == 0) continue;
    best.reset(first);
    best_simplex.reset(first);
    double q_simplex = 0.0;
    for (const WrenchBasis& b : test.bases()) q_simplex = std::max(q_simplex, b.simplex_volume);
    Row row{test.quality(), q_simplex, 0, 0, 0, 0, 0, 0, 0, 0};
    // The new tests, timed over the whole vertex loop (a test is tens of ns: timing each call
    // would measure the clock).
    t = Clock::now();
    for (int i = 0; i < tried; ++i) fresh[static_cast<std::size_t>(i)] = test.test(o.normal.col(o.fourth[static_cast<std::size_t>(i)])).accepted;
    t_new.push_back(us_since(t) / tried);
    t = Clock::now();
    for (int i = 0; i < tried; ++i) {
      const int d = o.fourth[static_cast<std::size_t>(i)];
      gammas.col(0) = o.normal.col(d);
      gammas.rightCols(3) = o.edges.middleCols(3 * d, 3);
      edges[static_cast<std::size_t>(i)] = test.test(gammas).accepted;
    }
    t_edges.push_back(us_since(t) / tried);
    t = Clock::now();
    for (int i = 0; i < tried; ++i) bst[static_cast<std::size_t>(i)] = best.test(o.normal.col(o.fourth[static_cast<std::size_t>(i)])).accepted;
    t_best.push_back(us_since(t) / tried);
    for (int i = 0; i < tried; ++i) {
      const int d = o.fourth[static_cast<std::size_t>(i)];
      const std::size_t u = static_cast<std::size_t>(i);
      if (d == f[0] || d == f[1] || d == f[2]) continue;
      ++row.tried;
      all << first, o.edges.middleCols(3 * d, 3);
      t = Clock::now();
      const HullForceClosureResult hull = hull_force_closure(all);
      t_hull.push_back(us_since(t));
      t = Clock::now();
      const LpForceClosureResult lp = lp_force_closure(all);
      t_lp.push_back(us_since(t));
      ++totals.candidates;
      row.classic += hull.force_closure;
      row.lp += lp.force_closure;
      row.fresh += fresh[u];
      row.edges += edges[u];
      row.best += bst[u];
      row.best_simplex += best_simplex.test(o.normal.col(d)).accepted;
      totals.screened += screened[u];
      totals.screened_but_accepted += screened[u] && (fresh[u] || bst[u]);
      row.screened += screened[u];
      totals.new_not_lp += fresh[u] && !lp.force_closure;
      totals.edges_not_lp += edges[u] && !lp.force_closure;
      totals.best_not_lp += bst[u] && !lp.force_closure;
      if ((fresh[u] || edges[u] || bst[u]) && !lp.force_closure) {
        gammas.col(0) = o.normal.col(d);
        gammas.rightCols(3) = o.edges.middleCols(3 * d, 3);
        const NewForceClosureOutcome why = test.test(gammas);
        char note[320];
        std::snprintf(note, sizeof note,
                      "new accepted, LP rejected: %s fingers %d %d %d + %d: beta max %.3e, |beta|max %.3e; LP margin %.3e; qhull quality %.3e",
                      o.name.c_str(), f[0], f[1], f[2], d, why.coefficients.maxCoeff(),
                      why.coefficients.cwiseAbs().maxCoeff(), lp.margin, hull.quality);
        totals.notes.push_back(note);
      }
      totals.hull_errors += hull.status == HullForceClosureStatus::kQhullError;
      if (hull.force_closure != lp.force_closure) {
        ++totals.hull_lp_disagree;
        char note[320];
        std::snprintf(note, sizeof note, "qhull %s, LP %s: %s fingers %d %d %d + %d, qhull quality %.3e, LP margin %.3e, LP residual %.3e, glpk status %d",
                      hull.force_closure ? "FC" : "not FC", lp.force_closure ? "FC" : "not FC", o.name.c_str(),
                      f[0], f[1], f[2], d, hull.quality, lp.margin, lp.residual, lp.glpk_status);
        totals.notes.push_back(note);
        totals.worst_disagreement_quality = std::max(totals.worst_disagreement_quality, std::abs(hull.quality));
        totals.worst_disagreement_margin = std::max(totals.worst_disagreement_margin, lp.margin);
      }
    }
    rows.push_back(row);
  }
  if (rows.empty()) {
    std::printf("\n## %s: no 3-finger location found\n", o.name.c_str());
    o.thresholds = {0, 0, 0, 0, 0};
    return;
  }
  // Thresholds Th0 = 0 < Th1 < ... < Th4: the thesis chose them empirically per object (5.2.1);
  // here they are the 0/25/50/75/90 % quantiles of quality(L) over the sampled locations. Table
  // 5.4 is printed for the default basis measure (volume of the unit-normalised wrenches) and, on
  // the sphere, for eq. 4.29 as printed (wrench_basis.h); the rapidity tables use the default.
  auto quantile_thresholds = [&](bool simplex) {
    std::vector<double> q;
    for (const Row& r : rows) q.push_back(simplex ? r.q_simplex : r.q);
    std::sort(q.begin(), q.end());
    std::vector<double> th{0.0};
    for (double p : {0.25, 0.5, 0.75, 0.9}) th.push_back(q[static_cast<std::size_t>(p * static_cast<double>(q.size() - 1))]);
    return th;
  };
  o.thresholds = quantile_thresholds(false);
  for (const bool simplex : {false, true}) {
    if (simplex && !print_simplex) continue;
    const std::vector<double> th = quantile_thresholds(simplex);
    std::printf("\n## %s: table 5.4, completeness, quality(L) = %s (mean 4th-finger solutions per 3-finger location, %zu locations, %d of %d candidates tried as 4th finger)\n",
                o.name.c_str(), simplex ? "eq. 4.29 as printed (simplex volume / h_max^6)" : "normalised volume |det|/prod|b_i| (default)",
                rows.size(), tried, count);
    std::printf("| Th | value | nL | classic (qhull) | LP | new normal | new/classic | new normal + edges | edges/classic | new best basis | best/classic | thesis classic | thesis new | thesis n/c |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    const double thesis[5][2] = {{315, 59}, {349, 82}, {366, 96}, {392, 118}, {419, 149}};
    for (std::size_t k = 0; k < th.size(); ++k) {
      double c = 0, l = 0, n = 0, e = 0, b = 0;
      int nl = 0;
      for (const Row& r : rows) {
        if ((simplex ? r.q_simplex : r.q) < th[k]) continue;
        ++nl;
        c += r.classic; l += r.lp; n += r.fresh; e += r.edges; b += simplex ? r.best_simplex : r.best;
      }
      std::printf("| Th%zu | %.4f | %d | %.1f | %.1f | %.1f | %.1f %% | %.1f | %.1f %% | %.1f | %.1f %% | %.0f | %.0f | %.1f %% |\n", k,
                  th[k], nl, c / nl, l / nl, n / nl, 100 * n / c, e / nl, 100 * e / c, b / nl,
                  100 * b / c, thesis[k][0], thesis[k][1], 100 * thesis[k][1] / thesis[k][0]);
    }
  }
  const Stats sh = stats(t_hull), sl = stats(t_lp), sn = stats(t_new), se = stats(t_edges),
              sb = stats(t_best), ss = stats(t_setup), sq = stats(t_bound), sc = stats(t_cone), sr = stats(t_screen);
  long tried_all = 0, fresh_all = 0, screened_all = 0;
  for (const Row& r : rows) {
    tried_all += r.tried;
    fresh_all += r.fresh;
    screened_all += r.screened;
  }
  std::printf("\n## %s: time per force-closure test (us; new tests: per 4th finger, averaged over each location's loop)\n", o.name.c_str());
  std::printf("| test | median | p95 | mean | ratio of medians to classic | ratio of p95 |\n|---|---|---|---|---|---|\n");
  std::printf("| classic qhull (12 wrenches) | %.2f | %.2f | %.2f | 1 | 1 |\n", sh.median, sh.p95, sh.mean);
  std::printf("| exact LP (GLPK) | %.2f | %.2f | %.2f | %.3f | %.3f |\n", sl.median, sl.p95, sl.mean, sl.median / sh.median, sl.p95 / sh.p95);
  std::printf("| new, normal wrench, all bases | %.4f | %.4f | %.4f | %.5f | %.5f |\n", sn.median, sn.p95, sn.mean, sn.median / sh.median, sn.p95 / sh.p95);
  std::printf("| new, normal + edges, all bases | %.4f | %.4f | %.4f | %.5f | %.5f |\n", se.median, se.p95, se.mean, se.median / sh.median, se.p95 / sh.p95);
  std::printf("| new, normal wrench, best basis | %.4f | %.4f | %.4f | %.5f | %.5f |\n", sb.median, sb.p95, sb.mean, sb.median / sh.median, sb.p95 / sh.p95);
  std::printf("| new set-up per 3 fingers (reset: elimination, Best_Basis) | %.3f | %.3f | %.3f | %.4f | %.4f |\n", ss.median, ss.p95, ss.mean, ss.median / sh.median, ss.p95 / sh.p95);
  std::printf("| are the 3 fingers force closure? (positive dependency, then the first facet of an open draw; per 3 fingers) | %.3f | %.3f | %.3f | %.4f | %.4f |\n", sq.median, sq.p95, sq.mean, sq.median / sh.median, sq.p95 / sh.p95);
  std::printf("| force-cone screen set-up per 3 fingers (ForceCone, smallest_cap_axis) | %.3f | %.3f | %.3f | %.4f | %.4f |\n", sc.median, sc.p95, sc.mean, sc.median / sh.median, sc.p95 / sh.p95);
  std::printf("| force-cone screen per 4th finger: excludes %.1f %% of them, %.1f %% of those the new test (normal, all bases) rejects | %.4f | %.4f | %.4f | %.5f | %.5f |\n",
              100.0 * static_cast<double>(screened_all) / static_cast<double>(tried_all),
              100.0 * static_cast<double>(screened_all) / static_cast<double>(tried_all - fresh_all), sr.median, sr.p95, sr.mean,
              sr.median / sh.median, sr.p95 / sh.p95);
}

// One planner configuration of the rapidity tables.
struct Variant {
  const char* name;
  ForceClosureMethod method;
  bool best_basis_only;
  int max_bases;
  NthFingerWrenches nth;
};

const Variant kClassic{"classic (qhull)", ForceClosureMethod::kClassic, false, 0, NthFingerWrenches::kNormal};
const Variant kVariants[] = {
    {"new, best basis, normal wrench (thesis 5.2.2)", ForceClosureMethod::kNew, true, 0, NthFingerWrenches::kNormal},
    {"new, 8 best bases, normal wrench", ForceClosureMethod::kNew, false, 8, NthFingerWrenches::kNormal},
    {"new, all bases, normal wrench (planner default)", ForceClosureMethod::kNew, false, 0, NthFingerWrenches::kNormal},
    {"new, all bases, normal + edges", ForceClosureMethod::kNew, false, 0, NthFingerWrenches::kNormalAndEdges},
};
constexpr std::size_t kVariantCount = sizeof kVariants / sizeof kVariants[0];

// Runs of one configuration: CPU and wall time per grasp found, Ferrari-Canny quality.
struct Runs {
  std::vector<double> cpu_ms, wall_ms, quality;
  std::vector<double> nth_tests;  // per grasp found: nth fingers tested (= first-finger draws that passed, at alpha 1)
  int found = 0, total = 0;
};

double grasp_quality(const Object& o, const GraspPlanResult& r) {
  WrenchMatrix all(6, 12);
  for (int k = 0; k < 4; ++k) all.middleCols(3 * k, 3) = o.edges.middleCols(3 * r.candidate_indices[static_cast<std::size_t>(k)], 3);
  return hull_force_closure(all).quality;
}

Runs run_planner(const Object& o, const Variant& v, double threshold, double alpha, int runs, std::uint64_t seed,
                 double budget_ms) {
  Runs out;
  for (int run = 0; run < runs; ++run) {
    GraspPlannerOptions p;
    p.wrenches = o.wrenches;
    p.method = v.method;
    p.new_test.best_basis_only = v.best_basis_only;
    p.new_test.basis.max_bases = v.max_bases;
    p.new_test.nth_wrenches = v.nth;
    p.quality_threshold = threshold;
    p.quality_quantile = 0.0;  // the tables' thresholds, nothing else
    p.alpha = alpha;
    p.seed = seed + static_cast<std::uint64_t>(run);
    p.compute_quality = false;
    p.time_budget_ms = budget_ms;
    const double c0 = thread_cpu_ms();
    const GraspPlanResult r = plan_grasp(*o.candidates, p);
    const double cpu = thread_cpu_ms() - c0;
    ++out.total;
    if (r.status != GraspStatus::kForceClosure) continue;
    out.nth_tests.push_back(static_cast<double>(r.nth_tests));
    ++out.found;
    out.cpu_ms.push_back(cpu);
    out.wall_ms.push_back(r.elapsed_ms);
    out.quality.push_back(grasp_quality(o, r));
  }
  return out;
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

struct Worst {
  double median = 0, mean = 0;
};

void print_row(const char* label, const Runs& c, const Runs& n, Worst& worst) {
  const Stats cc = stats(c.cpu_ms), nc = stats(n.cpu_ms), cw = stats(c.wall_ms), nw = stats(n.wall_ms);
  const double r_med = nc.median / cc.median, r_mean = nc.mean / cc.mean;
  worst.median = std::max(worst.median, r_med);
  worst.mean = std::max(worst.mean, r_mean);
  std::printf("| %s | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.1f %% | %.1f %% | %.1f %% | %.1f %% | %d/%d | %d/%d |\n", label,
              cc.mean, cc.median, cc.p95, nc.mean, nc.median, nc.p95, 100 * r_mean, 100 * r_med, 100 * nc.p95 / cc.p95,
              100 * nw.median / cw.median, n.found, n.total, c.found, c.total);
}

const char* kRowHeader =
    "| %s | classic mean | classic median | classic p95 | new mean | new median | new p95 | n/c means | n/c medians | n/c p95 | n/c wall medians | found new | found classic |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";

// CPU ms of a planner call that makes exactly `draws` passing draws of the first fingers at
// alpha = 1 (same draw path as both planners: non-aligned, quality(L) >= threshold, not force
// closure) and tests one nth finger on each with a test that never accepts (new test, every
// basis, an unreachable tolerance), mean over runs.
double probe_draws_ms(const Object& o, double threshold, std::int64_t draws, int runs, std::uint64_t seed,
                      bool closed_form = true) {
  std::vector<double> cpu;
  for (int run = 0; run < runs; ++run) {
    GraspPlannerOptions p;
    p.wrenches = o.wrenches;
    p.new_test.tolerance = 1e300;
    p.closed_form_quality = closed_form;
    p.quality_threshold = threshold;
    p.quality_quantile = 0.0;
    p.alpha = 1.0;
    p.seed = seed + static_cast<std::uint64_t>(run);
    p.compute_quality = false;
    p.force_cone_screen = false;  // every probe draw reaches the (free) test, as the floor assumes
    p.max_nth_tests = draws;
    p.time_budget_ms = 0.0;
    const double c0 = thread_cpu_ms();
    const GraspPlanResult r = plan_grasp(*o.candidates, p);
    cpu.push_back(thread_cpu_ms() - c0);
    if (r.status == GraspStatus::kForceClosure || r.nth_tests != draws) {
      std::fprintf(stderr, "bench_fc: draw probe made %ld nth tests, not %ld\n", static_cast<long>(r.nth_tests),
                   static_cast<long>(draws));
      std::exit(1);
    }
  }
  return mean_of(cpu);
}

void rapidity_tables(const Object& o, int runs, std::uint64_t seed, double budget_ms) {
  // Classic runs once per cell; every variant sees the same seeds and candidates.
  std::vector<Runs> classic_alpha, classic_th;
  std::vector<std::vector<Runs>> new_alpha(kVariantCount), new_th(kVariantCount);
  for (int a = 0; a <= 10; ++a) {
    classic_alpha.push_back(run_planner(o, kClassic, o.thresholds[4], a / 10.0, runs, seed, budget_ms));
    for (std::size_t v = 0; v < kVariantCount; ++v)
      new_alpha[v].push_back(run_planner(o, kVariants[v], o.thresholds[4], a / 10.0, runs, seed, budget_ms));
  }
  for (std::size_t k = 0; k < o.thresholds.size(); ++k) {
    classic_th.push_back(run_planner(o, kClassic, o.thresholds[k], 1.0, runs, seed, budget_ms));
    for (std::size_t v = 0; v < kVariantCount; ++v)
      new_th[v].push_back(run_planner(o, kVariants[v], o.thresholds[k], 1.0, runs, seed, budget_ms));
  }
  std::vector<Worst> worst(kVariantCount);
  for (std::size_t v = 0; v < kVariantCount; ++v) {
    std::printf("\n## %s: table 5.5, time per force-closure grasp (CPU ms) at Th4 = %.4f, %d runs per row; new = %s\n",
                o.name.c_str(), o.thresholds[4], runs, kVariants[v].name);
    std::printf(kRowHeader, "alpha");
    for (int a = 0; a <= 10; ++a) {
      char label[16];
      std::snprintf(label, sizeof label, "%.1f", a / 10.0);
      print_row(label, classic_alpha[static_cast<std::size_t>(a)], new_alpha[v][static_cast<std::size_t>(a)], worst[v]);
    }
    std::printf("\n## %s: table 5.6, time per force-closure grasp (CPU ms) at alpha = 1, %d runs per row; new = %s\n",
                o.name.c_str(), runs, kVariants[v].name);
    std::printf(kRowHeader, "threshold");
    for (std::size_t k = 0; k < o.thresholds.size(); ++k) {
      print_row(("Th" + std::to_string(k)).c_str(), classic_th[k], new_th[v][k], worst[v]);
    }
  }
  std::printf("\n## %s: table 5.7, mean Ferrari-Canny quality of the grasps found at alpha = 1 (torque / %.4f m)\n",
              o.name.c_str(), o.length);
  std::printf("| threshold | classic |");
  for (std::size_t v = 0; v < kVariantCount; ++v) std::printf(" %s | n/c |", kVariants[v].name);
  std::printf(" thesis classic | thesis new | thesis n/c |\n|---|---|");
  for (std::size_t v = 0; v < kVariantCount; ++v) std::printf("---|---|");
  std::printf("---|---|---|\n");
  const double thesis[5][2] = {{0.0689, 0.1431}, {0.0700, 0.1445}, {0.0731, 0.1458}, {0.0826, 0.1545}, {0.0955, 0.1627}};
  for (std::size_t k = 0; k < o.thresholds.size(); ++k) {
    const double qc = mean_of(classic_th[k].quality);
    std::printf("| Th%zu | %.4f |", k, qc);
    for (std::size_t v = 0; v < kVariantCount; ++v) {
      const double qn = mean_of(new_th[v][k].quality);
      std::printf(" %.4f | %.3f |", qn, qn / qc);
    }
    std::printf(" %.4f | %.4f | %.3f |\n", thesis[k][0], thesis[k][1], thesis[k][1] / thesis[k][0]);
  }
  // Why alpha = 1 rows are hard to win: every method pays for the draws of the first fingers
  // (uniform, non-aligned, quality(L) >= Th, not force closure on their own), and at alpha = 1
  // each draw gets one nth finger. A test that cost nothing and were as complete as qhull would
  // still need the classic planner's passing draws per grasp D: floor = P(1) + (D - 1) x d, with
  // P(k) the time of a call making k passing draws and d = (P(21) - P(1)) / 20 the cost of one
  // more (each probe draw also pays one rejected new test, ~0.3 us: the floor is a hair high).
  // The same probes with closed_form_quality off give d as the elimination alone decides the
  // threshold: the baseline of the closed form (ThreeFingerVolumes), measured in the same run.
  std::printf("\n## %s: floor at alpha = 1: time per grasp of a free test as complete as qhull (shared draws only), %d runs per probe\n",
              o.name.c_str(), runs);
  std::printf("| threshold | classic ms per grasp (mean) | classic passing draws per grasp D (mean) | first call P(1) ms | ms per further passing draw d | d, elimination only | closed form speed-up of d | floor ms | floor / classic | ");
  for (std::size_t v = 0; v < kVariantCount; ++v) std::printf("%s / classic (means) | ", kVariants[v].name);
  std::printf("\n|---|---|---|---|---|---|---|---|---|");
  for (std::size_t v = 0; v < kVariantCount; ++v) std::printf("---|");
  std::printf("\n");
  for (std::size_t k = 0; k < o.thresholds.size(); ++k) {
    const double classic_ms = mean_of(classic_th[k].cpu_ms);
    const double draws = mean_of(classic_th[k].nth_tests);
    const double first = probe_draws_ms(o, o.thresholds[k], 1, runs, seed);
    const double more = (probe_draws_ms(o, o.thresholds[k], 21, runs, seed) - first) / 20.0;
    const double first_eliminated = probe_draws_ms(o, o.thresholds[k], 1, runs, seed, false);
    const double more_eliminated =
        (probe_draws_ms(o, o.thresholds[k], 21, runs, seed, false) - first_eliminated) / 20.0;
    const double floor_ms = first + std::max(0.0, draws - 1.0) * more;
    std::printf("| Th%zu | %.4f | %.2f | %.4f | %.4f | %.4f | %.2f x | %.4f | %.1f %% | ", k, classic_ms, draws, first, more,
                more_eliminated, more_eliminated / more, floor_ms, 100 * floor_ms / classic_ms);
    for (std::size_t v = 0; v < kVariantCount; ++v) std::printf("%.1f %% | ", 100 * mean_of(new_th[v][k].cpu_ms) / classic_ms);
    std::printf("\n");
  }
  std::printf("\n## %s: worst ratio over the 16 rows of tables 5.5 and 5.6 (target: new <= 10 %% of classic per grasp)\n", o.name.c_str());
  std::printf("| new | worst n/c medians | worst n/c means |\n|---|---|---|\n");
  for (std::size_t v = 0; v < kVariantCount; ++v)
    std::printf("| %s | %.1f %% | %.1f %% |\n", kVariants[v].name, 100 * worst[v].median, 100 * worst[v].mean);
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int sphere_triples = 150, mug_triples = 20, tool_triples = 20, runs = 100, max_fourth = 800;
  std::uint64_t seed = 1;
  std::string tools_dir = std::string(GBC_SOURCE_DIR) + "/../shared/data/workshop-tools";
  std::string tools = "Hammer,Screwdriver";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--sphere-triples")) sphere_triples = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--mug-triples")) mug_triples = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--tool-triples")) tool_triples = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--max-fourth")) max_fourth = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--seed")) seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--tools-dir")) tools_dir = argv[i + 1];
    else if (!std::strcmp(argv[i], "--tools")) tools = argv[i + 1];
    else {
      std::fprintf(stderr,
                   "usage: bench_fc [--sphere-triples N] [--mug-triples N] [--tool-triples N] [--runs R] [--seed S] "
                   "[--tools-dir DIR] [--tools A,B] [--max-fourth K]\n");
      return 2;
    }
  }
  if (argc % 2 == 0) {
    std::fprintf(stderr, "bench_fc: option %s needs a value\n", argv[argc - 1]);
    return 2;
  }
  std::printf("# bench_fc: mu = 0.5, m = 3, n = 4, torque scaled by the characteristic length, seed %llu\n",
              static_cast<unsigned long long>(seed));
  std::vector<Object> objects;
  std::vector<int> object_triples;
  objects.push_back(make_sphere());
  object_triples.push_back(sphere_triples);
  objects.push_back(make_mug_handle());
  object_triples.push_back(mug_triples);
  const std::vector<std::string> tool_list = split(tools);
  if (!tool_list.empty()) {
    if (!std::filesystem::exists(tools_dir)) {
      std::printf("workshop tools: skipped, %s not found\n", tools_dir.c_str());
    } else {
      const HandleClassifier model = HandleClassifier::load(std::string(GBC_SOURCE_DIR) + "/common/classify/model/handle_model.yml");
      for (const std::string& tool : tool_list) {
        Object o;
        if (!make_tool_handle(tools_dir, tool, model, o)) continue;
        objects.push_back(std::move(o));
        object_triples.push_back(tool_triples);
      }
    }
  }
  for (Object& o : objects) prepare(o, max_fourth, seed);
  Totals totals;
  for (std::size_t i = 0; i < objects.size(); ++i) completeness(objects[i], object_triples[i], seed, i == 0, totals);
  std::printf("\n## soundness over %ld candidates (all objects)\n", totals.candidates);
  std::printf("| check | count |\n|---|---|\n");
  std::printf("| new (normal, all bases) accepted, LP rejected | %ld |\n", totals.new_not_lp);
  std::printf("| new (normal + edges, all bases) accepted, LP rejected | %ld |\n", totals.edges_not_lp);
  std::printf("| new (best basis) accepted, LP rejected | %ld |\n", totals.best_not_lp);
  std::printf("| force-cone screen excluded (%ld), new (normal, all bases or best basis) accepted | %ld |\n", totals.screened,
              totals.screened_but_accepted);
  std::printf("| qhull != LP | %ld (agreement %.4f %%; qhull errors %ld; largest |hull quality| among them %.2e, largest LP margin %.2e) |\n",
              totals.hull_lp_disagree,
              100.0 * (1.0 - static_cast<double>(totals.hull_lp_disagree) / static_cast<double>(totals.candidates)),
              totals.hull_errors, totals.worst_disagreement_quality, totals.worst_disagreement_margin);
  for (const std::string& note : totals.notes) std::printf("  - %s\n", note.c_str());
  if (runs <= 0) return 0;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    // The sphere gets every run; the handles half (their classic runs are longer).
    rapidity_tables(objects[i], i == 0 ? runs : std::max(1, runs / 2), seed, i == 0 ? 5000.0 : 2000.0);
  }
  return 0;
}
