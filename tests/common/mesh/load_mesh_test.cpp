#include "mesh/load_mesh.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <set>

#include "mesh/vertex_normals.h"
#include "mesh_test_files.h"

namespace gbc {
namespace {

using testing::ScratchDir;
namespace fs = std::filesystem;

const char* const kInvalidDir = "/usr/share/assimp/models/invalid";

// Runs load_mesh, expecting a refusal with `code`; returns the message (empty on no throw).
std::string refusal(const std::string& path, MeshErrorCode code, const MeshLoadOptions& options = {}) {
  try {
    load_mesh(path, options);
  } catch (const MeshIntakeError& e) {
    EXPECT_EQ(e.code(), code) << "for " << path << ": got " << to_string(e.code()) << ": " << e.what();
    EXPECT_EQ(e.path(), path);
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << "message does not name the file: " << msg;
    EXPECT_EQ(msg.back(), '.') << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one sentence: " << msg;
    return msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": threw a non-intake error: " << e.what();
    return "";
  }
  ADD_FAILURE() << path << ": was accepted but should be refused with " << to_string(code);
  return "";
}

// Expects a refusal with `code` whose message contains `fragment`.
void expect_refused(const std::string& path, MeshErrorCode code, const std::string& fragment,
                    const MeshLoadOptions& options = {}) {
  const std::string msg = refusal(path, code, options);
  EXPECT_NE(msg.find(fragment), std::string::npos) << "message: " << msg;
}

void expect_unit_cube(const LoadedMesh& m, const std::string& what) {
  SCOPED_TRACE(what);
  const MeshReport& r = m.report;
  EXPECT_EQ(r.vertices, 8);
  EXPECT_EQ(r.faces, 12);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.boundary_edges, 0);
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_TRUE(r.watertight);
  EXPECT_NEAR(r.area, 6.0, 1e-6);
  EXPECT_NEAR(r.volume, 1.0, 1e-6);
  EXPECT_NEAR((r.centroid - Eigen::Vector3d(1.5, 2.5, 3.5)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((r.bbox_min - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((r.bbox_max - Eigen::Vector3d(2, 3, 4)).norm(), 0.0, 1e-6);
  EXPECT_EQ(r.unit, LengthUnit::kMetre);
  // Outward normals: each points away from the centroid along the corner's diagonal.
  ASSERT_EQ(m.normals.rows(), 8);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d out = m.mesh.vertices().row(i).transpose() - r.centroid;
    EXPECT_GT(m.normals.row(i).dot(out.normalized()), 0.9) << "vertex " << i;
  }
}

// ------------------------------------------------------------------ valid files

TEST(LoadMesh, LoadsCubeInEveryTextAndBinaryFormat) {
  ScratchDir dir("cube-formats");
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F);
  const std::map<std::string, std::string> files = {
      {"cube.obj", testing::obj_text(V, F)},        {"cube.off", testing::off_text(V, F)},
      {"cube_ascii.ply", testing::ply_ascii(V, F)}, {"cube_binary.ply", testing::ply_binary(V, F)},
      {"cube_ascii.stl", testing::stl_ascii(V, F)}, {"cube_binary.stl", testing::stl_binary(V, F)},
  };
  const std::map<std::string, std::string> formats = {
      {"cube.obj", "obj"},           {"cube.off", "off"},
      {"cube_ascii.ply", "ply-ascii"}, {"cube_binary.ply", "ply-binary"},
      {"cube_ascii.stl", "stl-ascii"}, {"cube_binary.stl", "stl-binary"},
  };
  for (const auto& [name, bytes] : files) {
    const LoadedMesh m = load_mesh(dir.write(name, bytes));
    expect_unit_cube(m, name);
    EXPECT_EQ(m.report.format, formats.at(name));
  }
  // STL repeats each corner per facet: 36 in, welded to 8.
  const LoadedMesh stl = load_mesh(dir.file("cube_binary.stl"));
  EXPECT_EQ(stl.report.input_vertices, 36);
  EXPECT_EQ(stl.report.input_faces, 12);
  EXPECT_EQ(stl.cleaning.welded_vertices, 28);
}

TEST(LoadMesh, LoadsCubeAsGltfAndGlbExportedByAssimp) {
  ScratchDir dir("cube-gltf");
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F);
  const std::string obj = dir.write("cube.obj", testing::obj_text(V, F));
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(obj, aiProcess_Triangulate);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(scene, "gltf2", dir.file("cube.gltf")), AI_SUCCESS) << exporter.GetErrorString();
  ASSERT_EQ(exporter.Export(scene, "glb2", dir.file("cube.glb")), AI_SUCCESS) << exporter.GetErrorString();
  const LoadedMesh gltf = load_mesh(dir.file("cube.gltf"));
  expect_unit_cube(gltf, "gltf");
  EXPECT_EQ(gltf.report.format, "gltf");
  EXPECT_NE(gltf.report.unit_reason.find("glTF"), std::string::npos);
  const LoadedMesh glb = load_mesh(dir.file("cube.glb"));
  expect_unit_cube(glb, "glb");
  EXPECT_EQ(glb.report.format, "glb");
}

TEST(LoadMesh, MergesSubMeshesWithNodeTransforms) {
  // Two OBJ groups become two assimp meshes; they share the cube's corners after welding.
  ScratchDir dir("submeshes");
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F);
  std::string text = testing::obj_text(V, Eigen::MatrixXi(0, 3));
  text += "o first\n";
  for (int f = 0; f < 6; ++f) text += "f " + std::to_string(F(f, 0) + 1) + " " + std::to_string(F(f, 1) + 1) + " " + std::to_string(F(f, 2) + 1) + "\n";
  text += "o second\n";
  for (int f = 6; f < 12; ++f) text += "f " + std::to_string(F(f, 0) + 1) + " " + std::to_string(F(f, 1) + 1) + " " + std::to_string(F(f, 2) + 1) + "\n";
  const LoadedMesh m = load_mesh(dir.write("two.obj", text));
  EXPECT_GE(m.cleaning.sub_meshes, 2);
  expect_unit_cube(m, "two groups");
}

