#pragma once

#include "mesh/triangle_mesh.h"
#include "superquadric/superquadric.h"

namespace gbc {

/// A closed, outward-wound triangle mesh of a superquadric's surface, sampled on its
/// (eta, omega) parametrisation with tapering, bending and pose applied.
///
/// @param superquadric the surface; its world frame is the mesh's frame (m).
/// @param stacks latitude bands (>= 2): rings at eta = pi/2 - pi i / stacks, i = 1..stacks-1,
///               plus one vertex at each pole (eta = +-pi/2) so the poles are not slivers.
/// @param slices longitude segments (>= 3), omega = 2 pi j / slices.
/// The mesh has 2 + (stacks - 1) slices vertices and 2 slices (stacks - 1) triangles, the
/// topology of make_uv_sphere (watertight, genus 0). Samples follow the parametrisation, so
/// they crowd at edges of box-like shapes (small e); an area-uniform sampler belongs to the
/// fitter. Fully tapered ends (|kx| = 1) collapse a ring to a point and give zero-area faces.
/// @throws std::invalid_argument if stacks < 2 or slices < 3.
TriangleMesh make_superquadric_mesh(const Superquadric& superquadric, int stacks, int slices);

}  // namespace gbc
