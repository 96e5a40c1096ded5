#include "pipeline/plan_object.h"

#include <chrono>
#include <stdexcept>
#include <utility>

#include "segmentation/chen_segmentation.h"

namespace gbc {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

void report(const PlanObjectOptions& options, const std::string& stage, const std::string& detail) {
  if (options.progress) options.progress(stage, detail);
}

PlanObjectResult finish(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                        const Eigen::Ref<const Eigen::MatrixXd>& normals, MeshSegmentation segmentation,
                        double segmentation_ms, const HandleClassifier& classifier, const PlanObjectOptions& options,
                        Clock::time_point start) {
  report(options, "fitting", std::to_string(segmentation.num_parts()) + " part(s)");
  MeshHandle handle = find_mesh_handle(vertices, faces, std::move(segmentation), classifier, options.handle);
  const int h = handle.choice.handle;
  report(options, "classification", "handle = part " + std::to_string(h));
  const bool has_handle = h >= 0 && h < handle.segmentation.num_parts();
  static const std::vector<int> kNoVertices;
  PlanObjectResult out;
  static_cast<HandlePlan&>(out) =
      plan_on_handle(vertices, faces, normals, has_handle ? h : -1,
                     has_handle ? handle.segmentation.parts[static_cast<size_t>(h)].vertices : kNoVertices,
                     has_handle ? handle.fits[static_cast<size_t>(h)].superquadric : Superquadric(), options);
  out.handle = std::move(handle);
  out.timings_ms.segmentation = segmentation_ms;
  out.timings_ms.mass_properties = out.mass_properties_ms;
  out.timings_ms.fitting = 1e3 * out.handle.seconds_fitting;
  out.timings_ms.classification = 1e3 * out.handle.seconds_classification;
  out.timings_ms.planning = out.planning_ms;
  out.timings_ms.verification = out.verification_ms;
  out.timings_ms.total = ms_since(start);
  return out;
}

}  // namespace

PlanObjectResult plan_object(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                             const Eigen::Ref<const Eigen::MatrixXi>& faces,
                             const Eigen::Ref<const Eigen::MatrixXd>& normals, const HandleClassifier& classifier,
                             const PlanObjectOptions& options) {
  const auto start = Clock::now();
  check_plan_inputs(vertices, faces, normals, options);  // refuse before the (long) segmentation
  report(options, "segmentation", std::to_string(vertices.rows()) + " vertices, " + std::to_string(faces.rows()) + " faces");
  MeshSegmentation s = segment_chen(vertices, faces, options.handle.segmentation);
  const double segmentation_ms = ms_since(start);
  return finish(vertices, faces, normals, std::move(s), segmentation_ms, classifier, options, start);
}

PlanObjectResult plan_object(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                             const Eigen::Ref<const Eigen::MatrixXi>& faces,
                             const Eigen::Ref<const Eigen::MatrixXd>& normals, MeshSegmentation segmentation,
                             const HandleClassifier& classifier, const PlanObjectOptions& options) {
  const auto start = Clock::now();
  check_plan_inputs(vertices, faces, normals, options);
  if (segmentation.vertex_labels.size() != vertices.rows()) {
    throw std::invalid_argument("plan_object: the segmentation labels " + std::to_string(segmentation.vertex_labels.size()) +
                                " vertices, the mesh has " + std::to_string(vertices.rows()));
  }
  const double segmentation_ms = 1e3 * segmentation.diagnostics.seconds_total;
  return finish(vertices, faces, normals, std::move(segmentation), segmentation_ms, classifier, options, start);
}

}  // namespace gbc
