#include "segmentation/region_merging.h"

#include <gtest/gtest.h>

#include <set>

#include "segmentation/mesh_segmentation.h"
#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

Eigen::VectorXd cells(const TriangleMesh& m) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(m.num_vertices());
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d p = m.vertices().row(m.faces()(f, 0)), q = m.vertices().row(m.faces()(f, 1)),
                          r = m.vertices().row(m.faces()(f, 2));
    for (int c = 0; c < 3; ++c) a(m.faces()(f, c)) += (q - p).cross(r - p).norm() / 6.0;
  }
  return a;
}

int distinct(const Eigen::VectorXi& l) { return static_cast<int>(std::set<int>(l.data(), l.data() + l.size()).size()); }

TEST(RegionMerging, SmallCapJoinsItsOnlyNeighbourAndHalvesStay) {
  const TriangleMesh s = make_uv_sphere(1.0, 30, 60);
  Eigen::VectorXi labels(s.num_vertices());
  for (int v = 0; v < s.num_vertices(); ++v) {
    const double z = s.vertices()(v, 2);
    labels(v) = z < -0.98 ? 2 : (z > 0 ? 0 : 1);  // the cap is ~1 % of the area
  }
  const RegionMergingResult r = merge_small_regions(s.vertices(), s.faces(), cells(s), labels);
  EXPECT_EQ(r.regions_before, 3);
  EXPECT_EQ(r.regions_after, 2);
  EXPECT_EQ(r.merges, 1);
  for (int v = 0; v < s.num_vertices(); ++v) {
    EXPECT_EQ(labels(v), s.vertices()(v, 2) > 0 ? 0 : 1);
  }
}

TEST(RegionMerging, SmallRegionJoinsTheNeighbourWithTheLongestBoundary) {
  // A patch just above the equator (0 < z <= 0.1, |y| < 0.4, x > 0) touches the south along its
  // bottom edge (~0.8) and the north along its top and both sides (~0.8 + 2 x 0.1): north wins.
  const TriangleMesh s = make_uv_sphere(1.0, 91, 180);
  Eigen::VectorXi labels(s.num_vertices());
  for (int v = 0; v < s.num_vertices(); ++v) {
    const Eigen::Vector3d p = s.vertices().row(v);
    if (p.z() > 0.0 && p.z() <= 0.1 && std::abs(p.y()) < 0.4 && p.x() > 0) labels(v) = 5;
    else labels(v) = p.z() > 0.0 ? 0 : 1;
  }
  const RegionMergingResult r = merge_small_regions(s.vertices(), s.faces(), cells(s), labels);
  EXPECT_EQ(r.merges, 1);
  EXPECT_EQ(distinct(labels), 2);
  for (int v = 0; v < s.num_vertices(); ++v) {
    EXPECT_EQ(labels(v), s.vertices()(v, 2) > 0.0 ? 0 : 1) << v;
  }
}

TEST(RegionMerging, AComponentAloneNeverMerges) {
  const TriangleMesh big = make_uv_sphere(1.0, 20, 40), small = make_uv_sphere(0.05, 6, 12);
  Eigen::MatrixXd v(big.num_vertices() + small.num_vertices(), 3);
  v << big.vertices(), (small.vertices().rowwise() + Eigen::RowVector3d(3, 0, 0));
  Eigen::MatrixXi f(big.num_faces() + small.num_faces(), 3);
  f << big.faces(), (small.faces().array() + big.num_vertices()).matrix();
  Eigen::VectorXi labels(v.rows());
  labels.head(big.num_vertices()).setZero();
  labels.tail(small.num_vertices()).setOnes();
  Eigen::VectorXd area = Eigen::VectorXd::Ones(v.rows());
  const RegionMergingResult r = merge_small_regions(v, f, area, labels);
  EXPECT_EQ(r.merges, 0);
  EXPECT_EQ(distinct(labels), 2);
}

TEST(RegionMerging, RejectsBadArguments) {
  const TriangleMesh s = make_uv_sphere(1.0, 6, 12);
  Eigen::VectorXi labels = Eigen::VectorXi::Zero(s.num_vertices());
  RegionMergingOptions o;
  o.min_area_fraction = 1.5;
  EXPECT_THROW(merge_small_regions(s.vertices(), s.faces(), cells(s), labels, o), std::invalid_argument);
  labels(3) = -2;
  EXPECT_THROW(merge_small_regions(s.vertices(), s.faces(), cells(s), labels), std::invalid_argument);
}

TEST(MeshSegmentation, PartsOrderedByAreaWithBoundaryLengths) {
  const TriangleMesh s = make_uv_sphere(1.0, 60, 120);
  Eigen::VectorXi labels(s.num_vertices());
  for (int v = 0; v < s.num_vertices(); ++v) labels(v) = s.vertices()(v, 2) > 0.5 ? 7 : 3;
  const MeshSegmentation seg = build_mesh_segmentation(s.vertices(), s.faces(), labels);
  ASSERT_EQ(seg.num_parts(), 2);
  EXPECT_GT(seg.parts[0].area, seg.parts[1].area);  // the southern 3/4 first
  EXPECT_NEAR(seg.parts[0].area + seg.parts[1].area, 4 * M_PI, 0.01);
  ASSERT_EQ(seg.adjacency.size(), 1u);
  // The cut circle near z = 0.5: radius ~ sqrt(3)/2, length ~ 5.44.
  EXPECT_NEAR(seg.adjacency[0].boundary_length, 2 * M_PI * std::sqrt(0.75), 0.1);
  EXPECT_EQ(seg.parts[0].faces.size() + seg.parts[1].faces.size(), static_cast<size_t>(s.num_faces()));
}

}  // namespace
}  // namespace gbc
