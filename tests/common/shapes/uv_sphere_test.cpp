#include "shapes/uv_sphere.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/mass_properties.h"

namespace gbc {
namespace {

TEST(UvSphere, ThesisSphereHas762Vertices) {
  const TriangleMesh sphere = make_uv_sphere(0.05, 20, 40);
  EXPECT_EQ(sphere.num_vertices(), 762);
  EXPECT_EQ(sphere.num_faces(), 2 * 40 * 19);
}

TEST(UvSphere, VolumeAndCentroidApproachAnalytic) {
  const double radius = 0.1;
  const TriangleMesh sphere = make_uv_sphere(radius, 64, 128);
  const MassProperties props = compute_mass_properties(sphere.vertices(), sphere.faces());
  const double exact = 4.0 / 3.0 * M_PI * radius * radius * radius;
  EXPECT_GT(props.volume, 0.0) << "wound outward";
  EXPECT_NEAR(props.volume / exact, 1.0, 2e-3);
  EXPECT_NEAR(props.area / (4.0 * M_PI * radius * radius), 1.0, 2e-3);
  EXPECT_LT(props.centroid.norm(), 1e-9);
}

TEST(UvSphere, RejectsBadArguments) {
  EXPECT_THROW(
      {
        try {
          make_uv_sphere(-1.0, 10, 10);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("radius -1"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace gbc
