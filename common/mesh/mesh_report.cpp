#include "mesh/mesh_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "mesh/mass_properties.h"
#include "mesh/mesh_topology.h"

namespace gbc {
namespace {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string json_vector(const Eigen::Vector3d& v) {
  return "[" + json_number(v.x()) + ", " + json_number(v.y()) + ", " + json_number(v.z()) + "]";
}

}  // namespace

void describe_mesh(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                   const Eigen::Ref<const Eigen::MatrixXi>& faces, MeshReport& report) {
  const MeshTopology topo = analyze_topology(faces, static_cast<int>(vertices.rows()));
  report.vertices = static_cast<int>(vertices.rows());
  report.faces = static_cast<int>(faces.rows());
  report.components = topo.components;
  report.boundary_edges = topo.boundary_edges;
  report.non_manifold_edges = topo.non_manifold_edges;
  report.inconsistently_oriented_edges = topo.inconsistently_oriented_edges;
  report.watertight = topo.watertight;
  if (vertices.rows() > 0) {
    report.bbox_min = vertices.colwise().minCoeff().transpose();
    report.bbox_max = vertices.colwise().maxCoeff().transpose();
  } else {
    report.bbox_min.setZero();
    report.bbox_max.setZero();
  }
  const MassProperties mp = compute_mass_properties(vertices, faces);
  report.area = mp.area;
  report.volume = mp.volume;
  report.centroid = mp.centroid;
  report.principal_axes = mp.principal_axes;
  report.principal_extents = mp.principal_extents;
}

std::string to_json(const MeshReport& r) {
  std::ostringstream o;
  o << "{\"file\": " << json_string(r.file) << ", \"format\": " << json_string(r.format)
    << ", \"input_vertices\": " << r.input_vertices << ", \"input_faces\": " << r.input_faces
    << ", \"vertices\": " << r.vertices << ", \"faces\": " << r.faces
    << ", \"components\": " << r.components << ", \"boundary_edges\": " << r.boundary_edges
    << ", \"non_manifold_edges\": " << r.non_manifold_edges
    << ", \"inconsistently_oriented_edges\": " << r.inconsistently_oriented_edges
    << ", \"watertight\": " << (r.watertight ? "true" : "false")
    << ", \"area\": " << json_number(r.area) << ", \"volume\": " << json_number(r.volume)
    << ", \"centroid\": " << json_vector(r.centroid) << ", \"bbox_min\": " << json_vector(r.bbox_min)
    << ", \"bbox_max\": " << json_vector(r.bbox_max) << ", \"principal_axes\": ["
    << json_vector(r.principal_axes.col(0)) << ", " << json_vector(r.principal_axes.col(1)) << ", "
    << json_vector(r.principal_axes.col(2)) << "], \"principal_extents\": "
    << json_vector(r.principal_extents) << ", \"units\": " << json_string(to_string(r.unit))
    << ", \"unit_reason\": " << json_string(r.unit_reason) << "}";
  return o.str();
}

}  // namespace gbc
