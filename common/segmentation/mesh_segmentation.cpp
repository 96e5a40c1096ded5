#include "segmentation/mesh_segmentation.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "segmentation/region_boundaries.h"

namespace gbc {

MeshSegmentation build_mesh_segmentation(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                         const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                         const Eigen::Ref<const Eigen::VectorXi>& vertex_labels) {
  const Eigen::Index nv = vertices.rows(), nf = faces.rows();
  if (vertices.cols() != 3 || faces.cols() != 3 || vertex_labels.size() != nv) {
    throw std::invalid_argument("build_mesh_segmentation: expected #V x 3 vertices, #F x 3 faces "
                                "and #V labels; got " + std::to_string(nv) + " x " +
                                std::to_string(vertices.cols()) + ", " + std::to_string(nf) +
                                " x " + std::to_string(faces.cols()) + " and " +
                                std::to_string(vertex_labels.size()));
  }
  int max_label = -1;
  for (Eigen::Index v = 0; v < nv; ++v) {
    if (vertex_labels(v) < 0) {
      throw std::invalid_argument("build_mesh_segmentation: vertex " + std::to_string(v) +
                                  " has negative label " + std::to_string(vertex_labels(v)));
    }
    max_label = std::max(max_label, vertex_labels(v));
  }
  // Barycentric cell areas.
  Eigen::VectorXd cell = Eigen::VectorXd::Zero(nv);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Eigen::Vector3d a = vertices.row(faces(f, 0)), b = vertices.row(faces(f, 1)),
                          c = vertices.row(faces(f, 2));
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) cell(faces(f, k)) += third;
  }
  // Compact ids by decreasing area, ties by first vertex.
  const size_t ids = static_cast<size_t>(max_label + 1);
  std::vector<double> area(ids, 0.0);
  std::vector<Eigen::Index> first(ids, nv);
  for (Eigen::Index v = 0; v < nv; ++v) {
    const size_t l = static_cast<size_t>(vertex_labels(v));
    area[l] += cell(v);
    first[l] = std::min(first[l], v);
  }
  std::vector<int> used;
  for (size_t l = 0; l < ids; ++l) {
    if (first[l] < nv) used.push_back(static_cast<int>(l));
  }
  std::sort(used.begin(), used.end(), [&](int x, int y) {
    const size_t sx = static_cast<size_t>(x), sy = static_cast<size_t>(y);
    return area[sx] != area[sy] ? area[sx] > area[sy] : first[sx] < first[sy];
  });
  std::vector<int> remap(ids, -1);
  for (size_t k = 0; k < used.size(); ++k) remap[static_cast<size_t>(used[k])] = static_cast<int>(k);

  MeshSegmentation s;
  s.parts.resize(used.size());
  s.vertex_labels.resize(nv);
  for (Eigen::Index v = 0; v < nv; ++v) {
    const int p = remap[static_cast<size_t>(vertex_labels(v))];
    s.vertex_labels(v) = p;
    s.parts[static_cast<size_t>(p)].vertices.push_back(static_cast<int>(v));
    s.parts[static_cast<size_t>(p)].area += cell(v);
  }
  s.face_labels.resize(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int l0 = s.vertex_labels(faces(f, 0)), l1 = s.vertex_labels(faces(f, 1)),
              l2 = s.vertex_labels(faces(f, 2));
    // Majority; when all differ the largest part (smallest label) among the three.
    const int label = (l0 == l1 || l0 == l2) ? l0 : (l1 == l2 ? l1 : std::min({l0, l1, l2}));
    s.face_labels(f) = label;
    s.parts[static_cast<size_t>(label)].faces.push_back(static_cast<int>(f));
  }
  std::map<std::pair<int, int>, double> lengths;
  segmentation_detail::for_each_cut_segment(
      vertices, faces, s.vertex_labels.data(),
      [&](int a, int b, double length) { lengths[{std::min(a, b), std::max(a, b)}] += length; });
  for (const auto& [key, length] : lengths) s.adjacency.push_back({key.first, key.second, length});
  return s;
}

std::string to_json(const MeshSegmentation& s, double length_scale) {
  std::ostringstream out;
  char buffer[512];
  const SegmentationDiagnostics& d = s.diagnostics;
  out << "{\"method\": \"" << d.method << "\", \"num_parts\": " << s.num_parts()
      << ", \"parts\": [";
  double total = 0.0;
  for (const MeshPart& p : s.parts) total += p.area;
  for (size_t i = 0; i < s.parts.size(); ++i) {
    const MeshPart& p = s.parts[i];
    std::snprintf(buffer, sizeof buffer,
                  "%s{\"label\": %zu, \"vertices\": %zu, \"faces\": %zu, \"area\": %.9g, "
                  "\"area_fraction\": %.6f}",
                  i ? ", " : "", i, p.vertices.size(), p.faces.size(),
                  p.area * length_scale * length_scale, total > 0 ? p.area / total : 0.0);
    out << buffer;
  }
  out << "], \"adjacency\": [";
  for (size_t i = 0; i < s.adjacency.size(); ++i) {
    const PartAdjacency& a = s.adjacency[i];
    std::snprintf(buffer, sizeof buffer, "%s{\"a\": %d, \"b\": %d, \"boundary_length\": %.9g}",
                  i ? ", " : "", a.a, a.b, a.boundary_length * length_scale);
    out << buffer;
  }
  std::snprintf(
      buffer, sizeof buffer,
      "], \"diagnostics\": {\"rings\": %d, \"rings_from_density\": %s, \"boundary_vertices\": %d, "
      "\"hyperbolic_vertices\": %d, \"concave_vertices\": %d, \"components\": %d, \"concaveness_spread\": %.6g, ",
      d.rings, d.rings_from_density ? "true" : "false", d.boundary_vertices,
      d.hyperbolic_vertices, d.concave_vertices, d.components, d.concaveness_spread);
  out << buffer;
  std::snprintf(buffer, sizeof buffer,
                "\"patch_radius\": %.9g, \"patch_samples\": %d, \"mean_patch_vertices\": %.6g, "
                "\"stopped_patches\": %d, \"boundary_area_fraction\": %.6g, \"rings_narrowed\": %d, "
                "\"patch_narrowed\": %d, "
                "\"edge_spread\": %.6g, \"roughness\": %.6g, \"roughness_ratio\": %.6g, \"noisy\": %s, "
                "\"denoise_iterations\": %d, ",
                d.patch_radius * length_scale, d.patch_samples, d.mean_patch_vertices,
                d.stopped_patches, d.boundary_area_fraction, d.rings_narrowed, d.patch_narrowed, d.edge_spread,
                d.roughness, d.roughness_ratio, d.noisy ? "true" : "false", d.denoise_iterations);
  out << buffer;
  std::snprintf(buffer, sizeof buffer,
                "\"regions_before_merging\": %d, \"regions_after_merging\": %d, \"merges\": %d, "
                "\"seconds_features\": %.6f, \"seconds_regions\": %.6f, \"seconds_merging\": "
                "%.6f, \"seconds_total\": %.6f}}",
                d.regions_before_merging, d.regions_after_merging, d.merges, d.seconds_features,
                d.seconds_regions, d.seconds_merging, d.seconds_total);
  out << buffer;
  return out.str();
}

}  // namespace gbc
