#pragma once

#include <Eigen/Core>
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
};

/// One mesh part's model: the fit and the superquadric that is coded.
struct PartModel {
  SuperquadricFitResult fit;  ///< fit_superquadric on the part's points (status, residual, ...)
  Superquadric coded;         ///< fit.superquadric with its sizes bounded by the points (bound_to_points)
  int points = 0;             ///< points the fit used (samples or vertices)
};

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
/// (vertex_labels); fitted (fit_superquadric with `fit`); sizes bounded (bound_to_points).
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
