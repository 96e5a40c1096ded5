// bench_fc: the thesis' experiments of 5.2 (tables 5.4-5.7) on the 762-vertex UV sphere and on
// the mug's handle, with the same contacts for every method, plus per-test times and soundness
// against the exact LP. Prints tables; not a ctest.
//
//   bench_fc [--sphere-triples N] [--mug-triples N] [--runs R] [--seed S]
//
// Conventions: mu = 0.5, m = 3, n = 4; torques scaled by the object's characteristic length
// (sphere radius; the mug's enclosing radius about its centre of mass), so qualities compare
// with the thesis' unit-scale numbers.
#include <algorithm>
#include <memory>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "grasp/contact_wrenches.h"
#include "grasp/grasp_planner.h"
#include "grasp/grasp_random.h"
#include "grasp/hull_force_closure.h"
#include "grasp/new_force_closure.h"
#include "lp_force_closure.h"
#include "mesh/mass_properties.h"
#include "mesh/vertex_normals.h"
#include "shapes/named_objects.h"
#include "shapes/uv_sphere.h"

namespace {

using namespace gbc;
using Clock = std::chrono::steady_clock;

double us_since(Clock::time_point t) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t).count();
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
  s.mean = sum / v.size();
  s.median = v[v.size() / 2];
  s.p95 = v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * v.size()))];
  return s;
}

struct Object {
  std::string name;
  Eigen::MatrixXd positions, normals;
  Eigen::Vector3d com;
  double length = 0;
  WrenchOptions wrenches;
  WrenchMatrix edges, normal;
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
  return o;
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
  o.positions.resize(static_cast<Eigen::Index>(rows.size()), 3);
  o.normals.resize(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    o.positions.row(static_cast<Eigen::Index>(k)) = v.row(rows[k]);
    o.normals.row(static_cast<Eigen::Index>(k)) = n.row(rows[k]);
  }
  o.com = compute_mass_properties(v, mug.mesh.faces()).centroid;
  o.length = characteristic_length(v, o.com);
  std::printf("mug: %d vertices, handle %zu vertices, characteristic length %.4f m\n",
              static_cast<int>(v.rows()), rows.size(), o.length);
  return o;
}

void prepare(Object& o) {
  o.wrenches.torque_length = o.length;
  candidate_wrenches(o.positions, o.normals, o.com, o.wrenches, o.edges, o.normal);
  o.candidates = std::make_unique<GraspCandidates>(o.positions, o.normals, o.com, o.wrenches);
}

struct Totals {
  long candidates = 0;
  long new_not_lp = 0, edges_not_lp = 0, best_not_lp = 0;
  long hull_lp_disagree = 0, hull_errors = 0;
  double worst_disagreement_quality = 0, worst_disagreement_margin = 0;
  std::vector<std::string> notes;  // every new-accepted, LP-rejected candidate, explained
};

