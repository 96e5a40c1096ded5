#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/face_geometry.h"
#include "geometry/gaussian_curvature.h"
#include "geometry/vertex_adjacency.h"

namespace gbc {

/// What one vertex contributes to a neighbourhood sum of Chen & Georganas' features (thesis
/// eqs. 3.1-3.4): a neighbourhood's features are sums of these records over its vertices, so a
/// pass over neighbourhoods (k-rings, radius patches) only adds nine numbers per vertex.
struct StarSums {
  double deficit = 0.0;    ///< radians: angle deficit (eq. 3.1 numerator / 3)
  double cell_area = 0.0;  ///< m^2: sum(A_i) / 3 over the star (eq. 3.1 denominator / 3)
  double star_area = 0.0;  ///< m^2: sum(A_i) over the star (eq. 3.2 denominator)
  double nx = 0.0, ny = 0.0, nz = 0.0;  ///< m^2: sum(A_i n_i) over the star (eq. 3.2)
  double cx = 0.0, cy = 0.0, cz = 0.0;  ///< m^3: sum(A_i c_i) over the star (eq. 3.2)

  /// Adds another record (a neighbourhood is the sum of its vertices' records).
  void add(const StarSums& o) {
    deficit += o.deficit;
    cell_area += o.cell_area;
    star_area += o.star_area;
    nx += o.nx;
    ny += o.ny;
    nz += o.nz;
    cx += o.cx;
    cy += o.cy;
    cz += o.cz;
  }

  /// 1/m^2: sum of deficits / sum of cell areas, the mean Gaussian curvature of the union of
  /// the cells (discrete Gauss-Bonnet; eq. 3.1 for one vertex); 0 without area.
  double curvature() const { return cell_area > 0.0 ? deficit / cell_area : 0.0; }

  /// |sum A n| / sum A in [0, 1]: how well the average plane of eq. 3.2 is defined (1 on a
  /// flat piece, near 0 when the normals cancel, e.g. around a part thinner than the piece).
  double coherence() const;

  /// m: signed distance d_s = (p_c - apex) . N of eqs. 3.2-3.4 (> 0 concave) with N the
  /// normalised area-weighted normal and p_c the area-weighted centroid of the summed stars;
  /// 0 where N is undefined. `normal` (optional) receives N, or zero.
  double concaveness(const Eigen::Vector3d& apex, Eigen::Vector3d* normal = nullptr) const;
};

/// The record of every vertex: its angle deficit (boundary vertices by `boundary`), its cell
/// area and the area-weighted normal and centroid sums over its star.
/// @param faces      #F x 3 zero-based indices, counter-clockwise seen from outside.
/// @param adjacency  build_vertex_adjacency(faces, #V).
/// @param geometry   compute_face_geometry(vertices, faces).
/// @throws std::logic_error if the three disagree on #V or #F.
std::vector<StarSums> compute_star_sums(const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                        const VertexAdjacency& adjacency, const FaceGeometry& geometry,
                                        BoundaryCurvature boundary);

}  // namespace gbc
