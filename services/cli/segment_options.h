#pragma once

// The segmentation options `gbc segment` and `gbc eval-seg` share.

#include <string>

#include "command_line.h"
#include "segmentation/chen_segmentation.h"
#include "segmentation/mesh_segmentation.h"
#include "segmentation/zhang_segmentation.h"

namespace gbc::cli {

/// Declares --method, --rings, --radius, --coherence, --min-part, --concave, --curvature on `cmd`.
void add_segment_options(CommandLine& cmd);

/// Runs the chosen method with the parsed options.
/// @throws UsageError on an unknown method or an option out of range.
MeshSegmentation run_segmentation(const CommandLine& cmd, const Eigen::MatrixXd& vertices,
                                  const Eigen::MatrixXi& faces);

}  // namespace gbc::cli
