#pragma once

#include <Eigen/Core>
#include <vector>

#include "grasp/contact.h"

namespace gbc {

/// 6-D wrench, force on top: (f_x, f_y, f_z, tau_x, tau_y, tau_z).
using Wrench = Eigen::Matrix<double, 6, 1>;
/// 6 x k matrix whose columns are wrenches.
using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Friction model and units of the primitive wrenches (thesis 4.1, eqs. 4.1-4.6).
///
/// Conventions, used everywhere in gbc/grasp:
///  - Coulomb friction, hard finger: the contact force lies in the cone of half-angle atan(mu)
///    around the INWARD normal -n (the finger pushes into the object).
///  - The cone is linearised by `edges` unit force directions on its boundary (inscribed
///    polyhedral cone, so the linearisation is conservative):
///        l_j = normalise(-n + mu (cos t_j  t1 + sin t_j  t2)),  t_j = 2 pi j / m,  j = 0..m-1,
///    where (t1, t2, n) is a right-handed frame built from n alone (tangent_frame below), so the
///    same contact always gives the same edges.
///  - Primitive wrench of edge j (eq. 4.6): w = (l; r x l) / |l| with r = p - c, p the contact
///    point and c the centre of mass (the volume centroid of the closed mesh). |l| = 1 here.
///  - Torque scale: when torque_length > 0 the torque rows are divided by it, so a wrench is
///    (l; (r x l) / L) and force and torque are both dimensionless; quality values (eq. 4.29,
///    Ferrari-Canny) then compare across objects of different sizes. torque_length = 0 keeps
///    torques in N m per N (metres).
///  - The normal wrench (the one the thesis tests for the nth finger, 5.2) is (-n; r x -n),
///    scaled the same way; -n is strictly inside the linearised cone, so it is a positive
///    combination of the edge wrenches.
struct WrenchOptions {
  double mu = 0.5;            ///< Coulomb friction coefficient (> 0); 0.5 = glass on metal (thesis 5.2)
  int edges = 3;              ///< edges m of the linearised cone (>= 3); the thesis uses 3 (prop. 16)
  double torque_length = 0.0; ///< characteristic length L, m: torques divided by L; 0: no scaling
};

/// Throws std::invalid_argument naming the field when mu <= 0 or non-finite, edges < 3, or
/// torque_length < 0 or non-finite.
void check_wrench_options(const WrenchOptions& options);

/// Right-handed orthonormal frame (t1, t2, n) from a unit normal; deterministic (t1 is n crossed
/// with the coordinate axis least aligned with n).
/// @param normal unit 3-vector.
/// @return 3 x 2 matrix [t1 t2].
Eigen::Matrix<double, 3, 2> tangent_frame(const Eigen::Vector3d& normal);

/// The m unit force directions (cone edges) of a contact, pointing into the object.
/// @param normal  outward unit normal.
/// @param options mu and edges (torque_length unused).
/// @return 3 x m matrix, column j = l_j as documented in WrenchOptions.
Eigen::Matrix3Xd friction_cone_edges(const Eigen::Vector3d& normal, const WrenchOptions& options);

/// Primitive wrenches of one contact (eq. 4.6), one column per cone edge.
/// @param contact        the contact (metres, object frame).
/// @param center_of_mass c, metres, object frame.
/// @param options        friction and torque scale.
/// @return 6 x m.
/// @throws std::invalid_argument on invalid options or a non-finite centre of mass.
WrenchMatrix contact_wrenches(const Contact& contact, const Eigen::Vector3d& center_of_mass,
                              const WrenchOptions& options);

/// Wrench of the pure normal force -n at the contact (the thesis' nth-finger wrench, 5.2).
/// Same arguments as contact_wrenches.
Wrench normal_wrench(const Contact& contact, const Eigen::Vector3d& center_of_mass,
                     const WrenchOptions& options);

/// The grasp's wrench matrix W (definition 6): contact_wrenches of every contact side by side,
/// finger-major (column i * m + j is edge j of contact i).
/// @return 6 x (n m).
WrenchMatrix grasp_wrench_matrix(const std::vector<Contact>& contacts,
                                 const Eigen::Vector3d& center_of_mass, const WrenchOptions& options);

/// Primitive wrenches of many candidate points at once (the planner precomputes these, as the
/// thesis does, "wrenches associated to each of its vertices are firstly computed").
/// @param positions      #C x 3 points, metres.
/// @param normals        #C x 3 outward normals (any positive length).
/// @param center_of_mass c, metres.
/// @param options        friction and torque scale.
/// @param edge_wrenches  out: 6 x (#C m), column i m + j = edge j of candidate i.
/// @param normal_wrenches out: 6 x #C normal wrenches.
/// @throws std::invalid_argument on mismatched shapes, non-finite values or a zero normal
///         (message names the row).
void candidate_wrenches(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                        const Eigen::Ref<const Eigen::MatrixXd>& normals,
                        const Eigen::Vector3d& center_of_mass, const WrenchOptions& options,
                        WrenchMatrix& edge_wrenches, WrenchMatrix& normal_wrenches);

/// A characteristic length for WrenchOptions::torque_length: the largest distance from the
/// centre of mass to a vertex (the radius of the enclosing ball centred at c).
/// @param vertices #V x 3, metres; @param center_of_mass c, metres.
/// @return metres (0 for an empty set).
double characteristic_length(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                             const Eigen::Vector3d& center_of_mass);

/// Numerical rank of a wrench matrix: singular values above rel_tol times the largest.
/// @param wrenches 6 x k; @param rel_tol relative threshold (e.g. 1e-9).
int wrench_rank(const Eigen::Ref<const WrenchMatrix>& wrenches, double rel_tol);

}  // namespace gbc