// Table 5.4 (completeness) and per-test times and soundness, on sampled 3-finger locations.
void completeness(Object& o, int triples, std::uint64_t seed, Totals& totals) {
  const int count = static_cast<int>(o.positions.rows());
  GraspRandom rng(seed);
  struct Row {
    double q, q_simplex;  // quality(L): normalised volume (default) and eq. 4.29 as printed
    int classic, lp, fresh, edges, best, best_simplex;
  };
  std::vector<Row> rows;
  std::vector<double> t_hull, t_lp, t_new, t_edges, t_best, t_setup;
  NewForceClosureOptions all_options;
  WrenchMatrix first(6, 9), all(6, 12), gammas(6, 4);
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
    const Clock::time_point s0 = Clock::now();
    const NewForceClosureTest test(first, all_options);
    t_setup.push_back(us_since(s0));
    if (test.bases().empty()) continue;
    NewForceClosureOptions best_options;
    best_options.best_basis_only = true;
    const NewForceClosureTest best(first, best_options);
    best_options.basis.measure = BasisQuality::kSimplexVolume;
    const NewForceClosureTest best_simplex(first, best_options);
    double q_simplex = 0.0;
    for (const WrenchBasis& b : test.bases()) q_simplex = std::max(q_simplex, b.simplex_volume);
    Row row{test.quality(), q_simplex, 0, 0, 0, 0, 0, 0};
    std::vector<char> fresh(static_cast<std::size_t>(count)), edges(fresh.size()), bst(fresh.size());
    // The new tests, timed over the whole vertex loop (a test is tens of ns: timing each call
    // would measure the clock).
    Clock::time_point t = Clock::now();
    for (int d = 0; d < count; ++d) fresh[d] = test.test(o.normal.col(d)).accepted;
    t_new.push_back(us_since(t) / count);
    t = Clock::now();
    for (int d = 0; d < count; ++d) {
      gammas.col(0) = o.normal.col(d);
      gammas.rightCols(3) = o.edges.middleCols(3 * d, 3);
      edges[d] = test.test(gammas).accepted;
    }
    t_edges.push_back(us_since(t) / count);
    t = Clock::now();
    for (int d = 0; d < count; ++d) bst[d] = best.test(o.normal.col(d)).accepted;
    t_best.push_back(us_since(t) / count);
    for (int d = 0; d < count; ++d) {
      if (d == f[0] || d == f[1] || d == f[2]) continue;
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
      row.fresh += fresh[d];
      row.edges += edges[d];
      row.best += bst[d];
      row.best_simplex += best_simplex.test(o.normal.col(d)).accepted;
      totals.new_not_lp += fresh[d] && !lp.force_closure;
      totals.edges_not_lp += edges[d] && !lp.force_closure;
      if ((fresh[d] || edges[d] || bst[d]) && !lp.force_closure) {
        gammas.col(0) = o.normal.col(d);
        gammas.rightCols(3) = o.edges.middleCols(3 * d, 3);
        const NewForceClosureOutcome why = test.test(gammas);
        char note[256];
        std::snprintf(note, sizeof note,
                      "new accepted, LP rejected: %s fingers %d %d %d + %d: beta max %.3e, |beta|max %.3e; LP margin %.3e; qhull quality %.3e",
                      o.name.c_str(), f[0], f[1], f[2], d, why.coefficients.maxCoeff(),
                      why.coefficients.cwiseAbs().maxCoeff(), lp.margin, hull.quality);
        totals.notes.push_back(note);
      }
      totals.best_not_lp += bst[d] && !lp.force_closure;
      totals.hull_errors += hull.status == HullForceClosureStatus::kQhullError;
      if (hull.force_closure != lp.force_closure) {
        ++totals.hull_lp_disagree;
        char note[256];
        std::snprintf(note, sizeof note, "qhull %s, LP %s: %s fingers %d %d %d + %d, qhull quality %.3e, LP margin %.3e, LP residual %.3e, glpk status %d",
                      hull.force_closure ? "FC" : "not FC", lp.force_closure ? "FC" : "not FC", o.name.c_str(),
                      f[0], f[1], f[2], d, hull.quality, lp.margin, lp.residual, lp.glpk_status);
        totals.notes.push_back(note);
        totals.worst_disagreement_quality =
            std::max(totals.worst_disagreement_quality, std::abs(hull.quality));
        totals.worst_disagreement_margin = std::max(totals.worst_disagreement_margin, lp.margin);
      }
    }
    rows.push_back(row);
  }
  // Thresholds Th0 = 0 < Th1 < ... < Th4: the thesis chose them empirically per object (5.2.1);
  // here they are the 0/25/50/75/90 % quantiles of quality(L) over the sampled locations. Table
  // 5.4 is printed for both basis measures (wrench_basis.h): the default (volume of the
  // unit-normalised wrenches) and eq. 4.29 as printed; the rapidity tables use the default.
  auto quantile_thresholds = [&](bool simplex) {
    std::vector<double> q;
    for (const Row& r : rows) q.push_back(simplex ? r.q_simplex : r.q);
    std::sort(q.begin(), q.end());
    std::vector<double> th{0.0};
    for (double p : {0.25, 0.5, 0.75, 0.9}) th.push_back(q[static_cast<std::size_t>(p * (q.size() - 1))]);
    return th;
  };
  o.thresholds = quantile_thresholds(false);
  for (const bool simplex : {false, true}) {
    const std::vector<double> th = quantile_thresholds(simplex);
    std::printf("\n## %s: table 5.4, completeness, quality(L) = %s (mean 4th-finger solutions per 3-finger location, %zu locations, %d candidates each)\n",
                o.name.c_str(), simplex ? "eq. 4.29 as printed (simplex volume / h_max^6)" : "normalised volume |det|/prod|b_i| (default)",
                rows.size(), count - 3);
    std::printf("| Th | value | nL | classic (qhull) | LP | new normal | new/classic | new all edges | edges/classic | new best basis | best/classic | thesis classic | thesis new | thesis n/c |\n");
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
              sb = stats(t_best), ss = stats(t_setup);
  std::printf("\n## %s: time per force-closure test (us)\n", o.name.c_str());
  std::printf("| test | median | p95 | mean | ratio of medians to classic |\n|---|---|---|---|---|\n");
  std::printf("| classic qhull (12 wrenches) | %.2f | %.2f | %.2f | 1 |\n", sh.median, sh.p95, sh.mean);
  std::printf("| exact LP (GLPK) | %.2f | %.2f | %.2f | %.3f |\n", sl.median, sl.p95, sl.mean, sl.median / sh.median);
  std::printf("| new, normal wrench, all bases | %.4f | %.4f | %.4f | %.5f |\n", sn.median, sn.p95, sn.mean, sn.median / sh.median);
  std::printf("| new, normal + edges, all bases | %.4f | %.4f | %.4f | %.5f |\n", se.median, se.p95, se.mean, se.median / sh.median);
  std::printf("| new, normal wrench, best basis (normalised volume) | %.4f | %.4f | %.4f | %.5f |\n", sb.median, sb.p95, sb.mean, sb.median / sh.median);
  std::printf("| new set-up per 3 fingers (all bases enumerated, factorised) | %.2f | %.2f | %.2f | %.4f |\n", ss.median, ss.p95, ss.mean, ss.median / sh.median);
}

