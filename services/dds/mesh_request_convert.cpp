#include "dds/mesh_request_convert.h"

#include <limits>
#include <string>

namespace gbc::dds {

void fill_mesh_request(const RawMesh& raw, LengthUnit unit, gbc::msg::MeshRequest& request) {
  std::vector<float> vertices(static_cast<size_t>(raw.vertices.size()));
  for (Eigen::Index i = 0; i < raw.vertices.rows(); ++i) {
    for (int k = 0; k < 3; ++k) vertices[static_cast<size_t>(3 * i + k)] = static_cast<float>(raw.vertices(i, k));
  }
  std::vector<uint32_t> triangles(static_cast<size_t>(raw.faces.size()));
  for (Eigen::Index f = 0; f < raw.faces.rows(); ++f) {
    for (int k = 0; k < 3; ++k) triangles[static_cast<size_t>(3 * f + k)] = static_cast<uint32_t>(raw.faces(f, k));
  }
  request.vertices(std::move(vertices));
  request.triangles(std::move(triangles));
  request.source_name(raw.source);
  const LengthUnit u = unit != LengthUnit::kAuto ? unit : raw.declared_unit;
  request.units(u == LengthUnit::kMetre        ? gbc::msg::UNIT_METRE
                : u == LengthUnit::kMillimetre ? gbc::msg::UNIT_MILLIMETRE
                                               : gbc::msg::UNIT_AUTO);
}

RawMesh raw_mesh_from_request(const gbc::msg::MeshRequest& request) {
  RawMesh raw;
  raw.source = request.source_name().empty() ? "request " + request.request_id().to_string()
                                             : request.source_name();
  const std::vector<float>& v = request.vertices();
  const std::vector<uint32_t>& t = request.triangles();
  if (v.size() % 3 != 0 || t.size() % 3 != 0) {
    throw MeshIntakeError(MeshErrorCode::kMalformed, raw.source,
                          "Cannot load mesh " + raw.source + ": its arrays hold " + std::to_string(v.size()) +
                              " vertex coordinates and " + std::to_string(t.size()) +
                              " triangle indices, not multiples of 3.");
  }
  raw.vertices.resize(static_cast<Eigen::Index>(v.size() / 3), 3);
  for (Eigen::Index i = 0; i < raw.vertices.rows(); ++i) {
    for (int k = 0; k < 3; ++k) raw.vertices(i, k) = static_cast<double>(v[static_cast<size_t>(3 * i + k)]);
  }
  raw.faces.resize(static_cast<Eigen::Index>(t.size() / 3), 3);
  for (Eigen::Index f = 0; f < raw.faces.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t index = t[static_cast<size_t>(3 * f + k)];
      // Indices beyond int range are out of range anyway; -1 makes the intake say so.
      raw.faces(f, k) = index > static_cast<uint32_t>(std::numeric_limits<int>::max()) ? -1 : static_cast<int>(index);
    }
  }
  if (request.units() == gbc::msg::UNIT_METRE) raw.declared_unit = LengthUnit::kMetre;
  if (request.units() == gbc::msg::UNIT_MILLIMETRE) raw.declared_unit = LengthUnit::kMillimetre;
  raw.unit_statement = "units of the MeshRequest";
  return raw;
}

}  // namespace gbc::dds
