#include "dds/recording.h"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

#include "dds/stage_runtime.h"
#include "gbc/GraspResultPubSubTypes.h"
#include "gbc/HandleChoicePubSubTypes.h"
#include "gbc/MeshRequestPubSubTypes.h"
#include "gbc/PartModelsPubSubTypes.h"
#include "gbc/SegmentedMeshPubSubTypes.h"
#include "gbc/ServiceStatusPubSubTypes.h"

namespace gbc::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

constexpr const char* kSchema =
    "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
    "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
    "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, "
    "data BLOB NOT NULL);"
    "CREATE INDEX timestamp_idx ON messages(timestamp ASC);";

std::string sqlite_error(sqlite3* db, const std::string& path, const std::string& what) {
  return "recording '" + path + "': " + what + ": " + (db != nullptr ? sqlite3_errmsg(db) : "out of memory");
}

void exec(sqlite3* db, const std::string& path, const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message != nullptr ? message : "unknown error";
    sqlite3_free(message);
    throw RecordingError("recording '" + path + "': " + text);
  }
}

// A prepared statement, finalized on scope exit.
struct Statement {
  sqlite3_stmt* stmt = nullptr;
  Statement(sqlite3* db, const std::string& path, const std::string& sql) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
      throw RecordingError(sqlite_error(db, path, "cannot prepare '" + sql + "'"));
    }
  }
  ~Statement() { sqlite3_finalize(stmt); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
};

std::string column_text(sqlite3_stmt* stmt, int column) {
  const unsigned char* text = sqlite3_column_text(stmt, column);
  return text != nullptr ? reinterpret_cast<const char*>(text) : "";
}

const char* reliability_text(fdds::ReliabilityQosPolicyKind kind) {
  return kind == fdds::RELIABLE_RELIABILITY_QOS ? "RELIABLE" : "BEST_EFFORT";
}

const char* durability_text(fdds::DurabilityQosPolicyKind kind) {
  switch (kind) {
    case fdds::VOLATILE_DURABILITY_QOS: return "VOLATILE";
    case fdds::TRANSIENT_LOCAL_DURABILITY_QOS: return "TRANSIENT_LOCAL";
    case fdds::TRANSIENT_DURABILITY_QOS: return "TRANSIENT";
    case fdds::PERSISTENT_DURABILITY_QOS: return "PERSISTENT";
  }
  return "UNKNOWN";
}

template <class Qos>
std::string yaml_of(const Qos& q) {
  std::ostringstream out;
  out << "reliability: " << reliability_text(q.reliability().kind) << "\n"
      << "durability: " << durability_text(q.durability().kind) << "\n"
      << "history: " << (q.history().kind == fdds::KEEP_LAST_HISTORY_QOS ? "KEEP_LAST" : "KEEP_ALL") << "\n"
      << "depth: " << q.history().depth << "\n"
      << "max_samples: " << q.resource_limits().max_samples << "\n"
      << "max_instances: " << q.resource_limits().max_instances << "\n"
      << "max_samples_per_instance: " << q.resource_limits().max_samples_per_instance << "\n";
  return out.str();
}

// A sample of a type support's type, deleted with it.
struct TypedSample {
  fdds::TypeSupport type;
  void* data;
  explicit TypedSample(fdds::TypeSupport t) : type(std::move(t)), data(type.create_data()) {}
  ~TypedSample() { type.delete_data(data); }
  TypedSample(const TypedSample&) = delete;
  TypedSample& operator=(const TypedSample&) = delete;
};

