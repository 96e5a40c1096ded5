#pragma once

#include "classify/handle_classifier.h"
#include "gbc/HandleChoice.h"
#include "gbc/PartModels.h"

namespace gbc::services {

/// The classifier's work on one object's part models (no DDS): code_parts of the models, then
/// the tournament (HandleClassifier::choose), as find_mesh_handle does in one process. A failed
/// input is forwarded with its status; identity fields, deadline and trace (segment, fit) are
/// copied, trace.classify is the caller's. Never throws: bad parameters give STATUS_INTERNAL_ERROR.
void classify_request(const gbc::msg::PartModels& models, const HandleClassifier& classifier,
                      gbc::msg::HandleChoice& out);

}  // namespace gbc::services
