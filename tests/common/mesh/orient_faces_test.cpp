#include "mesh/orient_faces.h"

#include <gtest/gtest.h>

#include <random>

#include "mesh/mass_properties.h"
#include "mesh/mesh_topology.h"
#include "mesh_test_files.h"

namespace gbc {
namespace {

TEST(OrientFaces, RandomlyFlippedCubeBecomesOutward) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::MatrixXi G = F;
    for (int f = 0; f < 12; ++f) {
      if (rng() % 2) std::swap(G(f, 1), G(f, 2));
    }
    const OrientFacesResult r = orient_faces(V, G);
    EXPECT_EQ(r.patches, 1);
    EXPECT_EQ(r.closed_patches, 1);
    EXPECT_EQ(r.conflicting_edges, 0);
    EXPECT_TRUE(analyze_topology(r.faces, 8).watertight);
    EXPECT_NEAR(compute_mass_properties(V, r.faces).volume, 1.0, 1e-12);
  }
}

TEST(OrientFaces, OpenPatchFacesAwayFromItsCentre) {
  // A cube without its top (z = 1) faces, wound inward.
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F, Eigen::Vector3d::Zero());
  Eigen::MatrixXi open(10, 3);
  open << F.topRows(2), F.bottomRows(8);
  open.col(1).swap(open.col(2));
  const OrientFacesResult r = orient_faces(V, open);
  EXPECT_EQ(r.closed_patches, 0);
  EXPECT_EQ(r.flipped_faces, 10);
}

TEST(OrientFaces, NestedShellIsACavity) {
  Eigen::MatrixXd Vo, Vi;
  Eigen::MatrixXi Fo, Fi;
  testing::cube(Vo, Fo, Eigen::Vector3d::Zero(), 4.0);
  testing::cube(Vi, Fi, Eigen::Vector3d::Ones(), 2.0);
  Eigen::MatrixXd V(16, 3);
  V << Vo, Vi;
  Eigen::MatrixXi F(24, 3);
  F << Fo, (Fi.array() + 8).matrix();
  OrientFacesResult r = orient_faces(V, F);
  EXPECT_EQ(r.cavity_patches, 1);
  EXPECT_NEAR(compute_mass_properties(V, r.faces).volume, 64.0 - 8.0, 1e-9);
  OrientFacesOptions no_cavities;
  no_cavities.detect_cavities = false;
  r = orient_faces(V, F, no_cavities);
  EXPECT_NEAR(compute_mass_properties(V, r.faces).volume, 72.0, 1e-9);
}

TEST(OrientFaces, SideBySideShellsAreBothOutward) {
  Eigen::MatrixXd Va, Vb;
  Eigen::MatrixXi Fa, Fb;
  testing::cube(Va, Fa, Eigen::Vector3d::Zero());
  testing::cube(Vb, Fb, Eigen::Vector3d(3, 0, 0));
  Eigen::MatrixXd V(16, 3);
  V << Va, Vb;
  Eigen::MatrixXi F(24, 3);
  F << Fa, (Fb.array() + 8).matrix();
  F.bottomRows(12).col(1).swap(F.bottomRows(12).col(2));
  const OrientFacesResult r = orient_faces(V, F);
  EXPECT_EQ(r.cavity_patches, 0);
  EXPECT_EQ(r.flipped_faces, 12);
  EXPECT_NEAR(compute_mass_properties(V, r.faces).volume, 2.0, 1e-12);
}

}  // namespace
}  // namespace gbc
