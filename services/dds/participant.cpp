#include "dds/participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "dds/checked_pub_sub_type.h"
#include "dds/endpoint_qos.h"
#include "gbc/GraspResultPubSubTypes.h"
#include "gbc/HandleChoicePubSubTypes.h"
#include "gbc/MeshRequestPubSubTypes.h"
#include "gbc/PartModelsPubSubTypes.h"
#include "gbc/SegmentedMeshPubSubTypes.h"
#include "gbc/ServiceStatusPubSubTypes.h"

namespace gbc::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

// Fast DDS keeps profiles process-wide: load each file once.
bool load_qos_file(const std::string& path) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  if (loaded.count(path) != 0) return true;
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("the DDS QoS profiles file '" + path + "' does not exist (--qos FILE)");
  }
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("Fast DDS could not load the QoS profiles file '" + path + "'");
  }
  loaded.insert(path);
  return true;
}

// Fast DDS logs to stdout by default, into the JSON a tool prints there (gbc submit --json); its
// warnings and errors (the security plugins' above all) go to stderr instead, with gbc's own logs.
void log_fastdds_to_stderr() {
  static std::once_flag once;
  std::call_once(once, [] {
    fdds::Log::ClearConsumers();
    fdds::Log::RegisterConsumer(std::unique_ptr<fdds::LogConsumer>(new fdds::StdoutErrConsumer()));
  });
}

bool has_writer_profile(const std::string& name) {
  eprosima::fastrtps::PublisherAttributes attributes;
  return eprosima::fastrtps::xmlparser::XMLProfileManager::fillPublisherAttributes(name, attributes, false) ==
         eprosima::fastrtps::xmlparser::XMLP_ret::XML_OK;
}

bool has_reader_profile(const std::string& name) {
  eprosima::fastrtps::SubscriberAttributes attributes;
  return eprosima::fastrtps::xmlparser::XMLProfileManager::fillSubscriberAttributes(name, attributes, false) ==
         eprosima::fastrtps::xmlparser::XMLP_ret::XML_OK;
}

}  // namespace

fdds::TypeSupport topic_type_support(Topic topic) {
  switch (topic) {
    case Topic::kMeshRequest: return fdds::TypeSupport(new CheckedPubSubType<gbc::msg::MeshRequestPubSubType>());
    case Topic::kSegmentedMesh: return fdds::TypeSupport(new CheckedPubSubType<gbc::msg::SegmentedMeshPubSubType>());
    case Topic::kPartModels: return fdds::TypeSupport(new CheckedPubSubType<gbc::msg::PartModelsPubSubType>());
    case Topic::kHandleChoice: return fdds::TypeSupport(new CheckedPubSubType<gbc::msg::HandleChoicePubSubType>());
    case Topic::kGraspResult: return fdds::TypeSupport(new CheckedPubSubType<gbc::msg::GraspResultPubSubType>());
    case Topic::kServiceStatus: return fdds::TypeSupport(new CheckedPubSubType<gbc::msg::ServiceStatusPubSubType>());
  }
  throw std::logic_error("topic_type_support: unknown topic");
}

Participant::Participant(const ParticipantOptions& options) : domain_(options.domain) {
  if (options.domain < 0 || options.domain > 232) {
    throw std::runtime_error("DDS domain must be in [0, 232], got " + std::to_string(options.domain));
  }
  log_fastdds_to_stderr();
  fdds::DomainParticipantFactory* factory = fdds::DomainParticipantFactory::get_instance();
  factory->load_profiles();  // FASTRTPS_DEFAULT_PROFILES_FILE (or DEFAULT_FASTRTPS_PROFILES.xml) once
  if (!options.qos_file.empty()) have_profiles_ = load_qos_file(options.qos_file);
  fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
  if (!options.name.empty()) qos.name(options.name);
  const bool secure = !options.security.dir.empty();
  if (secure && !(options.security.stall_seconds > 0)) {
    throw std::runtime_error("the DDS Security handshake stall time must be > 0 s, got " +
                             std::to_string(options.security.stall_seconds));
  }
  if (secure) {
    // Checks the files first: Fast DDS would only say that the participant was not created.
    const eprosima::fastrtps::rtps::PropertyPolicy policy = security_properties(options.security, options.domain);
    for (const auto& property : policy.properties()) qos.properties().properties().push_back(property);
  }
  // The watch takes no entity status (mask none): readers and writers keep their own listeners.
  if (secure) watch_ = std::make_unique<HandshakeWatch>();
  participant_ = factory->create_participant(options.domain, qos, watch_.get(), fdds::StatusMask::none());
  if (participant_ == nullptr && secure) {
    throw std::runtime_error("Fast DDS refused the DDS Security files of identity '" + options.security.identity +
                             "' in " + options.security.dir + " on domain " + std::to_string(options.domain) +
                             " (its error above says why)");
  }
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create a DDS participant on domain " + std::to_string(options.domain) +
                             " (check FASTRTPS_DEFAULT_PROFILES_FILE)");
  }
  if (watch_ != nullptr) {
    std::ostringstream prefix;
    prefix << participant_->guid().guidPrefix;
    watch_->start_guard(prefix.str(), options.name.empty() ? "gbc" : options.name, std::chrono::steady_clock::now(),
                        options.security);
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    if (watch_ != nullptr) watch_->stop_guard();
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw std::runtime_error("cannot create a DDS publisher and subscriber");
  }
}