TEST(LoadMesh, ReportsUnitCube) {
  ScratchDir dir("unit-cube");
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F, Eigen::Vector3d::Zero());
  const LoadedMesh m = load_mesh(dir.write("unit.off", testing::off_text(V, F)));
  EXPECT_NEAR(m.report.area, 6.0, 1e-12);
  EXPECT_NEAR(m.report.volume, 1.0, 1e-12);
  EXPECT_NEAR((m.report.centroid - Eigen::Vector3d::Constant(0.5)).norm(), 0.0, 1e-12);
  EXPECT_EQ(m.report.input_vertices, 8);
  EXPECT_EQ(m.report.input_faces, 12);
  EXPECT_EQ(m.report.watertight, true);
  EXPECT_NEAR(m.report.principal_extents(0), std::sqrt(1.0 / 12.0), 1e-9);  // side / sqrt(12)
  const std::string json = to_json(m.report);
  for (const char* key : {"\"vertices\": 8", "\"faces\": 12", "\"components\": 1", "\"boundary_edges\": 0",
                          "\"non_manifold_edges\": 0", "\"watertight\": true", "\"area\": 6",
                          "\"volume\": 1", "\"centroid\": [0.5, 0.5, 0.5]", "\"bbox_min\": [0, 0, 0]",
                          "\"bbox_max\": [1, 1, 1]", "\"units\": \"m\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << " not in " << json;
  }
}

TEST(LoadMesh, OrientsInwardAndInconsistentWindingOutward) {
  ScratchDir dir("orientation");
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F);
  Eigen::MatrixXi inward = F;
  inward.col(1).swap(inward.col(2));
  Eigen::MatrixXi mixed = F;
  for (int f = 0; f < 12; f += 2) std::swap(mixed(f, 1), mixed(f, 2));
  for (const auto& [name, faces] : {std::pair<std::string, Eigen::MatrixXi>{"inward.off", inward},
                                    std::pair<std::string, Eigen::MatrixXi>{"mixed.off", mixed}}) {
    const LoadedMesh m = load_mesh(dir.write(name, testing::off_text(V, faces)));
    expect_unit_cube(m, name);
    EXPECT_GT(m.cleaning.flipped_faces, 0) << name;
    // Face normals too point away from the centroid.
    const Eigen::MatrixXd fn = compute_face_normals(m.mesh.vertices(), m.mesh.faces());
    for (int f = 0; f < m.mesh.num_faces(); ++f) {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) c += m.mesh.vertices().row(m.mesh.faces()(f, k)).transpose() / 3.0;
      EXPECT_GT(fn.row(f).dot(c - m.report.centroid), 0.0) << name << " face " << f;
    }
  }
}

