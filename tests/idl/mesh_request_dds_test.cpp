// The 200k-vertex MeshRequest through a real Fast DDS 2.9 DataWriter and DataReader (one
// process, loopback only): it arrives intact with PREALLOCATED_WITH_REALLOC, and the write is
// refused with PREALLOCATED, whose payloads are sized by the type's (100-element) maximum.
#include "idl_samples.h"

#include "gbc/MeshRequestPubSubTypes.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <unistd.h>

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::MemoryManagementPolicy_t;

namespace {

// A participant on loopback UDP only (also the default of the test profiles file), on the
// domain reserved for this test in tests/CMakeLists.txt.
class LoopbackParticipant {
 public:
  LoopbackParticipant() {
    fdds::DomainParticipantQos qos;
    qos.name("gbc_idl_test");
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.push_back("127.0.0.1");
    qos.transport().user_transports.push_back(udp);
    qos.transport().use_builtin_transports = false;
    const fdds::DomainId_t domain = GBC_TEST_DOMAIN;
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(domain, qos);
  }
  ~LoopbackParticipant() {
    if (participant_ != nullptr) {
      participant_->delete_contained_entities();
      fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    }
  }
  fdds::DomainParticipant* get() const { return participant_; }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
};

struct Endpoints {
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;
};

// The topic name carries the process id, so that tests run in parallel (ctest -j) on the same
// domain never match one another's endpoints.
Endpoints make_endpoints(fdds::DomainParticipant* p, MemoryManagementPolicy_t policy) {
  Endpoints e;
  const std::string topic_name = "gbc_test/MeshRequest/" + std::to_string(getpid());
  fdds::TypeSupport type(new gbc::msg::MeshRequestPubSubType());
  // As the services do (services/dds/participant.cpp): no TypeObject in discovery. Fast DDS 2.9
  // builds a dynamic type from every peer's TypeObject on its receive threads and crashes now
  // and then (DynamicType::get_all_members) when tests in other processes share the domain.
  type->auto_fill_type_information(false);
  type->auto_fill_type_object(false);
  if (type.register_type(p) != ReturnCode_t::RETCODE_OK) return e;
  fdds::Topic* topic = p->create_topic(topic_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* pub = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* sub = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (topic == nullptr || pub == nullptr || sub == nullptr) return e;

  fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
  wq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  wq.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  wq.history().depth = 1;
  wq.endpoint().history_memory_policy = policy;
  wq.data_sharing().off();
  fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
  rq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  rq.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  rq.history().depth = 1;
  rq.endpoint().history_memory_policy = MemoryManagementPolicy_t::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  rq.data_sharing().off();
  e.reader = sub->create_datareader(topic, rq);
  e.writer = pub->create_datawriter(topic, wq);
  return e;
}

bool wait_matched(fdds::DataWriter* w) {
  for (int i = 0; i < 500; ++i) {
    fdds::PublicationMatchedStatus s;
    w->get_publication_matched_status(s);
    if (s.current_count > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

TEST(MeshRequestDds, LargeMeshArrivesWithPreallocatedWithRealloc) {
  LoopbackParticipant participant;
  ASSERT_NE(participant.get(), nullptr);
  Endpoints e = make_endpoints(participant.get(), MemoryManagementPolicy_t::PREALLOCATED_WITH_REALLOC_MEMORY_MODE);
  ASSERT_NE(e.writer, nullptr);
  ASSERT_NE(e.reader, nullptr);
  ASSERT_TRUE(wait_matched(e.writer));

  gbc::msg::MeshRequest in = gbc_test::make_mesh_request();
  ASSERT_EQ(e.writer->write(&in), true);
  ASSERT_TRUE(e.reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(10, 0)));
  gbc::msg::MeshRequest out;
  fdds::SampleInfo info;
  ASSERT_EQ(e.reader->take_next_sample(&out, &info), ReturnCode_t::RETCODE_OK);
  ASSERT_TRUE(info.valid_data);
  EXPECT_TRUE(out == in);
  EXPECT_EQ(out.vertices().size(), 600000u);
  EXPECT_EQ(out.triangles().size(), 1200000u);
}

TEST(MeshRequestDds, PreallocatedHistoryRefusesALargeMesh) {
  LoopbackParticipant participant;
  ASSERT_NE(participant.get(), nullptr);
  Endpoints e = make_endpoints(participant.get(), MemoryManagementPolicy_t::PREALLOCATED_MEMORY_MODE);
  ASSERT_NE(e.writer, nullptr);
  gbc::msg::MeshRequest big = gbc_test::make_mesh_request();
  EXPECT_FALSE(e.writer->write(&big));
  gbc::msg::MeshRequest tiny = gbc_test::make_mesh_request(4, 4);  // 16 vertices fit in m_typeSize
  EXPECT_TRUE(e.writer->write(&tiny));
}
