#include "segmenter/segment_request.h"

#include "dds/mesh_request_convert.h"
#include "dds/segmented_mesh_convert.h"
#include "mesh/intake_mesh.h"

namespace gbc::services {

void segment_request(const gbc::msg::MeshRequest& request, const SegmenterOptions& options,
                     const MeshLoadOptions& intake, gbc::msg::SegmentedMesh& out) {
  out.request_id(request.request_id());
  out.object_id(request.object_id());
  out.stamp_ns(request.stamp_ns());
  out.options(request.options());
  out.failed_stage(gbc::msg::STAGE_NONE);
  try {
    SegmenterOptions o = options;
    switch (request.options().segmentation()) {
      case gbc::msg::SEGMENTATION_ZHANG: o.method = SegmentationMethod::kZhang; break;
      case gbc::msg::SEGMENTATION_WATERSHED: o.method = SegmentationMethod::kChen; break;
      case gbc::msg::SEGMENTATION_NONE: o.method = SegmentationMethod::kNone; break;
      case gbc::msg::SEGMENTATION_DEFAULT: break;
    }
    const LoadedMesh mesh = intake_mesh(dds::raw_mesh_from_request(request), intake);
    const MeshSegmentation segmentation = segment_mesh(mesh.mesh.vertices(), mesh.mesh.faces(), o);
    dds::fill_segmented_mesh(mesh, segmentation, o.method, out);
    out.reason("none");
  } catch (const MeshIntakeError& e) {
    out.status(gbc::msg::STATUS_INVALID_INPUT);
    out.failed_stage(gbc::msg::STAGE_SEGMENT);
    out.reason(to_string(e.code()));
    out.message(e.what());
  } catch (const std::invalid_argument& e) {
    out.status(gbc::msg::STATUS_INVALID_INPUT);
    out.failed_stage(gbc::msg::STAGE_SEGMENT);
    out.reason("invalid-options");
    out.message(e.what());
  } catch (const std::exception& e) {
    out.status(gbc::msg::STATUS_INTERNAL_ERROR);
    out.failed_stage(gbc::msg::STAGE_SEGMENT);
    out.reason("internal-error");
    out.message(std::string("segmenter: ") + e.what());
  }
}

}  // namespace gbc::services
