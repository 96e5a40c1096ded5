// The IDL conversions keep every stage bit-identical to an in-process run: a file sent as a
// MeshRequest and taken in by the segmenter gives the mesh load_mesh gives, and a SegmentedMesh
// gives every reader those same doubles back.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "dds/grasp_result_convert.h"
#include "dds/mesh_request_convert.h"
#include "dds/segmented_mesh_convert.h"
#include "mesh/intake_mesh.h"
#include "mesh/write_ply.h"
#include "pipeline/segment_mesh.h"
#include "shapes/named_objects.h"

namespace gbc::dds {
namespace {

std::string mug_file(double scale, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(GBC_TEST_BINARY_DIR) / "services_convert_files";
  std::filesystem::create_directories(dir);
  const SyntheticObject mug = make_named_object("mug");
  const std::string path = (dir / name).string();
  write_ply(path, mug.mesh.vertices() * scale, mug.mesh.faces(), Eigen::VectorXi(), Eigen::VectorXi(), Eigen::MatrixXd());
  return path;
}

TEST(MeshRequestConvert, SegmenterIntakeEqualsLoadMeshBitForBit) {
  for (const double scale : {1.0, 1000.0}) {  // metres and millimetres
    const std::string path = mug_file(scale, scale == 1.0 ? "mug_m.ply" : "mug_mm.ply");
    const LoadedMesh direct = load_mesh(path);
    gbc::msg::MeshRequest request;
    request.request_id("r");
    fill_mesh_request(read_mesh_file(path, MeshLoadOptions{}), LengthUnit::kAuto, request);
    const LoadedMesh wire = intake_mesh(raw_mesh_from_request(request));
    ASSERT_EQ(wire.mesh.vertices().rows(), direct.mesh.vertices().rows());
    EXPECT_TRUE(wire.mesh.vertices() == direct.mesh.vertices()) << "scale " << scale;
    EXPECT_TRUE(wire.mesh.faces() == direct.mesh.faces());
    EXPECT_TRUE(wire.normals == direct.normals);
    EXPECT_EQ(wire.report.unit, direct.report.unit);

    // SegmentedMesh -> every reader recomputes the same doubles.
    const MeshSegmentation s = segment_mesh(direct.mesh.vertices(), direct.mesh.faces());
    gbc::msg::SegmentedMesh sample;
    sample.request_id("r");
    fill_segmented_mesh(direct, s, SegmentationMethod::kChen, sample);
    const StageMesh m = stage_mesh_from(sample);
    EXPECT_TRUE(m.vertices == direct.mesh.vertices()) << "scale " << scale;
    EXPECT_TRUE(m.labels == s.vertex_labels);
    EXPECT_EQ(m.parts, s.num_parts());
  }
}

TEST(MeshRequestConvert, RefusesRaggedArraysWithTheIntakeCause) {
  gbc::msg::MeshRequest request;
  request.request_id("ragged");
  request.vertices({0.f, 0.f, 0.f, 1.f});
  try {
    raw_mesh_from_request(request);
    FAIL() << "no exception";
  } catch (const MeshIntakeError& e) {
    EXPECT_EQ(e.code(), MeshErrorCode::kMalformed);
    EXPECT_STREQ(e.what(),
                 "Cannot load mesh request ragged: its arrays hold 4 vertex coordinates and 0 triangle indices, not "
                 "multiples of 3.");
  }
}

TEST(SegmentedMeshConvert, RefusesLabelsOutOfRange) {
  gbc::msg::SegmentedMesh s;
  s.request_id("bad");
  s.unit_scale(1.0);
  s.vertices({0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f});
  s.triangles({0, 1, 2});
  s.part_labels({0, 0, 3});
  s.parts(std::vector<gbc::msg::PartSummary>(1));
  try {
    stage_mesh_from(s);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "SegmentedMesh bad: vertex 2 has label 3 but there are 1 parts");
  }
}

TEST(GraspResultConvert, StatusNamesAreStable) {
  EXPECT_STREQ(to_string(gbc::msg::STATUS_INVALID_INPUT), "INVALID_INPUT");
  EXPECT_STREQ(to_string(gbc::msg::STAGE_CLASSIFY), "classify");
}

}  // namespace
}  // namespace gbc::dds
