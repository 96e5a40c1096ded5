#include "dds/topics.h"

#include <stdexcept>

namespace gbc::dds {

const char* topic_name(Topic topic) {
  switch (topic) {
    case Topic::kMeshRequest: return "gbc/MeshRequest";
    case Topic::kSegmentedMesh: return "gbc/SegmentedMesh";
    case Topic::kPartModels: return "gbc/PartModels";
    case Topic::kHandleChoice: return "gbc/HandleChoice";
    case Topic::kGraspResult: return "gbc/GraspResult";
    case Topic::kServiceStatus: return "gbc/ServiceStatus";
  }
  return "";
}

const char* type_name(Topic topic) {
  switch (topic) {
    case Topic::kMeshRequest: return "gbc::msg::MeshRequest";
    case Topic::kSegmentedMesh: return "gbc::msg::SegmentedMesh";
    case Topic::kPartModels: return "gbc::msg::PartModels";
    case Topic::kHandleChoice: return "gbc::msg::HandleChoice";
    case Topic::kGraspResult: return "gbc::msg::GraspResult";
    case Topic::kServiceStatus: return "gbc::msg::ServiceStatus";
  }
  return "";
}

Topic parse_topic(const std::string& text) {
  std::string known;
  for (Topic t : kAllTopics) {
    const std::string name = topic_name(t);
    if (text == name || text == name.substr(4)) return t;
    known += (known.empty() ? "" : ", ") + name;
  }
  throw std::invalid_argument("unknown topic '" + text + "' (topics: " + known + ")");
}

}  // namespace gbc::dds
