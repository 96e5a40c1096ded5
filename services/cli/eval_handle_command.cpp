// gbc eval-handle: does the chosen handle contain the point where a person grasps the tool?
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "classify/handle_classifier.h"
#include "classify/mesh_handle.h"
#include "classify/tournament_summary.h"
#include "classify/workshop_tool_grasp.h"
#include "command_line.h"
#include "dds/installed_file.h"
#include "exit_status.h"
#include "mesh/load_mesh.h"
#include "segment_options.h"
#include "subcommands.h"

namespace gbc::cli {

/// The model named by --model (handle_command.cpp).
HandleClassifier load_handle_model(const CommandLine& cmd);

int run_eval_handle(const std::vector<std::string>& args) {
  CommandLine cmd("gbc eval-handle DIR... [--model MODEL.yml] [--json]",
                  "Scores the handle classifier on tools in the Workshop Tools Dataset format (DIR/mesh.ply "
                  "in millimetres, DIR/Inertia.yaml with GRASP_WRT_MESH in metres, mesh frame): a tool is a "
                  "hit when the point of the mesh surface nearest to the origin of the person's grasp frame "
                  "(closest point on the triangles, not the nearest vertex) lies on the part `gbc handle` "
                  "chooses. Prints one row per tool and the hit count.\n\n"
                  "exit status: 0 done (whatever the hits); 1 model or a tool unreadable; 2 usage error");
  cmd.add_positional("DIR...", "tool folders");
  cmd.set_positional_count(1, 1000);
  cmd.add_option("--model", "MODEL.yml", "handle model (gbc train)", dds::default_handle_model());
  add_segment_options(cmd);
  cmd.add_flag("--json", "print the table as JSON lines");
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }
  std::optional<HandleClassifier> model;
  try {
    model = load_handle_model(cmd);
  } catch (const std::runtime_error& e) {
    std::cerr << "gbc eval-handle: " << e.what() << "\n";
    return kExitInternalError;
  }
  int hits = 0, tools = 0, status = kExitOk;
  std::vector<std::string> why_missed;  // one line per miss, printed under the table
  if (!cmd.flag("--json")) {
    std::printf("%-20s %7s %6s %7s %6s %10s %6s %7s %s\n", "tool", "faces", "parts", "handle", "score", "grasp_part",
                "dist", "seconds", "result");
  }
  for (const std::string& dir : cmd.positional()) {
    std::string name = dir;
    while (!name.empty() && name.back() == '/') name.pop_back();
    name = name.substr(name.find_last_of('/') + 1);
    try {
      const Eigen::Vector3d grasp = read_workshop_grasp_origin(dir + "/Inertia.yaml");  // metres
      MeshLoadOptions load_options;
      load_options.unit = LengthUnit::kMillimetre;
      const LoadedMesh loaded = load_mesh(dir + "/mesh.ply", load_options);  // -> metres
      const Eigen::MatrixXd& v = loaded.mesh.vertices();
      MeshSegmentation s = run_segmentation(cmd, v, loaded.mesh.faces());
      const double seg_seconds = s.diagnostics.seconds_total;
      const MeshHandle h = find_mesh_handle(v, loaded.mesh.faces(), std::move(s), *model);
      const SurfacePart near = surface_part_nearest(v, loaded.mesh.faces(), h.segmentation.face_labels, grasp);
      const int grasp_part = near.part;
      const bool hit = grasp_part == h.choice.handle;
      hits += hit ? 1 : 0;
      ++tools;
      const double seconds = seg_seconds + h.seconds_fitting + h.seconds_classification;
      const double dist_mm = 1000.0 * near.distance;
      // Where the part under the person's grasp left the tournament (a miss), and by how much.
      const std::optional<TournamentMatch> lost = match_lost_by(h.choice, grasp_part);
      if (cmd.flag("--json")) {
        nlohmann::json j;  // one object per line; the library escapes the tool's name
        j["tool"] = name;
        j["faces"] = loaded.mesh.num_faces();
        j["parts"] = h.segmentation.num_parts();
        j["handle"] = h.choice.handle;
        j["score"] = h.choice.scores[static_cast<size_t>(h.choice.handle)];
        j["grasp_part"] = grasp_part;
        j["grasp_distance_mm"] = dist_mm;
        j["seconds"] = seconds;
        j["hit"] = hit;
        j["grasp_part_lost"] = lost ? nlohmann::json{{"to", lost->winner}, {"margin", lost->margin}} : nlohmann::json();
        std::printf("%s\n", j.dump().c_str());
      } else {
        if (lost) {
          char buffer[160];  // numbers only: the tool's name may be any length
          std::snprintf(buffer, sizeof buffer, ": part %d, under the grasp, lost to part %d by %.3f%s; chosen: part %d",
                        grasp_part, lost->winner, lost->margin, lost->margin < kCloseMatchMargin ? " (close)" : "",
                        h.choice.handle);
          why_missed.push_back(name + buffer);
        }
        std::printf("%-20s %7ld %6d %7d %6.3f %10d %6.1f %7.1f %s\n", name.c_str(),
                    static_cast<long>(loaded.mesh.num_faces()), h.segmentation.num_parts(), h.choice.handle,
                    h.choice.scores[static_cast<size_t>(h.choice.handle)], grasp_part, dist_mm, seconds,
                    hit ? "hit" : "miss");
      }
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::cerr << "gbc eval-handle: " << name << ": " << e.what() << "\n";
      status = kExitInternalError;
    }
  }
  if (!cmd.flag("--json")) {
    std::printf("hits: %d / %d\n", hits, tools);
    for (const std::string& line : why_missed) std::printf("%s\n", line.c_str());
  }
  return status;
}

}  // namespace gbc::cli
