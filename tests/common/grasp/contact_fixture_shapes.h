#pragma once

// Contact candidates of every fixture shape, for the grasp tests that run a property over all of
// them: the 762-vertex UV sphere (radius 5 cm) and every named synthetic object at ~1500
// vertices, each with its vertex normals and volume centroid.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mesh/mass_properties.h"
#include "mesh/vertex_normals.h"
#include "shapes/named_objects.h"
#include "shapes/uv_sphere.h"

namespace gbc {

struct ContactFixtureShape {
  std::string name;
  Eigen::MatrixXd positions, normals;  ///< #V x 3, metres; outward unit normals
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< volume centroid, metres
};

inline std::vector<ContactFixtureShape> contact_fixture_shapes() {
  std::vector<ContactFixtureShape> shapes;
  const TriangleMesh sphere = make_uv_sphere(0.05, 20, 40);
  shapes.push_back({"sphere", sphere.vertices(), compute_vertex_normals(sphere.vertices(), sphere.faces()),
                    compute_mass_properties(sphere.vertices(), sphere.faces()).centroid});
  SyntheticObjectOptions small;
  small.target_vertices = 1500;
  for (const std::string& name : list_named_objects()) {
    const SyntheticObject o = make_named_object(name, small);
    const Eigen::MatrixXd& v = o.mesh.vertices();
    shapes.push_back({name, v, compute_vertex_normals(v, o.mesh.faces()),
                      compute_mass_properties(v, o.mesh.faces()).centroid});
  }
  return shapes;
}

}  // namespace gbc
