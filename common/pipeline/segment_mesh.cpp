#include "pipeline/segment_mesh.h"

#include <chrono>
#include <stdexcept>

namespace gbc {

const char* to_string(SegmentationMethod method) {
  switch (method) {
    case SegmentationMethod::kChen: return "chen";
    case SegmentationMethod::kZhang: return "zhang";
    case SegmentationMethod::kNone: return "none";
  }
  return "unknown";
}

SegmentationMethod parse_segmentation_method(const std::string& text) {
  if (text == "chen") return SegmentationMethod::kChen;
  if (text == "zhang") return SegmentationMethod::kZhang;
  if (text == "none") return SegmentationMethod::kNone;
  throw std::invalid_argument("segmentation method must be chen, zhang or none, got '" + text + "'");
}

MeshSegmentation segment_mesh(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                              const Eigen::Ref<const Eigen::MatrixXi>& faces, const SegmenterOptions& options) {
  switch (options.method) {
    case SegmentationMethod::kChen: return segment_chen(vertices, faces, options.chen);
    case SegmentationMethod::kZhang: return segment_zhang(vertices, faces, options.zhang);
    case SegmentationMethod::kNone: {
      const auto start = std::chrono::steady_clock::now();
      MeshSegmentation s = build_mesh_segmentation(vertices, faces, Eigen::VectorXi::Zero(vertices.rows()));
      s.diagnostics.method = "none";
      s.diagnostics.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return s;
    }
  }
  throw std::logic_error("segment_mesh: unknown method");
}

}  // namespace gbc