std::int64_t wall_ns_of(const eprosima::fastrtps::rtps::Time_t& t) {
  const std::int64_t ns = t.to_ns();
  return ns > 0 ? ns : wall_clock_ns();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// RecordingWriter

RecordingWriter::RecordingWriter(const std::string& path, bool overwrite) : path_(path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    if (!overwrite) throw RecordingError("recording '" + path + "' already exists (remove it or choose another --out)");
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) std::filesystem::remove(path + suffix, ec);
    if (std::filesystem::exists(path)) throw RecordingError("recording '" + path + "' exists and cannot be removed");
  }
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr) !=
      SQLITE_OK) {
    const std::string message = sqlite_error(db_, path, "cannot create it");
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordingError(message);
  }
  try {
    // WAL: a reader (sqlite3 shell) may look while it is written; NORMAL: no fsync per sample, a
    // killed recorder still leaves a consistent file with every committed sample.
    exec(db_, path_, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
    exec(db_, path_, kSchema);
    if (sqlite3_prepare_v2(db_, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?, ?, ?)", -1,
                           &insert_message_, nullptr) != SQLITE_OK) {
      throw RecordingError(sqlite_error(db_, path_, "cannot prepare the message insert"));
    }
  } catch (...) {
    sqlite3_finalize(insert_message_);
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

RecordingWriter::~RecordingWriter() {
  sqlite3_finalize(insert_message_);
  if (db_ != nullptr) sqlite3_close(db_);  // the last connection checkpoints and removes the WAL file
}

std::int64_t RecordingWriter::add_topic(const std::string& name, const std::string& type,
                                        const std::string& offered_qos_profiles,
                                        const std::string& serialization_format) {
  Statement s(db_, path_,
              "INSERT INTO topics(name, type, serialization_format, offered_qos_profiles) VALUES(?, ?, ?, ?)");
  sqlite3_bind_text(s.stmt, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.stmt, 2, type.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.stmt, 3, serialization_format.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.stmt, 4, offered_qos_profiles.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.stmt) != SQLITE_DONE) throw RecordingError(sqlite_error(db_, path_, "cannot add topic " + name));
  return sqlite3_last_insert_rowid(db_);
}

void RecordingWriter::write(std::int64_t topic_id, std::int64_t timestamp_ns, const std::uint8_t* data,
                            std::size_t size) {
  sqlite3_reset(insert_message_);
  sqlite3_clear_bindings(insert_message_);
  sqlite3_bind_int64(insert_message_, 1, topic_id);
  sqlite3_bind_int64(insert_message_, 2, timestamp_ns);
  // A zero-length blob must still be a blob, not NULL (data is NOT NULL).
  static const std::uint8_t kEmpty = 0;
  sqlite3_bind_blob64(insert_message_, 3, size > 0 ? data : &kEmpty, static_cast<sqlite3_uint64>(size),
                      SQLITE_STATIC);
  const int rc = sqlite3_step(insert_message_);
  sqlite3_reset(insert_message_);
  if (rc != SQLITE_DONE) throw RecordingError(sqlite_error(db_, path_, "cannot store a message"));
  ++messages_;
}

// ---------------------------------------------------------------------------------------------
// RecordingReader

RecordingReader::RecordingReader(const std::string& path) : path_(path) {
  if (!std::filesystem::is_regular_file(path)) throw RecordingError("recording '" + path + "' does not exist");
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK) {
    const std::string message = sqlite_error(db_, path, "cannot open it");
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordingError(message);
  }
  try {
    Statement s(db_, path_, "SELECT id, name, type, serialization_format, offered_qos_profiles FROM topics ORDER BY id");
    int rc;
    while ((rc = sqlite3_step(s.stmt)) == SQLITE_ROW) {
      RecordedTopic t;
      t.id = sqlite3_column_int64(s.stmt, 0);
      t.name = column_text(s.stmt, 1);
      t.type = column_text(s.stmt, 2);
      t.serialization_format = column_text(s.stmt, 3);
      t.offered_qos_profiles = column_text(s.stmt, 4);
      topics_.push_back(std::move(t));
    }
    if (rc != SQLITE_DONE) throw RecordingError(sqlite_error(db_, path_, "cannot read its topics"));
    Statement m(db_, path_, "SELECT id, topic_id, timestamp, data FROM messages LIMIT 0");
  } catch (const RecordingError& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordingError(std::string(e.what()) + " (not a gbc recording?)");
  }
}

RecordingReader::~RecordingReader() {
  if (db_ != nullptr) sqlite3_close(db_);
}

std::optional<RecordedTopic> RecordingReader::find_topic(const std::string& name) const {
  for (const RecordedTopic& t : topics_) {
    if (t.name == name) return t;
  }
  return std::nullopt;
}

