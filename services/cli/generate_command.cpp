// gbc generate: a synthetic object with its ground-truth part labels, as PLY.
#include <iostream>
#include <sstream>

#include "command_line.h"
#include "exit_status.h"
#include "mesh/write_ply.h"
#include "shapes/named_objects.h"
#include "subcommands.h"

namespace gbc::cli {
namespace {

std::string joined_names() {
  std::ostringstream out;
  const std::vector<std::string> names = list_named_objects();
  for (size_t i = 0; i < names.size(); ++i) out << (i ? ", " : "") << names[i];
  return out.str();
}

}  // namespace

int run_generate(const std::vector<std::string>& args) {
  CommandLine cmd("gbc generate NAME --out FILE.ply [--vertices N] [--noise SIGMA] [--seed S]",
                  "Writes a synthetic watertight object as PLY with an integer `label` property "
                  "(the ground-truth part) and a colour per vertex and per face.\n\nobjects: " +
                      joined_names());
  cmd.add_positional("NAME", "which object (see the list above)");
  cmd.set_positional_count(1, 1);
  cmd.add_option("--out", "FILE.ply", "output file (required)");
  cmd.add_option("--vertices", "N", "approximate vertex count; 0 keeps the object's default", "0");
  cmd.add_option("--noise", "SIGMA", "Gaussian noise along the normals, metres", "0");
  cmd.add_option("--seed", "S", "seed of the noise", "1");
  cmd.add_option("--units", "m|mm", "unit of the written coordinates", "m");
  cmd.add_flag("--ascii", "write ascii PLY instead of binary");
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }
  if (!cmd.has_option("--out") || cmd.option("--out").empty()) {
    throw UsageError("--out FILE.ply is required");
  }
  const std::string units = cmd.option("--units");
  if (units != "m" && units != "mm") {
    throw UsageError("--units must be m or mm, got '" + units + "'");
  }

  SyntheticObjectOptions options;
  options.target_vertices = static_cast<int>(cmd.integer_option("--vertices"));
  options.noise_sigma = cmd.number_option("--noise");
  options.seed = static_cast<std::uint64_t>(cmd.integer_option("--seed"));
  SyntheticObject object;
  try {
    object = make_named_object(cmd.positional()[0], options);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  PlyWriteOptions ply;
  ply.binary = !cmd.flag("--ascii");
  ply.scale = units == "mm" ? 1000.0 : 1.0;
  const std::string& out = cmd.option("--out");
  try {
    write_ply(out, object.mesh.vertices(), object.mesh.faces(), object.vertex_labels,
              object.face_labels, Eigen::MatrixXd(0, 3), ply);
  } catch (const std::runtime_error& e) {
    std::cerr << "gbc generate: " << e.what() << "\n";
    return kExitOutputError;
  }
  std::cout << "wrote " << object.name << " to " << out << ": " << object.mesh.num_vertices()
            << " vertices, " << object.mesh.num_faces() << " faces, parts";
  for (size_t i = 0; i < object.part_names.size(); ++i) {
    std::cout << (i ? ", " : " ") << i << " " << object.part_names[i];
  }
  std::cout << "\n";
  return kExitOk;
}

}  // namespace gbc::cli
