#pragma once

#include "gbc/MeshRequest.h"
#include "mesh/load_mesh.h"
#include "mesh/read_mesh_file.h"

namespace gbc::dds {

/// A client's request: the file's triangles as read (file units, nothing cleaned) rounded to
/// float, the unit the file states (or `unit` when given), no options set (the services'
/// defaults). request_id, object_id, stamp_ns and timeout_ms are the caller's.
/// @param unit kAuto: the file's declared unit, else UNIT_AUTO (the segmenter's bounding-box rule).
void fill_mesh_request(const RawMesh& raw, LengthUnit unit, gbc::msg::MeshRequest& request);

/// The arrays of a request as the intake's input (float -> double, exact).
/// @throws MeshIntakeError (kMalformed) when the lengths are not multiples of 3, naming them.
RawMesh raw_mesh_from_request(const gbc::msg::MeshRequest& request);

}  // namespace gbc::dds
