#include "shapes/uv_sphere.h"

#include <sstream>
#include <stdexcept>

#include "superquadric/superquadric.h"
#include "superquadric/superquadric_mesh.h"

namespace gbc {

TriangleMesh make_uv_sphere(double radius, int stacks, int slices) {
  if (!(radius > 0.0) || stacks < 2 || slices < 3) {
    std::ostringstream msg;
    msg << "make_uv_sphere: need radius > 0, stacks >= 2, slices >= 3; got radius " << radius
        << ", stacks " << stacks << ", slices " << slices;
    throw std::invalid_argument(msg.str());
  }
  // A sphere is the superquadric with e1 = e2 = 1 and equal sizes; its lat-long mesh is ours.
  SuperquadricParameters sphere;
  sphere.size = Eigen::Vector3d::Constant(radius);
  return make_superquadric_mesh(Superquadric(sphere), stacks, slices);
}

}  // namespace gbc
