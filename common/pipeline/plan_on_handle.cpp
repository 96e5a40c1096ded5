#include "pipeline/plan_on_handle.h"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "grasp/grasp_candidates.h"
#include "mesh/face_samples.h"
#include "mesh/hidden_faces.h"
#include "mesh/mass_properties.h"

namespace gbc {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

void report(const HandlePlanOptions& options, const std::string& stage, const std::string& detail) {
  if (options.progress) options.progress(stage, detail);
}

// The planner's candidates on the handle into `out` (candidate_* fields, vertex_candidates,
// hidden_*): its vertices with a usable outward normal, then points sampled on its faces (those
// whose three corners are handle vertices), none hidden inside another body.
void gather_candidates(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                       const Eigen::Ref<const Eigen::MatrixXd>& normals, const std::vector<int>& handle_vertices,
                       int surface_samples, HandlePlan& out) {
  std::vector<Eigen::Vector3d> sample_points, sample_normals;
  std::vector<int> sample_faces_of;
  std::vector<int> usable;
  std::vector<char> in_handle(static_cast<size_t>(vertices.rows()), 0);
  for (int v : handle_vertices) {
    if (v < 0 || v >= vertices.rows()) {
      throw std::invalid_argument("plan_on_handle: handle vertex " + std::to_string(v) + " is outside [0, " +
                                  std::to_string(vertices.rows()) + ")");
    }
    in_handle[static_cast<size_t>(v)] = 1;
    const Eigen::Vector3d n = normals.row(v).transpose();
    if (n.allFinite() && n.norm() > 1e-12 && vertices.row(v).allFinite()) usable.push_back(v);
  }
  const std::vector<bool> hidden = hidden_vertices(vertices, faces, usable);
  for (size_t k = 0; k < usable.size(); ++k) {
    if (hidden[k]) {
      ++out.hidden_vertices;
    } else {
      out.candidate_vertices.push_back(usable[k]);
    }
  }
  out.vertex_candidates = static_cast<int>(out.candidate_vertices.size());
  if (surface_samples > 0) {
    std::vector<int> handle_faces;
    double area = 0.0;
    for (Eigen::Index f = 0; f < faces.rows(); ++f) {
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        const int v = faces(f, k);
        inside = inside && v >= 0 && v < vertices.rows() && in_handle[static_cast<size_t>(v)];
      }
      if (!inside) continue;
      handle_faces.push_back(static_cast<int>(f));
      const Eigen::Vector3d a = vertices.row(faces(f, 0)).transpose();
      const Eigen::Vector3d ab = vertices.row(faces(f, 1)).transpose() - a;
      const Eigen::Vector3d ac = vertices.row(faces(f, 2)).transpose() - a;
      area += 0.5 * ab.cross(ac).norm();
    }
    if (area > 0.0 && std::isfinite(area)) {
      const FaceSamples samples =
          sample_faces(vertices, faces, handle_faces, std::sqrt(area / surface_samples));
      const std::vector<bool> hidden_sample = hidden_points(vertices, faces, samples.points, samples.faces);
      for (size_t i = 0; i < samples.faces.size(); ++i) {
        if (hidden_sample[i]) {
          ++out.hidden_samples;
          continue;
        }
        // The face's winding gives its normal; the corners' given normals say which side is out.
        const int f = samples.faces[i];
        Eigen::Vector3d n = samples.normals.row(static_cast<Eigen::Index>(i)).transpose();
        Eigen::Vector3d corners = Eigen::Vector3d::Zero();
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d c = normals.row(faces(f, k)).transpose();
          if (c.allFinite()) corners += c;
        }
        if (n.dot(corners) < 0.0) n = -n;
        sample_points.push_back(samples.points.row(static_cast<Eigen::Index>(i)).transpose());
        sample_normals.push_back(n);
        sample_faces_of.push_back(f);
        out.candidate_vertices.push_back(-1);
      }
    }
  }
  out.candidate_faces.assign(static_cast<size_t>(out.vertex_candidates), -1);
  out.candidate_faces.insert(out.candidate_faces.end(), sample_faces_of.begin(), sample_faces_of.end());
  const int c = static_cast<int>(out.candidate_vertices.size());
  out.candidate_positions.resize(c, 3);
  out.candidate_normals.resize(c, 3);
  for (int i = 0; i < out.vertex_candidates; ++i) {
    out.candidate_positions.row(i) = vertices.row(out.candidate_vertices[static_cast<size_t>(i)]);
    out.candidate_normals.row(i) = normals.row(out.candidate_vertices[static_cast<size_t>(i)]);
  }
  for (int i = out.vertex_candidates; i < c; ++i) {
    out.candidate_positions.row(i) = sample_points[static_cast<size_t>(i - out.vertex_candidates)].transpose();
    out.candidate_normals.row(i) = sample_normals[static_cast<size_t>(i - out.vertex_candidates)].transpose();
  }
}

}  // namespace

