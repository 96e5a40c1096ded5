#include "segmentation/patch_features.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "geometry/star_sums.h"

namespace gbc {
namespace {

constexpr int kMinVerticesPerThread = 20000;
constexpr int kBands = 64;  // distance bands the coherence-stopped growth adds in order
constexpr double kPi = 3.14159265358979323846;

// Positions packed contiguously (the Ref may be strided): the walks read them at random.
struct Points {
  std::vector<double> xyz;
  Eigen::Vector3d operator[](int v) const {
    const double* p = xyz.data() + 3 * static_cast<std::size_t>(v);
    return {p[0], p[1], p[2]};
  }
  double squared_distance(int a, int b) const {
    const double* p = xyz.data() + 3 * static_cast<std::size_t>(a);
    const double* q = xyz.data() + 3 * static_cast<std::size_t>(b);
    const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
    return dx * dx + dy * dy + dz * dz;
  }
};

// Shortest edge-length paths from `centre` up to `radius` by a label-correcting walk in FIFO
// order (Bellman-Ford-Moore): the distances Dijkstra gives, without a priority queue (on a
// mesh a vertex is expanded about once). `dist` holds the best distances known (infinite where
// none; a shared array bounds the walk by what other centres already reached);
// `improved(u, d)` is called whenever u gets a shorter distance d.
template <typename Improved>
void relax_from(const VertexAdjacency& adjacency, const std::vector<double>& edge_length, int centre,
                double radius, std::vector<double>& dist, std::vector<unsigned char>& queued,
                std::vector<int>& queue, Improved&& improved) {
  queue.clear();
  improved(centre, 0.0);  // before the distance is set, so the callee sees whether it is new
  dist[static_cast<std::size_t>(centre)] = 0.0;
  queue.push_back(centre);
  queued[static_cast<std::size_t>(centre)] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int v = queue[head];
    queued[static_cast<std::size_t>(v)] = 0;
    const double dv = dist[static_cast<std::size_t>(v)];
    for (int i = adjacency.vv_offsets[static_cast<std::size_t>(v)];
         i < adjacency.vv_offsets[static_cast<std::size_t>(v) + 1]; ++i) {
      const int u = adjacency.vv_indices[static_cast<std::size_t>(i)];
      const double du = dv + edge_length[static_cast<std::size_t>(i)];
      if (du > radius || du >= dist[static_cast<std::size_t>(u)]) continue;
      improved(u, du);
      dist[static_cast<std::size_t>(u)] = du;
      if (!queued[static_cast<std::size_t>(u)]) {
        queued[static_cast<std::size_t>(u)] = 1;
        queue.push_back(u);
      }
    }
  }
}

struct SampleFeatures {
  double curvature = 0.0, concaveness = 0.0, scale = 0.0, coherence = 0.0;
  bool stopped = false;
  double fit_gauss = 0.0, fit_k_min = 0.0, fit_k_max = 0.0;
  long long size = 0;
};

// Quadric height field z = a x^2 + b xy + c y^2 + d x + e y + f over the patch in the frame of
// its average plane (normal w), coordinates in units of `reach` (conditioning), cell-area
// weights; fills the Gaussian and principal curvatures at the apex.
void fit_quadric(const std::vector<int>& patch, const Points& points, const std::vector<StarSums>& terms,
                 const Eigen::Vector3d& apex, const Eigen::Vector3d& w, double reach, SampleFeatures& out) {
  if (patch.size() < 6 || !(reach > 0.0) || w.squaredNorm() == 0.0) return;
  const Eigen::Vector3d helper = std::abs(w.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = w.cross(helper).normalized();
  const Eigen::Vector3d t = w.cross(u);
  const double inv = 1.0 / reach;
  // Normal equations, lower triangle accumulated by hand (the rank-1 update is the inner loop).
  double m[21] = {0.0};
  double rhs[6] = {0.0};
  for (int v : patch) {
    const Eigen::Vector3d q = (points[v] - apex) * inv;
    const double x = q.dot(u), y = q.dot(t), z = q.dot(w);
    const double row[6] = {x * x, x * y, y * y, x, y, 1.0};
    const double a = terms[static_cast<std::size_t>(v)].cell_area;
    int k = 0;
    for (int i = 0; i < 6; ++i) {
      const double ai = a * row[i];
      rhs[i] += ai * z;
      for (int j = 0; j <= i; ++j) m[k++] += ai * row[j];
    }
  }
  Eigen::Matrix<double, 6, 6> full;
  Eigen::Matrix<double, 6, 1> atb;
  for (int i = 0, k = 0; i < 6; ++i) {
    atb(i) = rhs[i];
    for (int j = 0; j <= i; ++j, ++k) full(i, j) = full(j, i) = m[k];
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(full);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return;
  const Eigen::Matrix<double, 6, 1> c = ldlt.solve(atb);
  if (!c.allFinite()) return;
  // In radius units K = (4ac - b^2) / R^2; principal curvatures are the eigenvalues of the
  // Hessian [[2a, b], [b, 2c]] over R.
  out.fit_gauss = (4.0 * c(0) * c(2) - c(1) * c(1)) * inv * inv;
  const double half_trace = c(0) + c(2);
  const double root = std::sqrt((c(0) - c(2)) * (c(0) - c(2)) + c(1) * c(1));
  out.fit_k_min = (half_trace - root) * inv;
  out.fit_k_max = (half_trace + root) * inv;
}

void check_arguments(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                     const VertexAdjacency& adjacency, const FaceGeometry& geometry,
                     const Eigen::Ref<const Eigen::VectorXd>& radius_of, const PatchFeaturesOptions& options) {
  const int n = adjacency.num_vertices();
  if (vertices.rows() != n || radius_of.size() != n || geometry.areas.size() != faces.rows()) {
    throw std::invalid_argument("compute_patch_features: vertices (" +
                                std::to_string(vertices.rows()) + "), radius_of (" +
                                std::to_string(radius_of.size()) + ") and adjacency (" +
                                std::to_string(n) + ") disagree on #V, or faces and geometry on #F");
  }
  if (!(options.sample_spacing_fraction > 0.0 && options.sample_spacing_fraction <= 1.0)) {
    throw std::invalid_argument("compute_patch_features: sample_spacing_fraction must be in (0, 1], got " +
                                std::to_string(options.sample_spacing_fraction));
  }
  if (!(options.apex_fraction >= 0.0 && options.apex_fraction <= 1.0)) {
    throw std::invalid_argument("compute_patch_features: apex_fraction must be in [0, 1], got " +
                                std::to_string(options.apex_fraction));
  }
  if (options.threads < 0) {
    throw std::invalid_argument("compute_patch_features: threads must be >= 0, got " +
                                std::to_string(options.threads));
  }
  for (int v = 0; v < n; ++v) {
    if (!(radius_of(v) >= 0.0) || !std::isfinite(radius_of(v))) {
      throw std::invalid_argument("compute_patch_features: radius_of(" + std::to_string(v) +
                                  ") must be finite and >= 0, got " + std::to_string(radius_of(v)));
    }
  }
}

}  // namespace

PatchFeatures compute_patch_features(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                     const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                     const VertexAdjacency& adjacency, const FaceGeometry& geometry,
                                     const Eigen::Ref<const Eigen::VectorXd>& radius_of,
                                     const PatchFeaturesOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_arguments(vertices, faces, adjacency, geometry, radius_of, options);
  const int n = adjacency.num_vertices();
  const std::vector<StarSums> terms = compute_star_sums(faces, adjacency, geometry, options.boundary);
  Points points;
  points.xyz.resize(3 * static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    for (int c = 0; c < 3; ++c) points.xyz[3 * static_cast<std::size_t>(v) + static_cast<std::size_t>(c)] = vertices(v, c);
  }

  PatchFeatures out;
  // Greedy sampling: a vertex outside the spacing disc of every sample so far becomes one; the
  // walks share one distance array, so each vertex ends with the nearest sample that reached it,
  // within that sample's spacing.
  std::vector<double> edge_length(adjacency.vv_indices.size());
  for (int v = 0; v < n; ++v) {
    for (int i = adjacency.vv_offsets[static_cast<std::size_t>(v)];
         i < adjacency.vv_offsets[static_cast<std::size_t>(v) + 1]; ++i) {
      edge_length[static_cast<std::size_t>(i)] =
          std::sqrt(points.squared_distance(v, adjacency.vv_indices[static_cast<std::size_t>(i)]));
    }
  }
  std::vector<double> cover(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<unsigned char> queued(static_cast<std::size_t>(n), 0);
  std::vector<int> samples, queue;
  out.sample_of.assign(static_cast<std::size_t>(n), -1);
  for (int s = 0; s < n; ++s) {
    if (out.sample_of[static_cast<std::size_t>(s)] >= 0) continue;
    samples.push_back(s);
    relax_from(adjacency, edge_length, s, options.sample_spacing_fraction * radius_of(s), cover, queued, queue,
               [&](int u, double) { out.sample_of[static_cast<std::size_t>(u)] = s; });
  }
  const int ns = static_cast<int>(samples.size());
  out.num_samples = ns;

  std::vector<SampleFeatures> features(static_cast<std::size_t>(ns));
  int threads = options.threads;
  if (threads == 0) {
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::min(threads, std::max(1, n / kMinVerticesPerThread));
  }
  threads = std::max(1, std::min(threads, std::max(1, ns / 64)));
  out.threads_used = threads;
  std::atomic<int> next{0};
  auto work = [&]() {
    std::vector<double> dist(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
    std::vector<unsigned char> my_queued(static_cast<std::size_t>(n), 0);
    std::vector<int> my_queue, patch, ordered, band_start;
    for (;;) {
      const int k = next.fetch_add(1);
      if (k >= ns) break;
      const int p = samples[static_cast<std::size_t>(k)];
      patch.clear();
      relax_from(adjacency, edge_length, p, radius_of(p), dist, my_queued, my_queue, [&](int u, double) {
        if (std::isinf(dist[static_cast<std::size_t>(u)])) patch.push_back(u);
      });
      StarSums sum;
      double reach = 0.0;
      if (options.stop_coherence > 0.0) {
        // Grow in order of distance (bands of radius / kBands, nearest first: a counting sort)
        // while the average plane stays defined.
        band_start.assign(kBands + 1, 0);
        const double to_band = radius_of(p) > 0.0 ? kBands / radius_of(p) : 0.0;
        auto band = [&](int v) {
          return std::min(kBands - 1, static_cast<int>(dist[static_cast<std::size_t>(v)] * to_band));
        };
        for (int v : patch) ++band_start[static_cast<std::size_t>(band(v)) + 1];
        for (int b = 0; b < kBands; ++b) band_start[static_cast<std::size_t>(b) + 1] += band_start[static_cast<std::size_t>(b)];
        ordered.resize(patch.size());
        for (int v : patch) ordered[static_cast<std::size_t>(band_start[static_cast<std::size_t>(band(v))]++)] = v;
        std::size_t kept = 0;
        const double c2 = options.stop_coherence * options.stop_coherence;
        for (; kept < ordered.size(); ++kept) {
          const int v = ordered[kept];
          const StarSums& t = terms[static_cast<std::size_t>(v)];
          const double x = sum.nx + t.nx, y = sum.ny + t.ny, z = sum.nz + t.nz, a = sum.star_area + t.star_area;
          if (kept > 0 && x * x + y * y + z * z < c2 * a * a) break;  // coherence below the stop
          sum.add(t);
          reach = std::max(reach, dist[static_cast<std::size_t>(v)]);
        }
        for (std::size_t i = kept; i < ordered.size(); ++i) dist[static_cast<std::size_t>(ordered[i])] = std::numeric_limits<double>::infinity();
        features[static_cast<std::size_t>(k)].stopped = kept < ordered.size();
        ordered.resize(kept);
        patch.swap(ordered);
      } else {
        for (int v : patch) {
          sum.add(terms[static_cast<std::size_t>(v)]);
          reach = std::max(reach, dist[static_cast<std::size_t>(v)]);
        }
      }
      // Apex: centroid of the inner disc of the radius actually reached.
      const double inner = options.apex_fraction * reach;
      double apex_area = 0.0;
      Eigen::Vector3d apex = Eigen::Vector3d::Zero();
      for (int v : patch) {
        if (dist[static_cast<std::size_t>(v)] > inner) continue;
        const double a = terms[static_cast<std::size_t>(v)].cell_area;
        apex += a * points[v];
        apex_area += a;
      }
      apex = apex_area > 0.0 ? Eigen::Vector3d(apex / apex_area) : points[p];
      for (int v : patch) dist[static_cast<std::size_t>(v)] = std::numeric_limits<double>::infinity();
      SampleFeatures& f = features[static_cast<std::size_t>(k)];
      f.size = static_cast<long long>(patch.size());
      f.curvature = sum.curvature();
      f.scale = std::sqrt(sum.cell_area / kPi);
      f.coherence = sum.coherence();
      Eigen::Vector3d normal;
      f.concaveness = sum.concaveness(apex, &normal);  // eq. 3.4
      fit_quadric(patch, points, terms, apex, normal, reach, f);
    }
  };
  if (threads == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(work);
    work();
    for (std::thread& th : pool) th.join();
  }

  std::vector<int> index_of(static_cast<std::size_t>(n), -1);
  for (int k = 0; k < ns; ++k) index_of[static_cast<std::size_t>(samples[static_cast<std::size_t>(k)])] = k;
  out.curvature.resize(n);
  out.concaveness.resize(n);
  out.fit_curvature.resize(n);
  out.fit_principal_min.resize(n);
  out.fit_principal_max.resize(n);
  out.scale.resize(n);
  out.coherence.resize(n);
  for (int v = 0; v < n; ++v) {
    const SampleFeatures& f = features[static_cast<std::size_t>(
        index_of[static_cast<std::size_t>(out.sample_of[static_cast<std::size_t>(v)])])];
    out.curvature(v) = f.curvature;
    out.concaveness(v) = f.concaveness;
    out.fit_curvature(v) = f.fit_gauss;
    out.fit_principal_min(v) = f.fit_k_min;
    out.fit_principal_max(v) = f.fit_k_max;
    out.scale(v) = f.scale;
    out.coherence(v) = f.coherence;
  }
  long long total = 0;
  for (const SampleFeatures& f : features) {
    total += f.size;
    out.stopped_samples += f.stopped;
  }
  out.mean_patch_vertices = ns > 0 ? static_cast<double>(total) / ns : 0.0;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace gbc
