// gbc plan: segment -> fit -> classify -> plan -> verify one mesh in one process (plan_object).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "classify/handle_classifier.h"
#include "classify/tournament_summary.h"
#include "command_line.h"
#include "dds/grasp_result_convert.h"
#include "dds/installed_file.h"
#include "dds/part_models_convert.h"
#include "exit_status.h"
#include "grasp_result_json.h"
#include "grasp/contact_wrenches.h"
#include "grasp/hand_model.h"
#include "mesh/load_mesh.h"
#include "pipeline/plan_object.h"
#include "segment_options.h"
#include "subcommands.h"
#include "viz/render_grasp.h"

namespace gbc::cli {

HandleClassifier load_handle_model(const CommandLine& cmd);  // handle_command.cpp

namespace {

using Clock = std::chrono::steady_clock;

std::string exit_status_help() {
  std::ostringstream out;
  out << "exit status: 0 a certified force-closure grasp; 1 model or hand unreadable, internal error; 2 usage "
         "error; 3 --json not written; "
      << kExitNoGrasp << " NO_GRASP (no force-closure grasp on the handle: see `reason`); " << kExitUnverified
      << " a grasp whose certificate did not verify (a bug); a refused input mesh exits with its cause:";
  for (int code = 10; code <= 19; ++code) out << "\n  " << code << "  " << to_string(static_cast<MeshErrorCode>(code));
  return out.str();
}

std::string vtext(const Eigen::Vector3d& v, const char* format = "%.4g") {
  std::string out = "(";
  for (int k = 0; k < 3; ++k) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, format, v(k));
    out += buffer;
    out += k < 2 ? ", " : ")";
  }
  return out;
}

std::string wrench_id_text(const WrenchId& id) {
  return "f" + std::to_string(id.finger) + (id.edge == WrenchId::kNormalWrench ? "/n" : "/e" + std::to_string(id.edge));
}


const char* status_text(const PlanObjectResult& r) {
  if (r.certified()) return "OK";
  if (r.grasp.status == GraspStatus::kForceClosure) return "UNVERIFIED";
  return "NO_GRASP";
}

std::string number_text(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

double number(const CommandLine& cmd, const std::string& name) {
  const double x = cmd.number_option(name);
  if (!std::isfinite(x)) throw UsageError(name + " must be finite, got " + cmd.option(name));
  return x;
}

}  // namespace

