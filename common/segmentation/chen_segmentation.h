#pragma once

#include <Eigen/Core>

#include "segmentation/mesh_segmentation.h"

namespace gbc {

/// How segment_chen chooses the neighbourhood its features are summed over (rings > 0 overrides).
enum class ChenNeighbourhood {
  /// Per mesh, from its own statistics (see segment_chen): a noisy mesh is smoothed and takes
  /// the radius patch; otherwise an adaptive tessellation (edge lengths spread over more than
  /// adaptive_edge_spread) takes the rings from density and a uniform one the radius patch.
  kAuto,
  /// k = ring_count_for_density(#V) rings (the thesis' rule), narrowed while the boundary
  /// covers more than max_boundary_fraction of the surface.
  kRingsFromDensity,
  /// a geodesic disc of radius patch_radius_fraction * sqrt(component area), kept on one side of
  /// thin parts (patch_stop_coherence; compute_patch_features); a noisy mesh is smoothed first.
  kRadiusPatch,
};

struct ChenSegmentationOptions {
  ChenNeighbourhood neighbourhood = ChenNeighbourhood::kAuto;  ///< neighbourhood rule when rings == 0
  int rings = 0;                        ///< fixed k-ring neighbourhood when > 0 (the thesis' form, no smoothing); 0: by `neighbourhood`
  double adaptive_edge_spread = 6.0;    ///< kAuto: a tessellation whose 90th / 10th percentile edge lengths differ by more than this factor is adaptive (CAD exports, decimated scans: vertices crowd where the surface bends, so the k-ring follows the features); a uniform one (about 2) has a k-ring sized by the sampling density alone
  int max_rings = 6;                    ///< widest neighbourhood the density rule may reach (thesis: 6 for laser scans)
  double max_boundary_fraction = 0.5;   ///< rings from density: one ring fewer while boundary vertices cover more than this fraction of the area (plateaus are bands between parts, not most of the surface)
  double patch_radius_fraction = 0.1;   ///< radius patch: a geodesic disc of radius at most this fraction of sqrt(area of the vertex's component) (scale- and density-free)
  double min_patch_radius_fraction = 0.03; ///< radius patch: narrowest radius fraction the leak rule below may reach; >= patch_radius_fraction: never narrowed
  double patch_narrowing = 0.7;         ///< radius patch: when the boundary covers at least leaking_boundary_fraction of the area yet every component ends as one part (the band leaks: a handle or blade thinner than the patch joins its neighbour through a gap), the features are taken again at this factor of the radius, while it stays at or above min_patch_radius_fraction, (0, 1)
  double leaking_boundary_fraction = 0.05; ///< radius patch: the boundary area fraction above which one part per component counts as a leaking band, not a one-part object (a smooth object has none), [0, 1]
  double patch_stop_coherence = 0.6;    ///< radius patch: the disc stops growing (nearest vertices first) before |sum A n| / sum A would fall below this, so around a part thinner than the radius it keeps to one side and its average plane stays meaningful (a cylinder patch reaching +-1.5 rad around: sin(t) / t = 0.66); the local scale of thin handles, stems and shafts
  double noise_roughness_ratio = 0.5;   ///< kAuto and radius patch: the mesh is noisy when 5 Taubin steps leave less than this fraction of its one-ring roughness (median |d_s| / r) and that roughness exceeds half the concaveness threshold: geometry keeps its roughness under smoothing (0.73-3.1 on the clean synthetic, Princeton and workshop meshes rough enough to count), vertex noise loses it (0.26-0.40 at 0.5 % noise)
  int denoise_iterations = 20;          ///< a noisy mesh is Taubin-smoothed (taubin_smooth) this many times before its features; 0: never (nor detected)
  double saddle_balance = 0.5;          ///< noisy mesh: a saddle also needs its weaker fitted principal curvature times the patch radius above this times sqrt(curvature_threshold) (noise on a thin tube reads as a saddle of large |K|: one curvature is the tube's, the other noise)
  double concaveness_threshold = 0.02;  ///< dimensionless; concave when d_s / scale exceeds it, scale = k r (rings, r the one-ring radius) or the patch radius (d_s / scale ~ sine of the fold's half-angle: 0.02 ~ a 2-3 degree fold)
  double curvature_threshold = 0.05;    ///< dimensionless; hyperbolic when -K * scale^2 exceeds it (an integrated angle deficit, radians); on the radius patch the quadric fit must agree that K < 0
  bool use_curvature = true;            ///< also mark hyperbolic vertices as boundary (Chen & Georganas: "hyperbolic or concave")
  double min_part_area_fraction = 0.02; ///< region merging: regions under this fraction of the area merge into their longest-boundary neighbour
  int threads = 0;                      ///< feature pass threads; 0 = hardware concurrency (results do not depend on it)
};

/// Ring count from mesh density when none is given (thesis 5.1.1: one ring for models up to a
/// few thousand vertices, six for 120k-180k-vertex laser scans): round(sqrt(#V / 5000)) clamped
/// to [1, 6], i.e. the ring reaches about the same geodesic radius whatever the resolution.
int ring_count_for_density(int num_vertices);

/// Watershed part segmentation of Chen & Georganas 2006 (thesis 3.5.1.4, 5.1.1):
///  1. neighbourhood (kAuto), from the mesh's own statistics:
///     - noisy (5 Taubin steps take away more than half of the one-ring roughness, which must
///       exceed half the concaveness threshold): the mesh is Taubin-smoothed
///       (denoise_iterations) and the features are taken on the smoothed copy over the radius
///       patch, saddles needing both fitted principal curvatures (saddle_balance);
///     - else adaptive tessellation (edge_length_spread > adaptive_edge_spread; the workshop
///       tools' CAD meshes: 13-139): k rings from density, narrowed while the boundary covers
///       more than max_boundary_fraction (the CAD hammer, 3 -> 2 rings). The tessellator put the
///       vertices where the surface bends, so the k-ring follows the features at their own
///       scale; a radius patch would span a wrench's ribs and grooves and cut them into parts;
///     - else (uniform: synthetic objects, the Princeton meshes, scans: 1.5-3): the radius patch,
///       a geodesic disc of patch_radius_fraction * sqrt(component area) that stops growing
///       before its normals cancel (patch_stop_coherence), so it keeps to one side of a handle
///       or stem thinner than the radius. Rings there would shrink with the sampling density
///       and miss smooth junctions (the Princeton cup: one part at one ring). When that gives one
///       part per component although the boundary covers leaking_boundary_fraction of the
///       surface, the band leaked around a part thinner than the patch (a mug handle, a knife
///       blade): the radius is narrowed by patch_narrowing, down to min_patch_radius_fraction,
///       until a part separates;
///  2. features: Gaussian curvature K and signed concaveness d_s (eqs. 3.1-3.4) summed over the
///     neighbourhood (compute_ring_features / compute_patch_features);
///  3. boundary (plateau) vertices: concave (d_s / scale > concaveness_threshold) or hyperbolic
///     (-K scale^2 > curvature_threshold; on the patch the quadric fit's K < 0 too); scale = k r
///     with rings, the patch's own radius otherwise: thresholds are dimensionless so that
///     neither the unit nor the resolution changes the result;
///  4. minima detection: each connected set of the other vertices is a basin with its own label;
///  5. plateau erosion: boundary vertices join the geodesically nearest basin, from the basins
///     outward;
///  6. region merging: regions under min_part_area_fraction of the area merge into the neighbour
///     with which they share the longest boundary, until stable (merge_small_regions).
/// Every component keeps at least one part; a mesh without concavity gives one part.
/// rings > 0 or kRingsFromDensity skip the noise test and use the rings as the thesis does.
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