std::uint64_t RecordingReader::message_count(std::int64_t topic_id) const {
  Statement s(db_, path_, "SELECT count(*) FROM messages WHERE topic_id = ?");
  sqlite3_bind_int64(s.stmt, 1, topic_id);
  if (sqlite3_step(s.stmt) != SQLITE_ROW) throw RecordingError(sqlite_error(db_, path_, "cannot count messages"));
  return static_cast<std::uint64_t>(sqlite3_column_int64(s.stmt, 0));
}

void RecordingReader::for_each_message(const std::vector<std::int64_t>& topic_ids,
                                       const std::function<bool(const RecordedMessage&)>& visit) const {
  std::string sql = "SELECT id, topic_id, timestamp, data FROM messages";
  if (!topic_ids.empty()) {
    sql += " WHERE topic_id IN (";
    for (std::size_t i = 0; i < topic_ids.size(); ++i) sql += (i ? ", " : "") + std::to_string(topic_ids[i]);
    sql += ")";
  }
  sql += " ORDER BY timestamp, id";
  Statement s(db_, path_, sql);
  RecordedMessage m;
  int rc;
  while ((rc = sqlite3_step(s.stmt)) == SQLITE_ROW) {
    m.id = sqlite3_column_int64(s.stmt, 0);
    m.topic_id = sqlite3_column_int64(s.stmt, 1);
    m.timestamp_ns = sqlite3_column_int64(s.stmt, 2);
    const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(s.stmt, 3));
    const int size = sqlite3_column_bytes(s.stmt, 3);
    m.data.assign(blob, blob + (blob != nullptr ? size : 0));
    if (!visit(m)) return;
  }
  if (rc != SQLITE_DONE) throw RecordingError(sqlite_error(db_, path_, "cannot read its messages"));
}

std::vector<RecordedMessage> RecordingReader::messages(const std::vector<std::int64_t>& topic_ids) const {
  std::vector<RecordedMessage> out;
  for_each_message(topic_ids, [&](const RecordedMessage& m) {
    out.push_back(m);
    return true;
  });
  return out;
}

// ---------------------------------------------------------------------------------------------
// Serialization

std::vector<std::uint8_t> serialize_sample(fdds::TypeSupport type, void* sample) {
  const std::uint32_t size = type.get_serialized_size_provider(sample)();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(size);  // zero-filled: padding bytes are 0
  if (!type.serialize(sample, &payload)) {
    throw std::runtime_error(std::string("cannot serialize a sample of ") + type.get_type_name());
  }
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

bool deserialize_sample(fdds::TypeSupport type, const std::vector<std::uint8_t>& data, void* sample) {
  if (data.size() < 4) return false;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(data.size()));
  std::memcpy(payload.data, data.data(), data.size());
  payload.length = static_cast<std::uint32_t>(data.size());
  try {
    return type.deserialize(&payload, sample);
  } catch (const std::exception&) {  // fastcdr throws BadParamException etc. on garbage
    return false;
  }
}

std::string qos_yaml(const fdds::DataReaderQos& qos) { return yaml_of(qos); }
std::string qos_yaml(const fdds::DataWriterQos& qos) { return yaml_of(qos); }

// ---------------------------------------------------------------------------------------------
// Recorder

class Recorder::TopicListener : public fdds::DataReaderListener {
 public:
  TopicListener(Recorder& recorder, Topic topic, std::int64_t topic_id, fdds::TypeSupport type)
      : recorder_(recorder), topic_(topic), topic_id_(topic_id), type_(std::move(type)) {}

  void on_data_available(fdds::DataReader* reader) override {
    for (;;) {
      TypedSample sample(type_);  // fresh per take: no sample carries a previous one's members
      fdds::SampleInfo info;
      if (reader->take_next_sample(sample.data, &info) != ReturnCode_t::RETCODE_OK) break;
      if (!info.valid_data) continue;  // dispose / unregister notifications are not recorded
      try {
        recorder_.store(topic_, topic_id_, serialize_sample(type_, sample.data), wall_ns_of(info.reception_timestamp));
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(recorder_.mutex_);
        ++recorder_.errors_;
        recorder_.last_error_ = e.what();
      }
    }
  }

