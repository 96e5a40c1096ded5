#pragma once

#include <Eigen/Core>

#include "segmentation/mesh_segmentation.h"

namespace gbc {

/// How segment_chen chooses the neighbourhood its features are summed over (rings > 0 overrides).
enum class ChenNeighbourhood {
  /// k = ring_count_for_density(#V) rings (the thesis' rule), narrowed while the boundary
  /// covers more than max_boundary_fraction of the surface.
  kRingsFromDensity,
  /// a geodesic disc of radius patch_radius_fraction * sqrt(component area) (compute_patch_features).
  kRadiusPatch,
};

struct ChenSegmentationOptions {
  ChenNeighbourhood neighbourhood = ChenNeighbourhood::kRingsFromDensity;  ///< neighbourhood rule when rings == 0
  double patch_radius_fraction = 0.05;  ///< kRadiusPatch: a geodesic disc of radius this fraction of sqrt(area of the vertex's component) (scale- and density-free; see compute_patch_features)
  double min_coherence = 0.3;           ///< patch neighbourhood: concaveness is void where |sum A n| / sum A over the patch is below this (the patch wraps a part thinner than the radius and its average plane means nothing: on a cylinder sin(t) / t = 0.3 at t = 2.5 rad, the patch reaching most of the way round; vertex noise alone brings a flat patch to about 0.5)
  double saddle_balance = 1.0;          ///< quadric-fit curvature: a saddle also needs its weaker principal curvature times the scale above this times sqrt(curvature_threshold) (1: both principal curvatures at least those of the balanced saddle at the threshold, so a bent thin handle whose axial curvature is noise is no saddle; 0: the product alone)
  bool curvature_from_fit = false;      ///< patch neighbourhood: hyperbolic by the quadric fit's K (robust to vertex noise) instead of the angle-deficit sum (eq. 3.1 over the patch)
  int rings = 0;                        ///< fixed k-ring neighbourhood when > 0 (the thesis' form); 0: by `neighbourhood`
  double max_boundary_fraction = 0.5;   ///< kRingsFromDensity: while boundary vertices cover more than this fraction of the area, one ring fewer (plateaus are bands between parts, not most of the surface)
  bool noise_fallback = true;           ///< kRingsFromDensity: if the boundary still covers more than max_boundary_fraction at one ring, try the radius patch with curvature_from_fit and keep it if its boundary is much thinner (fallback_max_boundary_ratio)
  double fallback_max_boundary_ratio = 2.0 / 3.0;  ///< noise_fallback: the patch is kept only if its boundary area is below this fraction of the one-ring's (it must clear at least a third of the plateau: noise vanishes from it, sharp creases do not)
  int max_rings = 6;                    ///< widest neighbourhood the automatic choice may reach (thesis: 6 for laser scans)
  double noise_spread_limit = 0.0;      ///< kRingsFromDensity: if > 0, widen by one ring while the robust spread (median absolute deviation) of d_s / (k r) exceeds this fraction of concaveness_threshold; 0 (default) disables it: the spread of clean thin parts (spoon, screwdriver) reads as noise and 6 rings then miss their junctions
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
///     k-ring (compute_ring_features), k from the density rule, then
///     - fewer rings while the boundary covers more than max_boundary_fraction of the area
///       (a CAD mesh whose vertices crowd in fans: the workshop hammer, 3 -> 2 rings);
///     - if it still does at one ring (vertex noise), the geodesic radius patch of
///       patch_radius_fraction * sqrt(component area) with quadric-fit curvature
///       (compute_patch_features), kept if its boundary is thinner (noise_fallback);
///     or, with neighbourhood = kRadiusPatch, the radius patch from the start (smooth dense
///     meshes such as the Princeton benchmark's);
///  2. boundary (plateau) vertices: concave (d_s / (k r) > concaveness_threshold) or hyperbolic
///     (-K_k (k r)^2 > curvature_threshold), k r replaced by the patch's own radius with the
///     radius patch; thresholds are dimensionless so that neither the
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
