#include "geometry/star_sums.h"

#include <cmath>
#include <cstddef>

namespace gbc {

double StarSums::coherence() const {
  return star_area > 0.0 ? std::sqrt(nx * nx + ny * ny + nz * nz) / star_area : 0.0;
}

double StarSums::concaveness(const Eigen::Vector3d& apex, Eigen::Vector3d* normal) const {
  const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (!(star_area > 0.0 && length > 0.0)) {
    if (normal != nullptr) normal->setZero();
    return 0.0;
  }
  const double inv = 1.0 / length, inv_area = 1.0 / star_area;
  const Eigen::Vector3d n(nx * inv, ny * inv, nz * inv);
  if (normal != nullptr) *normal = n;
  return (cx * inv_area - apex.x()) * n.x() + (cy * inv_area - apex.y()) * n.y() +
         (cz * inv_area - apex.z()) * n.z();
}

std::vector<StarSums> compute_star_sums(const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                        const VertexAdjacency& adjacency, const FaceGeometry& geometry,
                                        BoundaryCurvature boundary) {
  GaussianCurvatureOptions curvature_options;
  curvature_options.boundary = boundary;
  const GaussianCurvatureResult one_ring = compute_gaussian_curvature(faces, adjacency, geometry, curvature_options);
  const int n = adjacency.num_vertices();
  std::vector<StarSums> sums(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    StarSums& t = sums[static_cast<std::size_t>(v)];
    t.deficit = one_ring.angle_deficit(v);
    t.cell_area = one_ring.vertex_area(v);
    for (int f : adjacency.faces(v)) {
      const double a = geometry.areas(f);
      t.star_area += a;
      t.nx += a * geometry.normals(f, 0);
      t.ny += a * geometry.normals(f, 1);
      t.nz += a * geometry.normals(f, 2);
      t.cx += a * geometry.centroids(f, 0);
      t.cy += a * geometry.centroids(f, 1);
      t.cz += a * geometry.centroids(f, 2);
    }
  }
  return sums;
}

}  // namespace gbc
