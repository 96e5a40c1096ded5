// gbc handle: segment -> fit -> classify one mesh and report which part a person grasps.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "classify/handle_classifier.h"
#include "classify/mesh_handle.h"
#include "classify/tournament_summary.h"
#include "command_line.h"
#include "dds/installed_file.h"
#include "exit_status.h"
#include "mesh/load_mesh.h"
#include "segment_options.h"
#include "subcommands.h"

namespace gbc::cli {

namespace {

// PLY with per-face `label` (part) and `handle` (1 on the chosen part) properties, binary
// little-endian, positions scaled to the file's units.
void write_handle_ply(const std::string& path, const Eigen::MatrixXd& v, const Eigen::MatrixXi& f,
                      const Eigen::VectorXi& face_labels, int handle, double scale) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << "ply\nformat binary_little_endian 1.0\ncomment gbc handle: label = part, handle = 1 on the chosen part\n"
      << "element vertex " << v.rows() << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << f.rows() << "\nproperty list uchar int vertex_indices\nproperty int label\n"
      << "property uchar handle\nend_header\n";
  for (Eigen::Index i = 0; i < v.rows(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const float x = static_cast<float>(v(i, k) * scale);
      out.write(reinterpret_cast<const char*>(&x), sizeof x);
    }
  }
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    const std::uint8_t n = 3;
    out.write(reinterpret_cast<const char*>(&n), 1);
    for (int k = 0; k < 3; ++k) {
      const std::int32_t idx = f(i, k);
      out.write(reinterpret_cast<const char*>(&idx), sizeof idx);
    }
    const std::int32_t label = face_labels(i);
    out.write(reinterpret_cast<const char*>(&label), sizeof label);
    const std::uint8_t h = label == handle ? 1 : 0;
    out.write(reinterpret_cast<const char*>(&h), 1);
  }
  if (!out) throw std::runtime_error("error writing '" + path + "'");
}

}  // namespace

HandleClassifier load_handle_model(const CommandLine& cmd) {
  const std::string path = cmd.has_option("--model") ? cmd.option("--model") : dds::default_handle_model();
  return HandleClassifier::load(path);
}

int run_handle(const std::vector<std::string>& args) {
  CommandLine cmd("gbc handle FILE [--json] [--out PARTS.ply] [--model MODEL.yml] [--units m|mm|auto]",
                  "Finds the part of a mesh a person grasps (thesis 3.6): segments it (Chen & Georganas), "
                  "fits a superquadric to every part, codes each part by (e1, e2, a1, a2, a3, kx, ky, gamma) "
                  "and runs the classifier's pairwise tournament. Prints parts, shapes, scores and the "
                  "handle; --json prints {handle, model_version, parts: [{label, shape, score, vertices}]}; "
                  "--out writes the mesh in the input's units and frame with per-face `label` and `handle` "
                  "(1 on the chosen part) properties.\n\n"
                  "exit status: 0 done; 1 model unreadable; 2 usage error; 3 output not written; 10-19 the "
                  "input mesh was refused (see gbc inspect -h)");
  cmd.add_positional("FILE", "mesh file (OBJ, PLY, STL, OFF, glTF/GLB)");
  cmd.set_positional_count(1, 1);
  cmd.add_option("--out", "PARTS.ply", "labelled output mesh");
  cmd.add_option("--model", "MODEL.yml", "handle model (gbc train)", dds::default_handle_model());
  cmd.add_option("--units", "m|mm|auto", "unit of the input coordinates", "auto");
  add_segment_options(cmd);
  cmd.add_flag("--json", "print the result as JSON");
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }
  MeshLoadOptions load_options;
  try {
    load_options.unit = parse_length_unit(cmd.option("--units"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::optional<HandleClassifier> loaded_model;
  try {
    loaded_model = load_handle_model(cmd);
  } catch (const std::runtime_error& e) {
    std::cerr << "gbc handle: " << e.what() << "\n";
    return kExitInternalError;
  }
  const HandleClassifier& model = *loaded_model;
  LoadedMesh loaded;
  try {
    loaded = load_mesh(cmd.positional()[0], load_options);
  } catch (const MeshIntakeError& e) {
    std::cerr << "gbc handle: " << e.what() << "\n";
    return exit_status(e.code());
  }
  const Eigen::MatrixXd& v = loaded.mesh.vertices();
  MeshSegmentation s = run_segmentation(cmd, v, loaded.mesh.faces());
  const MeshHandle h = find_mesh_handle(v, loaded.mesh.faces(), std::move(s), model);
  const double file_units_per_metre = 1.0 / metres_per_unit(loaded.report.unit);
  if (cmd.has_option("--out")) {
    try {
      write_handle_ply(cmd.option("--out"), v, loaded.mesh.faces(), h.segmentation.face_labels, h.choice.handle,
                       file_units_per_metre);
    } catch (const std::runtime_error& e) {
      std::cerr << "gbc handle: " << e.what() << "\n";
      return kExitOutputError;
    }
  }
  if (cmd.flag("--json")) {
    nlohmann::json j;
    j["file"] = loaded.report.file;
    j["handle"] = h.choice.handle;
    j["model_version"] = h.choice.model_version;
    nlohmann::json parts = nlohmann::json::array();
    for (int i = 0; i < h.segmentation.num_parts(); ++i) {
      const SuperquadricFitResult& f = h.fits[static_cast<size_t>(i)];
      nlohmann::json p;
      p["label"] = i;
      p["shape"] = to_string(f.shape);
      p["fit_status"] = to_string(f.status);
      p["score"] = h.choice.scores[static_cast<size_t>(i)];
      p["vertices"] = h.segmentation.parts[static_cast<size_t>(i)].vertices.size();
      std::vector<double> code(h.codes.col(i).data(), h.codes.col(i).data() + kPartCodeSize);
      p["code"] = code;
      parts.push_back(p);
    }
    j["parts"] = parts;
    nlohmann::json matches = nlohmann::json::array();
    for (const TournamentMatch& m : h.choice.matches) {
      matches.push_back({{"a", m.a}, {"b", m.b}, {"winner", m.winner}, {"margin", m.margin}});
    }
    j["tournament"] = matches;
    j["seconds"] = {{"segmentation", h.segmentation.diagnostics.seconds_total},
                    {"fitting", h.seconds_fitting},
                    {"classification", h.seconds_classification}};
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << loaded.report.file << ": " << h.segmentation.num_parts() << " part(s); handle = part "
            << h.choice.handle << " (model " << h.choice.model_version << ")\n";
  std::printf("%5s %8s %-16s %6s  %s\n", "label", "vertices", "shape", "score", "code (e1 e2 a1 a2 a3 kx ky gamma)");
  for (int i = 0; i < h.segmentation.num_parts(); ++i) {
    const SuperquadricFitResult& f = h.fits[static_cast<size_t>(i)];
    std::printf("%5d %8zu %-16s %6.3f  ", i, h.segmentation.parts[static_cast<size_t>(i)].vertices.size(),
                (f.status == SuperquadricFitStatus::kOk ? to_string(f.shape) : to_string(f.status)).c_str(),
                h.choice.scores[static_cast<size_t>(i)]);
    for (int k = 0; k < kPartCodeSize; ++k) std::printf(" %.3f", h.codes(k, i));
    std::printf("%s\n", i == h.choice.handle ? "   <- handle" : "");
  }
  if (const std::string tournament = describe_tournament(h.choice); !tournament.empty()) std::cout << tournament << "\n";
  if (cmd.has_option("--out")) std::cout << "wrote " << cmd.option("--out") << "\n";
  return kExitOk;
}

}  // namespace gbc::cli
