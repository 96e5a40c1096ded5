// gbc on several hosts (issue 8, "Several hosts"), on one machine: every host is a network
// namespace of its own on a virtual LAN made by the test (virtual_network.h), every process runs
// inside its host's namespace (the test process itself enters the client host's), and the DDS
// profile is the one deploy/ ships, UDP only (shared memory would connect the namespaces behind
// the network's back):
//  - through the discovery servers (deploy/discovery: two servers started with
//    gbc-discovery-server, the client profile rendered from client.xml.in by
//    render-client-profile.sh): a `gbc submit` from the client host is served by a segmenter,
//    fitter, classifier and planner on four other hosts; with the primary server's host gone the
//    backup alone lets new participants find the services; with both gone nothing is found (no
//    multicast fallback hides a broken server setup);
//  - a stream of requests loses nothing when a fitter's host crashes (every process in its
//    namespace frozen, then SIGKILLed) and later when another fitter's host drops off the
//    network (its link brought down, its processes still running): each request is answered
//    exactly once, OK; none sent after a host went is fitted there, and the requests sent right
//    after it went whose ids it owns (its peers still count it live) are taken over;
//  - a 200k-vertex MeshRequest (7.2 MB) crosses from one host to another with
//    deploy/dds/cross_host.xml (SIMPLE discovery over multicast, no discovery server).
// Skipped, with the reason, where network namespaces cannot be made (not root, no veth).
//
// DDS domain 71 (tests/CMakeLists.txt); the namespaces keep even parallel runs apart.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "dds/recording.h"
#include "dds/rendezvous.h"
#include "pipeline_client.h"
#include "service_processes.h"
#include "virtual_network.h"

