#pragma once

// Recording and replay of gbc topics (gbc record / gbc replay, issue 7).
//
// A recording is one SQLite file in a rosbag2-like schema, readable with the `sqlite3` shell:
//
//   CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,
//                       serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);
//   CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL,
//                         timestamp INTEGER NOT NULL, data BLOB NOT NULL);
//   CREATE INDEX timestamp_idx ON messages(timestamp ASC);
//
//  - topics.name is the DDS topic name ("gbc/MeshRequest"), type the IDL type name
//    ("gbc::msg::MeshRequest"), serialization_format "cdr", offered_qos_profiles a short YAML text
//    of the QoS the recorder's reader used (qos_yaml);
//  - messages.timestamp is the reception time, ns since the Unix epoch (wall clock of the
//    recording host); data is the sample's serialized payload exactly as the type support writes it
//    on the wire: the 4-byte encapsulation header (00 01 00 00 for little-endian plain CDR) followed
//    by the CDR body. Only valid samples are recorded (no dispose / unregister notifications).
//
//   sqlite3 run.db3 "select t.name, count(*) from messages m join topics t on t.id = m.topic_id group by t.name"
//
// The file is written in WAL mode with one transaction per sample, so a recorder that is killed
// loses at most the sample being written, and the file can be read while it is being written.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds/participant.h"
#include "dds/topics.h"

struct sqlite3;
struct sqlite3_stmt;

namespace gbc::dds {

/// A recording file that cannot be created, written or read (the message names the file and the cause).
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One row of `topics`.
struct RecordedTopic {
  std::int64_t id = 0;
  std::string name;                       ///< DDS topic name, e.g. "gbc/MeshRequest"
  std::string type;                       ///< IDL type name, e.g. "gbc::msg::MeshRequest"
  std::string serialization_format = "cdr";
  std::string offered_qos_profiles;       ///< YAML text (qos_yaml)
};

/// One row of `messages`.
struct RecordedMessage {
  std::int64_t id = 0;
  std::int64_t topic_id = 0;
  std::int64_t timestamp_ns = 0;   ///< reception time, ns since the epoch
  std::vector<std::uint8_t> data;  ///< serialized payload, encapsulation header included
};

/// Writes a recording. Not thread-safe (Recorder serialises its callers).
class RecordingWriter {
 public:
  /// Creates `path` with the schema. An existing file is refused unless `overwrite` (then it is
  /// replaced). @throws RecordingError naming the file.
  explicit RecordingWriter(const std::string& path, bool overwrite = false);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  /// Adds a row to `topics` and returns its id. @throws RecordingError.
  std::int64_t add_topic(const std::string& name, const std::string& type, const std::string& offered_qos_profiles,
                         const std::string& serialization_format = "cdr");

  /// Adds one message (its own transaction). @throws RecordingError (e.g. disk full).
  void write(std::int64_t topic_id, std::int64_t timestamp_ns, const std::uint8_t* data, std::size_t size);
  void write(std::int64_t topic_id, std::int64_t timestamp_ns, const std::vector<std::uint8_t>& data) {
    write(topic_id, timestamp_ns, data.data(), data.size());
  }

  /// Messages written so far.
  std::uint64_t message_count() const { return messages_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_message_ = nullptr;
  std::uint64_t messages_ = 0;
};

/// Reads a recording (opened read-only).
class RecordingReader {
 public:
  /// @throws RecordingError when the file is missing, not SQLite, or lacks the two tables.
  explicit RecordingReader(const std::string& path);
  ~RecordingReader();
  RecordingReader(const RecordingReader&) = delete;
  RecordingReader& operator=(const RecordingReader&) = delete;

  /// Every row of `topics`, by id.
  const std::vector<RecordedTopic>& topics() const { return topics_; }
  /// The topic row named `name` ("gbc/MeshRequest"), if any.
  std::optional<RecordedTopic> find_topic(const std::string& name) const;

  /// Messages of one topic.
  std::uint64_t message_count(std::int64_t topic_id) const;

  /// Calls `visit` for every message of `topic_ids` (every topic when empty) in timestamp order
  /// (ties in insertion order), streaming (one message in memory at a time); `visit` returns false
  /// to stop. @throws RecordingError on a read error.
  void for_each_message(const std::vector<std::int64_t>& topic_ids,
                        const std::function<bool(const RecordedMessage&)>& visit) const;

