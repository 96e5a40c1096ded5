#include "pipeline/plan_object.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "grasp/grasp_candidates.h"
#include "mesh/mass_properties.h"
#include "segmentation/chen_segmentation.h"

namespace gbc {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

void report(const PlanObjectOptions& options, const std::string& stage, const std::string& detail) {
  if (options.progress) options.progress(stage, detail);
}

// Everything that can be refused is refused before the (long) segmentation and fitting.
void check_inputs(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                  const Eigen::Ref<const Eigen::MatrixXd>& normals, const PlanObjectOptions& options) {
  check_grasp_planner_options(options.planner);
  if (options.hand) check_hand_model(*options.hand);
  if (vertices.cols() != 3) throw std::invalid_argument("plan_object: vertices must be #V x 3");
  if (faces.cols() != 3) throw std::invalid_argument("plan_object: faces must be #F x 3");
  if (normals.rows() != vertices.rows() || normals.cols() != 3) {
    throw std::invalid_argument("plan_object: normals must be #V x 3 (" + std::to_string(vertices.rows()) +
                                " x 3), got " + std::to_string(normals.rows()) + " x " +
                                std::to_string(normals.cols()));
  }
}

PlanObjectResult finish(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                        const Eigen::Ref<const Eigen::MatrixXd>& normals, MeshSegmentation segmentation,
                        double segmentation_ms, const HandleClassifier& classifier, const PlanObjectOptions& options,
                        Clock::time_point start) {
  PlanObjectResult out;
  out.timings_ms.segmentation = segmentation_ms;

  auto t = Clock::now();
  out.center_of_mass = compute_mass_properties(vertices, faces).centroid;
  out.timings_ms.mass_properties = ms_since(t);

  report(options, "fitting", std::to_string(segmentation.num_parts()) + " part(s)");
  out.handle = find_mesh_handle(vertices, std::move(segmentation), classifier, options.handle.fit);
  out.timings_ms.fitting = 1e3 * out.handle.seconds_fitting;
  out.timings_ms.classification = 1e3 * out.handle.seconds_classification;
  report(options, "classification", "handle = part " + std::to_string(out.handle.choice.handle));

  const int handle = out.handle.choice.handle;
  GraspPlannerOptions planner = options.planner;
  planner.part = handle;

  // Candidates: the handle's vertices with a usable outward normal.
  if (handle >= 0 && handle < out.handle.segmentation.num_parts()) {
    for (int v : out.handle.segmentation.parts[static_cast<size_t>(handle)].vertices) {
      const Eigen::Vector3d n = normals.row(v).transpose();
      if (n.allFinite() && n.norm() > 1e-12 && vertices.row(v).allFinite()) out.candidate_vertices.push_back(v);
    }
    const Superquadric& sq = out.handle.fits[static_cast<size_t>(handle)].superquadric;
    out.handle_axis.point = sq.translation();
    out.handle_axis.direction = sq.rotation().col(2);
  }
  const int c = static_cast<int>(out.candidate_vertices.size());
  report(options, "planning",
         std::to_string(c) + " candidate(s) on the handle, " + std::to_string(planner.fingers) + " fingers" +
             (options.hand ? ", hand '" + options.hand->name + "'" : std::string()));
  t = Clock::now();
  out.used_hand = options.hand.has_value();
  const int fingers = options.hand ? static_cast<int>(options.hand->fingers.size()) : planner.fingers;
  if (handle < 0) {
    out.grasp.reason = NoGraspReason::kTooFewCandidates;
    out.grasp.why = "the mesh has no part to grasp";
  } else if (c < fingers) {
    out.grasp.reason = NoGraspReason::kTooFewCandidates;
    out.grasp.why = "the handle (part " + std::to_string(handle) + ") has " + std::to_string(c) +
                    " candidate point(s), fewer than the " + std::to_string(fingers) + " fingers";
  } else {
    Eigen::MatrixXd positions(c, 3), candidate_normals(c, 3);
    for (int i = 0; i < c; ++i) {
      positions.row(i) = vertices.row(out.candidate_vertices[static_cast<size_t>(i)]);
      candidate_normals.row(i) = normals.row(out.candidate_vertices[static_cast<size_t>(i)]);
    }
    const GraspCandidates candidates(positions, candidate_normals, out.center_of_mass, planner.wrenches, handle);
    if (options.hand) {
      HandGraspOptions hand_options;
      hand_options.planner = planner;
      hand_options.approach_directions = options.approach_directions;
      hand_options.min_reachable = options.min_reachable;
      HandGraspResult h = plan_hand_grasp(candidates, *options.hand, out.handle_axis, hand_options);
      out.grasp = std::move(h.grasp);
      out.grasp.status = h.status;
      out.grasp.reason = h.reason;
      out.grasp.why = h.why;
      out.palm = std::move(h.palm);
      out.placements_tried = h.placements_tried;
      out.placements_planned = h.placements_planned;
    } else {
      out.grasp = plan_grasp(candidates, planner);
    }
    for (int row : out.grasp.candidate_indices) {
      out.contact_vertices.push_back(row >= 0 && row < c ? out.candidate_vertices[static_cast<size_t>(row)] : -1);
    }
  }
  out.timings_ms.planning = ms_since(t);

  if (out.grasp.status == GraspStatus::kForceClosure) {
    report(options, "verification", "certificate of " + std::to_string(out.grasp.contacts.size()) + " contacts");
    t = Clock::now();
    if (out.grasp.has_certificate) {
      out.check = verify_certificate(out.grasp.contacts, out.center_of_mass, planner.wrenches, out.grasp.certificate,
                                     options.check);
    } else {
      out.check.reason = "the grasp carries no certificate (classic test)";
    }
    out.timings_ms.verification = ms_since(t);
  } else {
    out.check.reason = "no grasp";
  }
  out.timings_ms.total = ms_since(start);
  return out;
}

}  // namespace

PlanObjectResult plan_object(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                             const Eigen::Ref<const Eigen::MatrixXi>& faces,
                             const Eigen::Ref<const Eigen::MatrixXd>& normals, const HandleClassifier& classifier,
                             const PlanObjectOptions& options) {
  const auto start = Clock::now();
  check_inputs(vertices, faces, normals, options);
  report(options, "segmentation", std::to_string(vertices.rows()) + " vertices, " + std::to_string(faces.rows()) + " faces");
  MeshSegmentation s = segment_chen(vertices, faces, options.handle.segmentation);
  const double segmentation_ms = ms_since(start);
  return finish(vertices, faces, normals, std::move(s), segmentation_ms, classifier, options, start);
}

PlanObjectResult plan_object(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                             const Eigen::Ref<const Eigen::MatrixXi>& faces,
                             const Eigen::Ref<const Eigen::MatrixXd>& normals, MeshSegmentation segmentation,
                             const HandleClassifier& classifier, const PlanObjectOptions& options) {
  const auto start = Clock::now();
  check_inputs(vertices, faces, normals, options);
  if (segmentation.vertex_labels.size() != vertices.rows()) {
    throw std::invalid_argument("plan_object: the segmentation labels " + std::to_string(segmentation.vertex_labels.size()) +
                                " vertices, the mesh has " + std::to_string(vertices.rows()));
  }
  const double segmentation_ms = 1e3 * segmentation.diagnostics.seconds_total;
  return finish(vertices, faces, normals, std::move(segmentation), segmentation_ms, classifier, options, start);
}

}  // namespace gbc
