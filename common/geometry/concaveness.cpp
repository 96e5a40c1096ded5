#include "geometry/concaveness.h"

#include "geometry/input_checks.h"
#include "geometry/mean_edge_length.h"

namespace gbc {

ConcavenessResult compute_concaveness(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                      const VertexAdjacency& adjacency,
                                      const FaceGeometry& geometry) {
  geometry_detail::require(
      vertices.rows() == adjacency.num_vertices() && geometry.areas.size() == adjacency.num_faces,
      "compute_concaveness: vertices, adjacency and face geometry disagree on #V or #F");
  const int nv = adjacency.num_vertices();
  ConcavenessResult r;
  r.signed_distance = Eigen::VectorXd::Zero(nv);
  r.plane_normals = Eigen::MatrixXd::Zero(nv, 3);
  r.plane_centres = vertices;
  for (int v = 0; v < nv; ++v) {
    double area = 0.0;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int f : adjacency.faces(v)) {
      const double a = geometry.areas(f);
      area += a;
      normal += a * geometry.normals.row(f).transpose();
      centre += a * geometry.centroids.row(f).transpose();
    }
    const double length = normal.norm();
    if (!(area > 0.0) || !(length > 0.0)) {
      ++r.num_undefined;
      continue;
    }
    normal /= length;  // eq. 3.2, then unit length so that eq. 3.3 is a distance
    centre /= area;    // eq. 3.2
    const double ds = (centre - vertices.row(v).transpose()).dot(normal);  // eq. 3.4
    r.signed_distance(v) = ds;
    r.plane_normals.row(v) = normal.transpose();
    r.plane_centres.row(v) = centre.transpose();
    if (ds > 0.0) ++r.num_concave;
  }
  r.mean_edge_length = mean_edge_length(vertices, adjacency);
  r.scaled = r.mean_edge_length > 0.0 ? Eigen::VectorXd(r.signed_distance / r.mean_edge_length)
                                      : Eigen::VectorXd::Zero(nv);
  return r;
}

ConcavenessResult compute_concaveness(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                      const Eigen::Ref<const Eigen::MatrixXi>& faces) {
  const FaceGeometry geometry = compute_face_geometry(vertices, faces);  // validates
  const VertexAdjacency adjacency =
      build_vertex_adjacency(faces, static_cast<int>(vertices.rows()));
  return compute_concaveness(vertices, adjacency, geometry);
}

}  // namespace gbc