HandleAxis handle_axis_of(const Superquadric& handle_model, const Eigen::Ref<const Eigen::MatrixXd>& candidates) {
  HandleAxis axis;
  // The fitted long axis: z for a bent part (its arc) or when a3 is the largest semi-axis,
  // otherwise the local axis of the largest one (a flat handle's fit can lie with z across it).
  const Eigen::Vector3d& size = handle_model.size();
  int longest = 2;
  if (!(handle_model.k() > 0.0)) {
    for (int i = 0; i < 2; ++i)
      if (size(i) > size(longest)) longest = i;
  }
  axis.direction = handle_model.rotation().col(longest);
  axis.point = handle_model.translation();
  if (candidates.rows() == 0) return axis;
  // A fit whose centre lies off the handle's points (beyond their box grown by a tenth of its
  // diagonal) would put the palm beside the handle: centre it on the points instead.
  const Eigen::Vector3d lo = candidates.colwise().minCoeff().transpose();
  const Eigen::Vector3d hi = candidates.colwise().maxCoeff().transpose();
  const double margin = 0.1 * (hi - lo).norm();
  const bool off = (axis.point.array() < lo.array() - margin).any() || (axis.point.array() > hi.array() + margin).any();
  if (off || !axis.point.allFinite()) axis.point = candidates.colwise().mean().transpose();
  return axis;
}

void check_plan_inputs(const Eigen::Ref<const Eigen::MatrixXd>& vertices, const Eigen::Ref<const Eigen::MatrixXi>& faces,
                       const Eigen::Ref<const Eigen::MatrixXd>& normals, const HandlePlanOptions& options) {
  check_grasp_planner_options(options.planner);
  if (options.hand) check_hand_model(*options.hand);
  if (options.surface_samples < 0) {
    throw std::invalid_argument("HandlePlanOptions: surface_samples must be >= 0, got " +
                                std::to_string(options.surface_samples));
  }
  if (vertices.cols() != 3) throw std::invalid_argument("plan_object: vertices must be #V x 3");
  if (faces.cols() != 3) throw std::invalid_argument("plan_object: faces must be #F x 3");
  if (normals.rows() != vertices.rows() || normals.cols() != 3) {
    throw std::invalid_argument("plan_object: normals must be #V x 3 (" + std::to_string(vertices.rows()) +
                                " x 3), got " + std::to_string(normals.rows()) + " x " +
                                std::to_string(normals.cols()));
  }
}

HandlePlan plan_on_handle(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                          const Eigen::Ref<const Eigen::MatrixXi>& faces,
                          const Eigen::Ref<const Eigen::MatrixXd>& normals, int handle,
                          const std::vector<int>& handle_vertices, const Superquadric& handle_model,
                          const HandlePlanOptions& options) {
  check_plan_inputs(vertices, faces, normals, options);
  HandlePlan out;
  auto t = Clock::now();
  out.center_of_mass = compute_mass_properties(vertices, faces).centroid;
  out.mass_properties_ms = ms_since(t);

  GraspPlannerOptions planner = options.planner;
  planner.part = handle;
  t = Clock::now();  // planning: candidates (with the hidden-surface test), search, quality

  if (handle >= 0) {
    gather_candidates(vertices, faces, normals, handle_vertices, options.surface_samples, out);
  } else {
    out.candidate_positions.resize(0, 3);
    out.candidate_normals.resize(0, 3);
  }
  const int c = static_cast<int>(out.candidate_vertices.size());
  if (handle >= 0) out.handle_axis = handle_axis_of(handle_model, out.candidate_positions);
  {
    const int hidden = out.hidden_vertices + out.hidden_samples;
    report(options, "planning",
           std::to_string(c) + " candidate(s) on the handle (" + std::to_string(out.vertex_candidates) + " vertices, " +
               std::to_string(c - out.vertex_candidates) + " points on its faces" +
               (hidden > 0 ? "; " + std::to_string(hidden) + " hidden inside another body" : std::string()) + ")" +
               ", " + std::to_string(planner.fingers) + " fingers" +
               (options.hand ? ", hand '" + options.hand->name + "'" : std::string()));
  }
  out.used_hand = options.hand.has_value();
  const int fingers = options.hand ? static_cast<int>(options.hand->fingers.size()) : planner.fingers;
  if (handle < 0) {
    out.grasp.reason = NoGraspReason::kTooFewCandidates;
    out.grasp.why = "the mesh has no part to grasp";
  } else if (c < fingers) {
    out.grasp.reason = NoGraspReason::kTooFewCandidates;
    out.grasp.why = "the handle (part " + std::to_string(handle) + ") has " + std::to_string(c) +
                    " candidate point(s), fewer than the " + std::to_string(fingers) + " fingers" +
                    (out.hidden_vertices + out.hidden_samples > 0
                         ? " (" + std::to_string(out.hidden_vertices + out.hidden_samples) +
                               " more are hidden inside another body)"
                         : std::string());
  } else {
    const GraspCandidates candidates(out.candidate_positions, out.candidate_normals, out.center_of_mass,
                                     planner.wrenches, handle);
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
      out.contact_faces.push_back(row >= 0 && row < c ? out.candidate_faces[static_cast<size_t>(row)] : -1);
    }
  }
  out.planning_ms = ms_since(t);

  if (out.grasp.status == GraspStatus::kForceClosure) {
    report(options, "verification", "certificate of " + std::to_string(out.grasp.contacts.size()) + " contacts");
    t = Clock::now();
    if (out.grasp.has_certificate) {
      out.check = verify_certificate(out.grasp.contacts, out.center_of_mass, planner.wrenches, out.grasp.certificate,
                                     options.check);
    } else {
      out.check.reason = "the grasp carries no certificate (classic test)";
    }
    out.verification_ms = ms_since(t);
  } else {
    out.check.reason = "no grasp";
  }
  return out;
}

}  // namespace gbc
