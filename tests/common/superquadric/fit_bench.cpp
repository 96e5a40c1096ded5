// bench_fit: baseline B1 (Solina & Bajcsy, as in thesis 3.5.2) against gbc's superquadric fitter
// on synthetic parts (issue 4). Not a ctest: prints one table row per condition, category and
// method. The full grid (900 parts x 18 conditions x 2 methods) takes a long time; use
// --parts / --conditions for a subset.
//
//   bench_fit [--parts N] [--points N] [--conditions LIST] [--methods b1,gbc] [--seed S] [--verbose]
//
// ms_* is each fit's wall time; cpu_* its thread CPU time (what a fit costs on one core, robust
// to other load on a shared machine).
//
// LIST: comma-separated noise/outliers/view triples "nN-oO-full|part", e.g. "n1-o10-full";
// "all" = the 18 of the issue (noise 0, 1, 2 %; outliers 0, 10, 20 %; full and 60 % views).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "superquadric/fit_superquadric.h"
#include "superquadric/fit_superquadric_solina.h"
#include "superquadric/superquadric_parameter_error.h"
#include "superquadric/superquadric_sampling.h"

namespace {

using gbc::Superquadric;
using gbc::SuperquadricParameters;

enum Category { kRigid = 0, kTapered = 1, kBent = 2 };
const char* kCategoryName[] = {"rigid", "tapered", "bent"};

struct Condition {
  int noise_percent = 0;
  int outlier_percent = 0;
  bool partial = false;
  std::string name() const {
    return "n" + std::to_string(noise_percent) + "-o" + std::to_string(outlier_percent) + (partial ? "-part" : "-full");
  }
};

// The truth of part `index` of a category (fixed seed per part): e1, e2 in [0.1, 1.9], sizes in
// [0.5, 2.5], random pose; tapered |kx|, |ky| <= 0.6; bent gamma = k a3 in [0, 60 deg] with
// k max(a1, a2) <= 0.6 (one-to-one: a1, a2 shrunk towards 0.5, then a3 grown, if needed).
Superquadric make_part(Category category, int index, std::uint32_t seed) {
  std::mt19937 rng(seed * 1000003u + static_cast<std::uint32_t>(category) * 100003u + static_cast<std::uint32_t>(index));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  SuperquadricParameters p;
  p.size = Eigen::Vector3d(0.5 + 2.0 * unit(rng), 0.5 + 2.0 * unit(rng), 0.5 + 2.0 * unit(rng));
  p.e1 = 0.1 + 1.8 * unit(rng);
  p.e2 = 0.1 + 1.8 * unit(rng);
  if (category == kTapered) {
    p.kx = -0.6 + 1.2 * unit(rng);
    p.ky = -0.6 + 1.2 * unit(rng);
  } else if (category == kBent) {
    const double gamma = (M_PI / 3.0) * unit(rng);
    double k = gamma / p.size.z();
    const double wide = std::max(p.size.x(), p.size.y());
    if (k * wide > 0.6) {
      const double cap = std::max(0.5, 0.6 / k);
      p.size.x() = std::min(p.size.x(), cap);
      p.size.y() = std::min(p.size.y(), cap);
      const double w2 = std::max(p.size.x(), p.size.y());
      if (gamma / p.size.z() * w2 > 0.6) p.size.z() = gamma * w2 / 0.6;
      k = gamma / p.size.z();
    }
    p.k = k;
    p.alpha = -M_PI + 2.0 * M_PI * unit(rng);
  }
  p.rotation = Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized().toRotationMatrix();
  p.translation = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 2.0 - Eigen::Vector3d::Ones();
  return Superquadric(p);
}

// The observed points: a partial view keeps the 60 % of a larger sample facing a random view
// direction; Gaussian noise of sigma = noise % of the largest size per coordinate; outliers
// replace that share of points with uniform points in the sample's bounding box grown by 20 %.
Eigen::MatrixXd observe(const Superquadric& truth, const Condition& c, int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::MatrixXd pts;
  if (c.partial) {
    const int total = static_cast<int>(std::ceil(count / 0.6));
    const Eigen::MatrixXd all = gbc::sample_superquadric_surface(truth, total, seed);
    const Eigen::Vector3d view = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    std::vector<std::pair<double, int>> order;
    for (int i = 0; i < total; ++i) order.emplace_back(-(all.row(i).transpose() - truth.translation()).dot(view), i);
    std::sort(order.begin(), order.end());
    pts.resize(count, 3);
    for (int i = 0; i < count; ++i) pts.row(i) = all.row(order[static_cast<size_t>(i)].second);
  } else {
    pts = gbc::sample_superquadric_surface(truth, count, seed);
  }
  const Eigen::RowVector3d lo = pts.colwise().minCoeff();
  const Eigen::RowVector3d hi = pts.colwise().maxCoeff();
  const double sigma = 0.01 * c.noise_percent * truth.size().maxCoeff();
  const int outliers = count * c.outlier_percent / 100;
  for (int i = 0; i < count; ++i) {
    if (i < outliers) {
      for (int a = 0; a < 3; ++a) pts(i, a) = lo(a) - 0.1 * (hi(a) - lo(a)) + 1.2 * (hi(a) - lo(a)) * unit(rng);
    } else if (sigma > 0.0) {
      for (int a = 0; a < 3; ++a) pts(i, a) += sigma * gauss(rng);
    }
  }
  return pts;
}

// Nearest-neighbour grid over a dense surface sample with normals: distance of a point to the
// surface ~ |(q - s) . n_s| for its nearest sample s (tangent-plane distance: second-order
// accurate, unlike the raw sample distance whose floor is half the sample spacing).
class SurfaceDistance {
 public:
  SurfaceDistance(const Superquadric& sq, int samples, std::uint32_t seed)
      : pts_(gbc::sample_superquadric_surface(sq, samples, seed)), normals_(pts_.rows(), 3) {
    for (Eigen::Index i = 0; i < pts_.rows(); ++i) {
      normals_.row(i) = sq.inside_outside_gradient(pts_.row(i).transpose()).normalized().transpose();
      if (!normals_.row(i).allFinite()) normals_.row(i).setZero();
    }
    lo_ = pts_.colwise().minCoeff().transpose();
    const Eigen::Vector3d hi = pts_.colwise().maxCoeff().transpose();
    double area_guess = 0.0;
    const Eigen::Vector3d e = hi - lo_;
    area_guess = 2.0 * (e.x() * e.y() + e.y() * e.z() + e.x() * e.z());
    cell_ = std::max(1e-9, 2.0 * std::sqrt(area_guess / static_cast<double>(samples)));
    for (Eigen::Index i = 0; i < pts_.rows(); ++i) grid_[key(cell_of(pts_.row(i).transpose()))].push_back(static_cast<int>(i));
  }