namespace {

using gbc_test::Clock;
using gbc_test::fs::path;
using namespace std::chrono_literals;

const std::string kDeployDir = GBC_DEPLOY_DIR;
constexpr int kDiscoveryPort = 11811;

#define SKIP_WITHOUT_NAMESPACES()                                                                       \
  do {                                                                                                  \
    const std::string why = gbc_test::VirtualNetwork::unavailable_reason();                             \
    if (!why.empty()) GTEST_SKIP() << "needs network namespaces to build several hosts: " << why;       \
  } while (false)

path fresh_dir(const std::string& name) {
  const path dir = path(GBC_TEST_BINARY_DIR) / ("multihost_" + name + "_" + std::to_string(::getpid()));
  gbc_test::fs::remove_all(dir);
  gbc_test::fs::create_directories(dir);
  return dir;
}

std::string shell_quoted(const std::string& s) { return "'" + s + "'"; }

// Runs `program args` on `host` (ip netns exec) through the shell, stdout and stderr into files;
// the exit status, -1 when it did not exit normally.
int run_on(const gbc_test::VirtualNetwork& net, const std::string& host, const std::string& program,
           const std::string& args, const path& out, const path& err) {
  std::string command;
  for (const std::string& a : net.launcher(host)) command += shell_quoted(a) + " ";
  command += shell_quoted(program) + " " + args + " >" + shell_quoted(out.string()) + " 2>" + shell_quoted(err.string());
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// Waits until `text` appears in `child`'s log; false when the child exits first or time runs out.
bool wait_for_log(gbc_test::ChildProcess& child, const std::string& text, std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  while (Clock::now() < until) {
    if (gbc_test::read_text(child.log()).find(text) != std::string::npos) return true;
    if (!child.running()) return false;
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The two discovery servers of deploy/discovery on hosts "ds-primary" and "ds-backup", and the
// client profile every other participant of the test uses (FASTRTPS_DEFAULT_PROFILES_FILE, set
// in this process before any participant exists; the children inherit it).
class DiscoveryServers {
 public:
  DiscoveryServers(gbc_test::VirtualNetwork& net, const path& dir) : net_(net) {
    const std::string primary = net.address("ds-primary") + ":" + std::to_string(kDiscoveryPort);
    const std::string backup = net.address("ds-backup") + ":" + std::to_string(kDiscoveryPort);
    ::setenv("GBC_DS_PRIMARY", primary.c_str(), 1);
    ::setenv("GBC_DS_BACKUP", backup.c_str(), 1);
    profile_ = (dir / "dds-profile.xml").string();
    const std::string render = shell_quoted(kDeployDir + "/discovery/render-client-profile.sh") + " " + shell_quoted(profile_) +
                               " >" + shell_quoted((dir / "render.log").string()) + " 2>&1";
    if (std::system(render.c_str()) != 0) {
      throw std::runtime_error("render-client-profile.sh failed: " + gbc_test::read_text(dir / "render.log"));
    }
    ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", profile_.c_str(), 1);
    for (const std::string role : {"primary", "backup"}) {
      servers_[role] = std::make_unique<gbc_test::ChildProcess>(
          concat(net.launcher("ds-" + role), {kDeployDir + "/discovery/gbc-discovery-server", role}),
          dir / ("discovery-" + role + ".log"));
    }
    for (auto& [role, server] : servers_) {
      if (!wait_for_log(*server, "Server is running", 20s)) {
        throw std::runtime_error("the " + role + " discovery server did not start (" + server->how_it_ended() +
                                 "); its log:\n" + gbc_test::tail_of(server->log()));
      }
    }
  }
  ~DiscoveryServers() {
    for (auto& [role, server] : servers_) server->stop();
  }

  /// The server's host crashes: everything in its namespace SIGKILLed, its link down.
  void crash(const std::string& role) {
    net_.signal_all("ds-" + role, SIGKILL);
    net_.unplug("ds-" + role);
    servers_.at(role)->kill();  // reaps it
  }

  const std::string& profile() const { return profile_; }

 private:
  gbc_test::VirtualNetwork& net_;
  std::string profile_;
  std::map<std::string, std::unique_ptr<gbc_test::ChildProcess>> servers_;
};

// `gbc status --json` on `host`: the instance names it lists.
std::set<std::string> listed_instances(const gbc_test::VirtualNetwork& net, const std::string& host, const path& dir,
                                       const std::string& tag) {
  const path out = dir / ("status_" + tag + ".json"), err = dir / ("status_" + tag + ".err");
  const int status = run_on(net, host, GBC_CLI_PATH, "status --domain " + std::to_string(GBC_TEST_DOMAIN) + " --wait 2.5 --json",
                            out, err);
  if (status != 0) throw std::runtime_error("gbc status exited " + std::to_string(status) + ": " + gbc_test::read_text(err));
  std::set<std::string> names;
  for (const auto& entry : nlohmann::json::parse(gbc_test::read_text(out))) names.insert(entry.at("instance").get<std::string>());
  return names;
}

std::string joined(const std::set<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text.empty() ? "none" : text;
}

}  // namespace

TEST(DeployMultiHost, ARequestCrossesEveryHostThroughTheDiscoveryServers) {
  SKIP_WITHOUT_NAMESPACES();
  const path dir = fresh_dir("cross");
  const std::map<std::string, std::string> stage_of = {{"segmenter", "segmenter"}, {"fitter-a", "fitter"},
                                                       {"fitter-b", "fitter"},     {"classifier", "classifier"},
                                                       {"planner", "planner"}};
  gbc_test::VirtualNetwork net({"ds-primary", "ds-backup", "segmenter", "fitter-a", "fitter-b", "classifier", "planner", "client"});
  DiscoveryServers servers(net, dir);
  const gbc_test::VirtualNetwork::Entered on_client = net.enter("client");  // this process is the client host

  gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "multihost_cross");
  std::vector<std::string> instances;
  for (const auto& [instance, stage] : stage_of) {
    pipeline.start(stage, instance, {}, net.launcher(instance));  // the instance is named after its host
    instances.push_back(instance);
  }
  ASSERT_TRUE(pipeline.wait_accepting(instances));
  for (const std::string& instance : instances) {
    EXPECT_TRUE(net.runs_in(pipeline.process(instance).pid(), instance)) << instance << " is not in its host's namespace";
  }

  const path mug = dir / "mug.ply";
  ASSERT_EQ(gbc_test::run_gbc("generate mug --out " + shell_quoted(mug.string()), dir / "generate.out", dir / "generate.err"), 0)
      << gbc_test::read_text(dir / "generate.err");
  const std::string submit = "submit " + shell_quoted(mug.string()) + " --domain " + std::to_string(GBC_TEST_DOMAIN) +
                             " --json --timeout 60 --wait-for-services 20";
  auto check_submit = [&](const std::string& tag) {
    const path out = dir / ("submit_" + tag + ".json"), err = dir / ("submit_" + tag + ".err");
    ASSERT_EQ(run_on(net, "client", GBC_CLI_PATH, submit, out, err), 0) << tag << ": " << gbc_test::read_text(err);
    const nlohmann::json result = nlohmann::json::parse(gbc_test::read_text(out));
    EXPECT_EQ(result.at("status"), "OK") << tag << ": " << result.dump(2).substr(0, 2000);
    const nlohmann::json& trace = result.at("trace");
    EXPECT_EQ(trace.at("segment"), "segmenter") << tag;
    EXPECT_TRUE(trace.at("fit") == "fitter-a" || trace.at("fit") == "fitter-b") << tag << ": fit by " << trace.at("fit");
    EXPECT_EQ(trace.at("classify"), "classifier") << tag;
    EXPECT_EQ(trace.at("plan"), "planner") << tag;
    std::cerr << tag << ": " << result.at("status") << " served by " << trace.dump() << " in "
              << result.at("timings_ms").at("total") << " ms\n";
  };
  check_submit("both_servers");

  // The primary server's host crashes: a new participant (every gbc submit is one) still finds
  // every service through the backup.
  servers.crash("primary");
  const std::set<std::string> all(instances.begin(), instances.end());
  EXPECT_EQ(listed_instances(net, "client", dir, "backup_only"), all);
  check_submit("backup_only");

  // The backup goes too: a participant started now finds nobody (discovery goes through the
  // servers only), while the services keep running.
  servers.crash("backup");
  const std::set<std::string> without_servers = listed_instances(net, "client", dir, "no_server");
  EXPECT_TRUE(without_servers.empty()) << "found without discovery servers: " << joined(without_servers);
  for (const std::string& instance : instances) EXPECT_TRUE(pipeline.process(instance).running()) << instance;

  const auto ended = pipeline.stop_all();
  for (const auto& [instance, how] : ended) EXPECT_EQ(how, "exit 0") << instance;
  if (!::testing::Test::HasFailure()) gbc_test::fs::remove_all(dir);
}

namespace {

constexpr int kRequests = 60;                    // the stream, besides the bursts
constexpr std::size_t kInFlight = 12;            // outstanding stream requests
constexpr int kCrashAfter = kRequests / 3;       // results in when fitter-a's host crashes
constexpr int kUnplugAfter = 2 * kRequests / 3;  // results in when fitter-b's host drops off
// Right after a host went, kBurst requests whose ids it owns (rendezvous over the fitters live
// before): its peers still count it live for the 1 s stale time of the fast timings, so these are
// requests the lost host was supposed to fit, which the fitters left must take over.
constexpr int kBurst = 6;
constexpr auto kFrozenBeforeKill = 400ms;  // fitter-a's host hangs this long before it dies

struct HostLoss {
  std::string victim;               // the fitter whose host went
  std::vector<std::string> live;    // the fitters live before it went
  std::size_t sent_before = 0;      // ids[0, sent_before) were sent before it went
  std::vector<std::string> burst;   // its own requests, sent right after it went
  Clock::time_point at{};           // when it went
};

}  // namespace

TEST(DeployMultiHost, LosingAFitterHostToACrashOrAPulledCableLosesNoRequest) {
  SKIP_WITHOUT_NAMESPACES();
  const path dir = fresh_dir("loss");
  const std::vector<std::string> fitters = {"fitter-a", "fitter-b", "fitter-c"};
  gbc_test::VirtualNetwork net({"ds-primary", "ds-backup", "segmenter", "fitter-a", "fitter-b", "fitter-c", "classifier",
                                "planner", "client"});
  DiscoveryServers servers(net, dir);
  const gbc_test::VirtualNetwork::Entered on_client = net.enter("client");

  gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "multihost_loss");
  std::vector<std::string> everyone = {"segmenter", "classifier", "planner"};
  pipeline.start("segmenter", "segmenter", {}, net.launcher("segmenter"));
  for (const std::string& f : fitters) {
    pipeline.start("fitter", f, {}, net.launcher(f));
    everyone.push_back(f);
  }
  pipeline.start("classifier", "classifier", {}, net.launcher("classifier"));
  pipeline.start("planner", "planner", {}, net.launcher("planner"));
  gbc_test::ResultCollector results(pipeline.participant());
  gbc_test::RequestSender sender(pipeline.participant());
  ASSERT_TRUE(pipeline.wait_accepting(everyone));
  ASSERT_TRUE(sender.wait_matched(1, 30s)) << "the segmenter's MeshRequest reader did not match";
  ASSERT_TRUE(results.wait_matched(1, 30s)) << "the planner's GraspResult writer did not match";

  const path object = dir / "sphere.ply";
  ASSERT_EQ(gbc_test::run_gbc("generate sphere_762 --out " + shell_quoted(object.string()), dir / "generate.out", dir / "generate.err"), 0)
      << gbc_test::read_text(dir / "generate.err");
  const gbc::msg::MeshRequest base = gbc_test::request_for_file(object.string(), 120000);

  std::vector<std::string> ids;
  std::set<std::string> outstanding;
  // Sends one request; with `owner`, one whose id the lost host owns.
  auto send = [&](const HostLoss* owner) {
    gbc::msg::MeshRequest request = base;
    for (;;) {
      gbc_test::restamp(request, "multihost");
      if (owner == nullptr) break;
      const int i = gbc::dds::rendezvous_owner(owner->live, request.request_id().to_string());
      if (owner->live[static_cast<std::size_t>(i)] == owner->victim) break;
    }
    request.object_id("sphere-" + std::to_string(ids.size()));
    if (!sender.send(request)) return false;
    ids.push_back(request.request_id().to_string());
    outstanding.insert(ids.back());
    return true;
  };
  HostLoss crash{"fitter-a", fitters, 0, {}, {}}, unplug{"fitter-b", {"fitter-b", "fitter-c"}, 0, {}, {}};
  auto lose = [&](HostLoss& loss) {
    loss.sent_before = ids.size();
    loss.at = Clock::now();
    for (int k = 0; k < kBurst; ++k) {
      if (!send(&loss)) return false;
      loss.burst.push_back(ids.back());
    }
    return true;
  };
  enum class Phase { kAllUp, kAFrozen, kACrashed, kBothGone } phase = Phase::kAllUp;
  int stream_sent = 0;
  const auto started = Clock::now();
  const auto give_up = started + 150s;
  while ((stream_sent < kRequests || !outstanding.empty()) && Clock::now() < give_up) {
    while (stream_sent < kRequests && outstanding.size() < kInFlight) {
      ASSERT_TRUE(send(nullptr)) << "request " << ids.size() << " could not be written";
      ++stream_sent;
    }
    std::this_thread::sleep_for(20ms);
    gbc_test::drop_answered(outstanding, results, sender);
    if (phase == Phase::kAllUp && results.distinct() >= static_cast<std::size_t>(kCrashAfter)) {
      // fitter-a's host hangs (every process in its namespace stopped), then dies.
      ASSERT_GT(net.signal_all("fitter-a", SIGSTOP), 0);
      ASSERT_TRUE(lose(crash)) << "a burst request could not be written";
      phase = Phase::kAFrozen;
    } else if (phase == Phase::kAFrozen && Clock::now() - crash.at >= kFrozenBeforeKill) {
      net.signal_all("fitter-a", SIGKILL);
      pipeline.process("fitter-a").kill();  // reaps it
      std::cerr << "fitter-a's host crashed " << std::chrono::duration<double>(crash.at - started).count()
                << " s into the stream, after " << crash.sent_before << " requests\n";
      phase = Phase::kACrashed;
    } else if (phase == Phase::kACrashed && results.distinct() >= static_cast<std::size_t>(kUnplugAfter)) {
      // fitter-b's host drops off the network; fitter-b itself keeps running, cut off.
      net.unplug("fitter-b");
      ASSERT_TRUE(lose(unplug)) << "a burst request could not be written";
      std::cerr << "fitter-b's host unplugged " << std::chrono::duration<double>(unplug.at - started).count()
                << " s into the stream, after " << unplug.sent_before << " requests\n";
      phase = Phase::kBothGone;
    }
  }
  const double stream_s = std::chrono::duration<double>(Clock::now() - started).count();
  std::cerr << ids.size() << " requests: " << results.distinct() << " answered in " << stream_s << " s\n";
  EXPECT_TRUE(phase == Phase::kBothGone) << "the stream ended before both fitter hosts were lost";
  EXPECT_TRUE(outstanding.empty()) << outstanding.size() << " requests unanswered after 150 s, e.g. " << *outstanding.begin();

  std::this_thread::sleep_for(2500ms);  // late duplicates (a takeover race) would come within a few stale periods
  const auto all = results.all();
  ASSERT_EQ(std::set<std::string>(ids.begin(), ids.end()).size(), static_cast<std::size_t>(kRequests + 2 * kBurst));
  std::map<std::string, int> by_fitter;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    auto it = all.find(ids[i]);
    if (it == all.end()) {
      ADD_FAILURE() << "no GraspResult for request " << i << " (" << ids[i] << ")";
      continue;
    }
    EXPECT_EQ(it->second.size(), 1u) << it->second.size() << " GraspResults for request " << i;
    const gbc::msg::GraspResult& r = it->second.front().result;
    EXPECT_EQ(r.status(), gbc::msg::STATUS_OK) << "request " << i << ": " << gbc_test::status_name(r.status()) << " "
                                               << r.message();
    const std::string fit = r.trace().fit().instance().to_string();
    ++by_fitter[fit];
    // Sent after a host went: never fitted there.
    if (crash.sent_before > 0 && i >= crash.sent_before) {
      EXPECT_NE(fit, "fitter-a") << "request " << i;
    }
    if (unplug.sent_before > 0 && i >= unplug.sent_before) {
      EXPECT_NE(fit, "fitter-b") << "request " << i;
    }
  }
  std::cerr << "fitted by:";
  for (const auto& [f, n] : by_fitter) std::cerr << " " << f << " " << n;
  std::cerr << "\n";
  EXPECT_EQ(all.size(), ids.size()) << "GraspResults for requests never sent";

