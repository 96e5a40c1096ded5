#include "superquadric/fit_superquadric.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

namespace gbc {
namespace {

struct Candidate {
  SuperquadricParameters parameters;
  double score = INFINITY;  // trimmed mean |radial residual| on the exploration points, m
  SuperquadricModel model = SuperquadricModel::kRigid;
};

double trimmed_score(const Eigen::Matrix3Xd& points, const SuperquadricParameters& p, double keep) {
  const Eigen::VectorXd r = superquadric_residuals(points, p, SuperquadricCost::kRadialDistance);
  std::vector<double> a(static_cast<size_t>(r.size()));
  for (Eigen::Index i = 0; i < r.size(); ++i) a[static_cast<size_t>(i)] = std::abs(r(i));
  const size_t count = std::max<size_t>(1, static_cast<size_t>(keep * static_cast<double>(a.size())));
  std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(count - 1), a.end());
  double sum = 0.0;
  for (size_t i = 0; i < count; ++i) sum += a[i];
  const double score = sum / static_cast<double>(count);
  return std::isfinite(score) ? score : INFINITY;
}

// The noise of the points about their surface, m, as a Gaussian sigma: the median over the
// first `queries` points of the distance from each to a quadric height field fitted to its
// `neighbours` nearest other points in their principal frame (second order, so that curvature
// does not pass for noise), / 0.6745. Edges, outliers and the fit's own leverage bias it up a
// little; it only decides when a rigid fit is already as good as the data allow.
double estimate_noise(const Eigen::Matrix3Xd& cloud, int queries, int neighbours) {
  const Eigen::Index n = cloud.cols();
  const int k = static_cast<int>(std::min<Eigen::Index>(neighbours, n - 1));
  if (k < 8) return 0.0;
  queries = static_cast<int>(std::min<Eigen::Index>(queries, n));
  std::vector<std::pair<double, int>> d(static_cast<size_t>(n));
  std::vector<double> err;
  err.reserve(static_cast<size_t>(queries));
  Eigen::Matrix3Xd nb(3, k);
  Eigen::MatrixXd design(k, 6);
  Eigen::VectorXd height(k);
  for (int qi = 0; qi < queries; ++qi) {
    const Eigen::Vector3d q = cloud.col(qi);
    for (Eigen::Index i = 0; i < n; ++i) d[static_cast<size_t>(i)] = {(cloud.col(i) - q).squaredNorm(), static_cast<int>(i)};
    // The query itself (distance 0) sorts first; its k nearest others follow.
    std::nth_element(d.begin(), d.begin() + k, d.end());
    int c = 0;
    for (int j = 0; j <= k && c < k; ++j) {
      if (d[static_cast<size_t>(j)].second == qi) continue;
      nb.col(c++) = cloud.col(d[static_cast<size_t>(j)].second);
    }
    const Eigen::Vector3d mean = nb.rowwise().mean();
    const Eigen::Matrix3Xd centred = nb.colwise() - mean;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(centred * centred.transpose());
    const Eigen::Matrix3d axes = eig.eigenvectors();  // column 0: the normal (least variance)
    const Eigen::Matrix3Xd local = axes.transpose() * centred;
    const Eigen::RowVectorXd u = local.row(2), v = local.row(1);
    design.col(0).setOnes();
    design.col(1) = u.transpose();
    design.col(2) = v.transpose();
    design.col(3) = u.transpose().array().square();
    design.col(4) = (u.array() * v.array()).transpose();
    design.col(5) = v.transpose().array().square();
    height = local.row(0).transpose();
    const Eigen::VectorXd coeff = design.colPivHouseholderQr().solve(height);
    const Eigen::Vector3d lq = axes.transpose() * (q - mean);
    const double pred = coeff(0) + coeff(1) * lq.z() + coeff(2) * lq.y() + coeff(3) * lq.z() * lq.z() +
                        coeff(4) * lq.z() * lq.y() + coeff(5) * lq.y() * lq.y();
    const double e = std::abs(lq.x() - pred);
    if (std::isfinite(e)) err.push_back(e);
  }
  if (err.empty()) return 0.0;
  const auto mid = err.begin() + static_cast<std::ptrdiff_t>(err.size() / 2);
  std::nth_element(err.begin(), mid, err.end());
  return *mid / 0.6745;
}

// Frame whose z is principal axis `z_axis` (right-handed), with centre and sizes from the
// 2-98 % percentile box of the points in that frame.
SuperquadricParameters moment_start(const Eigen::Matrix3Xd& points, const PrincipalFrame& frame, int z_axis) {
  const int xa = (z_axis + 1) % 3;
  const int ya = (z_axis + 2) % 3;
  Eigen::Matrix3d r;
  r.col(0) = frame.axes.col(xa);
  r.col(1) = frame.axes.col(ya);
  r.col(2) = frame.axes.col(z_axis);
  if (r.determinant() < 0.0) r.col(0) = -r.col(0);
  const Eigen::Matrix3Xd local = r.transpose() * (points.colwise() - frame.centroid);
  Eigen::Vector3d lo, hi;
  const Eigen::Index n = local.cols();
  std::vector<double> v(static_cast<size_t>(n));
  for (int a = 0; a < 3; ++a) {
    for (Eigen::Index i = 0; i < n; ++i) v[static_cast<size_t>(i)] = local(a, i);
    std::sort(v.begin(), v.end());
    lo(a) = v[static_cast<size_t>(0.02 * static_cast<double>(n - 1))];
    hi(a) = v[static_cast<size_t>(0.98 * static_cast<double>(n - 1))];
  }
  SuperquadricParameters p;
  p.rotation = r;
  p.translation = frame.centroid + r * (0.5 * (lo + hi));
  p.size = (0.5 * (hi - lo)).cwiseMax(1e-6 * (hi - lo).maxCoeff() + 1e-12);
  return p;
}

// The principal axis (0-2) whose extent (the moment starts' a3) stands out from the other
// two by the larger ratio: the long axis of a stick, the short one of a disc. A body of
// revolution has its axis there, and the generator's and the thesis' parts have z on it.
int symmetry_axis(const std::array<SuperquadricParameters, 3>& starts) {
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return starts[static_cast<size_t>(a)].size.z() < starts[static_cast<size_t>(b)].size.z();
  });
  const double lo = starts[static_cast<size_t>(order[0])].size.z();
  const double mid = starts[static_cast<size_t>(order[1])].size.z();
  const double hi = starts[static_cast<size_t>(order[2])].size.z();
  return hi * lo >= mid * mid ? order[2] : order[0];  // hi / mid >= mid / lo
}

