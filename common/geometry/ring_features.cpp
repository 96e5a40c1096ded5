#include "geometry/ring_features.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "geometry/input_checks.h"
#include "geometry/k_ring.h"
#include "geometry/mean_edge_length.h"
#include "geometry/star_sums.h"

namespace gbc {
namespace {

struct Totals {
  long long ring_vertices = 0;
  int max_ring_vertices = 0;
};

constexpr int kBlock = 1024;  // vertices per work item
constexpr int kMinVerticesPerThread = 20000;

void check_options(const RingFeaturesOptions& options) {
  if (options.rings < 1 || options.threads < 0) {
    std::ostringstream msg;
    msg << "compute_ring_features: need rings >= 1 and threads >= 0, got rings " << options.rings
        << ", threads " << options.threads;
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

RingFeatures compute_ring_features(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                   const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                   const VertexAdjacency& adjacency, const FaceGeometry& geometry,
                                   const RingFeaturesOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_options(options);
  geometry_detail::require(vertices.rows() == adjacency.num_vertices() &&
                               faces.rows() == adjacency.num_faces &&
                               geometry.areas.size() == faces.rows(),
                           "compute_ring_features: vertices, faces, adjacency and face geometry "
                           "disagree on #V or #F");
  const int nv = adjacency.num_vertices();
  const int k = options.rings;

  const std::vector<StarSums> terms = compute_star_sums(faces, adjacency, geometry, options.boundary);

  RingFeatures out;
  out.rings = k;
  out.num_boundary_vertices = adjacency.num_boundary_vertices;
  out.curvature.resize(nv);
  out.concaveness.resize(nv);
  out.plane_normals.resize(nv, 3);

  int threads = options.threads;
  if (threads == 0) {
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::min(threads, std::max(1, nv / kMinVerticesPerThread));
  }
  threads = std::max(1, std::min(threads, (nv + kBlock - 1) / kBlock));
  out.threads_used = threads;

  std::atomic<int> next_block{0};
  std::vector<Totals> totals(static_cast<std::size_t>(threads));
  double* curvature = out.curvature.data();
  double* concaveness = out.concaveness.data();
  const StarSums* vt = terms.data();
  auto work = [&](int thread_index) {
    KRingWalker walker(adjacency);
    Totals& tot = totals[static_cast<std::size_t>(thread_index)];
    for (;;) {
      const int begin = next_block.fetch_add(kBlock);
      if (begin >= nv) break;
      const int end = std::min(nv, begin + kBlock);
      for (int p = begin; p < end; ++p) {
        const IndexSpan ring = walker.collect(p, k - 1);
        StarSums s;
        for (int v : ring) s.add(vt[v]);
        // Gauss-Bonnet over the cells of the (k-1)-ring; eq. 3.1 at k = 1.
        curvature[p] = s.curvature();
        // Eqs. 3.2-3.4 over the stars of the (k-1)-ring.
        Eigen::Vector3d normal;
        concaveness[p] = s.concaveness(vertices.row(p).transpose(), &normal);
        out.plane_normals.row(p) = normal.transpose();
        const int rs = static_cast<int>(ring.size());
        tot.ring_vertices += rs;
        tot.max_ring_vertices = std::max(tot.max_ring_vertices, rs);
      }
    }
  };
  if (threads == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(threads) - 1);
    for (int i = 1; i < threads; ++i) pool.emplace_back(work, i);
    work(0);
    for (std::thread& th : pool) th.join();
  }

  Totals all;
  for (const Totals& t : totals) {
    all.ring_vertices += t.ring_vertices;
    all.max_ring_vertices = std::max(all.max_ring_vertices, t.max_ring_vertices);
  }
  out.mean_ring_vertices = nv > 0 ? static_cast<double>(all.ring_vertices) / nv : 0.0;
  out.max_ring_vertices = all.max_ring_vertices;
  out.num_hyperbolic = static_cast<int>((out.curvature.array() < 0.0).count());
  out.num_concave = static_cast<int>((out.concaveness.array() > 0.0).count());

  out.mean_edge_length = mean_edge_length(vertices, adjacency);
  const double l = out.mean_edge_length;
  if (l > 0.0) {
    out.curvature_scaled = out.curvature * (l * l);
    out.concaveness_scaled = out.concaveness / l;
  } else {
    out.curvature_scaled = Eigen::VectorXd::Zero(nv);
    out.concaveness_scaled = Eigen::VectorXd::Zero(nv);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

RingFeatures compute_ring_features(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                   const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                   const RingFeaturesOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_options(options);
  const FaceGeometry geometry = compute_face_geometry(vertices, faces);  // validates
  const VertexAdjacency adjacency =
      build_vertex_adjacency(faces, static_cast<int>(vertices.rows()));
  RingFeatures out = compute_ring_features(vertices, faces, adjacency, geometry, options);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace gbc
