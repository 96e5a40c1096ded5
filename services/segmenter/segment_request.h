#pragma once

#include "gbc/MeshRequest.h"
#include "gbc/SegmentedMesh.h"
#include "mesh/load_mesh.h"
#include "pipeline/segment_mesh.h"

namespace gbc::services {

/// The segmenter's work on one request (no DDS): gbc's intake on the request's arrays
/// (intake_mesh, as `gbc plan` on a file), then segment_mesh with `options` (the request's
/// segmentation field overrides the method). Identity fields, deadline and grasp options are
/// copied; trace.segment is the caller's. A refused mesh gives STATUS_INVALID_INPUT with the
/// intake's sentence and cause; any other exception STATUS_INTERNAL_ERROR. Never throws.
void segment_request(const gbc::msg::MeshRequest& request, const SegmenterOptions& options,
                     const MeshLoadOptions& intake, gbc::msg::SegmentedMesh& out);

}  // namespace gbc::services
