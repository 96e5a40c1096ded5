#pragma once

#include "classify/part_model.h"
#include "gbc/PartModels.h"
#include "gbc/SegmentedMesh.h"
#include "superquadric/fit_superquadric.h"

namespace gbc::services {

/// The fitter's work on one segmented mesh (no DDS): one superquadric per part
/// (model_mesh_parts: fitted to points spread over the part's triangles, sizes bounded by them,
/// the models the classifier codes), as find_mesh_handle does in one process. A failed input is
/// forwarded with its status; identity fields and deadline are copied, trace.segment too
/// (trace.fit is the caller's). Never throws: a bad sample gives STATUS_INTERNAL_ERROR.
void fit_request(const gbc::msg::SegmentedMesh& mesh, const SuperquadricFitOptions& fit,
                 const PartModelOptions& part, gbc::msg::PartModels& out);

}  // namespace gbc::services
