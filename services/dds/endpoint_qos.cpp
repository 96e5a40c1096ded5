#include "dds/endpoint_qos.h"

namespace gbc::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;

TopicLimits topic_limits(Topic topic) {
  switch (topic) {
    case Topic::kMeshRequest: return {64, 4096};     // a client's requests in flight (meshes: up to ~10 MB each)
    case Topic::kSegmentedMesh: return {256, 4096};  // meshes a segmenter keeps until their results are out
    case Topic::kPartModels:
    case Topic::kHandleChoice:
    case Topic::kGraspResult: return {4096, 4096};   // small samples
    case Topic::kServiceStatus: return {1, 1024};    // one instance per service; peers and tools
  }
  return {1, 1};
}

namespace {

fdds::DurabilityQosPolicyKind durability(Topic topic) {
  return topic == Topic::kGraspResult ? fdds::VOLATILE_DURABILITY_QOS : fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
}

template <class Qos>
void common(Qos& q, Topic topic, int instances) {
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(1, 0);
  q.durability().kind = durability(topic);
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = 1;
  q.resource_limits().max_instances = instances;
  q.resource_limits().max_samples_per_instance = 1;
  q.resource_limits().max_samples = instances;
  q.resource_limits().allocated_samples = instances < 16 ? instances : 16;
  q.endpoint().history_memory_policy = PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  q.data_sharing().off();
}

}  // namespace

fdds::DataWriterQos default_writer_qos(Topic topic) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  common(q, topic, topic_limits(topic).writer_instances);
  return q;
}

fdds::DataReaderQos default_reader_qos(Topic topic) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  common(q, topic, topic_limits(topic).reader_instances);
  return q;
}

}  // namespace gbc::dds