Participant::~Participant() {
  if (watch_ != nullptr) watch_->stop_guard();  // no restart while the participant goes away
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

fdds::TypeSupport Participant::type_support(Topic t) {
  auto it = types_.find(t);
  if (it != types_.end()) return it->second;
  fdds::TypeSupport type = topic_type_support(t);
  // No TypeObject / TypeInformation in discovery: Fast DDS 2.9 crashes while building a dynamic
  // type from a peer's TypeObject that holds a sequence of bounded strings
  // (ServiceStatus.working_on; TypeNamesGenerator::get_sequence_type_name), and peers of another
  // vendor match on type names anyway.
  type->auto_fill_type_information(false);
  type->auto_fill_type_object(false);
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(std::string("cannot register the DDS type ") + type_name(t));
  }
  types_.emplace(t, type);
  return type;
}

fdds::Topic* Participant::topic(Topic t) {
  auto it = topics_.find(t);
  if (it != topics_.end()) return it->second;
  const fdds::TypeSupport type = type_support(t);
  fdds::Topic* created = participant_->create_topic(topic_name(t), type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (created == nullptr) throw std::runtime_error(std::string("cannot create the DDS topic ") + topic_name(t));
  topics_.emplace(t, created);
  return created;
}

fdds::DataWriterQos Participant::writer_qos(Topic t) const {
  fdds::DataWriterQos qos = default_writer_qos(t);
  const std::string profile = std::string(topic_name(t)) + ".writer";
  if (have_profiles_ && has_writer_profile(profile)) publisher_->get_datawriter_qos_from_profile(profile, qos);
  return qos;
}

fdds::DataReaderQos Participant::reader_qos(Topic t) const {
  fdds::DataReaderQos qos = default_reader_qos(t);
  const std::string profile = std::string(topic_name(t)) + ".reader";
  if (have_profiles_ && has_reader_profile(profile)) subscriber_->get_datareader_qos_from_profile(profile, qos);
  return qos;
}

fdds::DataWriter* Participant::create_writer(Topic t, fdds::DataWriterListener* listener) {
  return create_writer(t, writer_qos(t), listener);
}

fdds::DataReader* Participant::create_reader(Topic t, fdds::DataReaderListener* listener) {
  return create_reader(t, reader_qos(t), listener);
}

fdds::DataWriter* Participant::create_writer(Topic t, const fdds::DataWriterQos& qos,
                                             fdds::DataWriterListener* listener) {
  fdds::DataWriter* w = publisher_->create_datawriter(topic(t), qos, listener);
  if (w == nullptr) throw std::runtime_error(std::string("cannot create a DDS writer of ") + topic_name(t));
  return w;
}

fdds::DataReader* Participant::create_reader(Topic t, const fdds::DataReaderQos& qos,
                                             fdds::DataReaderListener* listener) {
  fdds::DataReader* r = subscriber_->create_datareader(topic(t), qos, listener);
  if (r == nullptr) throw std::runtime_error(std::string("cannot create a DDS reader of ") + topic_name(t));
  return r;
}

void Participant::delete_reader(fdds::DataReader* reader) {
  if (reader == nullptr) return;
  reader->set_listener(nullptr);
  subscriber_->delete_datareader(reader);
}

}  // namespace gbc::dds
