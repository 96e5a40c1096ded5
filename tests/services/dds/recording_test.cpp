// gbc record / replay (services/dds/recording.h): the SQLite file format, byte-identical samples
// of every type, the schema as the `sqlite3` shell sees it, and a DDS round trip in one process
// (writer -> Recorder -> file -> replay -> a fresh reader). Optionally, when the `gbc` binary is
// built, the same file through `gbc replay` into `gbc watch`.
//
// The DDS test uses the real gbc topic names, so it runs on its own domain (41, tests/CMakeLists.txt)
// and is the only test of this executable that starts participants (tests of one executable may run
// in parallel under ctest -j).
#include "dds/recording.h"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "../../idl/idl_samples.h"
#include "dds/endpoint_qos.h"
#include "dds/grasp_result_convert.h"
#include "dds/participant.h"
#include "dds/stage_runtime.h"
#include "gbc/GraspResult.h"
#include "gbc/HandleChoice.h"
#include "grasp/force_closure_certificate.h"
#include "grasp/grasp_planner.h"

namespace fdds = eprosima::fastdds::dds;
using gbc::dds::Participant;
using gbc::dds::ParticipantOptions;
using gbc::dds::RecordedMessage;
using gbc::dds::RecordedTopic;
using gbc::dds::RecordingError;
using gbc::dds::RecordingReader;
using gbc::dds::RecordingWriter;
using gbc::dds::Topic;

