// make_fuzz_corpus OUT_DIR: writes the fuzz targets' seed inputs, OUT_DIR/<target>/<seed>, the
// files committed in tests/fuzz/corpus/. Mesh seeds are small valid files of every variant
// read_mesh_file accepts (a cube, a tetrahedron, quads, units comments, node transforms); DDS seeds
// are the payloads of one small mug's request through the services' own stage functions
// (fuzz_seed_pipeline.h). Deterministic: the same build writes the same bytes.
//
//   build/tests/fuzz/make_fuzz_corpus tests/fuzz/corpus
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../common/mesh/mesh_test_files.h"
#include "fuzz_entry_points.h"
#include "fuzz_seed_pipeline.h"

namespace {

namespace fs = std::filesystem;
namespace t = gbc::testing;
using gbc::fuzz::Target;

std::string base64(const std::string& bytes) {
  static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += {a[v >> 18], a[(v >> 12) & 63], a[(v >> 6) & 63], a[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += {a[v >> 18], a[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += {a[v >> 18], a[(v >> 12) & 63], a[(v >> 6) & 63], '='};
  }
  return out;
}

// Positions (float VEC3) then indices (uint16), as one glTF buffer.
std::string gltf_buffer(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::string b;
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    for (int c = 0; c < 3; ++c) t::put<float>(b, static_cast<float>(V(i, c)));
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) t::put<std::uint16_t>(b, static_cast<std::uint16_t>(F(f, c)));
  }
  return b;
}

// glTF 2.0 JSON of one mesh under a translated node; `uri` empty for GLB's binary chunk.
std::string gltf_json(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const std::string& uri) {
  const size_t positions = static_cast<size_t>(V.rows()) * 12, indices = static_cast<size_t>(F.rows()) * 6;
  std::ostringstream o;
  o.precision(9);
  const Eigen::RowVector3d lo = V.colwise().minCoeff(), hi = V.colwise().maxCoeff();
  o << "{\"asset\":{\"version\":\"2.0\",\"generator\":\"gbc make_fuzz_corpus\"},\"scene\":0,"
    << "\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0,\"translation\":[0.01,0,0]}],"
    << "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1,\"mode\":4}]}],"
    << "\"buffers\":[{\"byteLength\":" << positions + indices;
  if (!uri.empty()) o << ",\"uri\":\"" << uri << "\"";
  o << "}],\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":" << positions << ",\"target\":34962},"
    << "{\"buffer\":0,\"byteOffset\":" << positions << ",\"byteLength\":" << indices << ",\"target\":34963}],"
    << "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":" << V.rows() << ",\"type\":\"VEC3\","
    << "\"min\":[" << lo(0) << "," << lo(1) << "," << lo(2) << "],\"max\":[" << hi(0) << "," << hi(1) << "," << hi(2)
    << "]},{\"bufferView\":1,\"componentType\":5123,\"count\":" << F.size() << ",\"type\":\"SCALAR\"}]}";
  return o.str();
}

std::string gltf(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  return gltf_json(V, F, "data:application/octet-stream;base64," + base64(gltf_buffer(V, F)));
}

std::string glb(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::string json = gltf_json(V, F, "");
  while (json.size() % 4 != 0) json += ' ';
  std::string bin = gltf_buffer(V, F);
  while (bin.size() % 4 != 0) bin += '\0';
  std::string s = "glTF";
  t::put<std::uint32_t>(s, 2);
  t::put<std::uint32_t>(s, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  t::put<std::uint32_t>(s, static_cast<std::uint32_t>(json.size()));
  t::put<std::uint32_t>(s, 0x4E4F534Au);  // "JSON"
  s += json;
  t::put<std::uint32_t>(s, static_cast<std::uint32_t>(bin.size()));
  t::put<std::uint32_t>(s, 0x004E4942u);  // "BIN\0"
  s += bin;
  return s;
}

// Big-endian binary PLY of the same header (float x y z, uchar count, int indices).
std::string ply_binary_big_endian(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::string s = t::ply_header("binary_big_endian", V.rows(), F.rows());
  auto put_be = [&s](auto v) {
    char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    for (size_t i = sizeof v; i-- > 0;) s += b[i];
  };
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    for (int c = 0; c < 3; ++c) put_be(static_cast<float>(V(i, c)));
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    s += static_cast<char>(3);
    for (int c = 0; c < 3; ++c) put_be(static_cast<std::int32_t>(F(f, c)));
  }
  return s;
}

void tetrahedron(Eigen::MatrixXd& V, Eigen::MatrixXi& F) {
  V.resize(4, 3);
  V << 0, 0, 0, 30, 0, 0, 0, 30, 0, 0, 0, 30;  // millimetres
  F.resize(4, 3);
  F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
}

class CorpusWriter {
 public:
  explicit CorpusWriter(fs::path root) : root_(std::move(root)) {}
  void write(Target target, const std::string& name, const std::string& bytes) {
    const fs::path dir = root_ / gbc::fuzz::target_name(target);
    fs::create_directories(dir);
    std::ofstream(dir / name, std::ios::binary) << bytes;
    std::printf("%-22s %-24s %7zu bytes\n", gbc::fuzz::target_name(target), name.c_str(), bytes.size());
  }
  void write(Target target, const std::string& name, gbc::dds::Topic topic, const void* sample) {
    const std::vector<std::uint8_t> p = gbc::fuzz::serialize_payload(topic, sample);
    write(target, name, std::string(p.begin(), p.end()));
  }

 private:
  fs::path root_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzz_corpus OUT_DIR   (writes OUT_DIR/<target>/<seed>)\n");
    return 2;
  }
  CorpusWriter out(argv[1]);
  Eigen::MatrixXd V, T;
  Eigen::MatrixXi F, TF;
  t::cube(V, F);
  tetrahedron(T, TF);

  out.write(Target::kMeshObj, "cube.obj", t::obj_text(V, F));
  out.write(Target::kMeshObj, "tetrahedron-mm-relative.obj",
            "# length unit = millimeters\no tetra\nv 0 0 0\nv 30 0 0\nv 0 30 0\nv 0 0 30\nvt 0 0\nvn 0 0 1\n"
            "g faces\nusemtl none\nf -4/1/1 -2/1/1 -3/1/1\nf 1//1 2//1 4//1\nf 1 4 3\nf 2 3 4\n");
  out.write(Target::kMeshObj, "cube-quads.obj",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
            "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4\n");
  out.write(Target::kMeshPly, "cube-ascii.ply", t::ply_ascii(V, F));
  out.write(Target::kMeshPly, "tetrahedron-ascii-mm.ply", t::ply_ascii(T, TF, "comment length unit = millimeters\n"));
  out.write(Target::kMeshPly, "cube-binary-le.ply", t::ply_binary(V, F));
  out.write(Target::kMeshPly, "cube-binary-be.ply", ply_binary_big_endian(V, F));
  out.write(Target::kMeshStl, "cube-ascii.stl", t::stl_ascii(V, F));
  out.write(Target::kMeshStl, "cube-binary.stl", t::stl_binary(V, F));
  out.write(Target::kMeshStl, "tetrahedron-binary.stl", t::stl_binary(T, TF));
  out.write(Target::kMeshOff, "cube.off", t::off_text(V, F));
  out.write(Target::kMeshOff, "cube-quads-comments.off",
            "OFF # a cube of quads\n# length unit = meters\n8 6 12\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
            "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n");
  out.write(Target::kMeshGltf, "cube.gltf", gltf(V, F));
  out.write(Target::kMeshGltf, "tetrahedron.gltf", gltf(T / 1000.0, TF));
  out.write(Target::kMeshGlb, "cube.glb", glb(V, F));
  out.write(Target::kMeshGlb, "tetrahedron.glb", glb(T / 1000.0, TF));

  const gbc::fuzz::SeedPipeline& s = gbc::fuzz::seed_pipeline();
  using gbc::dds::Topic;
  out.write(Target::kMeshRequest, "mug.cdr", Topic::kMeshRequest, &s.request);
  gbc::msg::MeshRequest cube_request;
  cube_request.request_id("0b8f7d1a-3c4e-4f5a-8b9c-0d1e2f3a4b5c");
  cube_request.object_id("cube");
  cube_request.units(gbc::msg::UNIT_MILLIMETRE);
  std::vector<float> cube_vertices;
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    for (int c = 0; c < 3; ++c) cube_vertices.push_back(static_cast<float>(40.0 * V(i, c)));
  }
  std::vector<std::uint32_t> cube_triangles;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) cube_triangles.push_back(static_cast<std::uint32_t>(F(f, c)));
  }
  cube_request.vertices(cube_vertices);
  cube_request.triangles(cube_triangles);
  gbc::msg::GraspOptions options;
  options.segmentation(gbc::msg::SEGMENTATION_ZHANG);
  options.finger_count(5);
  options.cone_edges(4);
  options.friction_coefficient(0.7);
  options.use_hand_model(false);
  cube_request.options(options);
  out.write(Target::kMeshRequest, "cube-mm-zhang.cdr", Topic::kMeshRequest, &cube_request);
  out.write(Target::kSegmentedMesh, "mug.cdr", Topic::kSegmentedMesh, &s.segmented);
  out.write(Target::kPartModels, "mug.cdr", Topic::kPartModels, &s.models);
  out.write(Target::kHandleChoice, "mug.cdr", Topic::kHandleChoice, &s.choice);
  out.write(Target::kGraspResult, "mug.cdr", Topic::kGraspResult, &s.result);
  out.write(Target::kServiceStatus, "fitter.cdr", Topic::kServiceStatus, &s.status);
  return 0;
}
