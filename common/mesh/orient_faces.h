#pragma once

#include <Eigen/Core>

namespace gbc {

/// Options of orient_faces.
struct OrientFacesOptions {
  bool outward = true;         ///< flip patches so closed ones enclose positive volume (cavities negative)
  bool detect_cavities = true; ///< closed patches nested inside an odd number of others face inward
  long long max_cavity_work = 200'000'000;  ///< cap on point-triangle solid-angle evaluations for cavity detection
};

/// Faces with consistent winding, and what it took.
struct OrientFacesResult {
  Eigen::MatrixXi faces;        ///< #F x 3, rows of the input with some windings reversed
  int flipped_faces = 0;        ///< faces whose winding was reversed
  int patches = 0;              ///< sets of faces connected through manifold (two-face) edges
  int closed_patches = 0;       ///< patches with no boundary or non-manifold edge
  int cavity_patches = 0;       ///< closed patches found inside another and wound inward
  int conflicting_edges = 0;    ///< manifold edges left inconsistent (non-orientable surface, e.g. Moebius)
  bool cavity_detection_skipped = false;  ///< true when max_cavity_work would have been exceeded
};

/// Makes the winding of each patch consistent by breadth-first search over faces sharing a
/// manifold edge (the seed, the lowest face id of the patch, keeps its winding), then turns
/// each patch outward: a closed patch is flipped when its signed volume is negative, an open
/// one when its signed volume about its vertex mean is negative (a heuristic that orients
/// nearly-closed scans outward). With `detect_cavities`, a closed patch inside an odd number
/// of other closed patches (by generalised winding number) is wound inward instead, so that
/// the total signed volume of a hollow solid is right.
///
/// @param vertices #V x 3 positions (any unit).
/// @param faces    #F x 3 zero-based indices.
/// @throws std::invalid_argument if an index is outside [0, #V) or a shape is wrong.
OrientFacesResult orient_faces(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                               const Eigen::Ref<const Eigen::MatrixXi>& faces,
                               const OrientFacesOptions& options = {});

}  // namespace gbc
