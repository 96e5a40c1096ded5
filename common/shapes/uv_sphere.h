#pragma once

#include "mesh/triangle_mesh.h"

namespace gbc {

/// A closed UV (latitude-longitude) sphere centred at the origin, wound outward.
///
/// @param radius  sphere radius, metres (> 0).
/// @param stacks  number of latitude bands (>= 2); there are stacks - 1 rings of vertices.
/// @param slices  number of longitude segments (>= 3).
/// The mesh has 2 + (stacks - 1) * slices vertices (two poles) and 2 * slices * (stacks - 1)
/// triangles; stacks = 20, slices = 40 gives the 762-vertex sphere of the thesis (5.2.1).
/// @throws std::invalid_argument on a non-positive radius or too few stacks or slices.
TriangleMesh make_uv_sphere(double radius, int stacks, int slices);

}  // namespace gbc
