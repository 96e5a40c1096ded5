#pragma once

#include <Eigen/Core>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "superquadric/superquadric.h"

namespace gbc {

// Meshing an implicit union of superquadrics into one watertight surface whose part junctions
// are real concave creases, with the part each vertex lies on as its ground-truth label.
//
// Choices, and why:
// - Implicit: phi(x) = min_i d_i(x), d_i = |c| (1 - 1 / f_i(c)^(e1/2)) with c the canonical
//   (undeformed local) point of part i: the signed distance from the part's surface along the
//   ray through its centre. It is exact for spheres and close to Euclidean near any surface,
//   so the min-union puts creases where the surfaces really cross and root finding is well
//   conditioned; the raw F = f^e1 would weigh parts by their size and exponent instead.
// - Mesher: marching tetrahedra on a regular grid, each cube split into the six Kuhn
//   (Freudenthal) tetrahedra around its main diagonal. The split is translation invariant, so
//   neighbouring cubes cut their shared face along the same diagonal and the tetrahedra form
//   one conforming complex: with "phi < 0 is inside" applied to every node, the output is a
//   closed, oriented 2-manifold by construction, with no lookup tables and none of marching
//   cubes' ambiguous cases. Vertices live on lattice edges and are shared through a sorted
//   edge-key array; each is placed by bracketed secant (Illinois) steps on phi, not by linear
//   interpolation. Orientation is decided combinatorially (from edge midpoints), so it cannot
//   flip on near-degenerate roots.
// - Clean-up: marching tetrahedra leaves slivers where the surface passes near a node. A few
//   rounds of tangential Laplacian smoothing move vertices within the surface, each followed by
//   Newton reprojection onto the surface of the part that is nearest (argmin of d_i), which
//   keeps crease vertices on the crease instead of rounding it. Topology never changes.
// - Resolution: the grid cell is chosen to hit a target vertex count (a few cheap grid passes
//   that count sign changes, rescaling the cell by sqrt(count / target)), capped so the
//   thinnest part is several cells thick and keeps its topology.
// No packaged mesher: CGAL is for benchmarks only and the rest would add a dependency for less
// control over labels and creases.

/// What mesh_superquadric_union does; defaults give a ~6,000-vertex mesh in well under 0.5 s.
struct SuperquadricUnionMeshOptions {
  int target_vertices = 6000;     ///< vertex count aimed at (within ~3 %); ignored when cell_size > 0
  double cell_size = 0.0;         ///< grid cell edge, m; > 0 fixes it and skips the targeting
  double min_cells_across = 3.0;  ///< cell <= (thinnest part's 2 min(a1, a2, a3)) / this; can raise the count above the target
  int smoothing_iterations = 3;   ///< tangential smoothing + reprojection rounds (0: raw marching tetrahedra)
  double smoothing_step = 0.5;    ///< fraction of the way to the neighbours' mean moved per round, (0, 1]
  long max_grid_nodes = 40'000'000;  ///< refuse grids larger than this (memory guard: 4 bytes a node)
};

/// A union mesh with its ground truth and how it was made.
struct SuperquadricUnionMesh {
  TriangleMesh mesh;               ///< closed, outward-wound, manifold; metres
  Eigen::VectorXi vertex_labels;   ///< #V index of the part whose surface the vertex lies on
  Eigen::VectorXi face_labels;     ///< #F majority label of the face's vertices (three-way ties: part nearest the centroid)
  double cell_size = 0.0;          ///< grid cell used, m
  Eigen::Vector3i grid_nodes = Eigen::Vector3i::Zero();  ///< nodes along x, y, z of the final grid
  int grid_passes = 0;             ///< grid evaluations spent aiming at the target count
  double max_residual = 0.0;       ///< max |phi| over the final vertices, m (how well they sit on the surface)
  int flipped_faces = 0;           ///< faces whose normal opposes the implicit gradient at their centroid (0 expected)
};

/// Signed distance-like value of the union at a world point: min_i d_i (see above).
///
/// @param parts  the superquadrics (non-empty).
/// @param p      point, world frame, m.
/// @param nearest if non-null, receives the index of the minimising part.
/// @return < 0 inside the union, 0 on its surface, > 0 outside; m.
double superquadric_union_distance(const std::vector<Superquadric>& parts, const Eigen::Vector3d& p,
                                   int* nearest = nullptr);

/// Meshes the union of the parts into one watertight triangle mesh with per-vertex and per-face
/// part labels (label i = parts[i]).
///
/// @param parts   the superquadrics, world frame, m (at least one). Parts that do not overlap
///                give one component each.
/// @param options resolution and clean-up.
/// @throws std::invalid_argument on no parts or invalid options (target < 100
///         without a cell size, negative/non-finite cell size, min_cells_across < 1, smoothing
///         step outside (0, 1], negative iterations), or a grid above max_grid_nodes; the
///         message names the value.
SuperquadricUnionMesh mesh_superquadric_union(const std::vector<Superquadric>& parts,
                                              const SuperquadricUnionMeshOptions& options = {});

}  // namespace gbc