// The e2-dual: the cross-section turned by 45 degrees, square <-> diamond (Liu et al. 2022).
SuperquadricParameters e2_dual(const SuperquadricParameters& p) {
  SuperquadricParameters d = p;
  d.e2 = std::clamp(2.0 - p.e2, 0.1, 1.9);
  const double scale = std::pow(2.0, 0.5 * (1.0 - p.e2));
  const double mean = 0.5 * (p.size.x() + p.size.y());
  d.size.x() = d.size.y() = mean * scale;
  d.rotation = p.rotation * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  d.kx = d.ky = 0.5 * (p.kx + p.ky);
  return d;
}

// The same rigid shape relabelled so that local axis `axis` becomes z (a start for the
// deformation stages, which act along z only).
SuperquadricParameters with_z_on(const SuperquadricParameters& p, int axis) {
  if (axis == 2) return p;
  SuperquadricParameters q = p;
  const int xa = (axis + 1) % 3;
  const int ya = (axis + 2) % 3;
  q.rotation.col(0) = p.rotation.col(xa);
  q.rotation.col(1) = p.rotation.col(ya);
  q.rotation.col(2) = p.rotation.col(axis);
  q.size = Eigen::Vector3d(p.size(xa), p.size(ya), p.size(axis));
  q.e1 = q.e2 = 0.5 * (p.e1 + p.e2);
  return q;
}