TEST(LoadMesh, HollowCubeKeepsItsCavityInward) {
  ScratchDir dir("hollow");
  Eigen::MatrixXd Vo, Vi;
  Eigen::MatrixXi Fo, Fi;
  testing::cube(Vo, Fo, Eigen::Vector3d::Zero(), 3.0);
  testing::cube(Vi, Fi, Eigen::Vector3d::Ones(), 1.0);  // both written outward
  Eigen::MatrixXd V(16, 3);
  V << Vo, Vi;
  Eigen::MatrixXi F(24, 3);
  F << Fo, (Fi.array() + 8).matrix();
  MeshLoadOptions metres;
  metres.unit = LengthUnit::kMetre;  // the 3 m cube's diagonal, 5.2, would read as millimetres
  const LoadedMesh m = load_mesh(dir.write("hollow.off", testing::off_text(V, F)), metres);
  EXPECT_EQ(m.report.components, 2);
  EXPECT_EQ(m.cleaning.cavity_patches, 1);
  EXPECT_NEAR(m.report.volume, 26.0, 1e-9);
  EXPECT_TRUE(m.report.watertight);
}

TEST(LoadMesh, CleansDuplicatesDegeneratesAndUnusedVertices) {
  ScratchDir dir("cleaning");
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F);
  Eigen::MatrixXd V2(11, 3);
  V2 << V, V.row(0), (V.row(0) + V.row(1)) / 2.0, Eigen::RowVector3d(9, 9, 9);  // dup of 0, edge midpoint, unused
  Eigen::MatrixXi F2(15, 3);
  F2 << F, F(3, 2), F(3, 0), F(3, 1),  // same triangle, rotated: duplicate
      8, 2, 1,                           // uses the duplicate of vertex 0: duplicate of face 0 once welded
      0, 9, 1;                           // collinear: zero area
  const LoadedMesh m = load_mesh(dir.write("dirty.off", testing::off_text(V2, F2)));
  expect_unit_cube(m, "dirty");
  EXPECT_EQ(m.report.input_vertices, 11);
  EXPECT_EQ(m.report.input_faces, 15);
  EXPECT_EQ(m.cleaning.welded_vertices, 1);
  EXPECT_EQ(m.cleaning.duplicate_faces, 2);
  EXPECT_EQ(m.cleaning.zero_area_faces, 1);
  EXPECT_EQ(m.cleaning.unreferenced_vertices, 2);
}

TEST(LoadMesh, TriangulatesPolygons) {
  ScratchDir dir("quads");
  const std::string off =
      "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n";
  const LoadedMesh m = load_mesh(dir.write("quads.off", off));
  EXPECT_EQ(m.report.faces, 12);
  EXPECT_EQ(m.report.input_faces, 6);
  EXPECT_NEAR(m.report.volume, 1.0, 1e-12);
}

// ------------------------------------------------------------------ units

TEST(LoadMesh, UnitsFollowTheDocumentedRule) {
  ScratchDir dir("units");
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F, Eigen::Vector3d::Zero(), 100.0);  // 100 units: diagonal 173 > 5 -> mm
  const std::string big = dir.write("big.obj", testing::obj_text(V, F));
  LoadedMesh m = load_mesh(big);
  EXPECT_EQ(m.report.unit, LengthUnit::kMillimetre);
  EXPECT_NE(m.report.unit_reason.find("diagonal"), std::string::npos) << m.report.unit_reason;
  EXPECT_NEAR(m.report.volume, 1e-3, 1e-12);  // (0.1 m)^3
  EXPECT_NEAR(m.report.bbox_max.x(), 0.1, 1e-12);

  MeshLoadOptions metres;
  metres.unit = LengthUnit::kMetre;
  m = load_mesh(big, metres);
  EXPECT_EQ(m.report.unit, LengthUnit::kMetre);
  EXPECT_NEAR(m.report.volume, 1e6, 1e-3);
  EXPECT_NE(m.report.unit_reason.find("requested"), std::string::npos);

  // A small cube whose header says millimetres is read as millimetres despite its size.
  testing::cube(V, F, Eigen::Vector3d::Zero(), 2.0);
  m = load_mesh(dir.write("small_mm.ply", testing::ply_ascii(V, F, "comment SOLIDWORKS generated,length unit = millimeters\n")));
  EXPECT_EQ(m.report.unit, LengthUnit::kMillimetre);
  EXPECT_NE(m.report.unit_reason.find("millimeters"), std::string::npos);
  EXPECT_NEAR(m.report.volume, 8e-9, 1e-18);

  EXPECT_EQ(parse_length_unit("m"), LengthUnit::kMetre);
  EXPECT_EQ(parse_length_unit("mm"), LengthUnit::kMillimetre);
  EXPECT_EQ(parse_length_unit("auto"), LengthUnit::kAuto);
  EXPECT_THROW(parse_length_unit("cm"), std::invalid_argument);
  EXPECT_THROW(parse_length_unit(""), std::invalid_argument);
}

