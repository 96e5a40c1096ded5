#include "mesh/load_mesh.h"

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

#include "mesh/clean_mesh.h"
#include "mesh/mesh_file_scan.h"
#include "mesh/orient_faces.h"
#include "mesh/vertex_normals.h"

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

LoadedMesh load_mesh(const std::string& path, const MeshLoadOptions& options) {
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
    Eigen::MatrixXd V(nv, 3);
    Eigen::MatrixXi F(nt, 3);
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

    LoadedMesh out;
    out.cleaning.non_triangle_primitives = static_cast<int>(other);
    out.cleaning.sub_meshes = static_cast<int>(instances.size());
    const CleanMeshResult clean = clean_mesh(V, F);
    out.cleaning.welded_vertices = clean.welded_vertices;
    out.cleaning.repeated_index_faces = clean.repeated_index_faces;
    out.cleaning.zero_area_faces = clean.zero_area_faces;
    out.cleaning.duplicate_faces = clean.duplicate_faces;
    out.cleaning.unreferenced_vertices = clean.unreferenced_vertices;
    if (clean.faces.rows() == 0) {
      fail(MeshErrorCode::kNoTriangles, path,
           "all its " + std::to_string(nt) + " triangles are degenerate (zero area or repeated vertices)");
    }

    Eigen::MatrixXi faces = clean.faces;
    if (options.orient) {
      OrientFacesResult oriented = orient_faces(clean.vertices, clean.faces);
      faces = std::move(oriented.faces);
      out.cleaning.flipped_faces = oriented.flipped_faces;
      out.cleaning.orientation_patches = oriented.patches;
      out.cleaning.cavity_patches = oriented.cavity_patches;
    }

    // Unit decision (see length_unit.h for the rule).
    MeshReport& r = out.report;
    if (options.unit != LengthUnit::kAuto) {
      r.unit = options.unit;
      r.unit_reason = std::string("requested (--units ") + to_string(options.unit) + ")";
    } else if (scan.declared_unit != LengthUnit::kAuto) {
      r.unit = scan.declared_unit;
      r.unit_reason = "the file says so: \"" + scan.unit_statement + "\"";
    } else {
      const double diagonal =
          (clean.vertices.colwise().maxCoeff() - clean.vertices.colwise().minCoeff()).norm();
      std::ostringstream why;
      why << "bounding-box diagonal " << diagonal << " file units is "
          << (diagonal > kAutoMillimetreDiagonal ? "above " : "at most ") << kAutoMillimetreDiagonal;
      r.unit = diagonal > kAutoMillimetreDiagonal ? LengthUnit::kMillimetre : LengthUnit::kMetre;
      r.unit_reason = why.str();
    }
    Eigen::MatrixXd vertices = clean.vertices * metres_per_unit(r.unit);

    r.file = path;
    r.format = to_string(scan.format);
    r.input_vertices = scan.vertices >= 0 ? scan.vertices : nv;
    r.input_faces = scan.faces >= 0 ? scan.faces : nt;
    r.loaded_vertices = nv;
    r.loaded_triangles = nt;
    describe_mesh(vertices, faces, r);
    out.normals = compute_vertex_normals(vertices, faces);
    out.mesh = TriangleMesh(std::move(vertices), std::move(faces));
    return out;
  } catch (const std::bad_alloc&) {
    fail(MeshErrorCode::kTooLarge, path, "it needs more memory than is available");
  }
}

}  // namespace gbc
