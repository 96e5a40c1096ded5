#include "classify/workshop_tool_grasp.h"

#include <cmath>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <vector>

#include "segmentation/surface_closest_point.h"

namespace gbc {

Eigen::Vector3d read_workshop_grasp_origin(const std::string& inertia_yaml) {
  std::ifstream in(inertia_yaml);
  if (!in) throw std::runtime_error("cannot read '" + inertia_yaml + "'");
  std::string line;
  while (std::getline(in, line)) {
    const auto key = line.find("GRASP_WRT_MESH:");
    if (key == std::string::npos) continue;
    const std::string rest = line.substr(key + 15);
    static const std::regex number(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
    std::vector<double> values;
    for (auto it = std::sregex_iterator(rest.begin(), rest.end(), number); it != std::sregex_iterator(); ++it) {
      values.push_back(std::stod(it->str()));
    }
    if (values.size() != 16) {
      throw std::runtime_error("'" + inertia_yaml + "': GRASP_WRT_MESH has " + std::to_string(values.size()) +
                               " numbers, expected 16");
    }
    return Eigen::Vector3d(values[3], values[7], values[11]);
  }
  throw std::runtime_error("'" + inertia_yaml + "' has no GRASP_WRT_MESH");
}

SurfacePart surface_part_nearest(const Eigen::Ref<const Eigen::MatrixXd>& vertices,
                                 const Eigen::Ref<const Eigen::MatrixXi>& faces,
                                 const Eigen::Ref<const Eigen::VectorXi>& face_labels, const Eigen::Vector3d& point) {
  if (face_labels.size() != faces.rows()) {
    throw std::invalid_argument("surface_part_nearest: " + std::to_string(face_labels.size()) + " face labels for " +
                                std::to_string(faces.rows()) + " faces");
  }
  const SurfaceClosestPoint surface(vertices, faces);  // validates the arrays
  const SurfaceClosestPoint::Hit near = surface.closest(point);
  SurfacePart out;
  out.face = near.face;
  out.part = face_labels(near.face);
  out.distance = std::sqrt(near.squared_distance);
  return out;
}

}  // namespace gbc
