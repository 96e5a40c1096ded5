#include "fitter/fit_request.h"

#include <algorithm>

#include "dds/part_models_convert.h"
#include "dds/segmented_mesh_convert.h"
#include "segmentation/mesh_segmentation.h"

namespace gbc::services {

void fit_request(const gbc::msg::SegmentedMesh& mesh, const SuperquadricFitOptions& fit, const PartModelOptions& part,
                 gbc::msg::PartModels& out) {
  out.request_id(mesh.request_id());
  out.object_id(mesh.object_id());
  out.stamp_ns(mesh.stamp_ns());
  out.deadline_ns(mesh.deadline_ns());
  gbc::msg::PipelineTrace trace = mesh.trace();
  out.trace(trace);
  if (mesh.status() != gbc::msg::STATUS_OK) {
    out.status(mesh.status());
    out.failed_stage(mesh.failed_stage());
    out.reason(mesh.reason());
    out.message(mesh.message());
    return;
  }
  try {
    const dds::StageMesh m = dds::stage_mesh_from(mesh);
    const MeshSegmentation s = build_mesh_segmentation(m.vertices, m.faces, m.labels);
    const std::vector<PartModel> models =
        model_mesh_parts(m.vertices, m.faces, s.vertex_labels, s.face_labels, s.num_parts(), part, fit);
    std::vector<gbc::msg::PartModel> parts;
    double max_size = 0.0;
    for (size_t p = 0; p < models.size(); ++p) {
      SuperquadricFitResult coded = models[p].fit;
      coded.superquadric = models[p].coded;
      coded.points = models[p].points;
      parts.push_back(dds::to_part_model(coded, static_cast<int>(p)));
      max_size = std::max(max_size, models[p].coded.size().maxCoeff());
    }
    out.parts(std::move(parts));
    out.object_max_size(max_size);
    out.status(gbc::msg::STATUS_OK);
    out.failed_stage(gbc::msg::STAGE_NONE);
    out.reason("none");
    out.message(std::to_string(models.size()) + " part(s) fitted");
  } catch (const std::exception& e) {
    out.status(gbc::msg::STATUS_INTERNAL_ERROR);
    out.failed_stage(gbc::msg::STAGE_FIT);
    out.reason("internal-error");
    out.message(std::string("fitter: ") + e.what());
  }
}

}  // namespace gbc::services