  // The requests each lost host owned went to the fitters left (the check above: none of them
  // fitted by the lost host), once its peers stopped hearing from it.
  for (const HostLoss* loss : {&crash, &unplug}) {
    ASSERT_EQ(loss->burst.size(), static_cast<std::size_t>(kBurst)) << loss->victim;
    std::map<std::string, int> taken_by;
    double first_s = 1e9, last_s = 0;
    for (const std::string& id : loss->burst) {
      auto it = all.find(id);
      if (it == all.end()) continue;  // reported above
      ++taken_by[it->second.front().result.trace().fit().instance().to_string()];
      const double s = std::chrono::duration<double>(it->second.front().at - loss->at).count();
      first_s = std::min(first_s, s);
      last_s = std::max(last_s, s);
    }
    std::cerr << loss->victim << "'s " << kBurst << " requests, sent after its host went, taken over by";
    for (const auto& [f, n] : taken_by) std::cerr << " " << f << " " << n;
    std::cerr << ", answered " << first_s << " to " << last_s << " s after it went\n";
  }

  const auto ended = pipeline.stop_all();
  for (const auto& [instance, how] : ended) {
    if (instance == "fitter-a") {
      EXPECT_EQ(how, "signal 9");
    } else if (instance != "fitter-b") {  // fitter-b: cut off, however it ends
      EXPECT_EQ(how, "exit 0") << instance;
    }
  }
  if (!::testing::Test::HasFailure()) gbc_test::fs::remove_all(dir);
}

