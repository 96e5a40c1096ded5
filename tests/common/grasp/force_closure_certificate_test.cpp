#include "grasp/force_closure_certificate.h"

#include <gtest/gtest.h>

#include "grasp/grasp_planner.h"
#include "mesh/mass_properties.h"
#include "mesh/vertex_normals.h"
#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

struct Planned {
  GraspPlanResult result;
  Eigen::Vector3d com;
  WrenchOptions wrenches;
};

Planned plan_on_sphere(std::uint64_t seed) {
  const TriangleMesh sphere = make_uv_sphere(0.05, 20, 40);
  const Eigen::MatrixXd normals = compute_vertex_normals(sphere.vertices(), sphere.faces());
  Planned p;
  p.com = compute_mass_properties(sphere.vertices(), sphere.faces()).centroid;
  GraspPlannerOptions o;
  o.seed = seed;
  o.wrenches.torque_length = 0.05;
  p.wrenches = o.wrenches;
  p.result = plan_grasp(sphere.vertices(), normals, p.com, o);
  return p;
}

TEST(ForceClosureCertificateTest, PlannedGraspsVerify) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Planned p = plan_on_sphere(seed);
    ASSERT_EQ(p.result.status, GraspStatus::kForceClosure) << p.result.why;
    ASSERT_TRUE(p.result.has_certificate);
    const CertificateCheck check =
        verify_certificate(p.result.contacts, p.com, p.wrenches, p.result.certificate);
    EXPECT_TRUE(check.valid) << "seed " << seed << ": " << check.reason;
    EXPECT_LT(check.max_coefficient, 0.0);
  }
}

TEST(ForceClosureCertificateTest, TamperedCertificatesFail) {
  const Planned p = plan_on_sphere(7);
  ASSERT_EQ(p.result.status, GraspStatus::kForceClosure) << p.result.why;
  const ForceClosureCertificate good = p.result.certificate;
  ASSERT_TRUE(verify_certificate(p.result.contacts, p.com, p.wrenches, good).valid);

  ForceClosureCertificate flipped = good;  // a coefficient of the wrong sign
  flipped.coefficients(2) = -flipped.coefficients(2);
  EXPECT_FALSE(verify_certificate(p.result.contacts, p.com, p.wrenches, flipped).valid);

  ForceClosureCertificate swapped = good;  // a different basis wrench
  swapped.basis[0].edge = (swapped.basis[0].edge + 1) % p.wrenches.edges;
  EXPECT_FALSE(verify_certificate(p.result.contacts, p.com, p.wrenches, swapped).valid);

  ForceClosureCertificate repeated = good;  // a singular basis
  repeated.basis[1] = repeated.basis[0];
  EXPECT_FALSE(verify_certificate(p.result.contacts, p.com, p.wrenches, repeated).valid);

  ForceClosureCertificate out_of_range = good;
  out_of_range.gamma.finger = 9;
  const CertificateCheck bad_id = verify_certificate(p.result.contacts, p.com, p.wrenches, out_of_range);
  EXPECT_FALSE(bad_id.valid);
  EXPECT_NE(bad_id.reason.find("not a wrench"), std::string::npos);

  std::vector<Contact> moved = p.result.contacts;  // a fingertip moved after planning
  const Contact& last = moved.back();
  moved.back() = Contact(last.position() + Eigen::Vector3d(0.02, 0.0, 0.0), -last.normal());
  EXPECT_FALSE(verify_certificate(moved, p.com, p.wrenches, good).valid);

  WrenchOptions other_mu = p.wrenches;  // claimed with a different friction model
  other_mu.mu = 0.2;
  EXPECT_FALSE(verify_certificate(p.result.contacts, p.com, other_mu, good).valid);
}

}  // namespace
}  // namespace gbc