  /// All of them at once (small recordings, tests).
  std::vector<RecordedMessage> messages(const std::vector<std::int64_t>& topic_ids = {}) const;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
  std::vector<RecordedTopic> topics_;
};

/// A sample's serialized payload (encapsulation header + CDR), as written on the wire.
/// @param sample points to the type's C++ sample (e.g. gbc::msg::GraspResult).
/// @throws std::runtime_error when the type support fails to serialize it.
std::vector<std::uint8_t> serialize_sample(eprosima::fastdds::dds::TypeSupport type, void* sample);

/// The inverse: fills `sample` from a payload. @return false when the bytes do not decode.
bool deserialize_sample(eprosima::fastdds::dds::TypeSupport type, const std::vector<std::uint8_t>& data, void* sample);

/// A short YAML text of a reader's (or writer's) QoS: reliability, durability, history, depth,
/// resource limits, e.g. "reliability: RELIABLE\ndurability: TRANSIENT_LOCAL\nhistory: KEEP_LAST\n...".
std::string qos_yaml(const eprosima::fastdds::dds::DataReaderQos& qos);
std::string qos_yaml(const eprosima::fastdds::dds::DataWriterQos& qos);

/// Records the samples of some gbc topics into a RecordingWriter while it lives: one reader per
/// topic with the topic's reader QoS (Participant::reader_qos: RELIABLE, and TRANSIENT_LOCAL on the
/// pipeline topics, so a recorder started late still gets the samples of unfinished requests that
/// writers keep), every valid sample taken at once, serialized and stored with its reception time.
/// Adds the topics' rows at construction, so a recording of a quiet system still lists them.
class Recorder {
 public:
  /// @param topics the topics to record (each once; duplicates are ignored).
  /// @throws std::runtime_error (DDS) or RecordingError.
  Recorder(Participant& participant, RecordingWriter& writer, const std::vector<Topic>& topics);
  /// Stops (see stop).
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Deletes the readers: no sample is written after it returns. Idempotent.
  void stop();

  /// Samples stored so far, per recorded topic (0 for a topic that saw none).
  std::map<Topic, std::uint64_t> counts() const;
  std::uint64_t total() const;
  /// Samples that could not be stored (serialization or SQLite failures) and the latest cause.
  std::uint64_t errors() const;
  std::string last_error() const;

 private:
  class TopicListener;
  void store(Topic topic, std::int64_t topic_id, const std::vector<std::uint8_t>& data, std::int64_t stamp_ns);

  Participant& participant_;
  RecordingWriter& writer_;
  std::vector<std::unique_ptr<TopicListener>> listeners_;
  std::vector<eprosima::fastdds::dds::DataReader*> readers_;
  mutable std::mutex mutex_;  // guards writer_ and everything below
  std::map<Topic, std::uint64_t> counts_;
  std::uint64_t errors_ = 0;
  std::string last_error_;
  bool stopped_ = false;
};

/// How replay publishes a recording.
struct ReplayOptions {
  /// Topics to publish; empty: every gbc topic present in the recording except gbc/ServiceStatus
  /// (heartbeats of processes that are gone would make live services see phantom peers; name it
  /// to replay it).
  std::vector<Topic> topics;
  double rate = 1.0;                 ///< original inter-sample gaps divided by this (> 0)
  bool as_fast_as_possible = false;  ///< no gaps at all
  /// Wait at most this long for every writer to match at least one reader before publishing.
  std::chrono::milliseconds wait_for_readers{5000};
  /// After publishing, wait at most this long (per writer) for the readers' acknowledgments.
  std::chrono::milliseconds ack_timeout{5000};
  /// Polled while waiting and between samples; true stops the replay early (e.g. on SIGINT).
  std::function<bool()> stop_requested;
  /// Progress lines ("waiting for readers of gbc/HandleChoice"...); may be empty.
  std::function<void(const std::string&)> log;
};

/// What replay did.
struct ReplayReport {
  std::map<Topic, std::uint64_t> sent;           ///< samples published, per replayed topic
  std::map<Topic, bool> matched;                 ///< whether the writer had a reader before publishing
  std::uint64_t undecodable = 0;                 ///< messages whose bytes did not deserialize (skipped)
  std::uint64_t write_failures = 0;              ///< DataWriter::write refusals (skipped)
  std::string last_write_error;                  ///< the latest refusal: topic and Fast DDS return code
  std::vector<std::string> skipped_topics;       ///< recorded topics not replayed, with why
  bool acknowledged = true;                      ///< every writer's samples were acknowledged in time
  bool stopped = false;                          ///< stop_requested ended it early
};

/// Publishes a recording again: one writer per replayed topic (Participant::writer_qos, with its
/// instance limits raised to the topic's message count so that a recording longer than the
/// writer's limits still goes out; KEEP_LAST 1 per instance, as the original writers: a later
/// sample of the same instance, e.g. a heartbeat, replaces an unacknowledged earlier one), waits for
/// readers (options.wait_for_readers), publishes every message deserialized into its typed sample in
/// timestamp order with the original gaps divided by options.rate (or none), then waits for the
/// acknowledgments. Messages of topics that are not gbc's, or whose type differs from gbc's, are
/// skipped (listed in skipped_topics).
/// @throws std::invalid_argument for rate <= 0; std::runtime_error (DDS) or RecordingError.
ReplayReport replay(Participant& participant, const RecordingReader& recording, const ReplayOptions& options);

}  // namespace gbc::dds