struct Cell {
  Stats classic_ms, new_ms;
  double classic_quality = 0, new_quality = 0;
  int classic_found = 0, new_found = 0;
};

double grasp_quality(const Object& o, const GraspPlanResult& r) {
  WrenchMatrix all(6, 12);
  for (int k = 0; k < 4; ++k) all.middleCols(3 * k, 3) = o.edges.middleCols(3 * r.candidate_indices[k], 3);
  return hull_force_closure(all).quality;
}

Cell rapidity(const Object& o, double threshold, double alpha, int runs, std::uint64_t seed,
              bool best_basis_only) {
  Cell cell;
  std::vector<double> tc, tn;
  double qc = 0, qn = 0;
  for (int run = 0; run < runs; ++run) {
    GraspPlannerOptions p;
    p.wrenches = o.wrenches;
    p.quality_threshold = threshold;
    p.alpha = alpha;
    p.seed = seed + static_cast<std::uint64_t>(run);
    p.compute_quality = false;
    p.time_budget_ms = 5000;
    p.new_test.best_basis_only = best_basis_only;
    p.method = ForceClosureMethod::kClassic;
    const GraspPlanResult c = plan_grasp(*o.candidates, p);
    p.method = ForceClosureMethod::kNew;
    const GraspPlanResult n = plan_grasp(*o.candidates, p);
    if (c.status == GraspStatus::kForceClosure) {
      tc.push_back(c.elapsed_ms);
      qc += grasp_quality(o, c);
      ++cell.classic_found;
    }
    if (n.status == GraspStatus::kForceClosure) {
      tn.push_back(n.elapsed_ms);
      qn += grasp_quality(o, n);
      ++cell.new_found;
    }
  }
  cell.classic_ms = stats(tc);
  cell.new_ms = stats(tn);
  cell.classic_quality = cell.classic_found ? qc / cell.classic_found : 0;
  cell.new_quality = cell.new_found ? qn / cell.new_found : 0;
  return cell;
}

void print_cell(const char* label, const Cell& c) {
  std::printf("| %s | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.1f %% | %.1f %% | %d/%d |\n", label,
              c.classic_ms.mean, c.classic_ms.median, c.classic_ms.p95, c.new_ms.mean, c.new_ms.median,
              c.new_ms.p95, 100 * c.new_ms.mean / c.classic_ms.mean,
              100 * c.new_ms.median / c.classic_ms.median, c.new_found, c.classic_found);
}

