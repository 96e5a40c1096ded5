// A robot controller on another vendor's DDS works with the Fast DDS pipeline (issue 8, "Any DDS,
// not only ours"): the four services run as processes (Fast DDS 2.9), the controller
// (cyclone_controller.c: Eclipse Cyclone DDS 0.10 C API, types from Cyclone's idlc) publishes its
// own MeshRequest of the synthetic mug and receives and decodes GraspResults, both its own and
// that of a request this test sends with its own Fast DDS writer.
//
// Checked: the controller's request is served (STATUS_OK, 4 contacts, the certificate verified by
// the controller's own C re-check and by the planner); the Fast DDS side receives the very same
// result for it (contacts equal to the last bit as printed with %.17g); the controller decodes the
// Fast DDS request's result to the same numbers the Fast DDS reader got; and since both requests
// carry the same mesh and the planner's default seed, both grasps are identical (the Cyclone-encoded
// mesh arrived bit for bit).
//
// Transports stay on loopback: the services and this test use tests/dds/loopback_profiles.xml (UDP
// on 127.0.0.1, set by the test main); the controller gets a Cyclone configuration written here
// (CYCLONEDDS_URI): interface 127.0.0.1, no multicast, unicast discovery of peer 127.0.0.1.
//
// DDS domain 70 (tests/CMakeLists.txt); the only test of this executable. Skips when Cyclone DDS
// (idlc, libddsc) was not found at configure time.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pipeline_client.h"
#include "service_processes.h"

namespace {

using gbc_test::Clock;
using gbc_test::fs::path;
using namespace std::chrono_literals;

#if GBC_HAVE_CYCLONE
constexpr const char* kControllerPath = GBC_CYCLONE_CONTROLLER_PATH;
#else
constexpr const char* kControllerPath = "";
#endif

// The mesh of `request` in the controller's flat text format (cyclone_controller.c): floats with
// 9 significant digits, which read back to the same float.
void write_flat_mesh(const gbc::msg::MeshRequest& request, const path& file) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_NE(f, nullptr) << file;
  const char* units = request.units() == gbc::msg::UNIT_METRE        ? "metre"
                      : request.units() == gbc::msg::UNIT_MILLIMETRE ? "millimetre"
                                                                     : "auto";
  const std::vector<float>& v = request.vertices();
  const std::vector<uint32_t>& t = request.triangles();
  std::fprintf(f, "gbc-flat-mesh 1\nunits %s\nvertices %zu\n", units, v.size() / 3);
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    std::fprintf(f, "%.9g %.9g %.9g\n", static_cast<double>(v[i]), static_cast<double>(v[i + 1]),
                 static_cast<double>(v[i + 2]));
  }
  std::fprintf(f, "triangles %zu\n", t.size() / 3);
  for (std::size_t i = 0; i + 2 < t.size(); i += 3) std::fprintf(f, "%u %u %u\n", t[i], t[i + 1], t[i + 2]);
  ASSERT_EQ(std::fclose(f), 0);
}

// Cyclone on loopback only: unicast discovery of the Fast DDS participants on 127.0.0.1 (Cyclone
// pings the SPDP ports of participant indices 0..MaxAutoParticipantIndex there; Fast DDS answers
// to the unicast locators Cyclone announces).
void write_cyclone_config(const path& file) {
  std::ofstream out(file);
  out << "<CycloneDDS>\n"
         "  <Domain id=\"any\">\n"
         "    <General>\n"
         "      <Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>\n"
         "      <AllowMulticast>false</AllowMulticast>\n"
         "    </General>\n"
         "    <Discovery>\n"
         "      <Peers><Peer address=\"127.0.0.1\"/></Peers>\n"
         "      <ParticipantIndex>auto</ParticipantIndex>\n"
         "      <MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>\n"
         "    </Discovery>\n"
         "  </Domain>\n"
         "</CycloneDDS>\n";
  ASSERT_TRUE(out.good()) << file;
}

