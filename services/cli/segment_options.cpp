#include "segment_options.h"

#include <stdexcept>

namespace gbc::cli {

void add_segment_options(CommandLine& cmd) {
  const ChenSegmentationOptions chen;
  cmd.add_option("--method", "chen|zhang", "segmentation method", "chen");
  cmd.add_option("--rings", "K", "chen: fixed k-ring neighbourhood; 0 chooses it by --neighbourhood", "0");
  cmd.add_option("--neighbourhood", "RULE", "chen, when --rings is 0: auto (per mesh: rings on adaptive CAD tessellations, the radius patch on uniform or noisy meshes), density (k rings from #V) or patch (geodesic radius patch)", "auto");
  cmd.add_option("--radius", "FRACTION", "chen: patch radius as a fraction of sqrt(component area)",
                 std::to_string(chen.patch_radius_fraction));
  cmd.add_option("--coherence", "C", "chen: the radius patch stops growing before |sum A n| / sum A would fall below C",
                 std::to_string(chen.patch_stop_coherence));
  cmd.add_option("--min-part", "FRACTION", "regions under this fraction of the area merge",
                 std::to_string(chen.min_part_area_fraction));
  cmd.add_option("--concave", "T", "chen: concaveness threshold, d_s over the ring radius",
                 std::to_string(chen.concaveness_threshold));
  cmd.add_option("--curvature", "T", "hyperbolic threshold, -K times the squared ring radius",
                 std::to_string(chen.curvature_threshold));
  cmd.add_flag("--no-curvature", "chen: concaveness alone marks boundaries");
}

MeshSegmentation run_segmentation(const CommandLine& cmd, const Eigen::MatrixXd& vertices,
                                  const Eigen::MatrixXi& faces) {
  const std::string method = cmd.option("--method");
  try {
    if (method == "chen") {
      ChenSegmentationOptions o;
      o.rings = static_cast<int>(cmd.integer_option("--rings"));
      o.patch_radius_fraction = cmd.number_option("--radius");
      o.patch_stop_coherence = cmd.number_option("--coherence");
      o.min_part_area_fraction = cmd.number_option("--min-part");
      o.concaveness_threshold = cmd.number_option("--concave");
      o.curvature_threshold = cmd.number_option("--curvature");
      o.use_curvature = !cmd.flag("--no-curvature");
      if (o.rings < 0) throw UsageError("--rings must be >= 0, got " + cmd.option("--rings"));
      const std::string rule = cmd.option("--neighbourhood");
      if (rule == "auto") {
        o.neighbourhood = ChenNeighbourhood::kAuto;
      } else if (rule == "density") {
        o.neighbourhood = ChenNeighbourhood::kRingsFromDensity;
      } else if (rule == "patch") {
        o.neighbourhood = ChenNeighbourhood::kRadiusPatch;
      } else {
        throw UsageError("--neighbourhood must be auto, density or patch, got '" + rule + "'");
      }
      return segment_chen(vertices, faces, o);
    }
    if (method == "zhang") {
      ZhangSegmentationOptions o;
      o.min_part_area_fraction = cmd.number_option("--min-part");
      o.curvature_threshold = cmd.number_option("--curvature");
      return segment_zhang(vertices, faces, o);
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  throw UsageError("--method must be chen or zhang, got '" + method + "'");
}

}  // namespace gbc::cli
