#include "segmentation/zhang_segmentation.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "segmentation/segmentation_metrics.h"
#include "shapes/named_objects.h"
#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

// The thesis (5.1.1, fig. 5.2) reports Zhang failing at high resolution on the three spheres.
// This test records what our implementation does at the three resolutions (printed). On these
// marching-tetrahedra meshes the creases run through triangles and the one-ring hyperbolic
// vertices do not close a loop by themselves (Zhang as published, boundary_dilation 0, leaves
// one part everywhere); dilated by one ring they do at 2,500 vertices (three parts), while at
// 5,000 and 19,000 the one-ring deficits fade and the junctions stay open, as the thesis says.
TEST(ZhangSegmentation, ThreeSpheresBehaviourAtThreeResolutionsIsReported) {
  for (const char* name : {"three_spheres_2500", "three_spheres_5000", "three_spheres_19000"}) {
    const SyntheticObject o = make_named_object(name);
    const MeshSegmentation s = segment_zhang(o.mesh.vertices(), o.mesh.faces());
    std::printf("[ zhang    ] %s: %d vertices, %d part(s), %d regions before merging, RI %.3f\n",
                name, o.mesh.num_vertices(), s.num_parts(), s.diagnostics.regions_before_merging,
                rand_index(s.vertex_labels, o.vertex_labels));
    EXPECT_GE(s.num_parts(), 1);
    EXPECT_EQ(s.vertex_labels.size(), o.mesh.num_vertices());
    EXPECT_GE(s.vertex_labels.minCoeff(), 0);
    EXPECT_LT(s.vertex_labels.maxCoeff(), s.num_parts());
  }
  const SyntheticObject coarse = make_named_object("three_spheres_2500");
  EXPECT_EQ(segment_zhang(coarse.mesh.vertices(), coarse.mesh.faces()).num_parts(), 3);
}

TEST(ZhangSegmentation, ConvexSphereIsOnePart) {
  const TriangleMesh sphere = make_uv_sphere(0.05, 20, 40);
  const MeshSegmentation s = segment_zhang(sphere.vertices(), sphere.faces());
  EXPECT_EQ(s.num_parts(), 1);
  EXPECT_EQ(s.diagnostics.boundary_vertices, 0);
}

TEST(ZhangSegmentation, TwoComponentsGiveTwoParts) {
  const TriangleMesh a = make_uv_sphere(0.05, 12, 24);
  Eigen::MatrixXd v(2 * a.num_vertices(), 3);
  v << a.vertices(), (a.vertices().rowwise() + Eigen::RowVector3d(1, 0, 0));
  Eigen::MatrixXi f(2 * a.num_faces(), 3);
  f << a.faces(), (a.faces().array() + a.num_vertices()).matrix();
  const MeshSegmentation s = segment_zhang(v, f);
  EXPECT_EQ(s.num_parts(), 2);
  EXPECT_EQ(s.diagnostics.components, 2);
}

TEST(ZhangSegmentation, BadOptionsThrow) {
  const TriangleMesh sphere = make_uv_sphere(0.05, 6, 12);
  ZhangSegmentationOptions o;
  o.min_part_area_fraction = 2.0;
  EXPECT_THROW(segment_zhang(sphere.vertices(), sphere.faces(), o), std::invalid_argument);
  ZhangSegmentationOptions d;
  d.boundary_dilation = -1;
  EXPECT_THROW(segment_zhang(sphere.vertices(), sphere.faces(), d), std::invalid_argument);
}

}  // namespace
}  // namespace gbc
