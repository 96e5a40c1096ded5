#include "dds/segmented_mesh_convert.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace gbc::dds {

void fill_segmented_mesh(const LoadedMesh& mesh, const MeshSegmentation& segmentation, SegmentationMethod method,
                         gbc::msg::SegmentedMesh& out) {
  const Eigen::MatrixXd& V = mesh.mesh.vertices();
  const Eigen::MatrixXi& F = mesh.mesh.faces();
  const double scale = metres_per_unit(mesh.report.unit);
  // V = double(float x) * scale exactly, so float(V / scale) gives x back (the error of the
  // division is far below half a float ulp) and every reader recomputes V bit for bit.
  std::vector<float> vertices(static_cast<size_t>(V.size())), normals(static_cast<size_t>(V.size()));
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    for (int k = 0; k < 3; ++k) {
      vertices[static_cast<size_t>(3 * i + k)] = static_cast<float>(V(i, k) / scale);
      normals[static_cast<size_t>(3 * i + k)] = static_cast<float>(mesh.normals(i, k));
    }
  }
  std::vector<uint32_t> triangles(static_cast<size_t>(F.size()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) triangles[static_cast<size_t>(3 * f + k)] = static_cast<uint32_t>(F(f, k));
  }
  out.status(gbc::msg::STATUS_OK);
  out.message(std::to_string(segmentation.num_parts()) + " part(s) by " + to_string(method));
  out.vertices(std::move(vertices));
  out.triangles(std::move(triangles));
  out.normals(std::move(normals));
  out.unit_scale(scale);
  out.unit_reason(mesh.report.unit_reason);
  out.source_vertex_count(static_cast<uint32_t>(mesh.report.loaded_vertices));
  out.source_face_count(static_cast<uint32_t>(mesh.report.loaded_triangles));
  out.center_of_mass({mesh.report.centroid(0), mesh.report.centroid(1), mesh.report.centroid(2)});
  out.surface_area(mesh.report.area);
  out.volume(mesh.report.volume);
  out.method(method == SegmentationMethod::kChen    ? gbc::msg::SEGMENTATION_WATERSHED
             : method == SegmentationMethod::kZhang ? gbc::msg::SEGMENTATION_ZHANG
                                                    : gbc::msg::SEGMENTATION_NONE);
  std::vector<uint16_t> labels(static_cast<size_t>(segmentation.vertex_labels.size()));
  for (Eigen::Index i = 0; i < segmentation.vertex_labels.size(); ++i) {
    labels[static_cast<size_t>(i)] = static_cast<uint16_t>(segmentation.vertex_labels(i));
  }
  out.part_labels(std::move(labels));
  std::vector<gbc::msg::PartSummary> parts;
  for (int p = 0; p < segmentation.num_parts(); ++p) {
    const MeshPart& part = segmentation.parts[static_cast<size_t>(p)];
    gbc::msg::PartSummary s;
    s.part_id(static_cast<uint16_t>(p));
    s.vertex_count(static_cast<uint32_t>(part.vertices.size()));
    s.face_count(static_cast<uint32_t>(part.faces.size()));
    s.area(part.area);
    parts.push_back(s);
  }
  out.parts(std::move(parts));
  std::vector<gbc::msg::PartAdjacency> adjacency;
  for (const PartAdjacency& a : segmentation.adjacency) {
    gbc::msg::PartAdjacency e;
    e.part_a(static_cast<uint16_t>(a.a));
    e.part_b(static_cast<uint16_t>(a.b));
    e.boundary_length(a.boundary_length);
    adjacency.push_back(e);
  }
  out.adjacency(std::move(adjacency));
}

StageMesh stage_mesh_from(const gbc::msg::SegmentedMesh& sample) {
  const std::vector<float>& v = sample.vertices();
  const std::vector<uint32_t>& t = sample.triangles();
  const std::vector<uint16_t>& labels = sample.part_labels();
  const std::string id = sample.request_id().to_string();
  if (v.size() % 3 != 0 || t.size() % 3 != 0 || labels.size() * 3 != v.size()) {
    throw std::invalid_argument("SegmentedMesh " + id + " holds " + std::to_string(v.size()) + " coordinates, " +
                                std::to_string(t.size()) + " triangle indices and " + std::to_string(labels.size()) +
                                " labels (expected 3 #V, 3 #F and #V)");
  }
  if (!(sample.unit_scale() > 0.0) || !std::isfinite(sample.unit_scale())) {
    throw std::invalid_argument("SegmentedMesh " + id + " has unit_scale " + std::to_string(sample.unit_scale()));
  }
  StageMesh m;
  m.unit_scale = sample.unit_scale();
  m.parts = static_cast<int>(sample.parts().size());
  const Eigen::Index nv = static_cast<Eigen::Index>(labels.size());
  m.vertices.resize(nv, 3);
  m.labels.resize(nv);
  for (Eigen::Index i = 0; i < nv; ++i) {
    for (int k = 0; k < 3; ++k) m.vertices(i, k) = static_cast<double>(v[static_cast<size_t>(3 * i + k)]) * m.unit_scale;
    m.labels(i) = labels[static_cast<size_t>(i)];
    if (m.labels(i) >= m.parts) {
      throw std::invalid_argument("SegmentedMesh " + id + ": vertex " + std::to_string(i) + " has label " +
                                  std::to_string(m.labels(i)) + " but there are " + std::to_string(m.parts) + " parts");
    }
  }
  m.faces.resize(static_cast<Eigen::Index>(t.size() / 3), 3);
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t index = t[static_cast<size_t>(3 * f + k)];
      if (index >= static_cast<uint32_t>(nv)) {
        throw std::invalid_argument("SegmentedMesh " + id + ": triangle " + std::to_string(f) + " refers to vertex " +
                                    std::to_string(index) + " of " + std::to_string(nv));
      }
      m.faces(f, k) = static_cast<int>(index);
    }
  }
  return m;
}

}  // namespace gbc::dds
