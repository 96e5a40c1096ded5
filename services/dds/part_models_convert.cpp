#include "dds/part_models_convert.h"

#include <Eigen/Geometry>
#include <cmath>

#include "superquadric/superquadric_shape.h"

namespace gbc::dds {

Eigen::Vector3d euler_zyz(const Eigen::Matrix3d& R) {
  const double theta = std::acos(std::clamp(R(2, 2), -1.0, 1.0));
  const double s = std::sin(theta);
  if (s > 1e-9) return {std::atan2(R(1, 2), R(0, 2)), theta, std::atan2(R(2, 1), -R(2, 0))};
  if (R(2, 2) > 0) return {std::atan2(R(1, 0), R(0, 0)), 0.0, 0.0};  // Rz(phi + psi)
  return {std::atan2(-R(1, 0), -R(0, 0)), M_PI, 0.0};                // Rz(phi) Ry(pi)
}

Eigen::Matrix3d rotation_from_euler_zyz(double phi, double theta, double psi) {
  return (Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

namespace {

gbc::msg::ShapeClass shape_class(SuperquadricShape shape) {
  switch (shape) {
    case SuperquadricShape::kCuboid: return gbc::msg::SHAPE_CUBOID;
    case SuperquadricShape::kEllipsoid: return gbc::msg::SHAPE_ELLIPSOID;
    case SuperquadricShape::kCylinder: return gbc::msg::SHAPE_CYLINDER;
    case SuperquadricShape::kTaperedCuboid: return gbc::msg::SHAPE_TAPERED_CUBOID;
    case SuperquadricShape::kTaperedCylinder: return gbc::msg::SHAPE_TAPERED_CYLINDER;
    case SuperquadricShape::kBentCuboid: return gbc::msg::SHAPE_BENT_CUBOID;
    case SuperquadricShape::kBentCylinder: return gbc::msg::SHAPE_BENT_CYLINDER;
  }
  return gbc::msg::SHAPE_UNCLASSIFIED;
}

}  // namespace

gbc::msg::PartModel to_part_model(const SuperquadricFitResult& fit, int part_id) {
  const Superquadric& q = fit.superquadric;
  gbc::msg::SuperquadricParameters p;
  p.a1(q.size()(0));
  p.a2(q.size()(1));
  p.a3(q.size()(2));
  p.e1(q.e1());
  p.e2(q.e2());
  p.kx(q.kx());
  p.ky(q.ky());
  p.k(q.k());
  p.alpha(q.alpha());
  p.px(q.translation()(0));
  p.py(q.translation()(1));
  p.pz(q.translation()(2));
  const Eigen::Vector3d e = euler_zyz(q.rotation());
  p.phi(e(0));
  p.theta(e(1));
  p.psi(e(2));
  gbc::msg::PartModel m;
  m.part_id(static_cast<uint16_t>(part_id));
  m.parameters(p);
  m.shape(fit.status == SuperquadricFitStatus::kOk ? shape_class(fit.shape) : gbc::msg::SHAPE_UNCLASSIFIED);
  m.fit_status(to_string(fit.status));
  m.residual(fit.residual);
  m.converged(fit.converged);
  m.iterations(static_cast<uint32_t>(fit.iterations));
  m.point_count(static_cast<uint32_t>(fit.points));
  return m;
}

Superquadric superquadric_from(const gbc::msg::SuperquadricParameters& p) {
  SuperquadricParameters q;
  q.size = {p.a1(), p.a2(), p.a3()};
  q.e1 = p.e1();
  q.e2 = p.e2();
  q.kx = p.kx();
  q.ky = p.ky();
  q.k = p.k();
  q.alpha = p.alpha();
  q.translation = {p.px(), p.py(), p.pz()};
  q.rotation = rotation_from_euler_zyz(p.phi(), p.theta(), p.psi());
  return Superquadric(q);
}

void fill_handle_choice(const HandleChoice& choice, const std::vector<gbc::msg::PartModel>& parts,
                        gbc::msg::HandleChoice& out) {
  out.status(gbc::msg::STATUS_OK);
  out.handle_part_id(static_cast<uint16_t>(choice.handle < 0 ? 0 : choice.handle));
  out.message(choice.handle < 0 ? "no part" : "handle = part " + std::to_string(choice.handle));
  std::vector<uint32_t> wins(choice.scores.size(), 0);
  for (const TournamentMatch& m : choice.matches) {
    if (m.winner >= 0 && static_cast<size_t>(m.winner) < wins.size()) ++wins[static_cast<size_t>(m.winner)];
  }
  std::vector<gbc::msg::PartScore> scores;
  for (size_t i = 0; i < choice.scores.size(); ++i) {
    gbc::msg::PartScore s;
    s.part_id(static_cast<uint16_t>(i));
    s.score(choice.scores[i]);
    s.wins(wins[i]);
    scores.push_back(s);
  }
  out.scores(std::move(scores));
  out.model_version(choice.model_version);
  out.parts(parts);
}

}  // namespace gbc::dds