 private:
  Recorder& recorder_;
  Topic topic_;
  std::int64_t topic_id_;
  fdds::TypeSupport type_;
};

Recorder::Recorder(Participant& participant, RecordingWriter& writer, const std::vector<Topic>& topics)
    : participant_(participant), writer_(writer) {
  std::set<Topic> seen;
  try {
    for (Topic t : topics) {
      if (!seen.insert(t).second) continue;
      const fdds::DataReaderQos qos = participant_.reader_qos(t);
      std::int64_t id;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        id = writer_.add_topic(topic_name(t), type_name(t), qos_yaml(qos));
        counts_[t] = 0;
      }
      listeners_.push_back(std::make_unique<TopicListener>(*this, t, id, participant_.type_support(t)));
      readers_.push_back(participant_.create_reader(t, qos, listeners_.back().get()));
    }
  } catch (...) {
    stop();
    throw;
  }
}

Recorder::~Recorder() { stop(); }

void Recorder::stop() {
  for (fdds::DataReader* r : readers_) participant_.delete_reader(r);
  readers_.clear();
  std::lock_guard<std::mutex> lock(mutex_);
  stopped_ = true;
}

void Recorder::store(Topic topic, std::int64_t topic_id, const std::vector<std::uint8_t>& data, std::int64_t stamp_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopped_) return;
  writer_.write(topic_id, stamp_ns, data);
  ++counts_[topic];
}

std::map<Topic, std::uint64_t> Recorder::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

std::uint64_t Recorder::total() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::uint64_t n = 0;
  for (const auto& [topic, count] : counts_) n += count;
  return n;
}

std::uint64_t Recorder::errors() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return errors_;
}

std::string Recorder::last_error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_error_;
}

// ---------------------------------------------------------------------------------------------
// Replay

namespace {

// Sleeps until `until` in short steps; false when stop() asked to stop.
bool sleep_until(std::chrono::steady_clock::time_point until, const std::function<bool()>& stop) {
  for (;;) {
    if (stop && stop()) return false;
    const auto now = std::chrono::steady_clock::now();
    if (now >= until) return true;
    std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(until - now, std::chrono::milliseconds(50)));
  }
}

}  // namespace

