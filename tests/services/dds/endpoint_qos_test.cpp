// deploy/dds/qos.xml states the same endpoint QoS as the code defaults (endpoint_qos.cpp), profile
// by profile, so that neither can be edited alone.
#include "dds/endpoint_qos.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include "dds/participant.h"

namespace gbc::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::xmlparser::XMLP_ret;
using eprosima::fastrtps::xmlparser::XMLProfileManager;

class EndpointQos : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_EQ(fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(GBC_DEFAULT_QOS_FILE),
              ReturnCode_t::RETCODE_OK);
  }
};

template <class Attributes, class Qos>
void expect_same(const Attributes& a, const Qos& q, const std::string& profile) {
  EXPECT_EQ(a.topic.historyQos.kind, q.history().kind) << profile;
  EXPECT_EQ(a.topic.historyQos.depth, q.history().depth) << profile;
  EXPECT_EQ(a.topic.resourceLimitsQos.max_samples, q.resource_limits().max_samples) << profile;
  EXPECT_EQ(a.topic.resourceLimitsQos.max_instances, q.resource_limits().max_instances) << profile;
  EXPECT_EQ(a.topic.resourceLimitsQos.max_samples_per_instance, q.resource_limits().max_samples_per_instance) << profile;
  EXPECT_EQ(a.topic.resourceLimitsQos.allocated_samples, q.resource_limits().allocated_samples) << profile;
  EXPECT_EQ(a.qos.m_durability.kind, q.durability().kind) << profile;
  EXPECT_EQ(a.qos.m_reliability.kind, q.reliability().kind) << profile;
  EXPECT_EQ(a.qos.m_reliability.max_blocking_time, q.reliability().max_blocking_time) << profile;
  EXPECT_EQ(a.historyMemoryPolicy, q.endpoint().history_memory_policy) << profile;
}

TEST_F(EndpointQos, DeployProfilesEqualTheCodeDefaults) {
  for (Topic t : kAllTopics) {
    const std::string writer = std::string(topic_name(t)) + ".writer";
    const std::string reader = std::string(topic_name(t)) + ".reader";
    eprosima::fastrtps::PublisherAttributes pa;
    eprosima::fastrtps::SubscriberAttributes sa;
    ASSERT_EQ(XMLProfileManager::fillPublisherAttributes(writer, pa, false), XMLP_ret::XML_OK) << writer << " missing";
    ASSERT_EQ(XMLProfileManager::fillSubscriberAttributes(reader, sa, false), XMLP_ret::XML_OK) << reader << " missing";
    expect_same(pa, default_writer_qos(t), writer);
    expect_same(sa, default_reader_qos(t), reader);
  }
}

TEST_F(EndpointQos, DefaultsAreReliableDurableAndBounded) {
  for (Topic t : kAllTopics) {
    const fdds::DataWriterQos w = default_writer_qos(t);
    EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    EXPECT_EQ(w.history().depth, 1);
    EXPECT_GT(w.resource_limits().max_instances, 0) << topic_name(t) << ": unbounded";
    EXPECT_EQ(w.durability().kind, t == Topic::kGraspResult ? fdds::VOLATILE_DURABILITY_QOS
                                                            : fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  }
}

TEST_F(EndpointQos, ParticipantUsesTheProfiles) {
  ParticipantOptions o;
  o.domain = GBC_TEST_DOMAIN;
  o.name = "endpoint_qos_test";
  Participant p(o);
  EXPECT_EQ(p.writer_qos(Topic::kSegmentedMesh).resource_limits().max_instances,
            topic_limits(Topic::kSegmentedMesh).writer_instances);
  EXPECT_NE(p.create_writer(Topic::kMeshRequest), nullptr);
  EXPECT_NE(p.create_reader(Topic::kGraspResult), nullptr);
}

TEST_F(EndpointQos, MissingQosFileIsNamed) {
  ParticipantOptions o;
  o.domain = GBC_TEST_DOMAIN;
  o.qos_file = "/nonexistent/qos.xml";
  try {
    Participant p(o);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the DDS QoS profiles file '/nonexistent/qos.xml' does not exist (--qos FILE)");
  }
}

}  // namespace
}  // namespace gbc::dds