namespace {

// A fresh temporary directory, removed with the object.
class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("gbc_recording_test_" + std::to_string(getpid()) + "_" + std::to_string(counter_++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

template <class T>
std::vector<std::uint8_t> bytes_of(Topic topic, T sample) {
  return gbc::dds::serialize_sample(gbc::dds::topic_type_support(topic), &sample);
}

template <class T>
T sample_of(Topic topic, const std::vector<std::uint8_t>& data) {
  T sample;
  EXPECT_TRUE(gbc::dds::deserialize_sample(gbc::dds::topic_type_support(topic), data, &sample));
  return sample;
}

// Output (stdout) of a shell command; its exit status in *status.
std::string run(const std::string& command, int* status = nullptr) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int rc = pclose(pipe);
  if (status != nullptr) *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

bool have_sqlite3_shell() { return std::system("command -v sqlite3 >/dev/null 2>&1") == 0; }

// One sample of every topic, serialized: what the recorder stores.
std::vector<std::pair<Topic, std::vector<std::uint8_t>>> one_of_each() {
  return {
      {Topic::kMeshRequest, bytes_of(Topic::kMeshRequest, gbc_test::make_mesh_request(20, 12))},
      {Topic::kSegmentedMesh, bytes_of(Topic::kSegmentedMesh, gbc_test::make_segmented_mesh(12, 8))},
      {Topic::kPartModels, bytes_of(Topic::kPartModels, gbc_test::make_part_models())},
      {Topic::kHandleChoice, bytes_of(Topic::kHandleChoice, gbc_test::make_handle_choice())},
      {Topic::kGraspResult, bytes_of(Topic::kGraspResult, gbc_test::make_grasp_result())},
      {Topic::kServiceStatus, bytes_of(Topic::kServiceStatus, gbc_test::make_service_status())},
  };
}

}  // namespace

TEST(RecordingFile, SamplesOfEveryTypeComeBackByteIdentical) {
  TempDir dir;
  const std::string path = dir.file("run.db3");
  const auto samples = one_of_each();
  std::map<Topic, std::int64_t> ids;
  {
    RecordingWriter writer(path);
    for (Topic t : gbc::dds::kAllTopics) {
      ids[t] = writer.add_topic(gbc::dds::topic_name(t), gbc::dds::type_name(t),
                                gbc::dds::qos_yaml(gbc::dds::default_reader_qos(t)));
    }
    std::int64_t stamp = 1734100000000000000LL;
    for (int round = 0; round < 2; ++round) {
      for (const auto& [topic, data] : samples) writer.write(ids[topic], stamp += 1000, data);
    }
    EXPECT_EQ(writer.message_count(), 12u);
  }
  RecordingReader reader(path);
  ASSERT_EQ(reader.topics().size(), 6u);
  for (const RecordedTopic& t : reader.topics()) {
    const Topic topic = gbc::dds::parse_topic(t.name);
    EXPECT_EQ(t.type, gbc::dds::type_name(topic));
    EXPECT_EQ(t.serialization_format, "cdr");
    EXPECT_NE(t.offered_qos_profiles.find("reliability: RELIABLE"), std::string::npos) << t.offered_qos_profiles;
    EXPECT_EQ(reader.message_count(t.id), 2u);
  }
  const std::vector<RecordedMessage> messages = reader.messages();
  ASSERT_EQ(messages.size(), 12u);
  for (std::size_t i = 0; i < messages.size(); ++i) {
    const auto& [topic, data] = samples[i % samples.size()];
    EXPECT_EQ(messages[i].topic_id, ids[topic]);
    EXPECT_EQ(messages[i].timestamp_ns, 1734100000000000000LL + 1000 * static_cast<std::int64_t>(i + 1));
    EXPECT_EQ(messages[i].data, data) << "message " << i;
    ASSERT_GE(messages[i].data.size(), 4u);
    EXPECT_EQ(messages[i].data[0], 0x00);  // CDR_LE encapsulation: 00 01 00 00
    EXPECT_EQ(messages[i].data[1], 0x01);
  }
  // The bytes decode into the samples they came from.
  EXPECT_EQ(sample_of<gbc::msg::GraspResult>(Topic::kGraspResult, messages[4].data), gbc_test::make_grasp_result());
  EXPECT_EQ(sample_of<gbc::msg::MeshRequest>(Topic::kMeshRequest, messages[0].data), gbc_test::make_mesh_request(20, 12));
  EXPECT_EQ(sample_of<gbc::msg::ServiceStatus>(Topic::kServiceStatus, messages[5].data), gbc_test::make_service_status());

  // A filter by topic keeps timestamp order.
  const auto grasps = reader.messages({ids[Topic::kGraspResult]});
  ASSERT_EQ(grasps.size(), 2u);
  EXPECT_LT(grasps[0].timestamp_ns, grasps[1].timestamp_ns);
  // Stopping a visit early.
  int visited = 0;
  reader.for_each_message({}, [&](const RecordedMessage&) { return ++visited < 3; });
  EXPECT_EQ(visited, 3);
}

TEST(RecordingFile, SchemaIsReadableWithTheSqlite3Shell) {
  if (!have_sqlite3_shell()) GTEST_SKIP() << "the sqlite3 shell is not installed";
  TempDir dir;
  const std::string path = dir.file("run.db3");
  {
    RecordingWriter writer(path);
    const auto samples = one_of_each();
    for (const auto& [topic, data] : samples) {
      const std::int64_t id = writer.add_topic(gbc::dds::topic_name(topic), gbc::dds::type_name(topic), "depth: 1\n");
      writer.write(id, 42, data);
    }
  }
  int status = -1;
  const std::string topics = run("sqlite3 '" + path + "' \"select name, type from topics order by id\"", &status);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(topics,
            "gbc/MeshRequest|gbc::msg::MeshRequest\n"
            "gbc/SegmentedMesh|gbc::msg::SegmentedMesh\n"
            "gbc/PartModels|gbc::msg::PartModels\n"
            "gbc/HandleChoice|gbc::msg::HandleChoice\n"
            "gbc/GraspResult|gbc::msg::GraspResult\n"
            "gbc/ServiceStatus|gbc::msg::ServiceStatus\n");
  const std::string counts = run("sqlite3 '" + path +
                                 "' \"select t.name, count(*), min(m.timestamp), hex(substr(m.data, 1, 4)) from messages m "
                                 "join topics t on t.id = m.topic_id where t.name = 'gbc/GraspResult' group by t.name\"");
  EXPECT_EQ(counts, "gbc/GraspResult|1|42|00010000\n");
  const std::string schema = run("sqlite3 '" + path + "' .schema");
  EXPECT_NE(schema.find("CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
                        "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL)"),
            std::string::npos)
      << schema;
  EXPECT_NE(schema.find("CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER "
                        "NOT NULL, data BLOB NOT NULL)"),
            std::string::npos)
      << schema;
  // The writer closed cleanly: no WAL file left behind.
  EXPECT_FALSE(std::filesystem::exists(path + "-wal"));
}

TEST(RecordingFile, RefusesToOverwriteAndRejectsOtherFiles) {
  TempDir dir;
  const std::string path = dir.file("run.db3");
  { RecordingWriter writer(path); }
  EXPECT_THROW(RecordingWriter writer(path), RecordingError);
  { RecordingWriter writer(path, /*overwrite=*/true); }
  EXPECT_THROW(RecordingReader reader(dir.file("missing.db3")), RecordingError);
  const std::string text = dir.file("text.db3");
  std::ofstream(text) << "not a database\n";
  EXPECT_THROW(RecordingReader reader(text), RecordingError);
  // An empty recording reads as no topics.
  RecordingReader empty(path);
  EXPECT_TRUE(empty.topics().empty());
  EXPECT_TRUE(empty.messages().empty());
  // Garbage does not decode.
  gbc::msg::GraspResult g;
  EXPECT_FALSE(gbc::dds::deserialize_sample(gbc::dds::topic_type_support(Topic::kGraspResult), {0, 1, 0, 0, 0xff, 0xff,
                                                                                               0xff, 0xff},
                                            &g));
}

namespace {

// A certified 4-finger grasp on a sphere of radius 5 cm (the library's planner), as the planner
// service would publish it: a GraspResult whose certificate verifies.
gbc::msg::GraspResult certified_result(int index) {
  const int n = 200;
  Eigen::MatrixXd normals(n, 3);
  for (int i = 0; i < n; ++i) {  // Fibonacci sphere
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z), phi = 2.399963229728653 * i;
    normals.row(i) << r * std::cos(phi), r * std::sin(phi), z;
  }
  const Eigen::MatrixXd positions = 0.05 * normals;
  gbc::GraspPlannerOptions options;
  options.wrenches.torque_length = 0.05;
  options.seed = 7 + static_cast<std::uint64_t>(index);
  const gbc::GraspPlanResult plan = gbc::plan_grasp(positions, normals, Eigen::Vector3d::Zero(), options);
  EXPECT_EQ(plan.status, gbc::GraspStatus::kForceClosure);
  gbc::msg::GraspResult out;
  out.request_id("00000000-0000-4000-8000-00000000000" + std::to_string(index));
  out.object_id("sphere-" + std::to_string(index));
  out.stamp_ns(gbc::dds::wall_clock_ns());
  out.status(gbc::msg::STATUS_OK);
  out.reason("none");
  out.message("test grasp " + std::to_string(index));
  std::vector<gbc::msg::Contact> contacts;
  for (const gbc::Contact& c : plan.contacts) {
    gbc::msg::Contact m;
    m.position({c.position()(0), c.position()(1), c.position()(2)});
    m.normal({c.normal()(0), c.normal()(1), c.normal()(2)});
    contacts.push_back(m);
  }
  out.contacts(contacts);
  gbc::msg::GraspQuality q;
  q.ferrari_canny(plan.ferrari_canny);
  q.basis_quality(plan.basis_quality);
  out.quality(q);
  gbc::msg::ForceClosureCertificate cert;
  cert.force_closure(true);
  cert.friction_coefficient(options.wrenches.mu);
  cert.cone_edges(static_cast<std::uint16_t>(options.wrenches.edges));
  cert.center_of_mass({0.0, 0.0, 0.0});
  cert.torque_scale(options.wrenches.torque_length);
  std::array<gbc::msg::WrenchRef, 6> basis;
  for (std::size_t k = 0; k < 6; ++k) {
    basis[k].finger(static_cast<std::uint16_t>(plan.certificate.basis[k].finger));
    basis[k].edge(static_cast<std::int16_t>(plan.certificate.basis[k].edge));
  }
  cert.basis(basis);
  gbc::msg::WrenchRef gamma;
  gamma.finger(static_cast<std::uint16_t>(plan.certificate.gamma.finger));
  gamma.edge(static_cast<std::int16_t>(plan.certificate.gamma.edge));
  cert.gamma(gamma);
  std::array<double, 6> beta;
  for (int k = 0; k < 6; ++k) beta[static_cast<std::size_t>(k)] = plan.certificate.coefficients(k);
  cert.coefficients(beta);
  cert.verified(true);
  out.certificate(cert);
  out.finger_count(4);
  out.unit_scale(1.0);
  return out;
}

gbc::msg::HandleChoice handle_choice(int index) {
  gbc::msg::HandleChoice h = gbc_test::make_handle_choice();
  h.request_id("00000000-0000-4000-8000-00000000000" + std::to_string(index));
  h.handle_part_id(static_cast<std::uint16_t>(index));
  return h;
}

// Collects the samples a reader takes, in order.
template <class T>
struct Collector {
  std::mutex mutex;
  std::vector<T> samples;
  gbc::dds::TakingListener<T> listener{[this](T&& s, const fdds::SampleInfo&) {
    std::lock_guard<std::mutex> lock(mutex);
    samples.push_back(std::move(s));
  }};
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex);
    return samples.size();
  }
};