// ------------------------------------------------------------------ assimp's invalid models

TEST(LoadMesh, RefusesEveryAssimpInvalidModel) {
  if (!fs::is_directory(kInvalidDir)) GTEST_SKIP() << kInvalidDir << " absent (install assimp-testmodels)";
  const std::map<std::string, std::pair<MeshErrorCode, std::string>> expected = {
      {"OutOfMemory.off", {MeshErrorCode::kHeaderCountsExceedFile, "353535235358 vertices"}},
      {"empty.3ds", {MeshErrorCode::kEmptyFile, "empty"}},
      {"empty.ase", {MeshErrorCode::kEmptyFile, "empty"}},
      {"empty.lwo", {MeshErrorCode::kEmptyFile, "empty"}},
      {"empty.md5mesh", {MeshErrorCode::kEmptyFile, "empty"}},
      {"empty.obj", {MeshErrorCode::kEmptyFile, "empty"}},
      {"empty.off", {MeshErrorCode::kEmptyFile, "empty"}},
      {"empty.ply", {MeshErrorCode::kEmptyFile, "empty"}},
      {"empty.raw", {MeshErrorCode::kEmptyFile, "empty"}},
      {"empty.smd", {MeshErrorCode::kEmptyFile, "empty"}},
      {"empty.x", {MeshErrorCode::kEmptyFile, "empty"}},
      {"emptyIrrMesh.xml", {MeshErrorCode::kUnknownFormat, "not OBJ, PLY, STL, OFF, glTF or GLB"}},
      {"malformed.obj", {MeshErrorCode::kIndexOutOfRange, "refers to vertex 0"}},
      {"malformed2.obj", {MeshErrorCode::kMalformed, "0 vertex references"}},
      {"readme.txt", {MeshErrorCode::kUnknownFormat, "not OBJ, PLY, STL, OFF, glTF or GLB"}},
  };
  int seen = 0;
  for (const auto& entry : fs::directory_iterator(kInvalidDir)) {
    const std::string name = entry.path().filename().string();
    const auto it = expected.find(name);
    if (it == expected.end()) {
      // A file added by a newer package: it must still be refused, with any code.
      EXPECT_THROW(load_mesh(entry.path().string()), MeshIntakeError) << name;
      continue;
    }
    ++seen;
    expect_refused(entry.path().string(), it->second.first, it->second.second);
  }
  EXPECT_EQ(seen, static_cast<int>(expected.size()));
}

TEST(LoadMesh, RefusesOutOfMemoryOffQuickly) {
  const std::string path = std::string(kInvalidDir) + "/OutOfMemory.off";
  if (!fs::exists(path)) GTEST_SKIP() << path << " absent (install assimp-testmodels)";
  const auto start = std::chrono::steady_clock::now();
  expect_refused(path, MeshErrorCode::kHeaderCountsExceedFile, "309 bytes");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "OutOfMemory.off refused in " << seconds * 1e3 << " ms\n";
  EXPECT_LT(seconds, 1.0);
}

