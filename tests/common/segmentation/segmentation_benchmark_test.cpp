#include "segmentation/segmentation_benchmark.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mesh/load_mesh.h"
#include "segmentation/chen_segmentation.h"
#include "shapes/uv_sphere.h"

namespace gbc {
namespace {

const std::string kShared = GBC_SHARED_DIR;

TEST(SegmentationBenchmark, TransferTakesTheNearestSurfacePointsFaceLabel) {
  const TriangleMesh sphere = make_uv_sphere(1.0, 20, 40);
  Eigen::VectorXi face_labels(sphere.num_faces());
  for (int f = 0; f < sphere.num_faces(); ++f) {
    face_labels(f) = sphere.vertices()(sphere.faces()(f, 0), 2) + sphere.vertices()(sphere.faces()(f, 1), 2) > 0 ? 1 : 0;
  }
  Eigen::MatrixXd points(2, 3);
  points << 0, 0, 1.5, 0.1, 0, -0.9;
  const Eigen::VectorXi l = transfer_face_labels(sphere.vertices(), sphere.faces(), face_labels, points);
  EXPECT_EQ(l(0), 1);
  EXPECT_EQ(l(1), 0);
}

TEST(SegmentationBenchmark, ReadsLabelledPointCloudAndLabelLines) {
  const std::string dir = std::string(GBC_TEST_BINARY_DIR) + "/seg_bench_files";
  std::filesystem::create_directories(dir);
  {
    std::ofstream ply(dir + "/cloud.ply");
    ply << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
           "property float z\nproperty uint8 segmentation\nend_header\n0 0 1 3\n1 2 3 0\n";
    std::ofstream seg(dir + "/labels.seg");
    seg << "4\n4\n7\n";
  }
  const LabelledPoints p = read_labelled_point_cloud(dir + "/cloud.ply");
  ASSERT_EQ(p.points.rows(), 2);
  EXPECT_EQ(p.labels(0), 3);
  EXPECT_EQ(p.points(1, 2), 3.0);
  EXPECT_EQ(read_label_lines(dir + "/labels.seg").size(), 3);
  EXPECT_THROW(read_labelled_point_cloud(dir + "/missing.ply"), std::runtime_error);
}

// Optional: the six workshop tools of ../shared (skips when absent). Checks the closing-note
// targets of issue 3 per tool: no over-segmentation (parts over 2 % of the area at least the
// ground truth's and at most two more) and the mean Rand index >= 0.97.
// Their CAD tessellations (edge spread 13-139) take the rings; the Hammer (58k vertices of CAD
// fans) gets 3 rings from the density rule, which make 88 % of it boundary and 8 parts over
// 2 %; segment_chen's max_boundary_fraction narrows it to 2.
TEST(SegmentationBenchmark, WorkshopToolsMeanRandIndexAndNoOverSegmentation) {
  const std::string dir = kShared + "/data/workshop-tools";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " absent";
  double sum = 0.0;
  const std::vector<SegmentationCase> cases = find_segmentation_cases(dir);
  ASSERT_EQ(cases.size(), 6u);
  for (const SegmentationCase& c : cases) {
    const LoadedMesh m = load_mesh(c.mesh_path);
    const MeshSegmentation s = segment_chen(m.mesh.vertices(), m.mesh.faces());
    EXPECT_GE(s.diagnostics.rings, 1) << c.name;
    EXPECT_FALSE(s.diagnostics.noisy) << c.name;
    const CaseScores r = score_segmentation_case(c, m.mesh.vertices(), m.mesh.faces(), s.face_labels,
                                                 metres_per_unit(m.report.unit));
    EXPECT_GE(r.parts_over_2_percent, r.truth_parts_over_2_percent) << c.name;
    EXPECT_LE(r.parts_over_2_percent, r.truth_parts_over_2_percent + 2) << c.name;
    sum += r.scores.rand_index;
  }
  EXPECT_GE(sum / 6.0, 0.97);
}

// Optional: the four Princeton benchmark meshes of ../shared (skips when absent): smooth, dense,
// uniform tessellations (edge spread 1.5-2.4) take the radius patch; issue 3 asks for a mean
// 1 - Rand index of at most 0.25 against the people (CGAL SDF: 0.416; one ring: 0.637).
TEST(SegmentationBenchmark, PrincetonMeanOneMinusRandIndexAtMostAQuarter) {
  const std::string dir = kShared + "/data/princeton-seg";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " absent";
  double sum = 0.0;
  const std::vector<SegmentationCase> cases = find_segmentation_cases(dir);
  ASSERT_EQ(cases.size(), 4u);
  for (const SegmentationCase& c : cases) {
    const LoadedMesh m = load_mesh(c.mesh_path);
    const MeshSegmentation s = segment_chen(m.mesh.vertices(), m.mesh.faces());
    EXPECT_EQ(s.diagnostics.rings, 0) << c.name;
    const CaseScores r = score_segmentation_case(c, m.mesh.vertices(), m.mesh.faces(), s.face_labels,
                                                 metres_per_unit(m.report.unit));
    EXPECT_GE(r.references, 10) << c.name;
    EXPECT_GE(r.parts, 2) << c.name;
    sum += 1.0 - r.scores.rand_index;
  }
  EXPECT_LE(sum / 4.0, 0.25);
}

}  // namespace
}  // namespace gbc