// One "key=value ..." record of the controller's output.
struct Record {
  std::string kind;
  std::map<std::string, std::string> fields;
  std::vector<double> position, normal;  // contact records
};

std::vector<Record> parse_output(const std::string& text) {
  std::vector<Record> records;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    Record r;
    words >> r.kind;
    if (r.kind != "result" && r.kind != "contact" && r.kind != "certificate" && r.kind != "types" &&
        r.kind != "trace" && r.kind != "done" && r.kind != "matched") {
      continue;
    }
    std::string word;
    while (words >> word) {
      const std::size_t eq = word.find('=');
      if (eq == std::string::npos) continue;
      const std::string key = word.substr(0, eq);
      const std::string value = word.substr(eq + 1);
      if (key == "position" || key == "normal") {
        std::vector<double>& xyz = key == "position" ? r.position : r.normal;
        xyz.push_back(std::strtod(value.c_str(), nullptr));
        for (int k = 0; k < 2 && (words >> word); ++k) xyz.push_back(std::strtod(word.c_str(), nullptr));
      } else {
        r.fields[key] = value;
      }
    }
    records.push_back(std::move(r));
  }
  return records;
}

const Record* find_record(const std::vector<Record>& records, const std::string& kind, const std::string& id) {
  for (const Record& r : records) {
    if (r.kind != kind) continue;
    auto it = r.fields.find("request_id");
    if (id.empty() || (it != r.fields.end() && it->second == id)) return &r;
  }
  return nullptr;
}

std::vector<const Record*> contacts_of(const std::vector<Record>& records, const std::string& id) {
  std::vector<const Record*> out;
  for (const Record& r : records) {
    auto it = r.fields.find("request_id");
    if (r.kind == "contact" && it != r.fields.end() && it->second == id) out.push_back(&r);
  }
  return out;
}

// The contacts the controller printed for `id` equal those of `result` (as Fast DDS decoded it).
void expect_same_contacts(const std::vector<Record>& records, const std::string& id, const gbc::msg::GraspResult& result,
                          const std::string& what) {
  SCOPED_TRACE(what);
  const std::vector<const Record*> printed = contacts_of(records, id);
  ASSERT_EQ(printed.size(), result.contacts().size());
  for (std::size_t i = 0; i < printed.size(); ++i) {
    const gbc::msg::Contact& c = result.contacts()[i];
    const Record& r = *printed[i];
    EXPECT_EQ(r.fields.at("index"), std::to_string(i));
    EXPECT_EQ(r.fields.at("part"), std::to_string(c.part_id())) << i;
    EXPECT_EQ(r.fields.at("vertex"), std::to_string(c.vertex_index())) << i;
    ASSERT_EQ(r.position.size(), 3u);
    ASSERT_EQ(r.normal.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(r.position[static_cast<std::size_t>(k)], c.position()[static_cast<std::size_t>(k)]) << "contact " << i;
      EXPECT_EQ(r.normal[static_cast<std::size_t>(k)], c.normal()[static_cast<std::size_t>(k)]) << "contact " << i;
    }
  }
}