ReplayReport replay(Participant& participant, const RecordingReader& recording, const ReplayOptions& options) {
  if (!(options.rate > 0.0) || !std::isfinite(options.rate)) {
    throw std::invalid_argument("replay rate must be a finite number > 0, got " + std::to_string(options.rate));
  }
  auto log = [&](const std::string& text) {
    if (options.log) options.log(text);
  };
  ReplayReport report;
  const std::set<Topic> wanted(options.topics.begin(), options.topics.end());

  struct Channel {
    Topic topic;
    fdds::TypeSupport type;
    fdds::DataWriter* writer = nullptr;
  };
  std::map<std::int64_t, Channel> channels;  // by topic id of the recording
  for (const RecordedTopic& rt : recording.topics()) {
    Topic topic;
    try {
      topic = parse_topic(rt.name);
    } catch (const std::invalid_argument&) {
      report.skipped_topics.push_back(rt.name + " (not a gbc topic)");
      continue;
    }
    if (rt.name != topic_name(topic)) {  // parse_topic also takes the short form: a stored name must be full
      report.skipped_topics.push_back(rt.name + " (not a gbc topic name)");
      continue;
    }
    if (wanted.empty() ? topic == Topic::kServiceStatus : wanted.count(topic) == 0) {
      report.skipped_topics.push_back(rt.name + " (not selected)");
      continue;
    }
    if (rt.type != type_name(topic) || rt.serialization_format != "cdr") {
      report.skipped_topics.push_back(rt.name + " (type " + rt.type + ", format " + rt.serialization_format +
                                      "; expected " + type_name(topic) + ", cdr)");
      continue;
    }
    const std::uint64_t messages = recording.message_count(rt.id);
    if (messages == 0) {
      report.skipped_topics.push_back(rt.name + " (no messages)");
      continue;
    }
    // The writer keeps (KEEP_LAST 1) every instance it wrote, as the original writers did until the
    // request was finished; raise its limits so the whole recording fits.
    fdds::DataWriterQos qos = participant.writer_qos(topic);
    const auto count = static_cast<std::int32_t>(std::min<std::uint64_t>(messages, 1u << 20));
    fdds::ResourceLimitsQosPolicy& limits = qos.resource_limits();
    if (limits.max_instances > 0 && limits.max_instances < count) limits.max_instances = count;
    if (limits.max_samples > 0 && limits.max_samples < count * std::max(1, limits.max_samples_per_instance)) {
      limits.max_samples = count * std::max(1, limits.max_samples_per_instance);
    }
    Channel c{topic, participant.type_support(topic), nullptr};
    c.writer = participant.create_writer(topic, qos);
    channels.emplace(rt.id, std::move(c));
    report.sent[topic] = 0;
    report.matched[topic] = false;
  }
  // Several rows of the same topic (a concatenated file) would give two writers of one topic: allowed.

  // Wait for readers.
  const auto wait_until = std::chrono::steady_clock::now() + options.wait_for_readers;
  for (;;) {
    bool all = true;
    for (auto& [id, c] : channels) {
      fdds::PublicationMatchedStatus status;
      c.writer->get_publication_matched_status(status);
      if (status.current_count > 0) report.matched[c.topic] = true;
      all = all && report.matched[c.topic];
    }
    if (all || std::chrono::steady_clock::now() >= wait_until) break;
    if (options.stop_requested && options.stop_requested()) {
      report.stopped = true;
      return report;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (const auto& [topic, matched] : report.matched) {
    if (!matched) log(std::string("no reader of ") + topic_name(topic) + " matched; publishing anyway");
  }

  std::vector<std::int64_t> ids;
  for (const auto& [id, c] : channels) ids.push_back(id);
  if (!ids.empty()) {
    bool first = true;
    std::int64_t first_stamp = 0;
    std::chrono::steady_clock::time_point start;
    recording.for_each_message(ids, [&](const RecordedMessage& m) {
      Channel& c = channels.at(m.topic_id);
      if (first) {
        first = false;
        first_stamp = m.timestamp_ns;
        start = std::chrono::steady_clock::now();
      } else if (!options.as_fast_as_possible) {
        const double gap_ns = static_cast<double>(m.timestamp_ns - first_stamp) / options.rate;
        const auto due = start + std::chrono::nanoseconds(static_cast<std::int64_t>(std::max(0.0, gap_ns)));
        if (!sleep_until(due, options.stop_requested)) {
          report.stopped = true;
          return false;
        }
      }
      if (options.stop_requested && options.stop_requested()) {
        report.stopped = true;
        return false;
      }
      // A fresh sample per message, so that a message that fails to decode leaks nothing into the next.
      TypedSample sample(c.type);
      if (!deserialize_sample(c.type, m.data, sample.data)) {
        ++report.undecodable;
        return true;
      }
      // write(void*, HANDLE_NIL) returns a ReturnCode_t (write(void*) only a bool).
      const ReturnCode_t rc = c.writer->write(sample.data, fdds::HANDLE_NIL);
      if (rc != ReturnCode_t::RETCODE_OK) {
        ++report.write_failures;
        report.last_write_error = std::string(topic_name(c.topic)) + ": Fast DDS return code " + std::to_string(rc());
        return true;
      }
      ++report.sent[c.topic];
      return true;
    });
  }
  if (report.stopped) return report;

  // Acknowledgments.
  const auto ack = std::chrono::duration<double>(options.ack_timeout).count();
  const eprosima::fastrtps::Duration_t ack_wait(ack);
  for (auto& [id, c] : channels) {
    if (!report.matched[c.topic]) {
      fdds::PublicationMatchedStatus status;
      c.writer->get_publication_matched_status(status);
      if (status.current_count == 0) continue;  // nobody to wait for
    }
    if (c.writer->wait_for_acknowledgments(ack_wait) != ReturnCode_t::RETCODE_OK) {
      report.acknowledged = false;
      log(std::string("not every reader of ") + topic_name(c.topic) + " acknowledged within " + std::to_string(ack) +
          " s");
    }
  }
  return report;
}

}  // namespace gbc::dds
