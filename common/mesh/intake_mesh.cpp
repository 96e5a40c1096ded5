#include "mesh/intake_mesh.h"

#include <cmath>
#include <new>
#include <sstream>

#include "mesh/clean_mesh.h"
#include "mesh/orient_faces.h"
#include "mesh/vertex_normals.h"

namespace gbc {
namespace {

[[noreturn]] void fail(MeshErrorCode code, const std::string& source, const std::string& cause) {
  throw MeshIntakeError(code, source, "Cannot load mesh " + source + ": " + cause + ".");
}

// What no later step could use, refused with the offending values (the file reader has already
// refused these for files; this is the guard for arrays that come from a client).
void check_raw(const RawMesh& raw, const MeshLoadOptions& options) {
  const std::string& s = raw.source;
  const Eigen::MatrixXd& V = raw.vertices;
  const Eigen::MatrixXi& F = raw.faces;
  if (V.cols() != 3 || F.cols() != 3) {
    fail(MeshErrorCode::kMalformed, s,
         "its arrays are " + std::to_string(V.rows()) + " x " + std::to_string(V.cols()) + " vertices and " +
             std::to_string(F.rows()) + " x " + std::to_string(F.cols()) + " faces, not #V x 3 and #F x 3");
  }
  if (V.rows() > options.max_vertices || F.rows() > options.max_faces) {
    fail(MeshErrorCode::kTooLarge, s,
         "it has " + std::to_string(V.rows()) + " vertices and " + std::to_string(F.rows()) +
             " triangles, more than the limits of " + std::to_string(options.max_vertices) + " (max_vertices) and " +
             std::to_string(options.max_faces) + " (max_faces)");
  }
  if (V.rows() < 3 || F.rows() == 0) {
    fail(MeshErrorCode::kNoTriangles, s,
         "it holds " + std::to_string(V.rows()) + " vertices and " + std::to_string(F.rows()) +
             " triangles, no closed surface can be made of that");
  }
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    if (!V.row(i).allFinite()) {
      std::ostringstream msg;
      msg << "vertex " << i << " has the coordinates (" << V(i, 0) << ", " << V(i, 1) << ", " << V(i, 2)
          << "), not all finite";
      fail(MeshErrorCode::kNonFiniteCoordinates, s, msg.str());
    }
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      if (F(f, c) < 0 || F(f, c) >= V.rows()) {
        fail(MeshErrorCode::kIndexOutOfRange, s,
             "triangle " + std::to_string(f) + " refers to vertex " + std::to_string(F(f, c)) + " of " +
                 std::to_string(V.rows()));
      }
    }
  }
}

}  // namespace

LoadedMesh intake_mesh(const RawMesh& raw, const MeshLoadOptions& options) {
  const std::string& source = raw.source;
  try {
    check_raw(raw, options);
    LoadedMesh out;
    out.cleaning.non_triangle_primitives = raw.non_triangle_primitives;
    out.cleaning.sub_meshes = raw.sub_meshes;
    const CleanMeshResult clean = clean_mesh(raw.vertices, raw.faces);
    out.cleaning.welded_vertices = clean.welded_vertices;
    out.cleaning.repeated_index_faces = clean.repeated_index_faces;
    out.cleaning.zero_area_faces = clean.zero_area_faces;
    out.cleaning.duplicate_faces = clean.duplicate_faces;
    out.cleaning.unreferenced_vertices = clean.unreferenced_vertices;
    if (clean.faces.rows() == 0) {
      fail(MeshErrorCode::kNoTriangles, source,
           "all its " + std::to_string(raw.faces.rows()) + " triangles are degenerate (zero area or repeated vertices)");
    }
    if (clean.faces.rows() < 4) {
      // gbc grasps solids: the smallest closed surface is a tetrahedron.
      fail(MeshErrorCode::kNoTriangles, source,
           "it holds only " + std::to_string(clean.faces.rows()) +
               " non-degenerate triangle(s); a closed surface needs at least 4");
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
    } else if (raw.declared_unit != LengthUnit::kAuto) {
      r.unit = raw.declared_unit;
      r.unit_reason = "the file says so: \"" + raw.unit_statement + "\"";
    } else {
      const double diagonal = (clean.vertices.colwise().maxCoeff() - clean.vertices.colwise().minCoeff()).norm();
      std::ostringstream why;
      why << "bounding-box diagonal " << diagonal << " file units is "
          << (diagonal > kAutoMillimetreDiagonal ? "above " : "at most ") << kAutoMillimetreDiagonal;
      r.unit = diagonal > kAutoMillimetreDiagonal ? LengthUnit::kMillimetre : LengthUnit::kMetre;
      r.unit_reason = why.str();
    }
    Eigen::MatrixXd vertices = clean.vertices * metres_per_unit(r.unit);

    r.file = source;
    r.format = raw.format;
    r.input_vertices = raw.input_vertices >= 0 ? raw.input_vertices : raw.vertices.rows();
    r.input_faces = raw.input_faces >= 0 ? raw.input_faces : raw.faces.rows();
    r.loaded_vertices = raw.vertices.rows();
    r.loaded_triangles = raw.faces.rows();
    describe_mesh(vertices, faces, r);
    out.normals = compute_vertex_normals(vertices, faces);
    out.mesh = TriangleMesh(std::move(vertices), std::move(faces));
    return out;
  } catch (const std::bad_alloc&) {
    fail(MeshErrorCode::kTooLarge, source, "it needs more memory than is available");
  }
}

}  // namespace gbc