TEST(LoadMesh, RefusesOutOfMemoryOffInBoundedMemory) {
  const std::string path = std::string(kInvalidDir) + "/OutOfMemory.off";
  if (!fs::exists(path)) GTEST_SKIP() << path << " absent (install assimp-testmodels)";
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // Child: refuse the file, report its peak resident set (KiB) through the pipe.
    close(fds[0]);
    int status = 3;
    try {
      load_mesh(path);
    } catch (const MeshIntakeError& e) {
      status = e.code() == MeshErrorCode::kHeaderCountsExceedFile ? 0 : 4;
    } catch (...) {
      status = 5;
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const long peak_kib = usage.ru_maxrss;
    if (write(fds[1], &peak_kib, sizeof peak_kib) != sizeof peak_kib) status = 6;
    _exit(status);
  }
  close(fds[1]);
  long peak_kib = -1;
  const ssize_t got = read(fds[0], &peak_kib, sizeof peak_kib);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "the child crashed (signal " << WTERMSIG(status) << ")";
  EXPECT_EQ(WEXITSTATUS(status), 0);
  ASSERT_EQ(got, static_cast<ssize_t>(sizeof peak_kib));
  std::cout << "peak RSS while refusing OutOfMemory.off: " << peak_kib / 1024.0 << " MiB\n";
  EXPECT_LT(peak_kib, 100 * 1024);
}

// ------------------------------------------------------------------ crafted bad files

TEST(LoadMesh, RefusesMissingAndUnreadablePaths) {
  ScratchDir dir("missing");
  expect_refused(dir.file("nope.obj"), MeshErrorCode::kFileNotFound, "no such file");
  fs::create_directories(dir.file("adir.ply"));
  expect_refused(dir.file("adir.ply"), MeshErrorCode::kUnreadable, "directory");
}

TEST(LoadMesh, RefusesEmptyFiles) {
  ScratchDir dir("empty");
  for (const char* name : {"e.obj", "e.ply", "e.stl", "e.off", "e.gltf", "e.glb", "e"}) {
    expect_refused(dir.write(name, ""), MeshErrorCode::kEmptyFile, "is empty");
  }
  expect_refused(dir.write("blank.obj", "  \n\t\r\n"), MeshErrorCode::kEmptyFile, "only whitespace");
}

TEST(LoadMesh, RefusesUnknownFormats) {
  ScratchDir dir("unknown");
  expect_refused(dir.write("notes.txt", "hello world\n"), MeshErrorCode::kUnknownFormat, ".txt");
  expect_refused(dir.write("model.3ds", std::string("\x4d\x4d\x10\x00\x00\x00junkjunk", 14)),
                 MeshErrorCode::kUnknownFormat, "the only formats gbc accepts");
  expect_refused(dir.write("scene.dae", "<?xml version=\"1.0\"?><COLLADA/>"), MeshErrorCode::kUnknownFormat, ".dae");
  // A known extension whose content is something else.
  expect_refused(dir.write("fake.ply", "this is not a ply\n"), MeshErrorCode::kMalformed, "does not start like a ply");
}

