// gbc eval-seg: score the segmenter against human part labels (workshop tools, Princeton).
#include <chrono>
#include <cstdio>
#include <iostream>

#include "command_line.h"
#include "exit_status.h"
#include "mesh/load_mesh.h"
#include "geometry/mean_edge_length.h"
#include "segment_options.h"
#include "segmentation/segmentation_benchmark.h"
#include "subcommands.h"

namespace gbc::cli {

int run_eval_seg(const std::vector<std::string>& args) {
  CommandLine cmd("gbc eval-seg DIR... [--method chen|zhang] [--rings K]",
                  "Segments every mesh of the given folders and scores it against the ground "
                  "truth: the workshop tools format (mesh.ply, point-cloud.ply whose last column "
                  "is the part; each point takes the label of the nearest point of the segmented "
                  "surface) and the Princeton benchmark format (ID.off, ID_N.seg per person; "
                  "scores averaged over people). Prints per mesh the part count (all, and those "
                  "over 2 % of the area beside the ground truth's), Rand index, GCE, LCE, the "
                  "corrected undersegmentation error, the published GCE when known, the time, "
                  "and the mean of each column per dataset folder.");
  cmd.add_positional("DIR", "a case folder or a folder of case folders");
  cmd.set_positional_count(1, 64);
  add_segment_options(cmd);
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }
  int status = kExitOk;
  for (const std::string& dir : cmd.positional()) {
    std::vector<SegmentationCase> cases;
    try {
      cases = find_segmentation_cases(dir);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    std::printf("%s (%s)\n", dir.c_str(), cmd.option("--method").c_str());
    std::printf("  %-18s %7s %6s %5s %9s %7s %7s %7s %7s %7s %7s %8s\n", "mesh", "verts", "diag/l", "parts",
                ">2%/truth", "RI", "1-RI", "GCE", "LCE", "UE", "pubGCE", "seconds");
    double sum_ri = 0, sum_gce = 0, sum_lce = 0, sum_ue = 0, sum_t = 0;
    int counted = 0;
    for (const SegmentationCase& c : cases) {
      LoadedMesh loaded;
      try {
        loaded = load_mesh(c.mesh_path);
      } catch (const MeshIntakeError& e) {
        std::cerr << "gbc eval-seg: " << e.what() << "\n";
        status = exit_status(e.code());
        continue;
      }
      const auto t0 = std::chrono::steady_clock::now();
      const MeshSegmentation s = run_segmentation(cmd, loaded.mesh.vertices(), loaded.mesh.faces());
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const CaseScores r = score_segmentation_case(c, loaded.mesh.vertices(), loaded.mesh.faces(),
                                                   s.face_labels, metres_per_unit(loaded.report.unit));
      char published[16] = "-";
      if (c.published_gce >= 0) std::snprintf(published, sizeof published, "%.3f", c.published_gce);
      char parts[24];
      std::snprintf(parts, sizeof parts, "%d/%d", r.parts_over_2_percent, r.truth_parts_over_2_percent);
      const Eigen::MatrixXd& mv = loaded.mesh.vertices();
      const double density = (mv.colwise().maxCoeff() - mv.colwise().minCoeff()).norm() /
                             mean_edge_length(mv, loaded.mesh.faces());
      std::printf("  %-18s %7d %6.0f %5d %9s %7.3f %7.3f %7.3f %7.3f %7.3f %7s %8.3f\n", c.name.c_str(),
                  loaded.mesh.num_vertices(), density, r.parts, parts, r.scores.rand_index,
                  1.0 - r.scores.rand_index, r.scores.global_consistency_error,
                  r.scores.local_consistency_error, r.scores.undersegmentation_error, published,
                  seconds);
      sum_ri += r.scores.rand_index;
      sum_gce += r.scores.global_consistency_error;
      sum_lce += r.scores.local_consistency_error;
      sum_ue += r.scores.undersegmentation_error;
      sum_t += seconds;
      ++counted;
    }
    if (counted > 0) {
      const double m = counted;
      std::printf("  %-18s %7s %6s %5s %9s %7.3f %7.3f %7.3f %7.3f %7.3f %7s %8.3f\n", "mean", "", "", "",
                  "", sum_ri / m, 1.0 - sum_ri / m, sum_gce / m, sum_lce / m, sum_ue / m, "",
                  sum_t / m);
    }
  }
  return status;
}

}  // namespace gbc::cli
