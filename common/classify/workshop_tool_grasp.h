#pragma once

#include <Eigen/Core>
#include <string>

namespace gbc {

/// Where a person grasps a tool of the Workshop Tools Dataset format (DIR/mesh.ply in
/// millimetres, DIR/Inertia.yaml): the origin of GRASP_WRT_MESH, a row-major 4 x 4 transform
/// (a list of lists) in metres, in the mesh frame.
/// @param inertia_yaml path of the tool's Inertia.yaml.
/// @return the grasp frame's origin, metres, mesh frame.
/// @throws std::runtime_error naming the file when it cannot be read, has no GRASP_WRT_MESH, or
///         that entry does not hold 16 numbers (the count found is named).
Eigen::Vector3d read_workshop_grasp_origin(const std::string& inertia_yaml);

/// The part of a segmented mesh under a point: the part of the face that holds the point of the
/// surface nearest to it (closest point on the triangles, not the nearest vertex: CAD meshes have
/// long thin triangles).
struct SurfacePart {
  int part = -1;          ///< face_labels of that face
  int face = -1;          ///< the nearest face
  double distance = 0.0;  ///< from the point to the surface, the vertices' unit
};

/// @param vertices    #V x 3 (any unit).  @param faces #F x 3 zero-based indices (#F >= 1).
/// @param face_labels #F part labels (MeshSegmentation::face_labels).
/// @param point       the query, the vertices' unit.
/// @throws std::invalid_argument on malformed arrays, an index out of range, no face, or a
///         label count other than #F (the sizes are named).
SurfacePart surface_part_nearest(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                 const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                 const Eigen::Ref<const Eigen::VectorXi>& face_labels, const Eigen::Vector3d& point);

}  // namespace gbc