int run_plan(const std::vector<std::string>& args) {
  CommandLine cmd(
      "gbc plan FILE [--fingers N] [--mu M] [--edges K] [--hand HAND.yaml] [--seed S] [--model MODEL.yml] "
      "[--json OUT.json] [--units m|mm|auto] [--budget-ms T] [--best-of K] [--quality-quantile Q] [--spacing D] [segmentation options]",
      "Grasps an unseen object on its handle in one process: loads and cleans the mesh, segments it "
      "(Chen & Georganas), fits a superquadric to every part, picks the handle with the classifier's "
      "tournament, plans an n-finger force-closure grasp on the handle's vertices with their outward "
      "normals about the object's centre of mass (volume centroid; thesis 4.4, prop. 21; with --hand the "
      "palm approaches along the handle's fitted superquadric axis and each finger touches only what its "
      "reach sphere holds, 5.3.2), and re-checks the grasp's certificate (verify_certificate). Prints stage "
      "timings, the parts with their classes and scores, the handle, the contacts, the Ferrari-Canny "
      "quality and the certificate; progress goes to stderr.\n\n"
      "--json writes {status (OK | NO_GRASP | UNVERIFIED), reason, why, file, units, mu, edges, "
      "torque_length, fingers, seed, center_of_mass, handle {part, score, shape, axis}, parts [...], contacts "
      "[{finger, position, normal (outward, unit), part, cone_edges (the m unit force directions, into the "
      "object)}], quality (Ferrari-Canny largest ball of the primitive wrenches: unit forces, torques "
      "divided by torque_length, or in metres when it is 0), basis_quality, certificate {basis, gamma ([{finger, edge | \"normal\"}]), "
      "coefficients, verified, ...}, hand, timings_ms}. Positions and the centre of mass are in the input's "
      "frame and units; the certificate is unit-invariant (scaling lengths scales the torque rows of every "
      "wrench alike).\n\n" +
          exit_status_help());
  cmd.add_positional("FILE", "mesh file (OBJ, PLY, STL, OFF, glTF/GLB), closed");
  cmd.set_positional_count(1, 1);
  const GraspPlannerOptions defaults;
  cmd.add_option("--fingers", "N", "number of fingertips n (>= 4; with --hand: the hand's)", std::to_string(defaults.fingers));
  cmd.add_option("--mu", "M", "Coulomb friction coefficient", "0.5");
  cmd.add_option("--edges", "K", "edges m of each linearised friction cone (>= 3)", std::to_string(defaults.wrenches.edges));
  cmd.add_option("--hand", "HAND.yaml", "hand model (deploy/hands/dlr4.yaml, human5.yaml): reach spheres, finger width");
  cmd.add_option("--seed", "S", "random seed of the search (same seed, same grasp)", std::to_string(defaults.seed));
  cmd.add_option("--budget-ms", "T", "wall-clock budget of the search (per hand placement with --hand)", "2000");
  cmd.add_option("--best-of", "K", "1: the first force-closure grasp; K > 1: the best of the first K by Ferrari-Canny", "1");
  cmd.add_option("--quality-quantile", "Q",
                 "in [0, 1): re-draw the first n-1 fingers while their basis quality is below this quantile of "
                 "sampled draws (the thesis' per-object threshold, 0.9 ~ Th4); 0: no threshold",
                 number_text(defaults.quality_quantile));
  cmd.add_option("--spacing", "D", "minimum distance between fingertips, in the input's units (with --hand: at least its finger width)", "0");
  cmd.add_option("--torque-length", "L|auto",
                 "torques divided by L (input units) so wrenches and quality are dimensionless; auto: the "
                 "bounding-box diagonal; 0: torques in metres (small objects then look rank-deficient to the "
                 "planner's tolerances)",
                 "auto");
  cmd.add_option("--model", "MODEL.yml", "handle model (gbc train)", dds::default_handle_model());
  cmd.add_option("--json", "OUT.json", "write the result as JSON");
  cmd.add_option("--png", "OUT.png", "write a picture of the grasp (two views, parts coloured, the handle bright, contacts red)");
  cmd.add_option("--units", "m|mm|auto", "unit of the input coordinates (as in gbc inspect)", "auto");
  add_segment_options(cmd);
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }
  const auto start = Clock::now();
  MeshLoadOptions load_options;
  PlanObjectOptions options;
  try {
    load_options.unit = parse_length_unit(cmd.option("--units"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const long long fingers = cmd.integer_option("--fingers");
  const long long edges = cmd.integer_option("--edges");
  const long long best_of = cmd.integer_option("--best-of");
  const long long seed = cmd.integer_option("--seed");
  if (fingers < 4 || fingers > 64) throw UsageError("--fingers must be in [4, 64], got " + cmd.option("--fingers"));
  if (edges < 3 || edges > 64) throw UsageError("--edges must be in [3, 64], got " + cmd.option("--edges"));
  if (best_of < 1) throw UsageError("--best-of must be >= 1, got " + cmd.option("--best-of"));
  if (seed < 0) throw UsageError("--seed must be >= 0, got " + cmd.option("--seed"));
  options.planner.fingers = static_cast<int>(fingers);
  options.planner.wrenches.mu = number(cmd, "--mu");
  options.planner.wrenches.edges = static_cast<int>(edges);
  options.planner.seed = static_cast<std::uint64_t>(seed);
  options.planner.best_of = static_cast<int>(best_of);
  options.planner.quality_quantile = number(cmd, "--quality-quantile");
  options.planner.time_budget_ms = number(cmd, "--budget-ms");
  const double spacing = number(cmd, "--spacing");
  if (options.planner.wrenches.mu <= 0) throw UsageError("--mu must be > 0, got " + cmd.option("--mu"));
  if (spacing < 0) throw UsageError("--spacing must be >= 0, got " + cmd.option("--spacing"));
  try {
    check_grasp_planner_options(options.planner);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  if (cmd.has_option("--hand")) {
    try {
      options.hand = load_hand_model(cmd.option("--hand"));
    } catch (const std::invalid_argument& e) {
      std::cerr << "gbc plan: " << e.what() << "\n";
      return kExitInternalError;
    }
    const int hand_fingers = static_cast<int>(options.hand->fingers.size());
    if (cmd.has_option("--fingers") && fingers != hand_fingers) {
      throw UsageError("--fingers " + cmd.option("--fingers") + " contradicts the hand '" + options.hand->name +
                       "', which has " + std::to_string(hand_fingers));
    }
    options.planner.fingers = hand_fingers;
  }
  std::optional<HandleClassifier> model;
  try {
    model = load_handle_model(cmd);
  } catch (const std::runtime_error& e) {
    std::cerr << "gbc plan: " << e.what() << "\n";
    return kExitInternalError;
  }

  std::cerr << "gbc plan: loading " << cmd.positional()[0] << "\n";
  LoadedMesh loaded;
  try {
    loaded = load_mesh(cmd.positional()[0], load_options);
  } catch (const MeshIntakeError& e) {
    std::cerr << "gbc plan: " << e.what() << "\n";
    return exit_status(e.code());
  }
  const double load_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  const Eigen::MatrixXd& v = loaded.mesh.vertices();
  const Eigen::MatrixXi& f = loaded.mesh.faces();
  const double metres_per_file_unit = metres_per_unit(loaded.report.unit);
  const double out_scale = 1.0 / metres_per_file_unit;  // metres -> the input's units
  options.planner.min_spacing = spacing * metres_per_file_unit;
  if (cmd.option("--torque-length") == "auto") {
    options.planner.wrenches.torque_length = v.rows() > 0 ? (v.colwise().maxCoeff() - v.colwise().minCoeff()).norm() : 0.0;
  } else {
    const double length = number(cmd, "--torque-length");
    if (length < 0) throw UsageError("--torque-length must be >= 0 or auto, got " + cmd.option("--torque-length"));
    options.planner.wrenches.torque_length = length * metres_per_file_unit;
  }
  options.progress = [](const std::string& stage, const std::string& detail) {
    std::cerr << "gbc plan: " << stage << " (" << detail << ")\n";
  };

  std::cerr << "gbc plan: segmentation (" << v.rows() << " vertices, " << f.rows() << " faces)\n";
  MeshSegmentation segmentation = run_segmentation(cmd, v, f);
  const PlanObjectResult r = plan_object(v, f, loaded.normals, std::move(segmentation), *model, options);
  const double total_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();

  const MeshHandle& h = r.handle;
  const int handle = h.choice.handle;
  const std::string unit = to_string(loaded.report.unit);
  const WrenchOptions& w = options.planner.wrenches;

  // Text report.
  std::cout << loaded.report.file << ": " << v.rows() << " vertices, " << f.rows() << " faces, units " << unit << " ("
            << loaded.report.unit_reason << "); centre of mass " << vtext(r.center_of_mass * out_scale) << " " << unit
            << "\n";
  std::printf("timings (ms): load %.1f, segmentation %.1f, fitting %.1f, classification %.1f, planning %.1f, "
              "verification %.3f, total %.1f\n",
              load_ms, r.timings_ms.segmentation, r.timings_ms.fitting, r.timings_ms.classification,
              r.timings_ms.planning, r.timings_ms.verification, total_ms);
  std::printf("%5s %8s %-16s %6s\n", "part", "vertices", "class", "score");
  for (int i = 0; i < h.segmentation.num_parts(); ++i) {
    const SuperquadricFitResult& fit = h.fits[static_cast<size_t>(i)];
    std::printf("%5d %8zu %-16s %6.3f%s\n", i, h.segmentation.parts[static_cast<size_t>(i)].vertices.size(),
                (fit.status == SuperquadricFitStatus::kOk ? to_string(fit.shape) : to_string(fit.status)).c_str(),
                h.choice.scores[static_cast<size_t>(i)], i == handle ? "   <- handle" : "");
  }
  if (handle >= 0) {
    if (const std::string tournament = describe_tournament(h.choice); !tournament.empty()) std::cout << tournament << "\n";
    std::cout << "handle: part " << handle << " (score " << h.choice.scores[static_cast<size_t>(handle)] << ", model "
              << h.choice.model_version << "), axis through " << vtext(r.handle_axis.point * out_scale) << " along "
              << vtext(r.handle_axis.direction.normalized(), "%.3f") << ", " << r.candidate_vertices.size()
              << " candidate points\n";
  }
  std::cout << "status: " << status_text(r);
  if (r.grasp.status != GraspStatus::kForceClosure) std::cout << " (" << to_string(r.grasp.reason) << ": " << r.grasp.why << ")";
  std::cout << "; " << options.planner.fingers << " fingers, mu " << w.mu << ", " << w.edges << " cone edges, seed "
            << options.planner.seed;
  if (r.used_hand) {
    std::cout << ", hand " << options.hand->name << " (" << r.placements_planned << " of " << r.placements_tried
              << " placements planned)";
  }
  std::cout << "\n";
  if (r.grasp.status == GraspStatus::kForceClosure) {
    std::printf("%6s  %-34s %-26s %s\n", "finger", ("position (" + unit + ")").c_str(), "outward normal", "part");
    for (size_t i = 0; i < r.grasp.contacts.size(); ++i) {
      const Contact& c = r.grasp.contacts[i];
      std::printf("%6zu  %-34s %-26s %d\n", i, vtext(c.position() * out_scale).c_str(),
                  vtext(c.normal(), "%.3f").c_str(), c.part());
    }
    std::printf("quality: Ferrari-Canny %.6g (torque length %.4g %s), basis quality of the first n-1 fingers %.6g (threshold %.6g)\n",
                r.grasp.ferrari_canny, w.torque_length * out_scale, unit.c_str(), r.grasp.basis_quality,
                r.grasp.quality_threshold);
    if (r.grasp.has_certificate) {
      const ForceClosureCertificate& cert = r.grasp.certificate;
      std::cout << "certificate: gamma " << wrench_id_text(cert.gamma) << " = B beta, B = [";
      for (size_t k = 0; k < cert.basis.size(); ++k) std::cout << (k ? " " : "") << wrench_id_text(cert.basis[k]);
      std::cout << "], beta = (";
      for (int k = 0; k < 6; ++k) std::printf("%s%.4g", k ? ", " : "", cert.coefficients(k));
      std::cout << "); " << (r.check.valid ? "verified" : "NOT verified: " + r.check.reason) << " (hadamard ratio "
                << r.check.hadamard_ratio << ", max beta " << r.check.max_coefficient << ")\n";
    }
  }

  if (cmd.has_option("--json")) {
    // The same document `gbc submit --json` prints for the services' answer: the in-process result
    // goes through the planner service's own conversion to a GraspResult.
    gbc::msg::GraspResult result;
    result.object_id(std::filesystem::path(cmd.positional()[0]).stem().string());
    dds::GraspResultContext context;
    context.handle = handle;
    context.model_version = h.choice.model_version;
    context.unit_scale = metres_per_file_unit;
    if (r.used_hand) context.hand_name = options.hand->name;
    for (int i = 0; i < h.segmentation.num_parts(); ++i) {
      const gbc::msg::PartModel m = dds::to_part_model(h.fits[static_cast<size_t>(i)], i);
      gbc::msg::PartReport p;
      p.part_id(static_cast<uint16_t>(i));
      p.shape(m.shape());
      p.fit_status(m.fit_status());
      p.score(h.choice.scores[static_cast<size_t>(i)]);
      p.vertex_count(static_cast<uint32_t>(h.segmentation.parts[static_cast<size_t>(i)].vertices.size()));
      context.parts.push_back(p);
    }
    dds::fill_grasp_result(r, options, context, result);
    gbc::msg::PipelineTrace trace;
    trace.segment().elapsed_ms(r.timings_ms.segmentation);
    trace.fit().elapsed_ms(r.timings_ms.fitting);
    trace.classify().elapsed_ms(r.timings_ms.classification);
    trace.plan().steps(dds::plan_step_timings(r));
    trace.plan().elapsed_ms(r.mass_properties_ms + r.planning_ms + r.verification_ms);
    trace.total_ms(total_ms);
    result.trace(trace);
    GraspJsonContext json_context;
    json_context.file = loaded.report.file;
    json_context.load_ms = load_ms;
    const nlohmann::json j = grasp_result_json(result, json_context);
    std::ofstream out(cmd.option("--json"));
    out << j.dump(2) << "\n";
    if (!out) {
      std::cerr << "gbc plan: cannot write '" << cmd.option("--json") << "'\n";
      return kExitOutputError;
    }
    std::cout << "wrote " << cmd.option("--json") << "\n";
  }
  if (cmd.has_option("--png")) {
    try {
      write_grasp_png(cmd.option("--png"), v, f, h.segmentation.vertex_labels, handle, r.grasp.contacts);
    } catch (const std::runtime_error& e) {
      std::cerr << "gbc plan: " << e.what() << "\n";
      return kExitOutputError;
    }
    std::cout << "wrote " << cmd.option("--png") << "\n";
  }
  if (r.certified()) return kExitOk;
  return r.grasp.status == GraspStatus::kForceClosure ? kExitUnverified : kExitNoGrasp;
}

}  // namespace gbc::cli
