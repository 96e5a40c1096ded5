#include "mesh/read_labeled_ply.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "mesh/mesh_intake_error.h"
#include "mesh/write_ply.h"

namespace gbc {
namespace {

std::string temp_path(const std::string& name) { return std::string(GBC_TEST_BINARY_DIR) + "/" + name; }

TEST(ReadLabeledPly, ReadsWhatWritePlyWritesInBinaryAndAscii) {
  Eigen::MatrixXd v(4, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  Eigen::MatrixXi f(4, 3);
  f << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  Eigen::VectorXi labels(4);
  labels << 3, 3, 7, -1;
  for (bool binary : {true, false}) {
    PlyWriteOptions o;
    o.binary = binary;
    const std::string path = temp_path(binary ? "labels_bin.ply" : "labels_ascii.ply");
    write_ply(path, v, f, labels, Eigen::VectorXi::Zero(4), Eigen::MatrixXd(0, 3), o);
    const LabeledPoints in = read_labeled_ply(path);
    EXPECT_TRUE(in.has_labels);
    EXPECT_EQ(in.labels, labels);
    EXPECT_TRUE(in.points.isApprox(v));
  }
}

TEST(ReadLabeledPly, UnlabelledAndWorkshopToolsStyle) {
  const std::string path = temp_path("segmentation.ply");
  std::ofstream(path) << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float32 x\nproperty float32 y\n"
                         "property float32 z\nproperty uint8 segmentation\nend_header\n1 2 3 4\n5 6 7 1\n";
  const LabeledPoints in = read_labeled_ply(path);
  EXPECT_EQ(in.label_property, "segmentation");
  EXPECT_EQ(in.labels(0), 4);
  const std::string plain = temp_path("plain.ply");
  std::ofstream(plain) << "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
                          "property double z\nend_header\n1 2 3\n";
  EXPECT_FALSE(read_labeled_ply(plain).has_labels);
}

TEST(ReadLabeledPly, RefusesHostileOrBrokenFiles) {
  const std::string huge = temp_path("huge.ply");
  std::ofstream(huge) << "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                         "property float y\nproperty float z\nend_header\n";
  try {
    read_labeled_ply(huge, 5'000'000'000LL);
    FAIL();
  } catch (const MeshIntakeError& e) {
    EXPECT_EQ(e.code(), MeshErrorCode::kHeaderCountsExceedFile);
  }
  const std::string big_endian = temp_path("be.ply");
  std::ofstream(big_endian) << "ply\nformat binary_big_endian 1.0\nelement vertex 1\nend_header\n";
  EXPECT_THROW(read_labeled_ply(big_endian), MeshIntakeError);
  EXPECT_THROW(read_labeled_ply(temp_path("missing.ply")), MeshIntakeError);
  const std::string cut = temp_path("cut.ply");
  std::ofstream(cut) << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                        "property float z\nend_header\n1 2 3\n4 5\n";
  EXPECT_THROW(read_labeled_ply(cut), MeshIntakeError);
}

}  // namespace
}  // namespace gbc