TEST(DeployMultiHost, A200kVertexMeshCrossesHostsWithTheCrossHostProfile) {
  SKIP_WITHOUT_NAMESPACES();
  const path dir = fresh_dir("large");
  gbc_test::VirtualNetwork net({"receiver", "client"});
  ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", (kDeployDir + "/dds/cross_host.xml").c_str(), 1);
  const path db = dir / "large.db3";
  gbc_test::ChildProcess recorder(concat(net.launcher("receiver"), {GBC_CLI_PATH, "record", "--topics", "MeshRequest", "--out",
                                                                    db.string(), "--domain", std::to_string(GBC_TEST_DOMAIN)}),
                                  dir / "record.log");
  const gbc_test::VirtualNetwork::Entered on_client = net.enter("client");

  gbc::msg::MeshRequest request;
  constexpr std::uint32_t kVertices = 200000, kTriangles = 400000;
  {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> coordinate(-0.1f, 0.1f);
    std::uniform_int_distribution<std::uint32_t> index(0, kVertices - 1);
    std::vector<float> vertices(3 * kVertices);
    for (float& v : vertices) v = coordinate(rng);
    std::vector<std::uint32_t> triangles(3 * kTriangles);
    for (std::uint32_t& t : triangles) t = index(rng);
    request.vertices(std::move(vertices));
    request.triangles(std::move(triangles));
  }
  gbc_test::restamp(request, "large");
  request.object_id("random-200k");

  {
    gbc::dds::ParticipantOptions options;
    options.domain = GBC_TEST_DOMAIN;
    options.name = "test-multihost-large-" + std::to_string(::getpid());
    gbc::dds::Participant participant(options);
    eprosima::fastdds::dds::DataWriter* writer = participant.create_writer(gbc::dds::Topic::kMeshRequest);
    eprosima::fastdds::dds::PublicationMatchedStatus matched;
    const auto until = Clock::now() + 30s;
    while ((writer->get_publication_matched_status(matched) != ReturnCode_t::RETCODE_OK || matched.current_count < 1) &&
           Clock::now() < until && recorder.running()) {
      std::this_thread::sleep_for(20ms);
    }
    ASSERT_GE(matched.current_count, 1) << "the recorder on the other host did not match (" << recorder.how_it_ended()
                                        << "); its log:\n" << gbc_test::tail_of(recorder.log());
    const auto start = Clock::now();
    ASSERT_TRUE(writer->write(&request));
    ASSERT_EQ(writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(60, 0)), ReturnCode_t::RETCODE_OK)
        << "the recorder did not acknowledge the mesh within 60 s";
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    const std::vector<std::uint8_t> bytes =
        gbc::dds::serialize_sample(gbc::dds::topic_type_support(gbc::dds::Topic::kMeshRequest), &request);
    std::cerr << "a " << bytes.size() / 1e6 << " MB MeshRequest (" << kVertices << " vertices, " << kTriangles
              << " triangles) crossed to the other host and was acknowledged in " << seconds << " s\n";
  }
  EXPECT_EQ(recorder.stop(), "exit 0") << gbc_test::tail_of(recorder.log());

  const gbc::dds::RecordingReader recording(db.string());
  const auto topic = recording.find_topic("gbc/MeshRequest");
  ASSERT_TRUE(topic.has_value());
  const std::vector<gbc::dds::RecordedMessage> messages = recording.messages({topic->id});
  ASSERT_EQ(messages.size(), 1u);
  gbc::msg::MeshRequest received;
  ASSERT_TRUE(gbc::dds::deserialize_sample(gbc::dds::topic_type_support(gbc::dds::Topic::kMeshRequest), messages[0].data,
                                           &received));
  EXPECT_EQ(received.request_id().to_string(), request.request_id().to_string());
  EXPECT_EQ(received.vertices().size(), 3u * kVertices);
  EXPECT_EQ(received.triangles().size(), 3u * kTriangles);
  EXPECT_TRUE(received.vertices() == request.vertices()) << "the vertices changed on the way";
  EXPECT_TRUE(received.triangles() == request.triangles()) << "the triangles changed on the way";
  if (!::testing::Test::HasFailure()) gbc_test::fs::remove_all(dir);
}
