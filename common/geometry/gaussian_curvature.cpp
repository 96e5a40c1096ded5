#include "geometry/gaussian_curvature.h"

#include <cmath>

#include "geometry/input_checks.h"

namespace gbc {

GaussianCurvatureResult compute_gaussian_curvature(const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                                   const VertexAdjacency& adjacency,
                                                   const FaceGeometry& geometry,
                                                   const GaussianCurvatureOptions& options) {
  geometry_detail::require(
      adjacency.num_faces == faces.rows() && geometry.areas.size() == faces.rows() &&
          geometry.corner_angles.rows() == faces.rows(),
      "compute_gaussian_curvature: faces, adjacency and face geometry disagree on #F");
  const Eigen::Index nv = adjacency.num_vertices();
  GaussianCurvatureResult r;
  Eigen::VectorXd angle_sum = Eigen::VectorXd::Zero(nv);
  r.vertex_area = Eigen::VectorXd::Zero(nv);
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const double third = geometry.areas(f) / 3.0;
    for (int c = 0; c < 3; ++c) {
      angle_sum(faces(f, c)) += geometry.corner_angles(f, c);
      r.vertex_area(faces(f, c)) += third;
    }
  }
  r.angle_deficit.resize(nv);
  r.curvature.resize(nv);
  for (Eigen::Index v = 0; v < nv; ++v) {
    double deficit = 0.0;
    const int vi = static_cast<int>(v);
    if (adjacency.faces(vi).empty()) {
      ++r.num_isolated_vertices;
    } else if (adjacency.is_boundary(vi)) {
      ++r.num_boundary_vertices;
      deficit = options.boundary == BoundaryCurvature::kTurningAngle ? M_PI - angle_sum(v) : 0.0;
    } else {
      deficit = 2.0 * M_PI - angle_sum(v);
    }
    r.angle_deficit(v) = deficit;
    // eq. 3.1: the deficit spread over the vertex's third of its triangles' area.
    r.curvature(v) = r.vertex_area(v) > 0.0 ? deficit / r.vertex_area(v) : 0.0;
    if (r.curvature(v) < 0.0) ++r.num_negative;
  }
  r.total_angle_deficit = r.angle_deficit.sum();
  return r;
}

GaussianCurvatureResult compute_gaussian_curvature(
    const Eigen::Ref<const Eigen::MatrixXd>& vertices,
    const Eigen::Ref<const Eigen::MatrixXi>& faces, const GaussianCurvatureOptions& options) {
  const FaceGeometry geometry = compute_face_geometry(vertices, faces);  // validates
  const VertexAdjacency adjacency =
      build_vertex_adjacency(faces, static_cast<int>(vertices.rows()));
  return compute_gaussian_curvature(faces, adjacency, geometry, options);
}

}  // namespace gbc
