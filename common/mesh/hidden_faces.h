#pragma once

#include <Eigen/Core>
#include <vector>

namespace gbc {

/// What hidden_faces counts as hidden.
struct HiddenFacesOptions {
  int rays = 3;  ///< rays cast from each face's centroid for the parity test (a majority decides), odd, >= 1
};

/// Per-face outcome of hidden_faces, with what it saw.
struct HiddenFaces {
  std::vector<bool> hidden;      ///< #F: the face's centroid lies inside the volume of another closed component
  std::vector<bool> hidden_vertex;  ///< #V: the vertex lies inside the volume of another closed component (a contact there is inside material)
  int components = 0;            ///< vertex-connected components of the mesh
  int closed_components = 0;     ///< of them, without boundary or non-manifold edges (they enclose a volume)
  int hidden_count = 0;          ///< faces hidden
  int hidden_vertex_count = 0;   ///< vertices hidden
  double hidden_area = 0.0;      ///< their area, in the input's unit squared
};

/// Faces and vertices of a CAD assembly that no fingertip or camera can reach: a face is hidden
/// when its centroid lies strictly inside the volume of another closed component of the mesh, a
/// vertex when it does (a file's
/// tang inside its ferrule, a handle's end inside a hammer head, bodies exported interpenetrating).
/// Inside is decided by the parity of crossings of `rays` rays in fixed, generic directions
/// (a majority, so a ray grazing an edge does not decide alone), against an axis-aligned
/// bounding-box tree of the closed components' faces; only points inside another closed
/// component's bounding box (found through a tree of those boxes) cast rays. A single-component
/// mesh (every synthetic object, a scan) has none and costs one component pass.
/// @param vertices #V x 3 (any unit).  @param faces #F x 3 zero-based indices.
/// @throws std::invalid_argument on malformed arrays, an index out of range, or rays even or < 1.
HiddenFaces hidden_faces(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                         const Eigen::Ref<const Eigen::MatrixXi>& faces, const HiddenFacesOptions& options = {});

/// The same test for some vertices only (no face is tested): which of `query` lie inside the
/// volume of another closed component. What the planner asks of a handle's candidate points.
/// @param query vertex indices in [0, #V).  @returns one flag per query entry.
/// @throws std::invalid_argument as hidden_faces, or on a query index out of range.
std::vector<bool> hidden_vertices(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                  const Eigen::Ref<const Eigen::MatrixXi>& faces, const std::vector<int>& query,
                                  const HiddenFacesOptions& options = {});

/// The same test for points on faces (e.g. sample_faces'): which lie inside the volume of a
/// closed component other than their face's.
/// @param points #P x 3, in the vertices' unit.  @param point_faces #P faces, in [0, #F).
/// @returns one flag per point.
/// @throws std::invalid_argument as hidden_faces, or on mismatched sizes or a face out of range.
std::vector<bool> hidden_points(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                const Eigen::Ref<const Eigen::MatrixXi>& faces, const Eigen::Ref<const Eigen::MatrixXd>& points,
                                const std::vector<int>& point_faces, const HiddenFacesOptions& options = {});

}  // namespace gbc