TEST(InteropCyclone, CycloneControllerIsServedAndDecodesTheFastDdsPipelinesResults) {
  if (!GBC_HAVE_CYCLONE) {
    GTEST_SKIP() << "Cyclone DDS was not found when gbc was configured, or GBC_INTEROP_CYCLONE is OFF (needs idlc and "
                    "libddsc; Debian: apt install "
                    "cyclonedds-dev cyclonedds-tools, then re-run cmake): no Cyclone controller to test";
  }
  const path dir = path(GBC_TEST_BINARY_DIR) / "interop_cyclone";
  gbc_test::fs::create_directories(dir);

  // Before any DDS participant or child exists: the controller's loopback Cyclone configuration.
  const path cyclone_config = dir / "cyclonedds.xml";
  ASSERT_NO_FATAL_FAILURE(write_cyclone_config(cyclone_config));
  ASSERT_EQ(::setenv("CYCLONEDDS_URI", ("file://" + cyclone_config.string()).c_str(), 1), 0);

  // The mug, as `gbc submit` would send it, and as a flat text file for the controller.
  const path ply = dir / "mug.ply";
  ASSERT_EQ(gbc_test::run_gbc("generate mug --out '" + ply.string() + "'", dir / "generate.out", dir / "generate.err"), 0)
      << gbc_test::read_text(dir / "generate.err");
  gbc::msg::MeshRequest request = gbc_test::request_for_file(ply.string());
  ASSERT_FALSE(request.vertices().empty());
  const path flat_mesh = dir / "mug.txt";
  ASSERT_NO_FATAL_FAILURE(write_flat_mesh(request, flat_mesh));

  gbc_test::ServicePipeline pipeline(GBC_TEST_DOMAIN, "interop");
  for (const char* stage : {"segmenter", "fitter", "classifier", "planner"}) {
    pipeline.start(stage, std::string(stage) + "-1");
  }
  ASSERT_TRUE(pipeline.wait_accepting({"segmenter-1", "fitter-1", "classifier-1", "planner-1"}));
  gbc_test::ResultCollector collector(pipeline.participant());
  gbc_test::RequestSender sender(pipeline.participant());
  ASSERT_TRUE(collector.wait_matched(1, 30s));
  ASSERT_TRUE(sender.wait_matched(1, 30s));

  // The controller, with its own request id; it also waits for the Fast DDS request's result.
  const std::string cyclone_id = gbc_test::make_request_id("cyclone");
  gbc_test::restamp(request, "fastdds");
  const std::string fastdds_id = request.request_id().to_string();
  const path log = dir / "cyclone_controller.log";
  gbc_test::ChildProcess controller({kControllerPath, "--domain", std::to_string(GBC_TEST_DOMAIN), "--mesh",
                                     flat_mesh.string(), "--request-id", cyclone_id, "--object-id", "mug-cyclone",
                                     "--expect", fastdds_id, "--timeout-s", "120", "--match-timeout-s", "60"},
                                    log);

  // READY: the controller discovered the planner and its GraspResult reader matches; only then is
  // the Fast DDS request sent (GraspResult is VOLATILE).
  const auto ready_until = Clock::now() + 90s;
  while (gbc_test::read_text(log).find("\nREADY\n") == std::string::npos) {
    ASSERT_TRUE(controller.running()) << "the controller ended (" << controller.how_it_ended()
                                      << ") before it was ready; its log " << log << ":\n"
                                      << gbc_test::tail_of(log);
    ASSERT_LT(Clock::now(), ready_until) << "the controller was not ready after 90 s; its log:\n"
                                         << gbc_test::tail_of(log);
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_TRUE(sender.send(request));

  const auto exit_until = Clock::now() + 150s;
  while (controller.running() && Clock::now() < exit_until) std::this_thread::sleep_for(50ms);
  const std::string ended = controller.stop();
  const std::string output = gbc_test::read_text(log);
  std::cout << "---- cyclone_controller output ----\n" << output << "-----------------------------------\n";
  EXPECT_EQ(ended, "exit 0") << "the controller's log " << log;

  // The Fast DDS side saw both results.
  ASSERT_TRUE(collector.wait_for({cyclone_id, fastdds_id}, 30s))
      << "results received by the Fast DDS reader: " << collector.distinct();
  const gbc::msg::GraspResult fast_of_cyclone = collector.first(cyclone_id)->result;
  const gbc::msg::GraspResult fast_of_fast = collector.first(fastdds_id)->result;
  sender.finished(fastdds_id);

  const std::vector<Record> records = parse_output(output);
  const Record* types = find_record(records, "types", "");
  ASSERT_NE(types, nullptr) << output;
  EXPECT_EQ(types->fields.at("graspresult"), "gbc::msg::GraspResult");
  EXPECT_EQ(types->fields.at("meshrequest"), "gbc::msg::MeshRequest");

  // 1. The controller's own request was served, and it decoded its result.
  {
    SCOPED_TRACE("the Cyclone controller's own request " + cyclone_id);
    const Record* own = find_record(records, "result", cyclone_id);
    ASSERT_NE(own, nullptr) << output;
    EXPECT_EQ(own->fields.at("own"), "1");
    EXPECT_EQ(own->fields.at("status"), "OK");
    EXPECT_EQ(own->fields.at("failed_stage"), "NONE");
    EXPECT_EQ(own->fields.at("contacts"), "4");
    EXPECT_EQ(own->fields.at("fingers"), "4");
    EXPECT_EQ(own->fields.at("planner_verified"), "1");
    EXPECT_EQ(own->fields.at("controller_check"), "ok") << "the controller's C re-check of the certificate";
    EXPECT_EQ(own->fields.at("object_id"), "mug-cyclone");
    EXPECT_EQ(own->fields.at("handle_part"), std::to_string(fast_of_cyclone.handle_part_id()));
    // The Fast DDS reader got the same result (the request went through the Fast DDS stages).
    EXPECT_EQ(fast_of_cyclone.status(), gbc::msg::STATUS_OK) << fast_of_cyclone.message();
    EXPECT_EQ(fast_of_cyclone.object_id(), "mug-cyclone");
    EXPECT_EQ(fast_of_cyclone.trace().segment().instance().to_string(), "segmenter-1");
    EXPECT_EQ(fast_of_cyclone.trace().plan().instance().to_string(), "planner-1");
    expect_same_contacts(records, cyclone_id, fast_of_cyclone, "own result, controller vs Fast DDS reader");
    const Record* trace = find_record(records, "trace", cyclone_id);
    ASSERT_NE(trace, nullptr);
    EXPECT_EQ(trace->fields.at("segment"), "segmenter-1");
    EXPECT_EQ(trace->fields.at("fit"), "fitter-1");
    EXPECT_EQ(trace->fields.at("classify"), "classifier-1");
    EXPECT_EQ(trace->fields.at("plan"), "planner-1");
  }

  // 2. The controller decoded the result of a request sent by the Fast DDS side.
  {
    SCOPED_TRACE("the Fast DDS request " + fastdds_id);
    const Record* other = find_record(records, "result", fastdds_id);
    ASSERT_NE(other, nullptr) << output;
    EXPECT_EQ(other->fields.at("own"), "0");
    EXPECT_EQ(fast_of_fast.status(), gbc::msg::STATUS_OK) << fast_of_fast.message();
    EXPECT_EQ(other->fields.at("status"), gbc_test::status_name(fast_of_fast.status()));
    EXPECT_EQ(other->fields.at("contacts"), std::to_string(fast_of_fast.contacts().size()));
    EXPECT_EQ(other->fields.at("handle_part"), std::to_string(fast_of_fast.handle_part_id()));
    EXPECT_EQ(other->fields.at("controller_check"), "ok");
    expect_same_contacts(records, fastdds_id, fast_of_fast, "Fast DDS request, controller vs Fast DDS reader");
  }

  // 3. Same mesh, same (default) planner seed: the same grasp, whichever vendor encoded the mesh.
  {
    SCOPED_TRACE("Cyclone-encoded vs Fast DDS-encoded request of the same mesh");
    ASSERT_EQ(fast_of_cyclone.contacts().size(), fast_of_fast.contacts().size());
    for (std::size_t i = 0; i < fast_of_fast.contacts().size(); ++i) {
      EXPECT_EQ(fast_of_cyclone.contacts()[i].vertex_index(), fast_of_fast.contacts()[i].vertex_index()) << i;
      EXPECT_EQ(fast_of_cyclone.contacts()[i].position(), fast_of_fast.contacts()[i].position()) << i;
    }
    EXPECT_EQ(fast_of_cyclone.quality().ferrari_canny(), fast_of_fast.quality().ferrari_canny());
    EXPECT_EQ(fast_of_cyclone.candidate_count(), fast_of_fast.candidate_count());
  }

  // Every service drains and exits 0.
  for (const auto& [instance, how] : pipeline.stop_all()) EXPECT_EQ(how, "exit 0") << instance;
}

}  // namespace
