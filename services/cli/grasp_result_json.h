#pragma once

// The JSON of a GraspResult, shared by `gbc plan --json` (its in-process result, converted with
// the planner service's own conversion) and `gbc submit --json` (the result a planner published),
// so the two are the same document for the same request.

#include <nlohmann/json.hpp>
#include <string>

#include "gbc/GraspResult.h"

namespace gbc::cli {

/// What the client adds to a result: the file and its load time.
struct GraspJsonContext {
  std::string file;      ///< the mesh file the request came from
  double load_ms = 0.0;  ///< reading it (client side), ms
};

/// {status (OK | NO_GRASP | UNVERIFIED | INVALID_INPUT | TIMEOUT | INTERNAL_ERROR), reason, why,
/// request_id, object_id, failed_stage, file, units, mu, edges, torque_length, fingers, seed,
/// center_of_mass, handle {part, score, scores, shape, model_version, candidates, axis} | null,
/// parts [{label, shape, fit_status, score, vertices}], contacts [{finger, position, normal (outward,
/// unit), part, vertex, cone_edges (the m unit force directions, into the object)}], quality
/// (Ferrari-Canny) | null, basis_quality | null, certificate {basis, gamma ([{finger, edge |
/// "normal"}]), coefficients, verified, reason, hadamard_ratio, max_coefficient, residual} | null,
/// hand {...} | null, search {...}, trace {stage: instance}, timings_ms {load, mass_properties,
/// segmentation, fitting, classification, planning, verification, total}}. Positions, the centre
/// of mass, the torque length and the handle axis point are in the request's units.
nlohmann::json grasp_result_json(const gbc::msg::GraspResult& result, const GraspJsonContext& context = {});

/// The status word of grasp_result_json ("UNVERIFIED" for an internal error whose reason is
/// "unverified_certificate").
std::string status_word(const gbc::msg::GraspResult& result);

}  // namespace gbc::cli
