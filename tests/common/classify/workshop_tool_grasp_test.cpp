// workshop_tool_grasp: the person's grasp of a Workshop Tools Dataset tool, and the part under it.
#include "classify/workshop_tool_grasp.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "mesh/load_mesh.h"

namespace gbc {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(WorkshopToolGrasp, ReadsTheOriginOfTheGraspFrame) {
  const std::string path = write_temp("gbc_inertia_ok.yaml",
                                      "MASS: 0.3\n"
                                      "GRASP_WRT_MESH: [[0, -1, 0, 0.01], [1, 0, 0, -0.025], [0, 0, 1, 3.5e-3], [0, 0, 0, 1]]\n");
  const Eigen::Vector3d origin = read_workshop_grasp_origin(path);
  EXPECT_DOUBLE_EQ(origin.x(), 0.01);
  EXPECT_DOUBLE_EQ(origin.y(), -0.025);
  EXPECT_DOUBLE_EQ(origin.z(), 0.0035);
  std::remove(path.c_str());
}

TEST(WorkshopToolGrasp, AMissingOrMalformedEntryThrowsNamingTheFile) {
  const std::string none = write_temp("gbc_inertia_none.yaml", "MASS: 0.3\n");
  EXPECT_NE(message_of([&] { read_workshop_grasp_origin(none); }).find("has no GRASP_WRT_MESH"), std::string::npos);
  EXPECT_NE(message_of([&] { read_workshop_grasp_origin(none); }).find(none), std::string::npos);
  const std::string short_one = write_temp("gbc_inertia_short.yaml", "GRASP_WRT_MESH: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]\n");
  EXPECT_NE(message_of([&] { read_workshop_grasp_origin(short_one); }).find("has 12 numbers, expected 16"),
            std::string::npos);
  EXPECT_NE(message_of([&] { read_workshop_grasp_origin(none + ".absent"); }).find("cannot read"), std::string::npos);
  std::remove(none.c_str());
  std::remove(short_one.c_str());
}

// A long thin triangle of part 7 beside a small one of part 2: the point above the thin one's
// middle is nearest to a vertex of part 2, yet on the surface it is over part 7.
TEST(WorkshopToolGrasp, ThePartUnderAPointIsFoundOnTheSurfaceNotAtTheNearestVertex) {
  Eigen::MatrixXd v(6, 3);
  v << 0.0, 0.0, 0.0,  //
      1.0, 0.0, 0.0,   //
      0.0, 0.02, 0.0,  // thin triangle 0..2 along x
      0.5, 0.06, 0.0,  //
      0.52, 0.06, 0.0, //
      0.5, 0.08, 0.0;  // small triangle 3..5 just beside its middle
  Eigen::MatrixXi f(2, 3);
  f << 0, 1, 2, 3, 4, 5;
  Eigen::VectorXi labels(2);
  labels << 7, 2;
  const Eigen::Vector3d p(0.5, 0.005, 0.03);
  const SurfacePart s = surface_part_nearest(v, f, labels, p);
  EXPECT_EQ(s.part, 7);
  EXPECT_EQ(s.face, 0);
  EXPECT_NEAR(s.distance, 0.03, 1e-12);
  // Its nearest vertex is the small triangle's.
  Eigen::Index nearest = 0;
  (v.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
  EXPECT_GE(nearest, 3);
  EXPECT_NE(message_of([&] { surface_part_nearest(v, f, Eigen::VectorXi::Zero(3), p); }).find("3 face labels for 2 faces"),
            std::string::npos);
}

// Every tool in ../shared: its grasp frame reads, and its origin lies near the tool's surface
// (a person's grasp is on the tool: within 2 cm).
TEST(WorkshopToolGrasp, EverySharedToolIsGraspedNearItsSurface) {
  const std::filesystem::path root = std::filesystem::path(GBC_SOURCE_DIR) / ".." / "shared" / "data" / "workshop-tools";
  if (!std::filesystem::is_directory(root)) GTEST_SKIP() << "no " << root;
  int tools = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root)) {
    if (!std::filesystem::exists(entry.path() / "Inertia.yaml")) continue;
    MeshLoadOptions load;
    load.unit = LengthUnit::kMillimetre;
    const LoadedMesh mesh = load_mesh((entry.path() / "mesh.ply").string(), load);
    const Eigen::Vector3d origin = read_workshop_grasp_origin((entry.path() / "Inertia.yaml").string());
    const SurfacePart s = surface_part_nearest(mesh.mesh.vertices(), mesh.mesh.faces(),
                                               Eigen::VectorXi::Zero(mesh.mesh.faces().rows()), origin);
    EXPECT_LT(s.distance, 0.02) << entry.path();
    ++tools;
  }
  EXPECT_GE(tools, 1);
}

}  // namespace
}  // namespace gbc
