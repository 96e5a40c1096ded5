// Throughput of the k-ring feature pass (curvature + concaveness for every vertex) on
// ~200k-vertex meshes, k = 1..6. Plain table, not a ctest test:
//   build-*/tests/common/geometry/ring_features_bench [runs]
// Each timing is one full compute_ring_features() call (validation, adjacency, per-face
// precomputation, ring pass, mean edge length); the median over `runs` (default 5) is shown,
// wall time (median_s, vertices/s) and process CPU time over all threads (cpu_s).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "geometry/face_geometry.h"
#include "geometry/ring_features.h"
#include "geometry/vertex_adjacency.h"
#include "shapes/uv_sphere.h"
#include "test_meshes.h"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU seconds of the whole process (all threads): on a shared machine it shows the work done
// even when wall time is inflated by other jobs.
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void bench(const std::string& name, const gbc::TriangleMesh& mesh, int runs) {
  const int nv = mesh.num_vertices();
  {
    std::vector<double> adj_t, geo_t;
    for (int i = 0; i < runs; ++i) {
      auto t0 = std::chrono::steady_clock::now();
      const gbc::VertexAdjacency a = gbc::build_vertex_adjacency(mesh.faces(), nv);
      adj_t.push_back(seconds_since(t0));
      t0 = std::chrono::steady_clock::now();
      const gbc::FaceGeometry g = gbc::compute_face_geometry(mesh.vertices(), mesh.faces());
      geo_t.push_back(seconds_since(t0));
    }
    std::printf("%s: %d vertices, %d faces; adjacency %.4f s, face geometry %.4f s (medians)\n",
                name.c_str(), nv, mesh.num_faces(), median(adj_t), median(geo_t));
  }
  std::printf("%-8s %2s %8s %7s %10s %12s %10s %10s\n", "mesh", "k", "vertices", "threads",
              "median_s", "vertices/s", "cpu_s", "mean_|R|");
  for (int threads : {0, 1}) {
    for (int k = 1; k <= 6; ++k) {
      gbc::RingFeaturesOptions o;
      o.rings = k;
      o.threads = threads;
      std::vector<double> t, cpu;
      gbc::RingFeatures r;
      for (int i = 0; i < runs; ++i) {
        const double c0 = process_cpu_seconds();
        r = gbc::compute_ring_features(mesh.vertices(), mesh.faces(), o);
        cpu.push_back(process_cpu_seconds() - c0);
        t.push_back(r.seconds);
      }
      const double s = median(t);
      std::printf("%-8s %2d %8d %7d %10.4f %12.3e %10.4f %10.1f\n", name.c_str(), k, nv,
                  r.threads_used, s, nv / s, median(cpu), r.mean_ring_vertices);
    }
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  // UV sphere of the brief: 2 + 316 * 632 = 199,714 vertices (poles of valence 632).
  bench("sphere", gbc::make_uv_sphere(1.0, 317, 632), runs);
  // Scan-like: valence-6 torus, 500 x 400 = 200,000 vertices, 0.2 % radial noise (fixed seed).
  gbc::TriangleMesh torus = gbc::test::make_torus(3.0, 1.0, 500, 400);
  Eigen::MatrixXd v = torus.vertices();
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 0.002);
  for (Eigen::Index i = 0; i < v.rows(); ++i) v.row(i) *= 1.0 + noise(rng);
  bench("torus", gbc::TriangleMesh(v, torus.faces()), runs);
  return 0;
}
