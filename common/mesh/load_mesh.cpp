#include "mesh/load_mesh.h"

#include "mesh/intake_mesh.h"
#include "mesh/read_mesh_file.h"

namespace gbc {

LoadedMesh load_mesh(const std::string& path, const MeshLoadOptions& options) {
  return intake_mesh(read_mesh_file(path, options), options);
}

}  // namespace gbc