// A bending start from the data: in the start's frame the axis of a part bent by k towards
// alpha is x = x0 + (k/2) z^2 cos(alpha), y = y0 + (k/2) z^2 sin(alpha) to second order (A.8),
// so a least-squares parabola in z gives k, alpha and the offset of the arc's middle.
SuperquadricParameters parabola_bend_start(const Eigen::Matrix3Xd& points, const SuperquadricParameters& p) {
  SuperquadricParameters q = p;
  const Eigen::Matrix3Xd local = p.rotation.transpose() * (points.colwise() - p.translation);
  Eigen::MatrixXd design(local.cols(), 2);
  design.col(0).setOnes();
  design.col(1) = local.row(2).transpose().array().square();
  const Eigen::MatrixXd rhs = local.topRows(2).transpose();
  const Eigen::MatrixXd coeff = design.colPivHouseholderQr().solve(rhs);  // 2 x 2: rows (offset, z^2)
  if (!coeff.allFinite()) return q;
  const double kc = 2.0 * coeff(1, 0);
  const double ks = 2.0 * coeff(1, 1);
  q.k = std::hypot(kc, ks);
  q.alpha = std::atan2(ks, kc);
  // The arc's middle sits at the parabola's vertex; the cross-section centre lies a1-ish inside,
  // but the vertex offset of surface points averages out across the section.
  q.translation = p.translation + p.rotation * Eigen::Vector3d(coeff(0, 0), coeff(0, 1), 0.0);
  return q;
}

// A bending start for strongly bent parts (a mug's C-shaped handle, gamma ~ pi/2), where the
// parabola of parabola_bend_start is too short and too flat: in the bending plane of the
// parabola estimate (spanned by the start's z and the direction alpha), a circle fitted to the
// points (Kasa's algebraic fit) gives k = 1/R, the arc's angular span gives gamma and a3 =
// R gamma, and the superquadric frame sits at the arc's middle with z along the tangent and x
// towards the centre (alpha = 0). Returns `fallback` when the circle is degenerate.
SuperquadricParameters arc_bend_start(const Eigen::Matrix3Xd& points, const SuperquadricParameters& p,
                                      const SuperquadricParameters& fallback) {
  const Eigen::Matrix3Xd local = p.rotation.transpose() * (points.colwise() - p.translation);
  const Eigen::Vector3d d(std::cos(fallback.alpha), std::sin(fallback.alpha), 0.0);
  const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d nrm = ez.cross(d);
  const Eigen::Index n = local.cols();
  Eigen::MatrixXd design(n, 3);
  Eigen::VectorXd rhs(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = local.col(i).dot(d), w = local.col(i).z();
    design(i, 0) = u;
    design(i, 1) = w;
    design(i, 2) = 1.0;
    rhs(i) = -(u * u + w * w);
  }
  const Eigen::Vector3d c = design.colPivHouseholderQr().solve(rhs);
  const double cu = -0.5 * c(0), cw = -0.5 * c(1);
  const double r2 = cu * cu + cw * cw - c(2);
  const double extent = 2.0 * p.size.maxCoeff();
  if (!c.allFinite() || !(r2 > 0.0) || std::sqrt(r2) > 50.0 * extent) return fallback;
  const double radius = std::sqrt(r2);
  std::vector<double> angle(static_cast<size_t>(n)), radial(static_cast<size_t>(n)), lateral(static_cast<size_t>(n));
  double sx = 0.0, sy = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = local.col(i).dot(d) - cu, w = local.col(i).z() - cw;
    const double h = std::hypot(u, w);
    sx += u / std::max(h, 1e-300);
    sy += w / std::max(h, 1e-300);
  }
  const double mean = std::atan2(sy, sx);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = local.col(i).dot(d) - cu, w = local.col(i).z() - cw;
    angle[static_cast<size_t>(i)] = std::remainder(std::atan2(w, u) - mean, 2.0 * M_PI);
    radial[static_cast<size_t>(i)] = std::hypot(u, w) - radius;
    lateral[static_cast<size_t>(i)] = local.col(i).dot(nrm);
  }
  auto range = [&](std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    return std::make_pair(v[static_cast<size_t>(0.02 * static_cast<double>(n - 1))],
                          v[static_cast<size_t>(0.98 * static_cast<double>(n - 1))]);
  };
  const auto [alo, ahi] = range(angle);
  const auto [rlo, rhi] = range(radial);
  const auto [llo, lhi] = range(lateral);
  const double mid = mean + 0.5 * (alo + ahi);
  const double half = 0.5 * (ahi - alo);
  if (!(half > 1e-3) || !(half < M_PI)) return fallback;
  const Eigen::Vector3d out = std::cos(mid) * d + std::sin(mid) * ez;  // centre -> arc middle
  const Eigen::Vector3d tangent = -std::sin(mid) * d + std::cos(mid) * ez;
  Eigen::Matrix3d frame;
  frame.col(0) = -out;
  frame.col(2) = tangent;
  frame.col(1) = tangent.cross(-out);
  const Eigen::Vector3d middle = cu * d + cw * ez + (radius + 0.5 * (rlo + rhi)) * out + 0.5 * (llo + lhi) * nrm;
  SuperquadricParameters q = fallback;
  q.rotation = p.rotation * frame;
  q.translation = p.translation + p.rotation * middle;
  q.size = Eigen::Vector3d(std::max(0.5 * (rhi - rlo), 1e-3 * extent), std::max(0.5 * (lhi - llo), 1e-3 * extent),
                           (radius + 0.5 * (rlo + rhi)) * half);
  q.k = 1.0 / (radius + 0.5 * (rlo + rhi));
  q.alpha = 0.0;
  q.kx = q.ky = 0.0;
  // A tube-like profile: with a round one (e1 = 1) the arc must overshoot in a3 to reach the
  // flat end caps, and k a3 then runs into the bend-angle bound (the mug handle went to 2 rad).
  q.e1 = 0.5;
  if (!q.rotation.allFinite() || !q.translation.allFinite() || !q.size.allFinite() || !std::isfinite(q.k)) return fallback;
  return q;
}

}  // namespace

