#pragma once

#include <Eigen/Core>

#include "segmentation/mesh_segmentation.h"

namespace gbc {

struct ChenSegmentationOptions {
  int rings = 0;                        ///< k-ring neighbourhood of the features; 0: from density, ring_count_for_density(#V), then widened while the features look noisy (see noise_spread_limit)
  int max_rings = 6;                    ///< widest neighbourhood the automatic choice may reach (thesis: 6 for laser scans)
  double noise_spread_limit = 0.0;      ///< automatic rings: if > 0, widen by one ring while the robust spread (median absolute deviation) of d_s / (k r) exceeds this fraction of concaveness_threshold; 0 (default) disables it: the spread of clean thin parts (spoon, screwdriver) reads as noise and 6 rings then miss their junctions
  double concaveness_threshold = 0.02;  ///< dimensionless; concave when d_s / (k * r) exceeds it, r the one-ring radius (d_s / r ~ sine of the fold's half-angle: 0.02 ~ a 2-3 degree fold)
  double curvature_threshold = 0.05;    ///< dimensionless; hyperbolic when -K_k * (k * r)^2 exceeds it (an integrated angle deficit over the ring, radians)
  bool use_curvature = true;            ///< also mark hyperbolic vertices as boundary (Chen & Georganas: "hyperbolic or concave")
  double min_part_area_fraction = 0.02; ///< region merging: regions under this fraction of the area merge into their longest-boundary neighbour
  int threads = 0;                      ///< feature pass threads; 0 = hardware concurrency (results do not depend on it)
};

/// Ring count from mesh density when none is given (thesis 5.1.1: one ring for models up to a
/// few thousand vertices, six for 120k-180k-vertex laser scans): round(sqrt(#V / 5000)) clamped
/// to [1, 6], i.e. the ring reaches about the same geodesic radius whatever the resolution.
int ring_count_for_density(int num_vertices);

/// Watershed part segmentation of Chen & Georganas 2006 (thesis 3.5.1.4, 5.1.1):
///  1. features: Gaussian curvature K_k and signed concaveness d_s (eqs. 3.1-3.4) over the
///     k-ring (compute_ring_features);
///  2. boundary (plateau) vertices: concave (d_s / (k r) > concaveness_threshold) or hyperbolic
///     (-K_k (k r)^2 > curvature_threshold); thresholds are dimensionless so that neither the
///     unit nor the resolution changes the result;
///  3. minima detection: each connected set of the other vertices is a basin with its own label;
///  4. plateau erosion: boundary vertices join the geodesically nearest basin, from the basins
///     outward;
///  5. region merging: regions under min_part_area_fraction of the area merge into the neighbour
///     with which they share the longest boundary, until stable (merge_small_regions).
/// Every component keeps at least one part; a mesh without concavity gives one part.
///
/// @param vertices #V x 3 positions, m (any unit works: nothing depends on the scale).
/// @param faces    #F x 3 zero-based indices, counter-clockwise seen from outside (concaveness
///                 sign depends on it; load_mesh orients them).
/// @throws std::invalid_argument on malformed arrays (shapes, non-finite values, indices out of
///         range), an empty mesh, or options out of range (the message names the value).
MeshSegmentation segment_chen(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                              const Eigen::Ref<const Eigen::MatrixXi>& faces,
                              const ChenSegmentationOptions& options = {});

}  // namespace gbc
