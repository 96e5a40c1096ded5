#pragma once

#include <string>
#include <vector>

#include "gbc/GraspResult.h"
#include "grasp/contact.h"
#include "grasp/contact_wrenches.h"
#include "grasp/force_closure_certificate.h"
#include "pipeline/plan_on_handle.h"

namespace gbc::dds {

/// What the planner knows about a request besides its plan.
struct GraspResultContext {
  int handle = -1;                                ///< the handle part, -1 when none
  std::vector<gbc::msg::PartReport> parts;        ///< per part: shape, fit status, score, vertices
  std::string model_version;                      ///< the classifier's model
  double unit_scale = 1.0;                        ///< metres per request unit
  std::string hand_name;                          ///< empty: free fingertips
};

/// The GraspResult of a plan: status OK for a certified grasp; NO_GRASP with the planner's reason
/// and sentence; INTERNAL_ERROR ("unverified_certificate") for a force-closure grasp whose
/// certificate did not verify (a bug). Contacts, quality, the certificate with the planner's own
/// check, the hand placement and the search diagnostics are filled; identity fields and the
/// trace are the caller's.
void fill_grasp_result(const HandlePlan& plan, const HandlePlanOptions& options, const GraspResultContext& context,
                       gbc::msg::GraspResult& out);

/// The planning stage's steps for PipelineTrace.plan.steps: "mass_properties", "planning",
/// "verification" with their wall times, ms.
std::vector<gbc::msg::StepTiming> plan_step_timings(const HandlePlan& plan);

/// A failed request's GraspResult (no plan): status, failed stage, reason and sentence.
void fill_failed_grasp_result(gbc::msg::ResultStatus status, gbc::msg::PipelineStage stage, const std::string& reason,
                              const std::string& message, gbc::msg::GraspResult& out);

/// The contacts of a result as library values (metres, outward normals).
/// @throws std::invalid_argument on a non-finite position or a zero normal.
std::vector<Contact> contacts_from(const gbc::msg::GraspResult& result);

/// The wrench options the certificate was made with (mu, m, torque scale).
WrenchOptions wrench_options_from(const gbc::msg::ForceClosureCertificate& certificate);

/// The certificate as the library's claim (finger and edge ids, coefficients).
ForceClosureCertificate certificate_from(const gbc::msg::ForceClosureCertificate& certificate);

/// Stable name of a status: "OK", "NO_GRASP", "INVALID_INPUT", "TIMEOUT", "INTERNAL_ERROR".
const char* to_string(gbc::msg::ResultStatus status);

/// "none", "segment", "fit", "classify", "plan", "tool".
const char* to_string(gbc::msg::PipelineStage stage);

}  // namespace gbc::dds