  double operator()(const Eigen::Vector3d& q) const {
    const Eigen::Vector3i c = cell_of(q);
    double best = INFINITY;
    int best_i = -1;
    for (int ring = 0; ring < 400; ++ring) {
      for (int dx = -ring; dx <= ring; ++dx)
        for (int dy = -ring; dy <= ring; ++dy)
          for (int dz = -ring; dz <= ring; ++dz) {
            if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != ring) continue;
            const auto it = grid_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
            if (it == grid_.end()) continue;
            for (int i : it->second) {
              const double d = (pts_.row(i).transpose() - q).squaredNorm();
              if (d < best) {
                best = d;
                best_i = i;
              }
            }
          }
      if (best_i >= 0 && std::sqrt(best) <= ring * cell_) break;
    }
    const Eigen::Vector3d diff = q - pts_.row(best_i).transpose();
    const Eigen::Vector3d n = normals_.row(best_i).transpose();
    const double plane = std::abs(diff.dot(n));
    return n.squaredNorm() > 0.0 ? std::min(plane, diff.norm()) : diff.norm();
  }
  const Eigen::MatrixXd& points() const { return pts_; }

 private:
  Eigen::Vector3i cell_of(const Eigen::Vector3d& q) const {
    return ((q - lo_) / cell_).array().floor().cast<int>();
  }
  static long long key(const Eigen::Vector3i& c) {
    return (static_cast<long long>(c.x() + 1048576) << 42) ^ (static_cast<long long>(c.y() + 1048576) << 21) ^
           static_cast<long long>(c.z() + 1048576);
  }
  Eigen::MatrixXd pts_, normals_;
  Eigen::Vector3d lo_;
  double cell_ = 1.0;
  std::unordered_map<long long, std::vector<int>> grid_;
};

