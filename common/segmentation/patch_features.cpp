#include "segmentation/patch_features.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

namespace gbc {
namespace {

// What a vertex adds to a patch sum (cf. ring_features.cpp).
struct Terms {
  double deficit = 0, cell_area = 0, star_area = 0;
  double nx = 0, ny = 0, nz = 0;  // sum A_f n_f over the star
  double cx = 0, cy = 0, cz = 0;  // sum A_f c_f over the star
};

using Item = std::pair<double, int>;
using MinHeap = std::priority_queue<Item, std::vector<Item>, std::greater<Item>>;

constexpr int kMinVerticesPerThread = 20000;
constexpr double kPi = 3.14159265358979323846;

}  // namespace

PatchFeatures compute_patch_features(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                     const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                     const VertexAdjacency& adjacency, const FaceGeometry& geometry,
                                     const Eigen::Ref<const Eigen::VectorXd>& radius_of,
                                     const PatchFeaturesOptions& options) {
  const auto start = std::chrono::steady_clock::now();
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
  if (!(options.stop_coherence >= 0.0 && options.stop_coherence <= 1.0)) {
    throw std::invalid_argument("compute_patch_features: stop_coherence must be in [0, 1], got " +
                                std::to_string(options.stop_coherence));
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

  GaussianCurvatureOptions curvature_options;
  curvature_options.boundary = options.boundary;
  const GaussianCurvatureResult one_ring =
      compute_gaussian_curvature(faces, adjacency, geometry, curvature_options);
  std::vector<Terms> terms(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    Terms& t = terms[static_cast<std::size_t>(v)];
    t.deficit = one_ring.angle_deficit(v);
    t.cell_area = one_ring.vertex_area(v);
    for (int f : adjacency.faces(v)) {
      const double a = geometry.areas(f);
      t.star_area += a;
      t.nx += a * geometry.normals(f, 0);
      t.ny += a * geometry.normals(f, 1);
      t.nz += a * geometry.normals(f, 2);
      t.cx += a * geometry.centroids(f, 0);
      t.cy += a * geometry.centroids(f, 1);
      t.cz += a * geometry.centroids(f, 2);
    }
  }
  // Edge lengths in CSR order.
  std::vector<double> edge_length(adjacency.vv_indices.size());
  for (int v = 0; v < n; ++v) {
    for (int i = adjacency.vv_offsets[static_cast<std::size_t>(v)];
         i < adjacency.vv_offsets[static_cast<std::size_t>(v) + 1]; ++i) {
      edge_length[static_cast<std::size_t>(i)] =
          (vertices.row(adjacency.vv_indices[static_cast<std::size_t>(i)]) - vertices.row(v)).norm();
    }
  }

  PatchFeatures out;
  // Greedy sampling: a vertex farther than its spacing from every sample so far becomes one;
  // a Dijkstra bounded by the spacing (and by the distances already known) keeps, for every
  // vertex, the nearest sample. Every vertex ends within its spacing of a sample, so the
  // bounded searches find its nearest one exactly.
  std::vector<double> cover(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  out.sample_of.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> samples;
  MinHeap heap;
  for (int s = 0; s < n; ++s) {
    const double spacing = options.sample_spacing_fraction * radius_of(s);
    if (out.sample_of[static_cast<std::size_t>(s)] >= 0) continue;  // already within a sample's spacing
    samples.push_back(s);
    cover[static_cast<std::size_t>(s)] = 0.0;
    out.sample_of[static_cast<std::size_t>(s)] = s;
    heap.push({0.0, s});
    while (!heap.empty()) {
      const auto [d, v] = heap.top();
      heap.pop();
      if (d > cover[static_cast<std::size_t>(v)]) continue;
      for (int i = adjacency.vv_offsets[static_cast<std::size_t>(v)];
           i < adjacency.vv_offsets[static_cast<std::size_t>(v) + 1]; ++i) {
        const int u = adjacency.vv_indices[static_cast<std::size_t>(i)];
        const double du = d + edge_length[static_cast<std::size_t>(i)];
        if (du <= spacing && du < cover[static_cast<std::size_t>(u)]) {
          cover[static_cast<std::size_t>(u)] = du;
          out.sample_of[static_cast<std::size_t>(u)] = s;
          heap.push({du, u});
        }
      }
    }
  }
  out.num_samples = static_cast<int>(samples.size());

  // Patch sums at every sample.
  const int ns = out.num_samples;
  std::vector<double> s_curvature(static_cast<std::size_t>(ns)), s_concave(static_cast<std::size_t>(ns)),
      s_scale(static_cast<std::size_t>(ns)), s_coherence(static_cast<std::size_t>(ns)),
      s_fit_gauss(static_cast<std::size_t>(ns)), s_fit_mean(static_cast<std::size_t>(ns)),
      s_fit_residual(static_cast<std::size_t>(ns)), s_fit_k_min(static_cast<std::size_t>(ns)),
      s_fit_k_max(static_cast<std::size_t>(ns));
  std::vector<long long> s_size(static_cast<std::size_t>(ns));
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
    std::vector<int> touched;
    std::vector<std::pair<double, int>> popped;
    MinHeap queue;
    for (;;) {
      const int k = next.fetch_add(1);
      if (k >= ns) break;
      const int p = samples[static_cast<std::size_t>(k)];
      const double radius = radius_of(p);
      Terms sum;
      long long size = 0;
      double reached = 0.0;
      popped.clear();
      dist[static_cast<std::size_t>(p)] = 0.0;
      touched.push_back(p);
      queue.push({0.0, p});
      while (!queue.empty()) {
        const auto [d, v] = queue.top();
        queue.pop();
        if (d > dist[static_cast<std::size_t>(v)]) continue;
        const Terms& t = terms[static_cast<std::size_t>(v)];
        if (size > 0 && options.stop_coherence > 0.0) {
          const double x = sum.nx + t.nx, y = sum.ny + t.ny, z = sum.nz + t.nz;
          const double area = sum.star_area + t.star_area;
          if (std::sqrt(x * x + y * y + z * z) < options.stop_coherence * area) break;
        }
        sum.deficit += t.deficit;
        sum.cell_area += t.cell_area;
        sum.star_area += t.star_area;
        sum.nx += t.nx;
        sum.ny += t.ny;
        sum.nz += t.nz;
        sum.cx += t.cx;
        sum.cy += t.cy;
        sum.cz += t.cz;
        ++size;
        reached = d;
        popped.push_back({d, v});
        for (int i = adjacency.vv_offsets[static_cast<std::size_t>(v)];
             i < adjacency.vv_offsets[static_cast<std::size_t>(v) + 1]; ++i) {
          const int u = adjacency.vv_indices[static_cast<std::size_t>(i)];
          const double du = d + edge_length[static_cast<std::size_t>(i)];
          if (du <= radius && du < dist[static_cast<std::size_t>(u)]) {
            if (std::isinf(dist[static_cast<std::size_t>(u)])) touched.push_back(u);
            dist[static_cast<std::size_t>(u)] = du;
            queue.push({du, u});
          }
        }
      }
      while (!queue.empty()) queue.pop();
      for (int v : touched) dist[static_cast<std::size_t>(v)] = std::numeric_limits<double>::infinity();
      touched.clear();
      // Apex: centroid of the inner disc of the radius actually reached.
      double apex_area = 0.0;
      Eigen::Vector3d apex = Eigen::Vector3d::Zero();
      for (const auto& [d, v] : popped) {
        if (d > options.apex_fraction * reached) break;  // popped in order of distance
        const double a = terms[static_cast<std::size_t>(v)].cell_area;
        apex += a * vertices.row(v).transpose();
        apex_area += a;
      }
      if (apex_area > 0.0) {
        apex /= apex_area;
      } else {
        apex = vertices.row(p).transpose();
      }
      const std::size_t ks = static_cast<std::size_t>(k);
      // Quadric height field over the patch in the frame of its average plane, coordinates in
      // units of the radius reached (conditioning), cell-area weights.
      {
        const double length_n = std::sqrt(sum.nx * sum.nx + sum.ny * sum.ny + sum.nz * sum.nz);
        double gauss = 0.0, mean = 0.0, residual = 1.0, k_min = 0.0, k_max = 0.0;
        if (length_n > 0.0 && reached > 0.0 && popped.size() >= 6) {
          const Eigen::Vector3d w(sum.nx / length_n, sum.ny / length_n, sum.nz / length_n);
          const Eigen::Vector3d helper = std::abs(w.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
          const Eigen::Vector3d u = w.cross(helper).normalized();
          const Eigen::Vector3d t = w.cross(u);
          const double inv = 1.0 / reached;
          Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
          Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero();
          for (const auto& [dv, v] : popped) {
            const Eigen::Vector3d q = (vertices.row(v).transpose() - apex) * inv;
            const double x = q.dot(u), y = q.dot(t), z = q.dot(w);
            Eigen::Matrix<double, 6, 1> row;
            row << x * x, x * y, y * y, x, y, 1.0;
            const double a = terms[static_cast<std::size_t>(v)].cell_area;
            ata.selfadjointView<Eigen::Lower>().rankUpdate(row, a);
            atb += a * z * row;
          }
          const Eigen::Matrix<double, 6, 6> full = ata.selfadjointView<Eigen::Lower>();
          const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(full);
          if (ldlt.info() == Eigen::Success && ldlt.isPositive()) {
            const Eigen::Matrix<double, 6, 1> c = ldlt.solve(atb);
            if (c.allFinite()) {
              // z = a x^2 + b xy + c y^2 in radius units: K = (4ac - b^2) / R^2, H = (a + c) / R.
              gauss = (4.0 * c(0) * c(2) - c(1) * c(1)) * inv * inv;
              mean = (c(0) + c(2)) * inv;
              // Principal curvatures: eigenvalues of the Hessian [[2a, b], [b, 2c]].
              const double half_trace = c(0) + c(2);
              const double root = std::sqrt((c(0) - c(2)) * (c(0) - c(2)) + c(1) * c(1));
              k_min = (half_trace - root) * inv;
              k_max = (half_trace + root) * inv;
              double squares = 0.0, weights = 0.0;
              for (const auto& [dv, v] : popped) {
                const Eigen::Vector3d q = (vertices.row(v).transpose() - apex) * inv;
                const double x = q.dot(u), y = q.dot(t), z = q.dot(w);
                const double fz = c(0) * x * x + c(1) * x * y + c(2) * y * y + c(3) * x + c(4) * y + c(5);
                const double a = terms[static_cast<std::size_t>(v)].cell_area;
                squares += a * (z - fz) * (z - fz);
                weights += a;
              }
              residual = weights > 0.0 ? std::sqrt(squares / weights) : 0.0;
            }
          }
        }
        s_fit_gauss[ks] = gauss;
        s_fit_mean[ks] = mean;
        s_fit_residual[ks] = residual;
        s_fit_k_min[ks] = k_min;
        s_fit_k_max[ks] = k_max;
      }
      s_size[ks] = size;
      s_curvature[ks] = sum.cell_area > 0.0 ? sum.deficit / sum.cell_area : 0.0;
      s_scale[ks] = std::sqrt(sum.cell_area / kPi);
      const double length = std::sqrt(sum.nx * sum.nx + sum.ny * sum.ny + sum.nz * sum.nz);
      s_coherence[ks] = sum.star_area > 0.0 ? length / sum.star_area : 0.0;
      if (sum.star_area > 0.0 && length > 0.0) {
        const Eigen::Vector3d normal(sum.nx / length, sum.ny / length, sum.nz / length);
        const Eigen::Vector3d centre(sum.cx / sum.star_area, sum.cy / sum.star_area,
                                     sum.cz / sum.star_area);
        s_concave[ks] = (centre - apex).dot(normal);  // eq. 3.4
      } else {
        s_concave[ks] = 0.0;
      }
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
  out.fit_mean_curvature.resize(n);
  out.fit_residual.resize(n);
  out.fit_principal_min.resize(n);
  out.fit_principal_max.resize(n);
  out.scale.resize(n);
  out.coherence.resize(n);
  for (int v = 0; v < n; ++v) {
    const std::size_t k = static_cast<std::size_t>(
        index_of[static_cast<std::size_t>(out.sample_of[static_cast<std::size_t>(v)])]);
    out.curvature(v) = s_curvature[k];
    out.concaveness(v) = s_concave[k];
    out.fit_curvature(v) = s_fit_gauss[k];
    out.fit_mean_curvature(v) = s_fit_mean[k];
    out.fit_residual(v) = s_fit_residual[k];
    out.fit_principal_min(v) = s_fit_k_min[k];
    out.fit_principal_max(v) = s_fit_k_max[k];
    out.scale(v) = s_scale[k];
    out.coherence(v) = s_coherence[k];
  }
  long long total = 0;
  for (long long s : s_size) total += s;
  out.mean_patch_vertices = ns > 0 ? static_cast<double>(total) / ns : 0.0;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace gbc
