// Segmentation benchmark table: every synthetic object under resolution changes, noise,
// rotation and scaling, Chen and Zhang; three spheres at the thesis' resolutions; dense
// ~200k-vertex mug and bottle. Prints parts, Rand index against the generator labels and time.
// Usage: segmentation_bench [--quick] [--dense-only]
#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "segmentation/chen_segmentation.h"
#include "segmentation/segmentation_metrics.h"
#include "segmentation/zhang_segmentation.h"
#include "shapes/gaussian_noise.h"
#include "shapes/named_objects.h"

namespace {

using namespace gbc;

double diagonal(const Eigen::MatrixXd& v) {
  return (v.colwise().maxCoeff() - v.colwise().minCoeff()).norm();
}

void row(const char* name, const char* variant, const Eigen::MatrixXd& v, const Eigen::MatrixXi& f,
         const Eigen::VectorXi& truth, int truth_parts) {
  const auto t0 = std::chrono::steady_clock::now();
  const MeshSegmentation chen = segment_chen(v, f);
  const double tc = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto t1 = std::chrono::steady_clock::now();
  const MeshSegmentation zhang = segment_zhang(v, f);
  const double tz = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  std::printf("%-20s %-10s %7d %5d | %2d %5d %3d %6.3f %6.4f %6.3f | %2d %5d %6.3f %6.3f\n", name,
              variant, static_cast<int>(v.rows()), truth_parts, chen.num_parts(),
              chen.diagnostics.regions_before_merging, chen.diagnostics.rings, chen.diagnostics.concaveness_spread,
              rand_index(chen.vertex_labels, truth), tc, zhang.num_parts(),
              zhang.diagnostics.regions_before_merging, rand_index(zhang.vertex_labels, truth), tz);
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const bool dense_only = argc > 1 && std::strcmp(argv[1], "--dense-only") == 0;
  std::printf("%-20s %-10s %7s %5s | %-33s | %s\n", "object", "variant", "verts", "truth",
              "chen: parts regions rings RI s", "zhang: parts regions RI s");
  if (!dense_only) {
    for (const std::string& name : list_named_objects()) {
      const SyntheticObject o = make_named_object(name);
      const int truth_parts = static_cast<int>(o.part_names.size());
      const Eigen::MatrixXd& v = o.mesh.vertices();
      const Eigen::MatrixXi& f = o.mesh.faces();
      row(name.c_str(), "default", v, f, o.vertex_labels, truth_parts);
      if (quick) continue;
      for (double level : {0.0005, 0.001, 0.005}) {  // sigma as a fraction of the bbox diagonal
        const Eigen::MatrixXd noisy = add_gaussian_noise(v, f, level * diagonal(v), NoiseDirection::kNormal, 7);
        char variant[32];
        std::snprintf(variant, sizeof variant, "noise%.2f%%", 100 * level);
        row(name.c_str(), variant, noisy, f, o.vertex_labels, truth_parts);
      }
      const Eigen::MatrixXd rotated =
          v * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix().transpose();
      row(name.c_str(), "rot+x1000", rotated * 1000.0, f, o.vertex_labels, truth_parts);
      if (name == "sphere_762") continue;
      for (double factor : {0.5, 2.0}) {
        SyntheticObjectOptions opt;
        opt.target_vertices = static_cast<int>(factor * o.mesh.num_vertices());
        const SyntheticObject r = make_named_object(name, opt);
        row(name.c_str(), factor < 1 ? "half-res" : "double-res", r.mesh.vertices(), r.mesh.faces(),
            r.vertex_labels, truth_parts);
      }
    }
  }
  if (quick) return 0;
  for (const char* name : {"mug", "bottle"}) {
    SyntheticObjectOptions opt;
    opt.target_vertices = 200000;
    const SyntheticObject o = make_named_object(name, opt);
    row(name, "200k", o.mesh.vertices(), o.mesh.faces(), o.vertex_labels,
        static_cast<int>(o.part_names.size()));
  }
  return 0;
}
