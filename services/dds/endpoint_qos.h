#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "dds/topics.h"

namespace gbc::dds {

/// Resource limits of the endpoint QoS (see default_writer_qos).
struct TopicLimits {
  int writer_instances;  ///< unfinished requests a writer keeps for late joiners (one sample each)
  int reader_instances;  ///< instances a reader tracks at once
};

/// The limits gbc uses per topic.
TopicLimits topic_limits(Topic topic);

/// The writer QoS of a topic when deploy/dds/qos.xml has no "<topic>.writer" profile (the file
/// states the same values; tests/services/dds/endpoint_qos_test checks they agree):
///  - RELIABLE (max blocking 1 s), KEEP_LAST depth 1 *per instance*: every request is its own
///    instance (request_id is the key), so a burst keeps one sample per request, never fewer;
///  - TRANSIENT_LOCAL for every pipeline topic except GraspResult, so a stage that starts after a
///    request was published still receives it (writers unregister an instance once the request's
///    GraspResult is out, so late joiners get only unfinished work); GraspResult is VOLATILE;
///  - resource limits from topic_limits (memory stays bounded under load);
///  - PREALLOCATED_WITH_REALLOC history (unbounded types: Common.idl), no data sharing.
eprosima::fastdds::dds::DataWriterQos default_writer_qos(Topic topic);

/// The reader QoS of a topic (profile "<topic>.reader"): the writer's reliability, durability
/// and history, topic_limits' reader_instances.
eprosima::fastdds::dds::DataReaderQos default_reader_qos(Topic topic);

}  // namespace gbc::dds
