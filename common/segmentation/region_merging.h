#pragma once

#include <Eigen/Core>

#include "geometry/vertex_adjacency.h"

namespace gbc {

struct RegionMergingOptions {
  double min_area_fraction = 0.02;  ///< a region below this fraction of the mesh area merges (Chen & Georganas' size rule; 2 %: slivers of creases are not parts)
};

struct RegionMergingResult {
  int regions_before = 0;  ///< distinct region ids given
  int regions_after = 0;   ///< distinct region ids left
  int merges = 0;          ///< merges performed
};

/// Watershed region merging of Chen & Georganas 2006: repeatedly, the smallest region whose area
/// is below `min_area_fraction` of the mesh area merges into the adjacent region with which it
/// shares the longest boundary, until no small region has a neighbour. A region alone on its
/// component never merges (so every component keeps at least one part).
///
/// Boundary length between regions A and B: inside every face whose corners carry different
/// labels, the cut runs through the midpoints of its cut edges (and through the centroid when
/// all three differ); each cut segment adds its length to the pair it separates.
///
/// @param vertices     #V x 3 positions, m.
/// @param faces        #F x 3 zero-based indices.
/// @param vertex_area  #V barycentric cell areas, m^2 (e.g. GaussianCurvatureResult::vertex_area).
/// @param labels       #V region ids >= 0, rewritten in place (merged regions take the id of the
///                     region they join; ids are not compacted).
/// @throws std::invalid_argument on wrong sizes, a negative label or a fraction outside [0, 1).
RegionMergingResult merge_small_regions(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                        const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                        const Eigen::Ref<const Eigen::VectorXd>& vertex_area,
                                        Eigen::Ref<Eigen::VectorXi> labels,
                                        const RegionMergingOptions& options = {});

}  // namespace gbc
