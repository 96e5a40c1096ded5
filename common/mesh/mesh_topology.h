#pragma once

#include <Eigen/Core>
#include <vector>

namespace gbc {

/// Combinatorial structure of a triangle mesh: edges, components, boundary, manifoldness and
/// orientation. Purely index-based (positions are not looked at).
struct MeshTopology {
  int num_vertices = 0;         ///< #V as passed in (including unreferenced vertices)
  int num_faces = 0;            ///< #F
  int used_vertices = 0;        ///< vertices referenced by at least one face
  int edges = 0;                ///< distinct undirected edges (degenerate a-a edges excluded)
  int components = 0;           ///< vertex-connected components of the used vertices
  int boundary_edges = 0;       ///< edges used by exactly one face
  int non_manifold_edges = 0;   ///< edges used by three or more faces
  int inconsistently_oriented_edges = 0;  ///< two-face edges traversed in the same direction by both faces
  int degenerate_faces = 0;     ///< faces with a repeated vertex index (their a-a edge is ignored)
  int euler_characteristic = 0; ///< used_vertices - edges + faces (2 per closed sphere-like component)
  bool closed = false;          ///< no boundary and no non-manifold edge (and at least one face)
  bool consistently_oriented = false;  ///< no inconsistently oriented edge
  bool watertight = false;      ///< closed and consistently oriented: encloses a well-defined volume
  Eigen::VectorXi face_component;  ///< #F component id per face, in [0, components)
  std::vector<bool> component_closed;  ///< per component: none of its edges is a boundary or non-manifold edge (it encloses a volume)
};

/// Edge-face incidence, connected components and closedness of a triangle mesh.
///
/// Edges are keyed by their sorted vertex pair; components come from a union-find over the
/// vertices of each face, so two triangles sharing only a vertex are in one component.
///
/// @param faces        #F x 3 zero-based vertex indices (any winding).
/// @param num_vertices #V, the number of vertex rows the indices refer to.
/// @throws std::invalid_argument if `faces` does not have 3 columns or an index is outside
///         [0, num_vertices) (a programmer error: the intake validates indices first).
MeshTopology analyze_topology(const Eigen::Ref<const Eigen::MatrixXi>& faces, int num_vertices);

}  // namespace gbc
