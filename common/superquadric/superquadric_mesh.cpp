#include "superquadric/superquadric_mesh.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gbc {

TriangleMesh make_superquadric_mesh(const Superquadric& superquadric, int stacks, int slices) {
  if (stacks < 2 || slices < 3) {
    std::ostringstream msg;
    msg << "make_superquadric_mesh: need stacks >= 2 and slices >= 3; got stacks " << stacks
        << ", slices " << slices;
    throw std::invalid_argument(msg.str());
  }
  const int rings = stacks - 1;
  const int north = 0;
  const int south = 1 + rings * slices;
  Eigen::MatrixXd vertices(2 + rings * slices, 3);
  vertices.row(north) = superquadric.surface_point(M_PI / 2, 0.0).transpose();
  vertices.row(south) = superquadric.surface_point(-M_PI / 2, 0.0).transpose();
  for (int r = 0; r < rings; ++r) {
    const double eta = M_PI / 2 - M_PI * (r + 1) / stacks;
    for (int s = 0; s < slices; ++s) {
      const double omega = 2.0 * M_PI * s / slices;
      vertices.row(1 + r * slices + s) = superquadric.surface_point(eta, omega).transpose();
    }
  }
  // Same winding as make_uv_sphere: counter-clockwise seen from outside for the undeformed
  // shape; tapering (factors > 0), bending (inside its one-to-one range) and rotation preserve
  // orientation, so every deformed mesh stays outward.
  auto ring_vertex = [&](int r, int s) { return 1 + r * slices + (s % slices); };
  Eigen::MatrixXi faces(2 * slices * rings, 3);
  int f = 0;
  for (int s = 0; s < slices; ++s) {
    faces.row(f++) << north, ring_vertex(0, s), ring_vertex(0, s + 1);
    faces.row(f++) << south, ring_vertex(rings - 1, s + 1), ring_vertex(rings - 1, s);
  }
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < slices; ++s) {
      faces.row(f++) << ring_vertex(r, s), ring_vertex(r + 1, s), ring_vertex(r + 1, s + 1);
      faces.row(f++) << ring_vertex(r, s), ring_vertex(r + 1, s + 1), ring_vertex(r, s + 1);
    }
  }
  return TriangleMesh(std::move(vertices), std::move(faces));
}

}  // namespace gbc
