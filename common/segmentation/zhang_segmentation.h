#pragma once

#include <Eigen/Core>

#include "segmentation/mesh_segmentation.h"

namespace gbc {

struct ZhangSegmentationOptions {
  double curvature_threshold = 0.05;    ///< dimensionless; a vertex is boundary when -K * r^2 exceeds it (K of eq. 3.1, r its one-ring radius)
  int boundary_dilation = 1;            ///< rings by which the boundary set grows before region growing: on meshes whose creases cut through triangles the hyperbolic vertices lie on both sides of the crease with gaps, and one ring closes the loop (0: Zhang 2002 as published)
  double min_part_area_fraction = 0.02; ///< region merging after growing (not in Zhang 2002; 0 disables it): regions under this area fraction merge
};

/// Part segmentation of Zhang, Paik, Koschan, Gorsich 2002 (thesis 3.5.1.3): one-ring Gaussian
/// curvature by angle deficit (eq. 3.1); vertices of strongly negative curvature are
/// boundaries (dilated by boundary_dilation rings), the rest seeds; region growing labels every connected set of seeds; each boundary
/// vertex takes the label of its nearest (Euclidean) neighbour that is a labelled seed; leftovers
/// with no such neighbour join the nearest labelled region along the mesh. Optionally small
/// regions are then merged as in segment_chen. Known to fail on dense meshes and at concave
/// corners where several creases meet (thesis 5.1.1, fig. 5.2): kept as the baseline.
///
/// @param vertices #V x 3 positions, m.
/// @param faces    #F x 3 zero-based indices.
/// @throws std::invalid_argument on malformed arrays, an empty mesh or options out of range.
MeshSegmentation segment_zhang(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                               const Eigen::Ref<const Eigen::MatrixXi>& faces,
                               const ZhangSegmentationOptions& options = {});

}  // namespace gbc
