// gbc segment: cut a mesh into parts at its concavities and write them as labelled PLY.
#include <iostream>

#include "command_line.h"
#include "exit_status.h"
#include "mesh/load_mesh.h"
#include "mesh/write_ply.h"
#include "segment_options.h"
#include "subcommands.h"

namespace gbc::cli {

int run_segment(const std::vector<std::string>& args) {
  CommandLine cmd("gbc segment FILE --out PARTS.ply [--method chen|zhang] [--rings K] [--json]",
                  "Segments a mesh into parts (Chen & Georganas 2006 watershed on k-ring "
                  "curvature and concaveness, or Zhang et al. 2002) and writes it as PLY with an "
                  "integer `label` property and a colour per vertex and per face, in the file's "
                  "own units and frame. --json prints the part summary (parts, areas in file "
                  "units squared, adjacency with boundary lengths, diagnostics).\n\n"
                  "exit status: 0 done; 2 usage error; 3 output not written; 10-19 the input "
                  "mesh was refused (see gbc inspect -h)");
  cmd.add_positional("FILE", "mesh file (OBJ, PLY, STL, OFF, glTF/GLB)");
  cmd.set_positional_count(1, 1);
  cmd.add_option("--out", "PARTS.ply", "output file; omitted: only the summary is printed");
  cmd.add_option("--units", "m|mm|auto", "unit of the input coordinates", "auto");
  add_segment_options(cmd);
  cmd.add_flag("--json", "print the summary as JSON");
  cmd.add_flag("--ascii", "write ascii PLY instead of binary");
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
  LoadedMesh loaded;
  try {
    loaded = load_mesh(cmd.positional()[0], load_options);
  } catch (const MeshIntakeError& e) {
    std::cerr << "gbc segment: " << e.what() << "\n";
    return exit_status(e.code());
  }
  const MeshSegmentation s =
      run_segmentation(cmd, loaded.mesh.vertices(), loaded.mesh.faces());
  const double file_units_per_metre = 1.0 / metres_per_unit(loaded.report.unit);
  if (cmd.has_option("--out")) {
    PlyWriteOptions ply;
    ply.binary = !cmd.flag("--ascii");
    ply.scale = file_units_per_metre;
    try {
      write_ply(cmd.option("--out"), loaded.mesh.vertices(), loaded.mesh.faces(), s.vertex_labels,
                s.face_labels, Eigen::MatrixXd(0, 3), ply);
    } catch (const std::runtime_error& e) {
      std::cerr << "gbc segment: " << e.what() << "\n";
      return kExitOutputError;
    }
  }
  if (cmd.flag("--json")) {
    std::cout << to_json(s, file_units_per_metre) << "\n";
    return kExitOk;
  }
  const SegmentationDiagnostics& d = s.diagnostics;
  double total = 0.0;
  for (const MeshPart& p : s.parts) total += p.area;
  std::cout << loaded.report.file << ": " << s.num_parts() << " part(s) by " << d.method << " ("
            << (d.rings > 0 ? std::to_string(d.rings) + "-ring" + (d.rings_from_density ? " from density" : "")
                            : "patch radius " + std::to_string(d.patch_radius * file_units_per_metre) + " (file units)")
            << ", "
            << d.boundary_vertices << " boundary vertices, " << d.regions_before_merging
            << " regions before merging) in " << d.seconds_total << " s\n";
  for (int i = 0; i < s.num_parts(); ++i) {
    const MeshPart& p = s.parts[static_cast<size_t>(i)];
    std::cout << "  part " << i << ": " << p.vertices.size() << " vertices, " << p.faces.size()
              << " faces, " << 100.0 * p.area / total << " % of the area\n";
  }
  if (cmd.has_option("--out")) std::cout << "wrote " << cmd.option("--out") << "\n";
  return kExitOk;
}

}  // namespace gbc::cli
