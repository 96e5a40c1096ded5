#include "shapes/synthetic_object.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "shapes/superquadric_union_mesher.h"

namespace gbc {

namespace {
constexpr int kDefaultTargetVertices = 6000;
}  // namespace

void check_synthetic_object_options(const SyntheticObjectOptions& options) {
  std::ostringstream bad;
  if (options.target_vertices < 0) bad << " target_vertices = " << options.target_vertices << " (must be >= 0);";
  if (!(std::isfinite(options.cell_size) && options.cell_size >= 0.0)) {
    bad << " cell_size = " << options.cell_size << " m (must be finite and >= 0);";
  }
  if (!(std::isfinite(options.noise_sigma) && options.noise_sigma >= 0.0)) {
    bad << " noise_sigma = " << options.noise_sigma << " m (must be finite and >= 0);";
  }
  const std::string problems = bad.str();
  if (!problems.empty()) {
    throw std::invalid_argument("SyntheticObjectOptions:" + problems.substr(0, problems.size() - 1));
  }
}

SyntheticObject make_superquadric_assembly(std::string name, std::vector<Superquadric> parts,
                                           std::vector<std::string> part_names,
                                           const SyntheticObjectOptions& options) {
  check_synthetic_object_options(options);
  if (part_names.size() != parts.size()) {
    std::ostringstream msg;
    msg << "make_superquadric_assembly('" << name << "'): " << part_names.size() << " part names for "
        << parts.size() << " parts";
    throw std::invalid_argument(msg.str());
  }
  SuperquadricUnionMeshOptions meshing;
  meshing.target_vertices = options.target_vertices > 0 ? options.target_vertices : kDefaultTargetVertices;
  meshing.cell_size = options.cell_size;
  SuperquadricUnionMesh meshed = mesh_superquadric_union(parts, meshing);

  SyntheticObject object;
  object.name = std::move(name);
  if (options.noise_sigma > 0.0) {
    Eigen::MatrixXd noisy = add_gaussian_noise(meshed.mesh.vertices(), meshed.mesh.faces(),
                                               options.noise_sigma, options.noise_direction, options.seed);
    object.mesh = TriangleMesh(std::move(noisy), meshed.mesh.faces());
  } else {
    object.mesh = std::move(meshed.mesh);
  }
  object.vertex_labels = std::move(meshed.vertex_labels);
  object.face_labels = std::move(meshed.face_labels);
  object.part_names = std::move(part_names);
  object.parts = std::move(parts);
  return object;
}

}  // namespace gbc
