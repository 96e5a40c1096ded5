// Segmentation benchmark table: every synthetic object under resolution changes, noise,
// rotation and scaling, Chen and Zhang; three spheres at the thesis' resolutions; dense
// ~200k-vertex mug and bottle. Prints parts, Rand index against the generator labels and time.
// Usage: segmentation_bench [--quick] [--dense-only] [--noise-only] [--seeds N]
//        [--neighbourhood auto|density|patch] [--radius F] [--coherence C]
//        [--saddle-balance B] [--no-denoise] [--rings K] [--no-curvature]
// (the options override ChenSegmentationOptions' defaults, to compare settings; --seeds N draws
// the 0.5 % noise with seeds 1..N instead of the table's fixed seed 7)
#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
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

ChenSegmentationOptions chen_options;
int rows = 0, failures = 0;

double diagonal(const Eigen::MatrixXd& v) {
  return (v.colwise().maxCoeff() - v.colwise().minCoeff()).norm();
}

void row(const char* name, const char* variant, const Eigen::MatrixXd& v, const Eigen::MatrixXi& f,
         const Eigen::VectorXi& truth, int truth_parts) {
  const auto t0 = std::chrono::steady_clock::now();
  const MeshSegmentation chen = segment_chen(v, f, chen_options);
  const double tc = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto t1 = std::chrono::steady_clock::now();
  const MeshSegmentation zhang = segment_zhang(v, f);
  const double tz = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const double ri = rand_index(chen.vertex_labels, truth);
  const bool held = chen.num_parts() == truth_parts && ri >= 0.95;
  std::printf("%-20s %-10s %7d %5d | %2d %5d %3d %5s %4.2f %6.4f %6.3f %4s | %2d %5d %6.3f %6.3f | %6d %6d %5.3f\n", name,
              variant, static_cast<int>(v.rows()), truth_parts, chen.num_parts(),
              chen.diagnostics.regions_before_merging, chen.diagnostics.rings, chen.diagnostics.noisy ? "yes" : "no",
              chen.diagnostics.roughness_ratio, ri, tc, held ? "ok" : "FAIL", zhang.num_parts(),
              zhang.diagnostics.regions_before_merging, rand_index(zhang.vertex_labels, truth), tz,
              chen.diagnostics.concave_vertices, chen.diagnostics.hyperbolic_vertices,
              chen.diagnostics.boundary_area_fraction);
  ++rows;
  failures += !held;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, dense_only = false, noise_only = false;
  int seeds = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--quick") quick = true;
    else if (a == "--dense-only") dense_only = true;
    else if (a == "--noise-only") noise_only = true;
    else if (a == "--no-curvature") chen_options.use_curvature = false;
    else if (a == "--no-denoise") chen_options.denoise_iterations = 0;
    else if (a == "--saddle-balance" && has_value) chen_options.saddle_balance = std::atof(argv[++i]);
    else if (a == "--radius" && has_value) chen_options.patch_radius_fraction = std::atof(argv[++i]);
    else if (a == "--coherence" && has_value) chen_options.patch_stop_coherence = std::atof(argv[++i]);
    else if (a == "--rings" && has_value) chen_options.rings = std::atoi(argv[++i]);
    else if (a == "--seeds" && has_value) seeds = std::atoi(argv[++i]);
    else if (a == "--neighbourhood" && has_value) {
      const std::string rule = argv[++i];
      if (rule == "auto") chen_options.neighbourhood = ChenNeighbourhood::kAuto;
      else if (rule == "density") chen_options.neighbourhood = ChenNeighbourhood::kRingsFromDensity;
      else if (rule == "patch") chen_options.neighbourhood = ChenNeighbourhood::kRadiusPatch;
      else {
        std::fprintf(stderr, "segmentation_bench: --neighbourhood auto|density|patch, got %s\n", rule.c_str());
        return 2;
      }
    }
    else {
      std::fprintf(stderr, "segmentation_bench: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  std::printf("%-20s %-10s %7s %5s | %-45s | %s\n", "object", "variant", "verts", "truth",
              "chen: parts regions rings noisy ratio RI s held", "zhang: parts regions RI s | chen: concave hyperbolic boundary-area");
  if (!dense_only) {
    for (const std::string& name : list_named_objects()) {
      const SyntheticObject o = make_named_object(name);
      const int truth_parts = static_cast<int>(o.part_names.size());
      const Eigen::MatrixXd& v = o.mesh.vertices();
      const Eigen::MatrixXi& f = o.mesh.faces();
      if (!noise_only) row(name.c_str(), "default", v, f, o.vertex_labels, truth_parts);
      if (quick) continue;
      for (double level : {0.0005, 0.001, 0.005}) {
        if (noise_only && level != 0.005) continue;  // sigma as a fraction of the bbox diagonal
        for (int seed = seeds > 0 ? 1 : 7; seed <= (seeds > 0 ? seeds : 7); ++seed) {
          const Eigen::MatrixXd noisy = add_gaussian_noise(v, f, level * diagonal(v), NoiseDirection::kNormal,
                                                           static_cast<std::uint64_t>(seed));
          char variant[32];
          std::snprintf(variant, sizeof variant, seeds > 0 ? "n%.2f%%s%d" : "noise%.2f%%", 100 * level, seed);
          row(name.c_str(), variant, noisy, f, o.vertex_labels, truth_parts);
        }
      }
      if (noise_only) continue;
      const Eigen::MatrixXd rotated =
          v * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix().transpose();
      row(name.c_str(), "rot+x1000", rotated * 1000.0, f, o.vertex_labels, truth_parts);
      if (name == "sphere_762") continue;
      for (double factor : {0.5, 2.0}) {
        const SyntheticObject r = make_named_object_at_resolution(name, factor);
        row(name.c_str(), factor < 1 ? "half-res" : "double-res", r.mesh.vertices(), r.mesh.faces(),
            r.vertex_labels, truth_parts);
      }
    }
  }
  if (quick || noise_only) {
    std::printf("chen: %d of %d rows hold (parts = truth, RI >= 0.95)\n", rows - failures, rows);
    return 0;
  }
  for (const char* name : {"mug", "bottle"}) {
    SyntheticObjectOptions opt;
    opt.target_vertices = 200000;
    const SyntheticObject o = make_named_object(name, opt);
    row(name, "200k", o.mesh.vertices(), o.mesh.faces(), o.vertex_labels,
        static_cast<int>(o.part_names.size()));
  }
  std::printf("chen: %d of %d rows hold (parts = truth, RI >= 0.95)\n", rows - failures, rows);
  return 0;
}
