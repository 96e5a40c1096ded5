#pragma once

#include <Eigen/Core>
#include <string>

#include "mesh/length_unit.h"

namespace gbc {

/// What the intake found in a mesh file: counts before and after cleaning, topology, geometry
/// (in metres, after unit conversion) and the unit decision.
struct MeshReport {
  std::string file;                ///< path as given to load_mesh
  std::string format;              ///< "obj", "ply-ascii", "ply-binary", "stl-ascii", "stl-binary", "off", "gltf", "glb"
  long long input_vertices = 0;    ///< vertices the file declares (header or lines); assimp's count for glTF
  long long input_faces = 0;       ///< polygons the file declares, before triangulation
  long long loaded_vertices = 0;   ///< vertices assimp delivered (after triangulation, merged sub-meshes)
  long long loaded_triangles = 0;  ///< triangles assimp delivered, before cleaning
  int vertices = 0;                ///< after cleaning
  int faces = 0;                   ///< triangles after cleaning
  int components = 0;              ///< vertex-connected components
  int boundary_edges = 0;          ///< edges with one face
  int non_manifold_edges = 0;      ///< edges with three or more faces
  int inconsistently_oriented_edges = 0;  ///< left after orientation (non-orientable parts only)
  bool watertight = false;         ///< closed, manifold and consistently oriented
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero();  ///< m
  Eigen::Vector3d bbox_max = Eigen::Vector3d::Zero();  ///< m
  double area = 0.0;               ///< m^2
  double volume = 0.0;             ///< m^3, signed (meaningful when watertight)
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< volume centroid, m (surface centroid if no volume)
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();  ///< columns, largest spread first
  Eigen::Vector3d principal_extents = Eigen::Vector3d::Zero();   ///< m, same order
  LengthUnit unit = LengthUnit::kMetre;  ///< unit the file was read in (never kAuto)
  std::string unit_reason;         ///< why that unit, e.g. "the PLY header says 'length unit = millimeters'"
};

/// Fills the topology and geometry fields of `report` (counts after cleaning, components,
/// edges, watertightness, bounding box, area, volume, centroid, principal axes) from a mesh;
/// file, format, input counts and unit fields are left as they are.
///
/// @param vertices #V x 3 positions, metres.
/// @param faces    #F x 3 zero-based indices, counter-clockwise seen from outside.
void describe_mesh(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                   const Eigen::Ref<const Eigen::MatrixXi>& faces, MeshReport& report);

/// The report as one JSON object with keys file, format, input_vertices, input_faces,
/// vertices, faces, components, boundary_edges, non_manifold_edges,
/// inconsistently_oriented_edges, watertight, area, volume, centroid, bbox_min, bbox_max,
/// principal_axes (3 unit column vectors), principal_extents, units, unit_reason.
std::string to_json(const MeshReport& report);

}  // namespace gbc