TEST(LoadMesh, RefusesMalformedContent) {
  ScratchDir dir("malformed");
  expect_refused(dir.write("coord.obj", "v 0 0 0\nv 1 0 zero\nv 0 1 0\nf 1 2 3\n"), MeshErrorCode::kMalformed,
                 "'zero', which is not a number");
  expect_refused(dir.write("ref.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 two 3\n"), MeshErrorCode::kMalformed,
                 "'two', which is not an integer");
  expect_refused(dir.write("short.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"), MeshErrorCode::kMalformed, "2 vertex references");
  expect_refused(dir.write("counts.off", "OFF\neight six zero\n"), MeshErrorCode::kMalformed, "vertex and face counts");
  expect_refused(dir.write("face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), MeshErrorCode::kMalformed,
                 "should be a face");
  expect_refused(dir.write("format.ply", "ply\nformat utf8 1.0\nend_header\n"), MeshErrorCode::kMalformed,
                 "PLY format 'utf8' is unknown");
  expect_refused(dir.write("noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), MeshErrorCode::kMalformed,
                 "no end_header");
  expect_refused(dir.write("prop.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quaternion x\nend_header\n0\n"),
                 MeshErrorCode::kMalformed, "not a valid PLY property");
  expect_refused(dir.write("value.ply", testing::ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 one 0\n3 0 1 2\n"),
                 MeshErrorCode::kMalformed, "'one', which is not a number");
  expect_refused(dir.write("binary.off", "OFF BINARY\n"), MeshErrorCode::kMalformed, "not supported");
  expect_refused(dir.write("two.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid x\n"),
                 MeshErrorCode::kMalformed, "facet 0 on line 2 has 2 vertices instead of 3");
}

TEST(LoadMesh, RefusesNonFiniteCoordinates) {
  ScratchDir dir("nan");
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F);
  expect_refused(dir.write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"), MeshErrorCode::kNonFiniteCoordinates,
                 "vertex 2 on line 2 has the non-finite coordinate 'nan'");
  expect_refused(dir.write("inf.off", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n"),
                 MeshErrorCode::kNonFiniteCoordinates, "'inf'");
  expect_refused(dir.write("inf.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 -infinity 0\nendloop\nendfacet\nendsolid x\n"),
                 MeshErrorCode::kNonFiniteCoordinates, "'-infinity'");
  Eigen::MatrixXd Vn = V;
  Vn(5, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_refused(dir.write("nan_binary.ply", testing::ply_binary(Vn, F)), MeshErrorCode::kNonFiniteCoordinates,
                 "vertex 5 has the non-finite coordinate y");
  expect_refused(dir.write("nan_ascii.ply", testing::ply_ascii(Vn, F)), MeshErrorCode::kNonFiniteCoordinates,
                 "vertex 5");
  Vn(5, 1) = std::numeric_limits<double>::infinity();
  expect_refused(dir.write("inf_binary.stl", testing::stl_binary(Vn, F)), MeshErrorCode::kNonFiniteCoordinates,
                 "non-finite coordinate inf");
}

TEST(LoadMesh, RefusesOutOfRangeIndices) {
  ScratchDir dir("indices");
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F);
  Eigen::MatrixXi Fb = F;
  Fb(7, 2) = 8;
  expect_refused(dir.write("big.obj", testing::obj_text(V, Fb)), MeshErrorCode::kIndexOutOfRange,
                 "refers to vertex 9 but the file defines only 8 vertices");
  expect_refused(dir.write("neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"), MeshErrorCode::kIndexOutOfRange,
                 "refers to vertex -4");
  expect_refused(dir.write("big.off", testing::off_text(V, Fb)), MeshErrorCode::kIndexOutOfRange,
                 "face 7 on line 18 refers to vertex 8, outside [0, 8)");
  expect_refused(dir.write("big_ascii.ply", testing::ply_ascii(V, Fb)), MeshErrorCode::kIndexOutOfRange,
                 "face 7 refers to vertex 8, outside [0, 8)");
  expect_refused(dir.write("big_binary.ply", testing::ply_binary(V, Fb)), MeshErrorCode::kIndexOutOfRange,
                 "face 7 refers to vertex 8");
  Fb(7, 2) = -1;
  expect_refused(dir.write("neg_binary.ply", testing::ply_binary(V, Fb)), MeshErrorCode::kIndexOutOfRange,
                 "refers to vertex -1");
}

// Ascii PLY holds one element per line; assimp parses it line by line and aborted (an ai_assert in
// its triangulation) on a face split over two lines (fuzz_mesh_ply).
TEST(LoadMesh, RefusesAsciiPlyRecordsThatDoNotFillOneLine) {
  ScratchDir dir("ply_lines");
  const std::string header = testing::ply_header("ascii", 4, 4);
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  const std::string faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";  // a tetrahedron
  expect_refused(dir.write("split.ply", header + vertices + "3 0 2\n1\n" + faces.substr(8)), MeshErrorCode::kMalformed,
                 "face 0 does not fill exactly one line");
  expect_refused(dir.write("extra.ply", header + vertices + "3 0 2 1 3\n" + faces.substr(8)), MeshErrorCode::kMalformed,
                 "face 0 does not fill exactly one line");
  expect_refused(dir.write("vertex.ply", header + "0 0\n0\n1 0 0\n0 1 0\n0 0 1\n" + faces), MeshErrorCode::kMalformed,
                 "vertex 0 does not fill exactly one line");
  // Vertical tabs and form feeds are no PLY separators (assimp reads them otherwise and aborted
  // on "\v\v3 0 3 2": fuzz_mesh_ply).
  expect_refused(dir.write("vtab.ply", header + vertices + faces.substr(0, 16) + "\v\v" + faces.substr(16)),
                 MeshErrorCode::kMalformed, "face 2");
  expect_refused(dir.write("formfeed.ply", header + "0 0\f0\n" + vertices.substr(6) + faces), MeshErrorCode::kMalformed,
                 "vertex 0");
  // Blank lines between records, trailing spaces and CRLF line ends are fine.
  const LoadedMesh ok =
      load_mesh(dir.write("loose.ply", header + "0 0 0 \r\n1 0 0\n\n0 1 0\n0 0 1\n3 0 2 1  \n3 0 1 3\r\n3 0 3 2\n3 1 2 3"));
  EXPECT_EQ(ok.mesh.num_faces(), 4);
}

TEST(LoadMesh, RefusesHeaderCountsTheFileCannotHold) {
  ScratchDir dir("counts");
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F);
  const std::string body_ascii = testing::ply_ascii(V, F).substr(testing::ply_header("ascii", 8, 12).size());
  expect_refused(dir.write("huge_ascii.ply", testing::ply_header("ascii", 2'000'000'000, 12) + body_ascii),
                 MeshErrorCode::kHeaderCountsExceedFile, "2000000000 vertices");
  const std::string body_binary = testing::ply_binary(V, F).substr(testing::ply_header("binary_little_endian", 8, 12).size());
  expect_refused(dir.write("huge_binary.ply", testing::ply_header("binary_little_endian", 8, 4'000'000'000LL) + body_binary),
                 MeshErrorCode::kHeaderCountsExceedFile, "4000000000 faces");
  // Counts that pass the size bound but whose data stops early.
  expect_refused(dir.write("truncated_binary.ply", testing::ply_binary(V, F).substr(0, testing::ply_binary(V, F).size() - 5)),
                 MeshErrorCode::kHeaderCountsExceedFile, "ends inside element 11");
  // A list length no integer type holds (fuzz_mesh_ply: converting it was undefined behaviour).
  std::string vertex_lines = body_ascii;
  for (std::size_t pos = 0, line = 0; pos < vertex_lines.size(); ++pos) {
    if (vertex_lines[pos] == '\n' && ++line == 8) {
      vertex_lines.resize(pos + 1);
      break;
    }
  }
  expect_refused(dir.write("huge_list.ply", testing::ply_header("ascii", 8, 1) + vertex_lines +
                                                "3000000000000000000000000000000000000000 0 1 2\n"),
                 MeshErrorCode::kMalformed, "which is not a count");
  expect_refused(dir.write("truncated.off", "OFF\n8 12 0\n" + std::string(200, ' ') + "\n0 0 0\n1 0 0\n"),
                 MeshErrorCode::kHeaderCountsExceedFile, "declares 8 vertices but the file ends after 2");
  expect_refused(dir.write("huge.off", "OFF\n99999999999 1 0\n0 0 0\n"), MeshErrorCode::kHeaderCountsExceedFile,
                 "99999999999 vertices");
  expect_refused(dir.write("huge.stl", testing::stl_binary(V, F, 1'000'000)), MeshErrorCode::kHeaderCountsExceedFile,
                 "declares 1000000 triangles");
  std::string glb = "glTF";
  testing::put<std::uint32_t>(glb, 2);
  testing::put<std::uint32_t>(glb, 1u << 30);
  testing::put<std::uint32_t>(glb, 8);
  testing::put<std::uint32_t>(glb, 0x4E4F534Au);
  glb += "{}      ";
  expect_refused(dir.write("huge.glb", glb), MeshErrorCode::kHeaderCountsExceedFile, "declares 1073741824 bytes");
}

TEST(LoadMesh, RefusesMoreThanTheConfiguredCaps) {
  ScratchDir dir("caps");
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  testing::cube(V, F);
  MeshLoadOptions few_vertices;
  few_vertices.max_vertices = 7;
  MeshLoadOptions few_faces;
  few_faces.max_faces = 11;
  for (const auto& [name, bytes] : std::map<std::string, std::string>{
           {"c.obj", testing::obj_text(V, F)}, {"c.off", testing::off_text(V, F)},
           {"c.ply", testing::ply_binary(V, F)}, {"ca.ply", testing::ply_ascii(V, F)},
           {"c.stl", testing::stl_binary(V, F)}, {"ca.stl", testing::stl_ascii(V, F)}}) {
    const std::string path = dir.write(name, bytes);
    expect_refused(path, MeshErrorCode::kTooLarge, "(max_vertices)", few_vertices);
    expect_refused(path, MeshErrorCode::kTooLarge, "(max_faces)", few_faces);
  }
  MeshLoadOptions few_bytes;
  few_bytes.max_file_bytes = 10;
  expect_refused(dir.file("c.obj"), MeshErrorCode::kTooLarge, "(max_file_bytes)", few_bytes);
  // glTF is capped after assimp read it (its counts live in accessors).
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(dir.file("c.obj"), aiProcess_Triangulate);
  ASSERT_NE(scene, nullptr);
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(scene, "glb2", dir.file("c.glb")), AI_SUCCESS);
  expect_refused(dir.file("c.glb"), MeshErrorCode::kTooLarge, "(max_vertices)", few_vertices);
  EXPECT_EQ(MeshLoadOptions{}.max_vertices, 5'000'000);
  EXPECT_EQ(MeshLoadOptions{}.max_faces, 5'000'000);
}

TEST(LoadMesh, RefusesFilesWithoutTriangles) {
  ScratchDir dir("no-triangles");
  expect_refused(dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), MeshErrorCode::kNoTriangles, "no face");
  expect_refused(dir.write("cloud.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 1 1\n"),
                 MeshErrorCode::kNoTriangles, "point cloud");
  expect_refused(dir.write("zero.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), MeshErrorCode::kNoTriangles, "0 faces");
  expect_refused(dir.write("flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n"), MeshErrorCode::kNoTriangles,
                 "degenerate");
  expect_refused(dir.write("zero.stl", testing::stl_binary(Eigen::MatrixXd(0, 3), Eigen::MatrixXi(0, 3))),
                 MeshErrorCode::kNoTriangles, "0 triangles");
}

TEST(MeshIntakeError, EveryCauseHasItsOwnExitStatusAndName) {
  const MeshErrorCode all[] = {MeshErrorCode::kFileNotFound, MeshErrorCode::kUnreadable,
                               MeshErrorCode::kEmptyFile, MeshErrorCode::kUnknownFormat,
                               MeshErrorCode::kMalformed, MeshErrorCode::kNonFiniteCoordinates,
                               MeshErrorCode::kIndexOutOfRange, MeshErrorCode::kHeaderCountsExceedFile,
                               MeshErrorCode::kTooLarge, MeshErrorCode::kNoTriangles};
  std::set<int> statuses;
  std::set<std::string> names;
  for (const MeshErrorCode c : all) {
    EXPECT_GE(exit_status(c), 10);
    EXPECT_LT(exit_status(c), 126);  // below the shell's reserved statuses
    statuses.insert(exit_status(c));
    names.insert(to_string(c));
  }
  EXPECT_EQ(statuses.size(), std::size(all));
  EXPECT_EQ(names.size(), std::size(all));
}

// ------------------------------------------------------------------ the workshop tools

TEST(LoadMesh, LoadsWorkshopToolsInMillimetres) {
  const fs::path root = fs::path(GBC_SHARED_DIR) / "data" / "workshop-tools";
  if (!fs::is_directory(root)) GTEST_SKIP() << root << " absent";
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(root)) {
    const fs::path mesh = entry.path() / "mesh.ply";
    if (!fs::exists(mesh)) continue;
    const auto start = std::chrono::steady_clock::now();
    const LoadedMesh m = load_mesh(mesh.string());
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const MeshReport& r = m.report;
    std::cout << entry.path().filename().string() << ": " << r.vertices << " vertices, " << r.faces
              << " faces, " << r.components << " components, " << r.boundary_edges << " boundary and "
              << r.non_manifold_edges << " non-manifold edges, " << (r.watertight ? "watertight" : "not watertight")
              << ", volume " << r.volume * 1e6 << " cm^3, loaded in " << ms << " ms\n";
    EXPECT_EQ(r.unit, LengthUnit::kMillimetre) << mesh;
    const double diagonal = (r.bbox_max - r.bbox_min).norm();
    EXPECT_GT(diagonal, 0.05) << mesh;  // 100-400 mm tools
    EXPECT_LT(diagonal, 0.6) << mesh;
    EXPECT_GT(r.faces, 1000) << mesh;
    EXPECT_EQ(r.watertight, r.boundary_edges == 0 && r.non_manifold_edges == 0 &&
                                r.inconsistently_oriented_edges == 0) << mesh;
    EXPECT_GT(r.volume, 0.0) << mesh;  // oriented outward
    EXPECT_LT(ms, 1000.0) << mesh;
    ++loaded;
  }
  EXPECT_GT(loaded, 0);
}

}  // namespace
}  // namespace gbc
