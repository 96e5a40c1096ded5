#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <map>
#include <memory>
#include <string>

#include "dds/handshake_watch.h"
#include "dds/participant_security.h"
#include "dds/topics.h"

namespace gbc::dds {

/// A new type support of a gbc topic's type (gbc::msg::<Type>PubSubType), usable without a
/// participant (serializing a sample offline, gbc record).
eprosima::fastdds::dds::TypeSupport topic_type_support(Topic topic);

/// How a gbc process joins DDS.
struct ParticipantOptions {
  int domain = 0;           ///< DDS domain id, [0, 232]; keep <= 100 (DESIGN.md)
  std::string name;         ///< participant name: the instance name ("fitter-2@hostA") or the tool's
  /// Endpoint QoS profiles ("<topic>.writer" / ".reader"), loaded before any endpoint; empty:
  /// the code defaults of endpoint_qos.h. The participant's own profile (transports, lease)
  /// comes, as usual for Fast DDS, from FASTRTPS_DEFAULT_PROFILES_FILE (deploy/dds/local.xml).
  std::string qos_file = GBC_DEFAULT_QOS_FILE;
  /// DDS Security (--secure DIR and the identity); empty dir: none (see participant_security.h).
  SecurityOptions security;
};

/// One DDS domain participant of a gbc process with its publisher and subscriber, the gbc
/// types registered on demand and one DDS topic per gbc Topic. Owns every entity it creates
/// (deleted with it). Not copyable.
class Participant {
 public:
  /// @throws std::runtime_error naming the domain or file when the participant cannot be
  ///         created or the QoS file cannot be loaded.
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// A writer of `topic` with its profile's QoS (or the default). @throws std::runtime_error.
  eprosima::fastdds::dds::DataWriter* create_writer(Topic topic,
                                                    eprosima::fastdds::dds::DataWriterListener* listener = nullptr);

  /// A reader of `topic` with its profile's QoS (or the default); the listener gets every
  /// status. @throws std::runtime_error.
  eprosima::fastdds::dds::DataReader* create_reader(Topic topic,
                                                    eprosima::fastdds::dds::DataReaderListener* listener = nullptr);

  /// The same, with a QoS given by the caller (tools that override durability or history).
  eprosima::fastdds::dds::DataWriter* create_writer(Topic topic, const eprosima::fastdds::dds::DataWriterQos& qos,
                                                    eprosima::fastdds::dds::DataWriterListener* listener = nullptr);
  eprosima::fastdds::dds::DataReader* create_reader(Topic topic, const eprosima::fastdds::dds::DataReaderQos& qos,
                                                    eprosima::fastdds::dds::DataReaderListener* listener = nullptr);

  /// Deletes a reader made here (no listener call runs after it returns).
  void delete_reader(eprosima::fastdds::dds::DataReader* reader);

  /// The QoS create_writer / create_reader use for `topic`.
  eprosima::fastdds::dds::DataWriterQos writer_qos(Topic topic) const;
  eprosima::fastdds::dds::DataReaderQos reader_qos(Topic topic) const;

  /// The registered type support of `topic` (for serializing samples, gbc record).
  eprosima::fastdds::dds::TypeSupport type_support(Topic topic);

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  int domain() const { return domain_; }

  /// The handshakes of a secured participant (who was announced, who authorized); nullptr
  /// without --secure.
  const HandshakeWatch* handshakes() const { return watch_.get(); }

 private:
  eprosima::fastdds::dds::Topic* topic(Topic topic);

  int domain_ = 0;
  bool have_profiles_ = false;
  std::unique_ptr<HandshakeWatch> watch_;  // participant_'s listener; deleted after it (~Participant)
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<Topic, eprosima::fastdds::dds::Topic*> topics_;
  std::map<Topic, eprosima::fastdds::dds::TypeSupport> types_;
};

}  // namespace gbc::dds
