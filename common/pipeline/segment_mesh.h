#pragma once

#include <Eigen/Core>
#include <string>

#include "segmentation/chen_segmentation.h"
#include "segmentation/mesh_segmentation.h"
#include "segmentation/zhang_segmentation.h"

namespace gbc {

/// Which part segmentation a pipeline runs (thesis chapter 3).
enum class SegmentationMethod {
  kChen,   ///< Chen & Georganas: curvature + concaveness, watershed, merging (segment_chen)
  kZhang,  ///< Zhang et al.: Gaussian curvature by angle deficit + region growing (segment_zhang)
  kNone,   ///< the whole mesh is one part
};

/// "chen", "zhang" or "none".
const char* to_string(SegmentationMethod method);

/// Inverse of to_string. @throws std::invalid_argument naming the text for anything else.
SegmentationMethod parse_segmentation_method(const std::string& text);

/// What segment_mesh does: the method and each method's own options.
struct SegmenterOptions {
  SegmentationMethod method = SegmentationMethod::kChen;  ///< the algorithm run
  ChenSegmentationOptions chen;    ///< used when method is kChen
  ZhangSegmentationOptions zhang;  ///< used when method is kZhang
};

/// Segments a mesh with the chosen method; kNone labels every vertex 0 (one part).
/// @param vertices #V x 3, m.  @param faces #F x 3, counter-clockwise from outside.
/// @throws std::invalid_argument on malformed arrays or options out of range (the method's own checks).
MeshSegmentation segment_mesh(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                              const Eigen::Ref<const Eigen::MatrixXi>& faces, const SegmenterOptions& options = {});

}  // namespace gbc