template <class F>
bool wait_for(F done, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

bool matched(fdds::DataWriter* w, int readers) {
  fdds::PublicationMatchedStatus s;
  w->get_publication_matched_status(s);
  return s.current_count >= readers;
}

ParticipantOptions options(const std::string& name) {
  ParticipantOptions o;
  o.domain = GBC_TEST_DOMAIN;
  o.name = name;
  return o;
}

}  // namespace

// The only DDS test of this executable (real topic names, domain 41).
TEST(RecordingDds, RecordedSamplesReplayIntoAFreshReaderEqualAndInOrder) {
  TempDir dir;
  const std::string path = dir.file("round_trip.db3");
  const int kCount = 3;
  const auto gap = std::chrono::milliseconds(150);
  std::vector<gbc::msg::GraspResult> results;
  std::vector<gbc::msg::HandleChoice> choices;
  for (int i = 0; i < kCount; ++i) {
    results.push_back(certified_result(i));
    choices.push_back(handle_choice(i));
    const gbc::CertificateCheck check =
        gbc::verify_certificate(gbc::dds::contacts_from(results.back()), Eigen::Vector3d::Zero(),
                                gbc::dds::wrench_options_from(results.back().certificate()),
                                gbc::dds::certificate_from(results.back().certificate()));
    ASSERT_TRUE(check.valid) << check.reason;
  }

  // 1. Record: a writer participant publishes, a Recorder stores.
  {
    auto source = std::make_unique<Participant>(options("recording_test_source"));
    Participant recorder_participant(options("recording_test_recorder"));
    RecordingWriter file(path);
    gbc::dds::Recorder recorder(recorder_participant, file, {Topic::kGraspResult, Topic::kHandleChoice});
    fdds::DataWriter* result_writer = source->create_writer(Topic::kGraspResult);
    fdds::DataWriter* choice_writer = source->create_writer(Topic::kHandleChoice);
    ASSERT_TRUE(wait_for([&] { return matched(result_writer, 1) && matched(choice_writer, 1); },
                         std::chrono::seconds(10)));
    for (int i = 0; i < kCount; ++i) {
      ASSERT_TRUE(choice_writer->write(&choices[static_cast<std::size_t>(i)]));
      std::this_thread::sleep_for(gap / 2);
      ASSERT_TRUE(result_writer->write(&results[static_cast<std::size_t>(i)]));
      std::this_thread::sleep_for(gap / 2);
    }
    ASSERT_TRUE(wait_for([&] { return recorder.total() == 2u * kCount; }, std::chrono::seconds(10)))
        << "recorded " << recorder.total();
    recorder.stop();
    EXPECT_EQ(recorder.counts().at(Topic::kGraspResult), static_cast<std::uint64_t>(kCount));
    EXPECT_EQ(recorder.counts().at(Topic::kHandleChoice), static_cast<std::uint64_t>(kCount));
    EXPECT_EQ(recorder.errors(), 0u) << recorder.last_error();
    source.reset();  // its TRANSIENT_LOCAL HandleChoice history must not reach the fresh reader below
  }

  // The file holds the serialized samples, byte for byte what the type support writes.
  {
    RecordingReader reader(path);
    const auto result_topic = reader.find_topic("gbc/GraspResult");
    ASSERT_TRUE(result_topic);
    const auto recorded = reader.messages({result_topic->id});
    ASSERT_EQ(recorded.size(), static_cast<std::size_t>(kCount));
    for (int i = 0; i < kCount; ++i) {
      EXPECT_EQ(recorded[static_cast<std::size_t>(i)].data, bytes_of(Topic::kGraspResult, results[static_cast<std::size_t>(i)]));
    }
    const auto all = reader.messages();
    ASSERT_EQ(all.size(), 2u * kCount);
    const std::int64_t span_ns = all.back().timestamp_ns - all.front().timestamp_ns;
    EXPECT_GT(span_ns, 0);
    EXPECT_LT(std::abs(all.front().timestamp_ns - gbc::dds::wall_clock_ns()), 60'000'000'000LL);  // ns since the epoch
  }

  // 2. Replay into a fresh reader (twice the original speed).
  {
    Participant sink(options("recording_test_sink"));
    Collector<gbc::msg::GraspResult> got_results;
    Collector<gbc::msg::HandleChoice> got_choices;
    sink.create_reader(Topic::kGraspResult, &got_results.listener);
    sink.create_reader(Topic::kHandleChoice, &got_choices.listener);
    {
      Participant player(options("recording_test_player"));
      RecordingReader reader(path);
      gbc::dds::ReplayOptions replay_options;
      replay_options.rate = 2.0;
      const auto start = std::chrono::steady_clock::now();
      const gbc::dds::ReplayReport report = gbc::dds::replay(player, reader, replay_options);
      const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      EXPECT_EQ(report.sent.at(Topic::kGraspResult), static_cast<std::uint64_t>(kCount));
      EXPECT_EQ(report.sent.at(Topic::kHandleChoice), static_cast<std::uint64_t>(kCount));
      EXPECT_TRUE(report.matched.at(Topic::kGraspResult));
      EXPECT_TRUE(report.acknowledged);
      EXPECT_EQ(report.undecodable, 0u);
      EXPECT_EQ(report.write_failures, 0u);
      // The recorded span was about (2 kCount - 1) gaps / 2; replayed at rate 2 it takes about half.
      const double recorded_s = (2 * kCount - 1) * std::chrono::duration<double>(gap / 2).count();
      EXPECT_GT(elapsed_s, 0.6 * recorded_s / 2) << "replay ignored the timing";
      ASSERT_TRUE(wait_for([&] { return got_results.size() == kCount && got_choices.size() == kCount; },
                           std::chrono::seconds(10)))
          << got_results.size() << " results, " << got_choices.size() << " choices";
    }
    for (int i = 0; i < kCount; ++i) {
      EXPECT_EQ(got_results.samples[static_cast<std::size_t>(i)], results[static_cast<std::size_t>(i)]) << i;
      EXPECT_EQ(got_choices.samples[static_cast<std::size_t>(i)], choices[static_cast<std::size_t>(i)]) << i;
    }
  }  // the sink leaves: below, gbc replay must wait for gbc watch's reader, not match the sink's

  // 3. The command-line tools on the same file, when gbc is built: `gbc replay` into `gbc watch`,
  //    whose certificate checks (its own and the library's) accept every grasp. The environment
  //    (loopback profiles, SKIP_DEFAULT_XML_FILE) is inherited from the test's main().
  const std::string gbc = std::string(GBC_TEST_BINARY_DIR) + "/../../services/cli/gbc";
  if (!std::filesystem::exists(gbc)) {
    std::cout << "[ note ] " << gbc << " not built: the gbc replay | gbc watch part is skipped\n";
    return;
  }
  const std::string domain = std::to_string(GBC_TEST_DOMAIN);
  const std::string watch_out = dir.file("watch.txt");
  const std::string watch_command = "'" + gbc + "' watch --domain " + domain + " --count " + std::to_string(kCount) +
                                    " --timeout 30 > '" + watch_out + "' 2>&1; echo $? >> '" + watch_out + ".rc'";
  std::thread watcher([&] { std::system(watch_command.c_str()); });
  std::this_thread::sleep_for(std::chrono::seconds(1));  // let the watcher join before the volatile results go out
  int replay_status = -1;
  const std::string replay_out = run("'" + gbc + "' replay '" + path + "' --domain " + domain +
                                         " --topics GraspResult --as-fast-as-possible --wait-for-readers 10 2>&1",
                                     &replay_status);
  watcher.join();
  EXPECT_EQ(replay_status, 0) << replay_out;
  EXPECT_NE(replay_out.find("gbc/GraspResult"), std::string::npos) << replay_out;
  std::ifstream watch_file(watch_out), rc_file(watch_out + ".rc");
  const std::string watched((std::istreambuf_iterator<char>(watch_file)), std::istreambuf_iterator<char>());
  int watch_status = -1;
  rc_file >> watch_status;
  EXPECT_EQ(watch_status, 0) << watched;
  for (int i = 0; i < kCount; ++i) EXPECT_NE(watched.find("sphere-" + std::to_string(i)), std::string::npos) << watched;
  EXPECT_EQ(watched.find("FAIL"), std::string::npos) << watched;
}
