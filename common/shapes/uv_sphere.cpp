#include "shapes/uv_sphere.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gbc {

TriangleMesh make_uv_sphere(double radius, int stacks, int slices) {
  if (!(radius > 0.0) || stacks < 2 || slices < 3) {
    std::ostringstream msg;
    msg << "make_uv_sphere: need radius > 0, stacks >= 2, slices >= 3; got radius " << radius
        << ", stacks " << stacks << ", slices " << slices;
    throw std::invalid_argument(msg.str());
  }
  const int rings = stacks - 1;
  const int north = 0;
  const int south = 1 + rings * slices;
  Eigen::MatrixXd vertices(2 + rings * slices, 3);
  vertices.row(north) << 0.0, 0.0, radius;
  vertices.row(south) << 0.0, 0.0, -radius;
  for (int r = 0; r < rings; ++r) {
    const double polar = M_PI * (r + 1) / stacks;
    for (int s = 0; s < slices; ++s) {
      const double azimuth = 2.0 * M_PI * s / slices;
      vertices.row(1 + r * slices + s) << radius * std::sin(polar) * std::cos(azimuth),
          radius * std::sin(polar) * std::sin(azimuth), radius * std::cos(polar);
    }
  }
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
