// Peer benchmark (never on the product's path; built only when CGAL is installed, and only on
// request: `cmake --build BUILD --target cgal_sdf_peer_bench`): CGAL's Shape Diameter Function
// segmentation (CGAL::sdf_values + CGAL::segmentation_from_sdf_values, default parameters
// k = 5, lambda = 0.26) beside gbc's Chen segmentation on the same loaded meshes in the same run,
// scored with the same transfer rule and metrics as `gbc eval-seg`.
// Usage: cgal_sdf_peer_bench DIR... [--max-faces N]   (N: skip CGAL on larger meshes)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "mesh/load_mesh.h"
#include "segmentation/chen_segmentation.h"
#include "segmentation/segmentation_benchmark.h"

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Face = boost::graph_traits<Mesh>::face_descriptor;

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Per-face CGAL SDF segment ids in gbc's face order; faces CGAL refused get their own id.
Eigen::VectorXi cgal_sdf_segments(const Eigen::MatrixXd& v, const Eigen::MatrixXi& f, int& refused) {
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vi;
  for (Eigen::Index i = 0; i < v.rows(); ++i) vi.push_back(mesh.add_vertex({v(i, 0), v(i, 1), v(i, 2)}));
  std::vector<Face> faces;
  refused = 0;
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    const Face face = mesh.add_face(vi[static_cast<size_t>(f(i, 0))], vi[static_cast<size_t>(f(i, 1))],
                                    vi[static_cast<size_t>(f(i, 2))]);
    refused += face == Mesh::null_face();
    faces.push_back(face);
  }
  auto sdf = mesh.add_property_map<Face, double>("f:sdf").first;
  CGAL::sdf_values(mesh, sdf);
  auto segment = mesh.add_property_map<Face, std::size_t>("f:sid").first;
  CGAL::segmentation_from_sdf_values(mesh, sdf, segment);
  Eigen::VectorXi labels(f.rows());
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    labels(i) = faces[static_cast<size_t>(i)] == Mesh::null_face()
                    ? 1000000 + static_cast<int>(i)
                    : static_cast<int>(segment[faces[static_cast<size_t>(i)]]);
  }
  return labels;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> dirs;
  long long max_faces = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--max-faces" && i + 1 < argc) max_faces = std::atoll(argv[++i]);
    else dirs.push_back(a);
  }
  for (const std::string& dir : dirs) {
    std::printf("%s\n  %-18s %7s %5s | %-36s | %-36s | %8s\n", dir.c_str(), "mesh", "faces", "truth",
                "gbc chen: parts >2% RI GCE s", "CGAL SDF: parts >2% RI GCE s", "CGAL/gbc");
    double sum[2] = {0, 0}, time_sum[2] = {0, 0};
    int counted = 0;
    for (const gbc::SegmentationCase& c : gbc::find_segmentation_cases(dir)) {
      const gbc::LoadedMesh m = gbc::load_mesh(c.mesh_path);
      const Eigen::MatrixXd& v = m.mesh.vertices();
      const Eigen::MatrixXi& f = m.mesh.faces();
      const double unit = gbc::metres_per_unit(m.report.unit);
      double t = now();
      const gbc::MeshSegmentation s = gbc::segment_chen(v, f);
      const double t_gbc = now() - t;
      const gbc::CaseScores ours = gbc::score_segmentation_case(c, v, f, s.face_labels, unit);
      if (max_faces >= 0 && f.rows() > max_faces) {
        std::printf("  %-18s %7d %5d | %5d %4d %7.3f %6.3f %7.3f | %-36s |\n", c.name.c_str(),
                    static_cast<int>(f.rows()), ours.truth_parts_over_2_percent, ours.parts,
                    ours.parts_over_2_percent, ours.scores.rand_index, ours.scores.global_consistency_error, t_gbc,
                    "skipped (--max-faces)");
        continue;
      }
      int refused = 0;
      t = now();
      const Eigen::VectorXi peer = cgal_sdf_segments(v, f, refused);
      const double t_cgal = now() - t;
      const gbc::CaseScores theirs = gbc::score_segmentation_case(c, v, f, peer, unit);
      std::printf("  %-18s %7d %5d | %5d %4d %7.3f %6.3f %7.3f | %5d %4d %7.3f %6.3f %7.2f | %8.0f%s\n",
                  c.name.c_str(), static_cast<int>(f.rows()), ours.truth_parts_over_2_percent, ours.parts,
                  ours.parts_over_2_percent, ours.scores.rand_index, ours.scores.global_consistency_error, t_gbc,
                  theirs.parts, theirs.parts_over_2_percent, theirs.scores.rand_index,
                  theirs.scores.global_consistency_error, t_cgal, t_cgal / t_gbc,
                  refused ? " (CGAL refused faces)" : "");
      std::fflush(stdout);
      sum[0] += ours.scores.rand_index;
      sum[1] += theirs.scores.rand_index;
      time_sum[0] += t_gbc;
      time_sum[1] += t_cgal;
      ++counted;
    }
    if (counted) {
      std::printf("  %-18s %7s %5s | %5s %4s %7.3f %6s %7.3f | %5s %4s %7.3f %6s %7.2f | %8.0f\n", "mean", "", "",
                  "", "", sum[0] / counted, "", time_sum[0] / counted, "", "", sum[1] / counted, "",
                  time_sum[1] / counted, time_sum[1] / time_sum[0]);
      std::printf("  %-18s %7s %5s | %5s %4s %7.3f %6s %7s | %5s %4s %7.3f %6s %7s |\n", "mean 1-RI", "", "", "",
                  "", 1.0 - sum[0] / counted, "", "", "", "", 1.0 - sum[1] / counted, "", "");
    }
  }
  return 0;
}
