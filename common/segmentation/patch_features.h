#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/face_geometry.h"
#include "geometry/gaussian_curvature.h"
#include "geometry/vertex_adjacency.h"

namespace gbc {

struct PatchFeaturesOptions {
  double sample_spacing_fraction = 1.0 / 3.0;  ///< features are evaluated at sample vertices about this fraction of `radius` apart; every vertex takes its nearest sample's (the patch barely moves over a third of its radius, and the cost no longer grows with the density squared)
  double apex_fraction = 1.0 / 3.0;   ///< the apex p of eq. 3.4 is the area-weighted centroid of the patch vertices within this fraction of `radius` (0: the sample vertex itself), so that vertex noise averages out
  double stop_coherence = 0.0;        ///< the patch stops growing (in order of distance) before the vertex that would bring |sum A n| / sum A below this: around a part thinner than the radius it stays on one side (0: never stops)
  BoundaryCurvature boundary = BoundaryCurvature::kZero;  ///< deficit rule at open-boundary vertices (kZero: a rim is no part boundary)
  int threads = 0;                    ///< worker threads; 0 = hardware concurrency (one below 20,000 vertices); results are identical for every value
};

struct PatchFeatures {
  Eigen::VectorXd curvature;      ///< #V, 1/m^2: sum of angle deficits over the patch / its cell area (Gauss-Bonnet mean of K)
  Eigen::VectorXd fit_curvature;  ///< #V, 1/m^2: Gaussian curvature 4ac - b^2 of the least-squares quadric z = a x^2 + b xy + c y^2 + d x + e y + f fitted (cell-area weights) to the patch in the frame of its average plane (Schroeder's N), at the apex; a fit over the whole patch, so vertex noise averages out where the angle deficits of a noisy mesh only telescope to a noisy rim term
  Eigen::VectorXd fit_principal_min;   ///< #V, 1/m: smaller principal curvature of the quadric (eigenvalue of its Hessian [[2a, b], [b, 2c]])
  Eigen::VectorXd fit_principal_max;   ///< #V, 1/m: larger principal curvature; fit_curvature = min * max
  Eigen::VectorXd concaveness;    ///< #V, m: d_s = (p_c - p) . N of eqs. 3.2-3.4 over the patch; > 0 concave
  Eigen::VectorXd scale;          ///< #V, m: the patch's own radius, sqrt(cell area / pi) (about the radius on a disc; smaller near rims and on tiny components)
  Eigen::VectorXd coherence;      ///< #V in [0, 1]: |sum A n| / sum A over the patch; near 0 when the patch wraps around a part thinner than the radius
  std::vector<int> sample_of;     ///< #V: the sample vertex whose patch the vertex's features come from
  int num_samples = 0;            ///< vertices the patches were evaluated at
  int stopped_samples = 0;        ///< samples whose patch stopped short of the radius (stop_coherence)
  double mean_patch_vertices = 0.0;  ///< mean vertices per sample patch
  int threads_used = 0;           ///< worker threads actually run
  double seconds = 0.0;           ///< wall time
};

/// Curvature and concaveness of Chen & Georganas 2006 (thesis 3.5.1.4, eqs. 3.1-3.4) over a
/// patch of fixed RADIUS instead of a fixed ring count, so that the neighbourhood is the same
/// piece of surface whatever the tessellation (dense scans, uniform remeshes):
///  - patch(p): the vertices within Euclidean distance `radius` of p that the mesh connects to
///    p through such vertices (the piece of the ball around p that holds p: the geodesic disc
///    wherever the surface bends less than the radius, found by a breadth-first walk without a
///    priority queue); always at least p itself;
///  - curvature: sum of angle deficits / sum of barycentric cell areas over the patch (discrete
///    Gauss-Bonnet: the mean Gaussian curvature of the patch);
///  - concaveness: N, p_c the area-weighted normal and centroid of the stars of the patch
///    vertices (eq. 3.2 over the patch, as compute_ring_features does over a ring; the same
///    StarSums records), and d_s = (p_c - p') . N (eq. 3.4) with p' the centroid of the patch
///    vertices within apex_fraction * radius (the thesis' p when the fraction is 0);
///  - fit_curvature and principal curvatures of a quadric height field fitted to the patch
///    (robust to vertex noise);
///  - coherence |sum A n| / sum A: the validity of the average plane (Schroeder 1992's plane is
///    meaningless when the normals of the patch cancel, i.e. the patch wraps a thin part).
/// Features are evaluated at samples chosen greedily (vertex order) so that every vertex lies
/// within sample_spacing_fraction * radius of one (radius: the sample's radius_of); each vertex
/// takes the features of the nearest sample whose spacing ball reached it. Cost ~ #samples x
/// patch size, i.e. linear in #V for a radius proportional to the object's size.
///
/// @param vertices   #V x 3 positions, m.
/// @param faces      #F x 3 zero-based indices, counter-clockwise seen from outside.
/// @param adjacency  build_vertex_adjacency(faces, #V).
/// @param geometry   compute_face_geometry(vertices, faces).
/// @param radius_of  #V patch radius per vertex, m, >= 0 (e.g. a fraction of the size of its
///                   component; 0 gives the one-ring star, eq. 3.2 itself).
/// @throws std::invalid_argument on sizes that disagree, a negative or non-finite radius, or
///         fractions outside (0, 1] (spacing) / [0, 1] (apex), or threads < 0.
PatchFeatures compute_patch_features(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                     const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                     const VertexAdjacency& adjacency, const FaceGeometry& geometry,
                                     const Eigen::Ref<const Eigen::VectorXd>& radius_of,
                                     const PatchFeaturesOptions& options = {});

}  // namespace gbc