// Symmetric Chamfer distance between two surfaces (mean of the two directed mean distances,
// 2,000 queries each way against 20,000-sample references), m.
double chamfer(const Superquadric& a, const SurfaceDistance& a_ref, const Superquadric& b) {
  const SurfaceDistance b_ref(b, 20000, 11);
  const Eigen::MatrixXd qa = a_ref.points().topRows(2000);
  const Eigen::MatrixXd qb = b_ref.points().topRows(2000);
  double ab = 0.0, ba = 0.0;
  for (Eigen::Index i = 0; i < qa.rows(); ++i) ab += b_ref(qa.row(i).transpose());
  for (Eigen::Index i = 0; i < qb.rows(); ++i) ba += a_ref(qb.row(i).transpose());
  (void)a;
  return 0.5 * (ab / static_cast<double>(qa.rows()) + ba / static_cast<double>(qb.rows()));
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::min<double>(static_cast<double>(v.size() - 1), q * static_cast<double>(v.size() - 1) + 0.5))];
}

struct Tally {
  std::vector<double> chamfer, ms, cpu, size, e1, e2, taper, bend;
  int success = 0, failed_status = 0;
};

// CPU time of the calling thread, ms: unlike wall time, robust to other load on a shared machine.
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int parts = 300;
  int points = 2000;
  std::uint32_t seed = 2024;
  std::string conditions_arg = "n1-o10-full";
  std::string methods_arg = "b1,gbc";
  std::string categories_arg = "rigid,tapered,bent";
  bool verbose = false;
  gbc::SuperquadricFitOptions gbc_options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) { std::fprintf(stderr, "bench_fit: %s needs a value\n", a.c_str()); std::exit(2); }
      return argv[++i];
    };
    if (a == "--parts") parts = std::stoi(next());
    else if (a == "--points") points = std::stoi(next());
    else if (a == "--seed") seed = static_cast<std::uint32_t>(std::stoul(next()));
    else if (a == "--conditions") conditions_arg = next();
    else if (a == "--methods") methods_arg = next();
    else if (a == "--categories") categories_arg = next();
    else if (a == "--verbose") verbose = true;
    else if (a == "--explore") gbc_options.exploration_points = std::stoi(next());
    else if (a == "--iterations") gbc_options.max_iterations = std::stoi(next());
    else if (a == "--refine") gbc_options.refine_iterations = std::stoi(next());
    else if (a == "--refine-points") gbc_options.refine_points = std::stoi(next());
    else if (a == "--noise-floor") gbc_options.noise_floor_factor = std::stod(next());
    else if (a == "--bend-axes") gbc_options.bend_axes = std::stoi(next());
    else if (a == "--race") gbc_options.race_iterations = std::stoi(next());
    else {
      std::printf("usage: bench_fit [--parts N per category (300)] [--points N (2000)] [--conditions LIST|all]\n"
                  "                 [--methods b1,gbc] [--categories rigid,tapered,bent] [--seed S] [--verbose]\n"
                  "                 [--explore N] [--iterations N] [--refine N] [--refine-points N] [--noise-floor F]\n"
                  "                 [--bend-axes N] [--race N]  (gbc options, see fit_superquadric.h)\n"
                  "LIST: e.g. n0-o0-full,n1-o10-full,n2-o20-part (noise %%, outliers %%, full or 60 %% view)\n");
      return a == "-h" || a == "--help" ? 0 : 2;
    }
  }
  std::vector<Condition> conditions;
  if (conditions_arg == "all") {
    for (int n : {0, 1, 2}) for (int o : {0, 10, 20}) for (bool part : {false, true}) conditions.push_back({n, o, part});
  } else {
    for (const std::string& s : split(conditions_arg, ',')) {
      Condition c;
      if (std::sscanf(s.c_str(), "n%d-o%d", &c.noise_percent, &c.outlier_percent) != 2) {
        std::fprintf(stderr, "bench_fit: bad condition '%s'\n", s.c_str());
        return 2;
      }
      c.partial = s.find("part") != std::string::npos;
      conditions.push_back(c);
    }
  }
  const std::vector<std::string> methods = split(methods_arg, ',');
  std::vector<Category> categories;
  for (const std::string& s : split(categories_arg, ',')) {
    categories.push_back(s == "rigid" ? kRigid : s == "tapered" ? kTapered : kBent);
  }

  std::printf("bench_fit: %d parts per category, %d points, seed %u; success = Chamfer / diagonal < 1 %%\n", parts, points, seed);
  std::printf("%-14s %-8s %-6s %8s %9s %9s %7s %7s %7s %7s %7s %8s %8s %8s %8s\n", "condition", "category", "method",
              "success", "chamf%med", "chamf%p95", "d_size", "d_e1", "d_e2", "d_taper", "d_bend", "ms_med", "ms_p95",
              "cpu_med", "cpu_p95");
  for (const Condition& c : conditions) {
    for (Category cat : categories) {
      std::vector<Tally> tallies(methods.size());
      for (int i = 0; i < parts; ++i) {
        const Superquadric truth = make_part(cat, i, seed);
        const Eigen::MatrixXd obs = observe(truth, c, points, seed + 17u * static_cast<std::uint32_t>(i) + 1u);
        const SurfaceDistance truth_ref(truth, 20000, 5);
        const Eigen::Vector3d lo = truth_ref.points().colwise().minCoeff().transpose();
        const Eigen::Vector3d hi = truth_ref.points().colwise().maxCoeff().transpose();
        const double diagonal = (hi - lo).norm();
        for (size_t m = 0; m < methods.size(); ++m) {
          const double cpu0 = thread_cpu_ms();
          const gbc::SuperquadricFitResult fit =
              methods[m] == "b1" ? gbc::fit_superquadric_solina(obs) : gbc::fit_superquadric(obs, gbc_options);
          const double cpu_ms = thread_cpu_ms() - cpu0;
          Tally& t = tallies[m];
          if (fit.status != gbc::SuperquadricFitStatus::kOk) {
            ++t.failed_status;
            continue;
          }
          const double ch = chamfer(truth, truth_ref, fit.superquadric) / diagonal;
          const gbc::SuperquadricParameterError e = gbc::superquadric_parameter_error(truth, fit.superquadric);
          t.chamfer.push_back(100.0 * ch);
          t.ms.push_back(fit.milliseconds);
          t.cpu.push_back(cpu_ms);
          t.size.push_back(e.size);
          t.e1.push_back(e.e1);
          t.e2.push_back(e.e2);
          t.taper.push_back(e.taper);
          t.bend.push_back(e.bend_angle);
          if (ch < 0.01) ++t.success;
          if (verbose) {
            const auto& tp = truth.parameters();
            const auto& fp = fit.superquadric.parameters();
            std::printf("  %s %s #%d %s: chamfer %.3f%% (%s) truth a=(%.2f %.2f %.2f) e=(%.2f %.2f) k=(%.2f %.2f) g=%.2f | "
                        "fit a=(%.2f %.2f %.2f) e=(%.2f %.2f) k=(%.2f %.2f) g=%.2f %s %.1f ms (%.1f cpu), %d runs, %d iterations\n",
                        c.name().c_str(), kCategoryName[cat], i, methods[m].c_str(), 100 * ch, ch < 0.01 ? "ok" : "FAIL",
                        tp.size.x(), tp.size.y(), tp.size.z(), tp.e1, tp.e2, tp.kx, tp.ky, truth.bend_angle(),
                        fp.size.x(), fp.size.y(), fp.size.z(), fp.e1, fp.e2, fp.kx, fp.ky, fit.superquadric.bend_angle(),
                        gbc::to_string(fit.model).c_str(), fit.milliseconds, cpu_ms, fit.starts, fit.iterations);
          }
        }
      }
      for (size_t m = 0; m < methods.size(); ++m) {
        const Tally& t = tallies[m];
        std::printf("%-14s %-8s %-6s %7.1f%% %9.3f %9.3f %7.3f %7.3f %7.3f %7.3f %7.3f %8.1f %8.1f %8.1f %8.1f\n", c.name().c_str(),
                    kCategoryName[cat], methods[m].c_str(), 100.0 * t.success / std::max(1, parts),
                    percentile(t.chamfer, 0.5), percentile(t.chamfer, 0.95), percentile(t.size, 0.5),
                    percentile(t.e1, 0.5), percentile(t.e2, 0.5), percentile(t.taper, 0.5), percentile(t.bend, 0.5),
                    percentile(t.ms, 0.5), percentile(t.ms, 0.95), percentile(t.cpu, 0.5), percentile(t.cpu, 0.95));
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
