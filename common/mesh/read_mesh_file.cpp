#include "mesh/read_mesh_file.h"

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>
#include <system_error>
#include <vector>

#include "mesh/load_mesh.h"
#include "mesh/mesh_file_scan.h"

namespace gbc {
namespace {


[[noreturn]] void fail(MeshErrorCode code, const std::string& path, const std::string& cause) {
  throw MeshIntakeError(code, path, "Cannot load mesh " + path + ": " + cause + ".");
}

std::string read_bytes(const std::string& path, const MeshLoadOptions& options) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) fail(MeshErrorCode::kFileNotFound, path, "no such file");
  if (std::filesystem::is_directory(status)) fail(MeshErrorCode::kUnreadable, path, "it is a directory");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) fail(MeshErrorCode::kUnreadable, path, "its size cannot be read (" + ec.message() + ")");
  if (static_cast<long long>(size) > options.max_file_bytes) {
    fail(MeshErrorCode::kTooLarge, path,
         "it has " + std::to_string(size) + " bytes, more than the limit of " +
             std::to_string(options.max_file_bytes) + " (max_file_bytes)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(MeshErrorCode::kUnreadable, path, "it cannot be opened for reading");
  std::string bytes(static_cast<size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<size_t>(in.gcount()) != size) {
    fail(MeshErrorCode::kUnreadable, path, "reading it stopped after " + std::to_string(in.gcount()) +
                                               " of " + std::to_string(size) + " bytes");
  }
  return bytes;
}

const char* assimp_hint(MeshFormat f) {
  switch (f) {
    case MeshFormat::kObj: return "obj";
    case MeshFormat::kPlyAscii:
    case MeshFormat::kPlyBinary: return "ply";
    case MeshFormat::kStlAscii:
    case MeshFormat::kStlBinary: return "stl";
    case MeshFormat::kOff: return "off";
    case MeshFormat::kGltf: return "gltf";
    case MeshFormat::kGlb: return "glb";
  }
  return "";
}

MeshErrorCode classify_assimp_error(const std::string& error) {
  std::string e = error;
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (e.find("out of range") != std::string::npos || e.find("index") != std::string::npos) {
    return MeshErrorCode::kIndexOutOfRange;
  }
  if (e.find("no suitable reader") != std::string::npos) return MeshErrorCode::kUnknownFormat;
  return MeshErrorCode::kMalformed;
}

struct Instance {
  const aiMesh* mesh;
  Eigen::Matrix4d transform;
};

void collect(const aiScene* scene, const aiNode* node, const Eigen::Matrix4d& parent,
             std::vector<Instance>& out, int depth) {
  if (!node || depth > 256) return;  // assimp validated the graph; the depth cap is belt and braces
  Eigen::Matrix4d local;
  const aiMatrix4x4& m = node->mTransformation;
  local << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  const Eigen::Matrix4d global = parent * local;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    if (node->mMeshes[i] < scene->mNumMeshes) out.push_back({scene->mMeshes[node->mMeshes[i]], global});
  }
  for (unsigned i = 0; i < node->mNumChildren; ++i) collect(scene, node->mChildren[i], global, out, depth + 1);
}

}  // namespace

RawMesh read_mesh_file(const std::string& path, const MeshLoadOptions& options) {
  try {
    const std::string bytes = read_bytes(path, options);
    const MeshFileScan scan = scan_mesh_file(path, bytes, {options.max_vertices, options.max_faces});

    Assimp::Importer importer;  // no DefaultLogger is created, so assimp stays silent
    const unsigned flags = aiProcess_Triangulate | aiProcess_ValidateDataStructure;
    const aiScene* scene = nullptr;
    if (scan.format == MeshFormat::kGltf || scan.format == MeshFormat::kGlb) {
      scene = importer.ReadFile(path, flags);  // may reference external buffers next to it
    } else {
      scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), flags, assimp_hint(scan.format));
    }
    if (!scene) {
      const std::string error = importer.GetErrorString();
      fail(classify_assimp_error(error), path, "assimp could not read it (" + error + ")");
    }

    // Merge every mesh instance of the node graph, with its accumulated transform.
    std::vector<Instance> instances;
    collect(scene, scene->mRootNode, Eigen::Matrix4d::Identity(), instances, 0);
    long long nv = 0, nt = 0, other = 0;
    for (const Instance& inst : instances) {
      nv += inst.mesh->mNumVertices;
      for (unsigned f = 0; f < inst.mesh->mNumFaces; ++f) {
        (inst.mesh->mFaces[f].mNumIndices == 3 ? nt : other) += 1;
      }
      if (nv > options.max_vertices || nt > options.max_faces) {
        std::ostringstream msg;
        msg << "its " << instances.size() << " mesh instances hold at least " << nv
            << " vertices and " << nt << " triangles, more than the limits of "
            << options.max_vertices << " (max_vertices) and " << options.max_faces << " (max_faces)";
        fail(MeshErrorCode::kTooLarge, path, msg.str());
      }
    }
    if (nt == 0) {
      fail(MeshErrorCode::kNoTriangles, path,
           "it holds no triangle (" + std::to_string(instances.size()) + " mesh instances, " +
               std::to_string(other) + " points or lines)");
    }
    RawMesh raw;
    Eigen::MatrixXd& V = raw.vertices;
    Eigen::MatrixXi& F = raw.faces;
    V.resize(nv, 3);
    F.resize(nt, 3);
    long long vbase = 0, frow = 0;
    for (const Instance& inst : instances) {
      const aiMesh* m = inst.mesh;
      for (unsigned i = 0; i < m->mNumVertices; ++i) {
        const aiVector3D& p = m->mVertices[i];
        const Eigen::Vector4d q = inst.transform * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
        const Eigen::Vector3d x = q.head<3>() / q(3);
        if (!x.allFinite()) {
          std::ostringstream msg;
          msg << "vertex " << i << " of mesh '" << m->mName.C_Str() << "' has the coordinates (" << p.x
              << ", " << p.y << ", " << p.z << ")" << (std::isfinite(p.x + p.y + p.z) ? " which its node transform makes non-finite" : ", not all finite");
          fail(MeshErrorCode::kNonFiniteCoordinates, path, msg.str());
        }
        V.row(vbase + i) = x.transpose();
      }
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const aiFace& face = m->mFaces[f];
        if (face.mNumIndices != 3) continue;
        for (int c = 0; c < 3; ++c) {
          if (face.mIndices[c] >= m->mNumVertices) {
            fail(MeshErrorCode::kIndexOutOfRange, path,
                 "face " + std::to_string(f) + " of mesh '" + m->mName.C_Str() + "' refers to vertex " +
                     std::to_string(face.mIndices[c]) + " of " + std::to_string(m->mNumVertices));
          }
          F(frow, c) = static_cast<int>(vbase + face.mIndices[c]);
        }
        ++frow;
      }
      vbase += m->mNumVertices;
    }

    raw.source = path;
    raw.format = to_string(scan.format);
    raw.declared_unit = scan.declared_unit;
    raw.unit_statement = scan.unit_statement;
    raw.input_vertices = scan.vertices >= 0 ? scan.vertices : nv;
    raw.input_faces = scan.faces >= 0 ? scan.faces : nt;
    raw.non_triangle_primitives = static_cast<int>(other);
    raw.sub_meshes = static_cast<int>(instances.size());
    return raw;
  } catch (const std::bad_alloc&) {
    fail(MeshErrorCode::kTooLarge, path, "it needs more memory than is available");
  }
}

}  // namespace gbc