void rapidity_tables(const Object& o, int runs, std::uint64_t seed) {
  const char* header =
      "| %s | classic mean | classic median | classic p95 | new mean | new median | new p95 | n/c means | n/c medians | found new/classic |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  std::printf("\n## %s: table 5.5, time per force-closure grasp (ms) at Th4 = %.4f, %d runs per row (new: normal wrench, best basis)\n",
              o.name.c_str(), o.thresholds[4], runs);
  std::printf(header, "alpha");
  for (int a = 0; a <= 10; ++a) {
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", a / 10.0);
    print_cell(label, rapidity(o, o.thresholds[4], a / 10.0, runs, seed, true));
  }
  std::vector<Cell> cells;
  std::printf("\n## %s: table 5.6, time per force-closure grasp (ms) at alpha = 1 (new: normal wrench, best basis)\n",
              o.name.c_str());
  std::printf(header, "threshold");
  for (std::size_t k = 0; k < o.thresholds.size(); ++k) {
    cells.push_back(rapidity(o, o.thresholds[k], 1.0, runs, seed, true));
    print_cell(("Th" + std::to_string(k)).c_str(), cells.back());
  }
  std::printf("\n## %s: table 5.7, mean Ferrari-Canny quality of the grasps found at alpha = 1\n", o.name.c_str());
  std::printf("| threshold | classic | new | n/c | thesis classic | thesis new | thesis n/c |\n|---|---|---|---|---|---|---|\n");
  const double thesis[5][2] = {{0.0689, 0.1431}, {0.0700, 0.1445}, {0.0731, 0.1458}, {0.0826, 0.1545}, {0.0955, 0.1627}};
  for (std::size_t k = 0; k < cells.size(); ++k) {
    std::printf("| Th%zu | %.4f | %.4f | %.3f | %.4f | %.4f | %.3f |\n", k, cells[k].classic_quality,
                cells[k].new_quality, cells[k].new_quality / cells[k].classic_quality, thesis[k][0],
                thesis[k][1], thesis[k][1] / thesis[k][0]);
  }
  std::printf("\n## %s: variant, new with all bases (normal wrench), alpha = 1\n", o.name.c_str());
  std::printf(header, "threshold");
  for (std::size_t k = 0; k < o.thresholds.size(); k += 2) {
    const Cell c = rapidity(o, o.thresholds[k], 1.0, runs, seed, false);
    print_cell(("Th" + std::to_string(k)).c_str(), c);
    std::printf("|   quality classic %.4f new %.4f (n/c %.3f) | | | | | | | | | |\n", c.classic_quality,
                c.new_quality, c.new_quality / c.classic_quality);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int sphere_triples = 200, mug_triples = 40, runs = 100;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--sphere-triples")) sphere_triples = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--mug-triples")) mug_triples = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seed")) seed = std::strtoull(argv[i + 1], nullptr, 10);
    else {
      std::fprintf(stderr, "usage: bench_fc [--sphere-triples N] [--mug-triples N] [--runs R] [--seed S]\n");
      return 2;
    }
  }
  std::printf("# bench_fc: mu = 0.5, m = 3, n = 4, torque scaled by the characteristic length\n");
  Object sphere = make_sphere();
  Object mug = make_mug_handle();
  prepare(sphere);
  prepare(mug);
  Totals totals;
  completeness(sphere, sphere_triples, seed, totals);
  completeness(mug, mug_triples, seed, totals);
  std::printf("\n## soundness over %ld candidates (both objects)\n", totals.candidates);
  std::printf("| check | count |\n|---|---|\n");
  std::printf("| new (normal) accepted, LP rejected | %ld |\n", totals.new_not_lp);
  std::printf("| new (normal + edges) accepted, LP rejected | %ld |\n", totals.edges_not_lp);
  std::printf("| new (best basis) accepted, LP rejected | %ld |\n", totals.best_not_lp);
  std::printf("| qhull != LP | %ld (agreement %.4f %%; qhull errors %ld; largest |hull quality| among them %.2e, largest LP margin %.2e) |\n",
              totals.hull_lp_disagree,
              100.0 * (1.0 - static_cast<double>(totals.hull_lp_disagree) / totals.candidates),
              totals.hull_errors, totals.worst_disagreement_quality, totals.worst_disagreement_margin);
  for (const std::string& note : totals.notes) std::printf("  - %s\n", note.c_str());
  if (runs <= 0) return 0;
  rapidity_tables(sphere, runs, seed);
  rapidity_tables(mug, std::max(1, runs / 2), seed);
  return 0;
}