SuperquadricFitResult fit_superquadric(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                       const SuperquadricFitOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  SuperquadricFitResult result;
  result.points = static_cast<int>(points.rows());
  result.status = check_fit_points(points, o.min_points, o.flatness, result.message);
  if (result.status != SuperquadricFitStatus::kOk) return result;

  const Eigen::Matrix3Xd all = points.transpose();
  const Eigen::Index n = all.cols();
  // Fixed-seed subsets: the exploration points are the first ones of the refinement points.
  std::vector<Eigen::Index> index(static_cast<size_t>(n));
  std::iota(index.begin(), index.end(), 0);
  std::mt19937 rng(o.seed);
  std::shuffle(index.begin(), index.end(), rng);
  auto subset = [&](int count) {
    if (count <= 0 || count >= n) return all;
    Eigen::Matrix3Xd s(3, count);
    for (int i = 0; i < count; ++i) s.col(i) = all.col(index[static_cast<size_t>(i)]);
    return s;
  };
  const Eigen::Matrix3Xd sub = subset(o.exploration_points);
  const Eigen::Matrix3Xd refine_cloud = subset(o.refine_points);
  const double diagonal = (all.rowwise().maxCoeff() - all.rowwise().minCoeff()).norm();
  const PrincipalFrame frame = principal_frame(points);

  SuperquadricLeastSquaresOptions lm;
  lm.cost = SuperquadricCost::kRadialDistance;
  lm.loss = o.loss;
  lm.robust_scale_factor = o.robust_scale_factor;
  lm.min_robust_scale = 1e-4 * diagonal;
  lm.min_size = 1e-4 * diagonal;
  lm.max_iterations = o.max_iterations;

  auto run = [&](const Eigen::Matrix3Xd& cloud, const SuperquadricParameters& start, bool taper, bool bend,
                 int iterations) {
    SuperquadricLeastSquaresOptions stage = lm;
    stage.free_taper = taper;
    stage.free_bend = bend;
    stage.max_iterations = iterations;
    const SuperquadricLeastSquaresResult fit = refine_superquadric(cloud, start, stage);
    result.iterations += fit.iterations;
    ++result.starts;
    return fit;
  };
  auto explore = [&](const SuperquadricParameters& start, bool taper, bool bend, SuperquadricModel model) {
    Candidate c;
    // Bending from straight travels far (k from 0 to ~1/a3): it gets twice the iterations.
    c.parameters = run(sub, start, taper, bend, bend ? 2 * o.max_iterations : o.max_iterations).parameters;
    c.score = trimmed_score(sub, c.parameters, o.trim_fraction);
    c.model = model;
    return c;
  };
  auto better = [](const Candidate& a, const Candidate& b) { return a.score < b.score; };
  // Races starts: each runs race_iterations, then only the `keep` best run on to the full
  // budget (most runs that lose after a few iterations lose at the end too).
  auto explore_race = [&](const std::vector<SuperquadricParameters>& starts, bool taper, bool bend,
                          SuperquadricModel model, size_t keep) {
    const int full = bend ? 2 * o.max_iterations : o.max_iterations;
    const bool race = o.race_iterations > 0 && o.race_iterations < full && starts.size() > keep;
    std::vector<Candidate> c;
    for (const SuperquadricParameters& start : starts) {
      Candidate x;
      x.parameters = run(sub, start, taper, bend, race ? o.race_iterations : full).parameters;
      x.score = trimmed_score(sub, x.parameters, o.trim_fraction);
      x.model = model;
      c.push_back(x);
    }
    std::sort(c.begin(), c.end(), better);
    if (race) {
      c.resize(keep);
      for (Candidate& x : c) {
        x.parameters = run(sub, x.parameters, taper, bend, full - o.race_iterations).parameters;
        x.score = trimmed_score(sub, x.parameters, o.trim_fraction);
      }
      std::sort(c.begin(), c.end(), better);
    }
    return c;  // best first
  };

  // The noise floor: a model whose trimmed residual is already at the floor leaves nothing for
  // a deformation to explain (below min_absolute_gain x diagonal no deformation can pay anyway).
  const bool deform = o.fit_tapering || o.fit_bending;
  result.noise = deform || o.noise_floor_factor > 0.0 ? estimate_noise(refine_cloud, o.noise_queries, o.noise_neighbours) : 0.0;
  const double floor_score = std::max(o.noise_floor_factor * result.noise, o.min_absolute_gain * diagonal);
  const auto at_floor = [&](const Candidate& c) { return o.noise_floor_factor > 0.0 && c.score <= floor_score; };

  // Stage 1: rigid, z on each principal axis, then the e2-dual of the best.
  const std::array<SuperquadricParameters, 3> rigid_starts{moment_start(all, frame, 0), moment_start(all, frame, 1),
                                                           moment_start(all, frame, 2)};
  const bool prefer_axis = o.symmetry_axis_tolerance >= 0.0;
  const int axis = symmetry_axis(rigid_starts);
  std::vector<Candidate> rigid = explore_race({rigid_starts.begin(), rigid_starts.end()}, false, false,
                                              SuperquadricModel::kRigid, 2);
  const auto best_rigid_it = rigid.begin();  // rigid is sorted, best first
  if (o.switch_candidates) {
    const Candidate dual = explore(e2_dual(best_rigid_it->parameters), false, false, SuperquadricModel::kRigid);
    if (dual.score < best_rigid_it->score) *best_rigid_it = dual;
  }
  Candidate best = *std::min_element(rigid.begin(), rigid.end(), better);
  // The rigid model kept if no deformation pays: the best fit whose z lies along the symmetry
  // axis (within ~25 degrees, wherever it started) when its residual is within the tolerance
  // of the best, or at the noise floor, where the data cannot tell them apart either (an open
  // tube, e.g. a stem cut from its foot and bowl, is matched as well by a long body across z
  // as by one along z). The deformation stages start from the best fit as without it.
  Candidate rigid_kept = best;
  if (prefer_axis) {
    const auto along = [&](const Candidate& c) {
      return std::abs(c.parameters.rotation.col(2).dot(frame.axes.col(axis))) >= 0.9;
    };
    auto on_axis = std::find_if(rigid.begin(), rigid.end(), along);
    if (on_axis == rigid.end()) {  // the start on the axis lost the race: run it to the end
      rigid.push_back(explore(rigid_starts[static_cast<size_t>(axis)], false, false, SuperquadricModel::kRigid));
      on_axis = along(rigid.back()) ? rigid.end() - 1 : rigid.end();
    }
    const double tie = std::max((1.0 + o.symmetry_axis_tolerance) * best.score, floor_score);
    if (on_axis != rigid.end() && on_axis->score <= tie) rigid_kept = *on_axis;
  }
  const auto pays = [&](const Candidate& complex, const Candidate& simple) {
    return complex.score <= (1.0 - o.min_relative_gain) * simple.score &&
           simple.score - complex.score >= o.min_absolute_gain * diagonal;
  };

  // Stage 2 and 3: deformations along each axis choice of the best rigid fit.
  std::array<Candidate, 3> per_axis;
  const bool skip_all = at_floor(best);
  if (!skip_all && (o.fit_tapering || o.fit_bending)) {
    for (int z = 0; z < 3; ++z) per_axis[static_cast<size_t>(z)] = Candidate{with_z_on(best.parameters, z), INFINITY, SuperquadricModel::kRigid};
  }
  if (!skip_all && o.fit_tapering) {
    Candidate best_taper;
    for (int z = 0; z < 3; ++z) {
      // Two starts per axis choice: the best rigid fit relabelled, and the moment start with z on
      // that principal axis (an ellipsoid, tapering free from the outset): a cone's rigid fit
      // is often a pinched bicone (e1 -> 1.9) from which tapering cannot be reached.
      Candidate& slot = per_axis[static_cast<size_t>(z)];
      const Candidate c = explore_race({slot.parameters, moment_start(all, frame, z)}, true, false, SuperquadricModel::kTapered, 1)[0];
      slot = c;
      if (c.score < best_taper.score) best_taper = c;
    }
    if (pays(best_taper, best)) best = best_taper;
  }
  if (!skip_all && !at_floor(best) && o.fit_bending) {
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return per_axis[static_cast<size_t>(a)].score < per_axis[static_cast<size_t>(b)].score;
    });
    std::vector<SuperquadricParameters> starts;
    for (int rank = 0; rank < std::clamp(o.bend_axes, 1, 3); ++rank) {
      const int z = order[static_cast<size_t>(rank)];
      // From straight (k = 0, k free to move either way), and from the parabola estimate.
      SuperquadricParameters start = per_axis[static_cast<size_t>(z)].parameters;
      start.k = 0.0;
      start.alpha = 0.0;
      starts.push_back(start);
      starts.push_back(parabola_bend_start(sub, start));
    }
    // And from the moment start on the longest principal axis, bent by the parabola estimate:
    // a strongly bent thin part's rigid fits are poor starts; if strongly bent (the parabola's
    // gamma beyond arc_gamma), also from a circle through the points.
    const SuperquadricParameters moment = moment_start(all, frame, 2);
    starts.push_back(parabola_bend_start(sub, moment));
    if (starts.back().k * moment.size.z() > o.arc_gamma) starts.push_back(arc_bend_start(sub, moment, starts.back()));
    const Candidate best_bend = explore_race(starts, true, true, SuperquadricModel::kBent, 2)[0];
    if (pays(best_bend, best)) best = best_bend;
  }

  if (best.model == SuperquadricModel::kRigid) best = rigid_kept;

  // Final refinement on all points with the kept model's freedoms.
  const bool taper = best.model != SuperquadricModel::kRigid;
  const bool bend = best.model == SuperquadricModel::kBent;
  const SuperquadricLeastSquaresResult fit = run(refine_cloud, best.parameters, taper, bend, o.refine_iterations);
  SuperquadricParameters p = fit.parameters;
  if (!bend) {
    p.k = 0.0;
    p.alpha = 0.0;
  }
  result.superquadric = Superquadric(p);
  result.model = best.model;
  result.converged = fit.converged;
  measure_fit(points, result);
  result.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace gbc
