#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "superquadric/fit_superquadric.h"

namespace gbc {

/// How one mesh part becomes the superquadric the classifier codes (thesis 3.6.1, fig. 3.18:
/// part -> superquadric -> code).
struct PartModelOptions {
  /// Points drawn uniformly in area on the part's triangles for the fit; <= 0: fit the part's
  /// vertices instead. CAD meshes (the workshop tools) have long thin triangles whose vertices
  /// sit only at the ends and edges of a part: a screwdriver shaft is two rings of vertices,
  /// a file blade a dozen points on its outline, and a fit to them extrapolates freely.
  int surface_samples = 1500;
  std::uint32_t seed = 1;  ///< sample seed (per part it is mixed with the part index)
  /// The coded size a_i is at most this times the half-range of the fitted points along the
  /// superquadric's canonical axis i (see bound_to_points); <= 0: sizes as fitted.
  double size_bound = 1.1;
  /// A fitted a3 beyond this times the points' half-range along z is a part cut open at both
  /// ends (a stem between foot and bowl): its end profile e1 is not seen and is coded as the
  /// flat cut it is, e1 = 0.1 (see bound_to_points); <= 0: e1 as fitted.
  double open_end_factor = 2.0;
  /// A part whose both z ends are cuts where it meets other parts (find_cut_ends: a stem
  /// between bowl and foot, a bolster, a handle joined to a body at both ends) is coded with
  /// flat ends, e1 = 0.1: its points never show how it would close. A rigid fit (ellipsoid or
  /// cuboid, whose z the fitter may lay across it) cut at both ends of x or y is first turned
  /// so that this axis is z. false: e1 and frame as fitted.
  bool flat_when_cut_at_both_ends = true;
};

/// Which ends of a part's superquadric are cuts: where the segmentation separated it from
/// another part across its whole cross-section. Per canonical axis (0: x, 1: y, 2: z).
struct CutEnds {
  std::array<bool, 3> plus{};   ///< the + end of that axis is a cut
  std::array<bool, 3> minus{};  ///< the - end of that axis is a cut
  /// Both ends of `axis` are cuts (a stem between bowl and foot along it).
  bool both(int axis) const { return plus.at(static_cast<size_t>(axis)) && minus.at(static_cast<size_t>(axis)); }
};

/// One mesh part's model: the fit and the superquadric that is coded.
struct PartModel {
  SuperquadricFitResult fit;  ///< fit_superquadric on the part's points (status, residual, ...)
  Superquadric coded;         ///< fit.superquadric with its sizes bounded by the points (bound_to_points)
  int points = 0;             ///< points the fit used (samples or vertices)
  CutEnds cut_ends;           ///< which ends of `coded` are cuts (find_cut_ends on its border loops with other parts)
};

/// The ends of `superquadric` (a part's model) at which it was cut from the rest of the object.
/// Coordinates are canonical (Superquadric::world_to_canonical), taken from the middle of the
/// part's `points` over their half-range per axis (a fit of an open tube may be centred anywhere
/// along it). Each border loop (the part's vertices shared with another part's faces, one
/// connected run each) cuts the + end of axis i when its centroid lies beyond 0.5 on it and its
/// points go around that axis, no angular gap between them (in the plane of the other two axes)
/// above 120 degrees: a ring across the part, as at a stem's ends, not a patch on its side, as
/// where a handle joins a body or a bail a bucket's rim. Likewise the - end.
/// @param points n x 3 world points of the part (those it was fitted to), m.
/// @param loops world points of each border loop (n_k x 3, m; loops with < 3 points are ignored).
/// @return no cut when points is not n x 3 or spans no volume.
CutEnds find_cut_ends(const Superquadric& superquadric, const Eigen::Ref<const Eigen::MatrixXd>& points,
                      const std::vector<Eigen::MatrixXd>& loops);

/// Points spread uniformly in area over triangles: each of `count` points picks a triangle with
/// probability proportional to its area, then a uniform point in it (deterministic in seed).
/// @param vertices #V x 3, m.  @param faces #F x 3.  @param face_ids the triangles to use.
/// @return count x 3 points, m (0 rows when the triangles have no area or count <= 0).
/// @throws std::invalid_argument if a face id or a vertex index is out of range.
Eigen::MatrixXd sample_triangles(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                 const Eigen::Ref<const Eigen::MatrixXi>& faces, const std::vector<int>& face_ids,
                                 int count, std::uint32_t seed);

/// The superquadric with every size a_i bounded by size_bound x the half-range of the points'
/// canonical coordinate i (Superquadric::world_to_canonical undoes pose, bending and tapering,
/// in which the surface spans [-a_i, a_i]). A least-squares fit only sees the surface where
/// there are points: a flat cap or a thin shaft is matched as well by a superquadric ten times
/// larger whose surface passes through the same points, and its size is not the part's. The
/// bound codes the extent the part shows; fits whose sizes the points span are unchanged.
/// With open_end_factor > 0, a fitted a3 beyond open_end_factor x the points' half-range along
/// z also sets e1 = 0.1: the fit closes the part far outside its points, so its e1 (how the
/// surface closes towards +-a3) is unconstrained - an open tube is fitted as well with e1 0.1 as
/// with 1.9 - and the part ends where the segmentation cut it, flat.
/// @param points n x 3 world points (n >= 1), m.  @param size_bound > 0.
/// @throws std::invalid_argument if points is empty or not n x 3, or size_bound <= 0.
Superquadric bound_to_points(const Superquadric& superquadric, const Eigen::Ref<const Eigen::MatrixXd>& points,
                             double size_bound, double open_end_factor = 0.0);

/// The models of every part of a labelled mesh: part p is the faces whose label is p, sampled
/// (options.surface_samples) or, with samples <= 0 or a part without faces, its vertices
/// (vertex_labels); fitted (fit_superquadric with `fit`); sizes bounded (bound_to_points); its
/// cut ends found on the vertices its faces share with other parts' faces (find_cut_ends), and
/// with options.flat_when_cut_at_both_ends a part cut at both ends coded with e1 = 0.1.
/// @param vertices #V x 3, m.  @param faces #F x 3.
/// @param vertex_labels #V, @param face_labels #F labels in [0, parts).  @param parts >= 1.
/// @return one model per part; a part with too few points has that fit status and codes the
///         fitter's fallback model.
/// @throws std::invalid_argument on size mismatches or labels out of range.
std::vector<PartModel> model_mesh_parts(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                        const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                        const Eigen::Ref<const Eigen::VectorXi>& vertex_labels,
                                        const Eigen::Ref<const Eigen::VectorXi>& face_labels, int parts,
                                        const PartModelOptions& options = {},
                                        const SuperquadricFitOptions& fit = {});

}  // namespace gbc
