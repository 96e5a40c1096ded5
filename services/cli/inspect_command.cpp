// gbc inspect: the intake report of a mesh file.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "command_line.h"
#include "exit_status.h"
#include "mesh/hidden_faces.h"
#include "mesh/load_mesh.h"
#include "subcommands.h"

namespace gbc::cli {
namespace {

std::string intake_status_table() {
  std::ostringstream out;
  out << "exit status: 0 report printed; 2 usage error; a refused file exits with its cause:";
  for (int code = 10; code <= 19; ++code) {
    out << "\n  " << code << "  " << to_string(static_cast<MeshErrorCode>(code));
  }
  return out.str();
}

std::string vector_text(const Eigen::Vector3d& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.6g, %.6g, %.6g)", v(0), v(1), v(2));
  return buffer;
}

void print_text_report(const LoadedMesh& loaded, std::ostream& out) {
  const MeshReport& r = loaded.report;
  const MeshCleaningDiagnostics& c = loaded.cleaning;
  const Eigen::Vector3d size = r.bbox_max - r.bbox_min;
  out << r.file << " (" << r.format << ")\n"
      << "  units        " << to_string(r.unit) << ": " << r.unit_reason << "\n"
      << "  in the file  " << r.input_vertices << " vertices, " << r.input_faces << " faces\n"
      << "  cleaned      " << r.vertices << " vertices, " << r.faces << " triangles ("
      << c.welded_vertices << " vertices welded, "
      << c.repeated_index_faces + c.zero_area_faces << " degenerate and " << c.duplicate_faces
      << " duplicate faces dropped, " << c.flipped_faces << " faces flipped)\n"
      << "  topology     " << r.components << " component(s), " << r.boundary_edges
      << " boundary edges, " << r.non_manifold_edges << " non-manifold edges: "
      << (r.watertight ? "watertight" : "NOT watertight") << "\n"
      << "  bounding box " << vector_text(r.bbox_min) << " to " << vector_text(r.bbox_max)
      << " m, size " << vector_text(size) << " m\n"
      << "  area         " << r.area << " m^2\n"
      << "  volume       " << r.volume << " m^3" << (r.watertight ? "" : " (open mesh: not a solid)")
      << "\n"
      << "  centroid     " << vector_text(r.centroid) << " m\n";
  for (int i = 0; i < 3; ++i) {
    out << "  axis " << i << "       " << vector_text(r.principal_axes.col(i)) << ", extent "
        << r.principal_extents(i) << " m\n";
  }
  if (r.components > 1) {
    // CAD assemblies export their bodies interpenetrating: what lies inside another body is
    // surface no finger reaches (the planner leaves those points out).
    const HiddenFaces h = hidden_faces(loaded.mesh.vertices(), loaded.mesh.faces());
    out << "  bodies       " << h.closed_components << " of " << h.components << " component(s) closed; "
        << h.hidden_count << " faces (" << h.hidden_area << " m^2) and " << h.hidden_vertex_count
        << " vertices inside another closed body\n";
  }
}

}  // namespace

int run_inspect(const std::vector<std::string>& args) {
  CommandLine cmd("gbc inspect FILE [--units m|mm|auto] [--json]",
                  "Loads a mesh (OBJ, PLY, STL, OFF, glTF/GLB), cleans it (welds identical "
                  "vertices, drops degenerate and duplicate faces, orients faces outward) and "
                  "prints what the intake found: counts before and after cleaning, components, "
                  "boundary and non-manifold edges, bounding box, area, volume, centroid and "
                  "principal axes, in metres; on several bodies, the faces and vertices inside another "
                  "closed body (text report).\n\n" +
                      intake_status_table());
  cmd.add_positional("FILE", "the mesh file");
  cmd.set_positional_count(1, 1);
  cmd.add_option("--units", "m|mm|auto",
                 "unit of the file's coordinates; auto: a unit comment in the file, else "
                 "millimetres when the bounding-box diagonal exceeds 5 file units",
                 "auto");
  cmd.add_option("--max-vertices", "N", "refuse files with more vertices", "5000000");
  cmd.add_option("--max-faces", "N", "refuse files with more faces", "5000000");
  cmd.add_flag("--json", "print the report as one JSON object");
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }

  MeshLoadOptions options;
  try {
    options.unit = parse_length_unit(cmd.option("--units"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  options.max_vertices = cmd.integer_option("--max-vertices");
  options.max_faces = cmd.integer_option("--max-faces");

  const std::string& path = cmd.positional()[0];
  try {
    const LoadedMesh loaded = load_mesh(path, options);
    if (cmd.flag("--json")) {
      std::cout << to_json(loaded.report) << "\n";
    } else {
      print_text_report(loaded, std::cout);
    }
    return kExitOk;
  } catch (const MeshIntakeError& e) {
    std::cerr << "gbc inspect: " << e.what() << "\n";
    return exit_status(e.code());
  }
}

}  // namespace gbc::cli
