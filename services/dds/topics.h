#pragma once

#include <array>
#include <string>

namespace gbc::dds {

/// The topics of gbc, their DDS names and the names of their endpoint QoS profiles in
/// deploy/dds/qos.xml ("<topic>.writer", "<topic>.reader"). Type names are "gbc::msg::<Type>".
enum class Topic {
  kMeshRequest,    ///< "gbc/MeshRequest":   clients -> segmenters (large, durable)
  kSegmentedMesh,  ///< "gbc/SegmentedMesh": segmenters -> fitters and planners (large, durable)
  kPartModels,     ///< "gbc/PartModels":    fitters -> classifiers (small, durable)
  kHandleChoice,   ///< "gbc/HandleChoice":  classifiers -> planners (small, durable)
  kGraspResult,    ///< "gbc/GraspResult":   planners -> clients, controllers, every stage (volatile)
  kServiceStatus,  ///< "gbc/ServiceStatus": every service -> peers and tools (latest per instance)
};

inline constexpr std::array<Topic, 6> kAllTopics = {Topic::kMeshRequest,  Topic::kSegmentedMesh,
                                                    Topic::kPartModels,   Topic::kHandleChoice,
                                                    Topic::kGraspResult,  Topic::kServiceStatus};

/// DDS topic name, e.g. "gbc/MeshRequest".
const char* topic_name(Topic topic);

/// IDL type name, e.g. "gbc::msg::MeshRequest" (what fastddsgen and Cyclone's idlc register).
const char* type_name(Topic topic);

/// Inverse of topic_name; also accepts the short form ("MeshRequest").
/// @throws std::invalid_argument naming the text and listing the topics.
Topic parse_topic(const std::string& text);

}  // namespace gbc::dds
