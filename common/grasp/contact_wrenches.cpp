#include "grasp/contact_wrenches.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace gbc {

void check_wrench_options(const WrenchOptions& options) {
  if (!(options.mu > 0.0) || !std::isfinite(options.mu)) {
    throw std::invalid_argument("WrenchOptions: mu must be finite and > 0, got " +
                                std::to_string(options.mu));
  }
  if (options.edges < 3) {
    throw std::invalid_argument("WrenchOptions: edges must be >= 3, got " +
                                std::to_string(options.edges));
  }
  if (!(options.torque_length >= 0.0) || !std::isfinite(options.torque_length)) {
    throw std::invalid_argument("WrenchOptions: torque_length must be finite and >= 0, got " +
                                std::to_string(options.torque_length));
  }
}

Eigen::Matrix<double, 3, 2> tangent_frame(const Eigen::Vector3d& normal) {
  Eigen::Index axis = 0;
  normal.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d t1 = normal.cross(Eigen::Vector3d::Unit(axis)).normalized();
  Eigen::Matrix<double, 3, 2> frame;
  frame.col(0) = t1;
  frame.col(1) = normal.cross(t1);
  return frame;
}

Eigen::Matrix3Xd friction_cone_edges(const Eigen::Vector3d& normal, const WrenchOptions& options) {
  check_wrench_options(options);
  const Eigen::Matrix<double, 3, 2> t = tangent_frame(normal);
  const double scale = 1.0 / std::sqrt(1.0 + options.mu * options.mu);
  Eigen::Matrix3Xd edges(3, options.edges);
  for (int j = 0; j < options.edges; ++j) {
    const double theta = 2.0 * M_PI * j / options.edges;
    edges.col(j) =
        scale * (-normal + options.mu * (std::cos(theta) * t.col(0) + std::sin(theta) * t.col(1)));
  }
  return edges;
}

namespace {

Wrench make_wrench(const Eigen::Vector3d& force, const Eigen::Vector3d& r, double torque_factor) {
  Wrench w;
  w.head<3>() = force;
  w.tail<3>() = torque_factor * r.cross(force);
  return w;
}

double torque_factor(const WrenchOptions& options) {
  return options.torque_length > 0.0 ? 1.0 / options.torque_length : 1.0;
}

void check_center(const Eigen::Vector3d& c) {
  if (!c.allFinite()) throw std::invalid_argument("center_of_mass is not finite");
}

}  // namespace

WrenchMatrix contact_wrenches(const Contact& contact, const Eigen::Vector3d& center_of_mass,
                              const WrenchOptions& options) {
  check_center(center_of_mass);
  const Eigen::Matrix3Xd edges = friction_cone_edges(contact.normal(), options);
  const Eigen::Vector3d r = contact.position() - center_of_mass;
  const double k = torque_factor(options);
  WrenchMatrix w(6, options.edges);
  for (int j = 0; j < options.edges; ++j) w.col(j) = make_wrench(edges.col(j), r, k);
  return w;
}

Wrench normal_wrench(const Contact& contact, const Eigen::Vector3d& center_of_mass,
                     const WrenchOptions& options) {
  check_wrench_options(options);
  check_center(center_of_mass);
  return make_wrench(-contact.normal(), contact.position() - center_of_mass, torque_factor(options));
}

WrenchMatrix grasp_wrench_matrix(const std::vector<Contact>& contacts,
                                 const Eigen::Vector3d& center_of_mass, const WrenchOptions& options) {
  check_wrench_options(options);
  const int m = options.edges;
  WrenchMatrix w(6, static_cast<Eigen::Index>(contacts.size()) * m);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    w.middleCols(static_cast<Eigen::Index>(i) * m, m) =
        contact_wrenches(contacts[i], center_of_mass, options);
  }
  return w;
}

void candidate_wrenches(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                        const Eigen::Ref<const Eigen::MatrixXd>& normals,
                        const Eigen::Vector3d& center_of_mass, const WrenchOptions& options,
                        WrenchMatrix& edge_wrenches, WrenchMatrix& normal_wrenches) {
  check_wrench_options(options);
  check_center(center_of_mass);
  if (positions.cols() != 3 || normals.cols() != 3 || positions.rows() != normals.rows()) {
    std::ostringstream os;
    os << "candidate_wrenches: positions (" << positions.rows() << " x " << positions.cols()
       << ") and normals (" << normals.rows() << " x " << normals.cols()
       << ") must both be #C x 3";
    throw std::invalid_argument(os.str());
  }
  const Eigen::Index count = positions.rows();
  const int m = options.edges;
  edge_wrenches.resize(6, count * m);
  normal_wrenches.resize(6, count);
  for (Eigen::Index i = 0; i < count; ++i) {
    Eigen::Vector3d n = normals.row(i).transpose();
    const Eigen::Vector3d p = positions.row(i).transpose();
    if (!p.allFinite() || !n.allFinite() || n.norm() < 1e-12) {
      throw std::invalid_argument("candidate_wrenches: candidate " + std::to_string(i) +
                                  " has a non-finite position or a zero or non-finite normal");
    }
    const Contact contact(p, n);
    edge_wrenches.middleCols(i * m, m) = contact_wrenches(contact, center_of_mass, options);
    normal_wrenches.col(i) = normal_wrench(contact, center_of_mass, options);
  }
}

double characteristic_length(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                             const Eigen::Vector3d& center_of_mass) {
  if (vertices.rows() == 0) return 0.0;
  return (vertices.rowwise() - center_of_mass.transpose()).rowwise().norm().maxCoeff();
}

int wrench_rank(const Eigen::Ref<const WrenchMatrix>& wrenches, double rel_tol) {
  if (wrenches.cols() == 0) return 0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(wrenches);
  const Eigen::VectorXd& s = svd.singularValues();
  if (!(s(0) > 0.0)) return 0;
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (s(i) > rel_tol * s(0)) ++rank;
  }
  return rank;
}

}  // namespace gbc
