// gbc submit: send meshes to the running services (MeshRequest), wait for their GraspResults, print them.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <thread>
#include <unistd.h>

#include "command_line.h"
#include "dds/mesh_request_convert.h"
#include "dds/participant.h"
#include "dds/stage_runtime.h"
#include "exit_status.h"
#include "gbc/GraspResult.h"
#include "gbc/MeshRequest.h"
#include "gbc/ServiceStatus.h"
#include "grasp_result_json.h"
#include "mesh/load_mesh.h"
#include "mesh/read_mesh_file.h"
#include "dds/grasp_result_convert.h"
#include "mesh/intake_mesh.h"
#include "subcommands.h"
#include "tool_participant.h"
#include "viz/render_grasp.h"

namespace gbc::cli {

namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

std::string make_uuid() {
  static std::mt19937_64 rng{std::random_device{}() ^ static_cast<std::uint64_t>(Clock::now().time_since_epoch().count())};
  const std::uint64_t a = rng(), b = rng();
  char text[40];
  std::snprintf(text, sizeof text, "%08x-%04x-4%03x-%04x-%012llx", static_cast<unsigned>(a >> 32),
                static_cast<unsigned>((a >> 16) & 0xffff), static_cast<unsigned>(a & 0xfff),
                static_cast<unsigned>(0x8000 | ((b >> 48) & 0x3fff)), static_cast<unsigned long long>(b & 0xffffffffffffULL));
  return text;
}

// The exit status of one result (0 when OK).
int exit_status_of(const gbc::msg::GraspResult& r) {
  switch (r.status()) {
    case gbc::msg::STATUS_OK: return kExitOk;
    case gbc::msg::STATUS_NO_GRASP: return kExitNoGrasp;
    case gbc::msg::STATUS_TIMEOUT: return kExitTimeout;
    case gbc::msg::STATUS_INVALID_INPUT:
      for (int code = 10; code <= 19; ++code) {
        if (r.reason() == to_string(static_cast<MeshErrorCode>(code))) return code;
      }
      return kExitUsage;
    case gbc::msg::STATUS_INTERNAL_ERROR:
      return r.reason() == "unverified_certificate" ? kExitUnverified : kExitInternalError;
  }
  return kExitInternalError;
}

struct Pending {
  std::string file;
  double load_ms = 0.0;
  Clock::time_point give_up;
};

}  // namespace

int run_submit(const std::vector<std::string>& args) {
  CommandLine cmd(
      "gbc submit FILE... [--units m|mm|auto] [--timeout S] [--json] [--domain N] [grasp options]",
      "Sends each mesh file to the running gbc services as a MeshRequest (the file's triangles as read, in its "
      "units; the segmenter runs the intake), waits for the GraspResult of each, and prints them: a summary per "
      "result, or with --json the document `gbc plan --json` writes (a list for several files) on stdout. "
      "Waits first until every stage has a live instance (--wait-for-services). The DDS transports come from "
      "FASTRTPS_DEFAULT_PROFILES_FILE as for the services.\n\n"
      "exit status: 0 every result OK; 4 a NO_GRASP; 5 an unverified certificate; 6 a TIMEOUT (no result in "
      "time); 10-19 a refused mesh (the intake's cause, as gbc inspect); 1 internal error; 2 usage error. With "
      "several failures, the first file's.");
  cmd.add_positional("FILE", "mesh files (OBJ, PLY, STL, OFF, glTF/GLB)");
  cmd.set_positional_count(1, 100000);
  cmd.add_option("--units", "m|mm|auto", "unit of the files' coordinates (auto: what the file says, else the segmenter's rule)", "auto");
  cmd.add_option("--timeout", "S", "give up on a request after S seconds (also its timeout_ms for the services)", "60");
  cmd.add_flag("--json", "print the results as JSON on stdout (summaries go to stderr)");
  cmd.add_option("--png-dir", "DIR", "write a picture of each grasp to DIR/<object>.png (the mesh and the contacts)");
  add_participant_options(cmd);
  cmd.add_option("--fingers", "N", "fingertips (0: the planner's)", "0");
  cmd.add_option("--mu", "M", "friction coefficient (0: the planner's)", "0");
  cmd.add_option("--edges", "K", "friction cone edges (0: the planner's)", "0");
  cmd.add_option("--seed", "S", "planner seed (0: the planner's)", "0");
  cmd.add_option("--method", "default|chen|zhang|none", "segmentation method", "default");
  cmd.add_flag("--hand", "ask the planner to respect its configured hand model");
  cmd.add_option("--repeat", "R", "send every file R times (a stream for load tests)", "1");
  cmd.add_option("--max-in-flight", "K", "requests outstanding at once", "16");
  cmd.add_option("--wait-for-services", "S", "wait up to S seconds for a live instance of every stage", "10");
  cmd.parse(args);
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return kExitOk;
  }
  LengthUnit unit;
  try {
    unit = parse_length_unit(cmd.option("--units"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const double timeout_s = cmd.number_option("--timeout");
  if (!(timeout_s > 0) || timeout_s > 86400) throw UsageError("--timeout must be in (0, 86400] s, got " + cmd.option("--timeout"));
  const dds::ParticipantOptions po = participant_options(cmd, "submit");
  const int domain = po.domain;
  const long long repeat = cmd.integer_option("--repeat");
  const long long max_in_flight = cmd.integer_option("--max-in-flight");
  if (repeat < 1) throw UsageError("--repeat must be >= 1, got " + cmd.option("--repeat"));
  if (max_in_flight < 1 || max_in_flight > 64) throw UsageError("--max-in-flight must be in [1, 64], got " + cmd.option("--max-in-flight"));
  const long long fingers = cmd.integer_option("--fingers"), edges = cmd.integer_option("--edges");
  const long long seed = cmd.integer_option("--seed");
  const double mu = cmd.number_option("--mu");
  if (fingers < 0 || fingers > 64 || (fingers > 0 && fingers < 4)) throw UsageError("--fingers must be 0 or in [4, 64], got " + cmd.option("--fingers"));
  if (edges < 0 || edges > 64 || (edges > 0 && edges < 3)) throw UsageError("--edges must be 0 or in [3, 64], got " + cmd.option("--edges"));
  if (seed < 0) throw UsageError("--seed must be >= 0, got " + cmd.option("--seed"));
  if (!(mu >= 0) || !std::isfinite(mu)) throw UsageError("--mu must be >= 0, got " + cmd.option("--mu"));
  gbc::msg::GraspOptions grasp;
  grasp.finger_count(static_cast<uint16_t>(fingers));
  grasp.friction_coefficient(mu);
  grasp.cone_edges(static_cast<uint16_t>(edges));
  grasp.seed(static_cast<uint64_t>(seed));
  grasp.use_hand_model(cmd.flag("--hand"));
  const std::string method = cmd.option("--method");
  if (method == "default") grasp.segmentation(gbc::msg::SEGMENTATION_DEFAULT);
  else if (method == "chen") grasp.segmentation(gbc::msg::SEGMENTATION_WATERSHED);
  else if (method == "zhang") grasp.segmentation(gbc::msg::SEGMENTATION_ZHANG);
  else if (method == "none") grasp.segmentation(gbc::msg::SEGMENTATION_NONE);
  else throw UsageError("--method must be default, chen, zhang or none, got '" + method + "'");
  const bool json = cmd.flag("--json");
  std::ostream& log = json ? std::cerr : std::cout;

  // Read every file first: a file the client cannot read never becomes a request.
  struct Job {
    std::string file;
    RawMesh raw;
    double load_ms = 0.0;
  };
  std::vector<Job> jobs;
  int first_failure = kExitOk;
  for (const std::string& file : cmd.positional()) {
    const auto t = Clock::now();
    try {
      Job job{file, read_mesh_file(file, MeshLoadOptions{}), 0.0};
      job.load_ms = std::chrono::duration<double, std::milli>(Clock::now() - t).count();
      jobs.push_back(std::move(job));
    } catch (const MeshIntakeError& e) {
      std::cerr << "gbc submit: " << e.what() << "\n";
      if (first_failure == kExitOk) first_failure = exit_status(e.code());
    }
  }
  if (jobs.empty()) return first_failure;

  dds::Participant participant(po);

  std::mutex mutex;
  std::condition_variable cv;
  std::map<std::string, gbc::msg::GraspResult> results;
  std::set<std::string> mine;
  dds::TakingListener<gbc::msg::GraspResult> result_listener([&](gbc::msg::GraspResult&& r, const fdds::SampleInfo&) {
    std::lock_guard<std::mutex> lock(mutex);
    const std::string id = r.request_id().to_string();
    if (mine.count(id) == 0 || results.count(id) != 0) return;  // not ours, or a duplicate (never expected)
    results.emplace(id, std::move(r));
    cv.notify_all();
  });
  std::map<gbc::msg::PipelineStage, std::set<std::string>> live;
  dds::TakingListener<gbc::msg::ServiceStatus> status_listener([&](gbc::msg::ServiceStatus&& s, const fdds::SampleInfo&) {
    std::lock_guard<std::mutex> lock(mutex);
    if (s.accepting()) live[s.stage()].insert(s.instance().to_string());
    cv.notify_all();
  });
  fdds::DataReader* result_reader = participant.create_reader(dds::Topic::kGraspResult, &result_listener);
  fdds::DataReader* status_reader = participant.create_reader(dds::Topic::kServiceStatus, &status_listener);
  fdds::DataWriter* writer = participant.create_writer(dds::Topic::kMeshRequest);

  // Wait for the services (each stage live) and for the segmenters' readers to match ours.
  const double wait_s = cmd.number_option("--wait-for-services");
  {
    std::unique_lock<std::mutex> lock(mutex);
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait_s));
    const auto all_live = [&] {
      for (auto stage : {gbc::msg::STAGE_SEGMENT, gbc::msg::STAGE_FIT, gbc::msg::STAGE_CLASSIFY, gbc::msg::STAGE_PLAN}) {
        if (live[stage].empty()) return false;
      }
      return true;
    };
    cv.wait_until(lock, until, all_live);
    if (!all_live()) log << "gbc submit: not every stage has a live instance after " << wait_s << " s; sending anyway\n";
    lock.unlock();
    fdds::PublicationMatchedStatus matched;
    while (Clock::now() < until && writer->get_publication_matched_status(matched) == ReturnCode_t::RETCODE_OK &&
           matched.current_count == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  // Send with at most max_in_flight outstanding; wait for every answer or its timeout.
  std::vector<std::string> order;  // request ids in submission order
  std::map<std::string, Pending> pending;
  const auto timeout = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  size_t next = 0;
  const size_t total = jobs.size() * static_cast<size_t>(repeat);
  std::map<std::string, gbc::msg::GraspResult> done;
  while (done.size() < total) {
    while (next < total && pending.size() < static_cast<size_t>(max_in_flight)) {
      const Job& job = jobs[next % jobs.size()];
      gbc::msg::MeshRequest request;
      const std::string id = make_uuid();
      request.request_id(id);
      request.object_id(std::filesystem::path(job.file).stem().string());
      request.stamp_ns(dds::wall_clock_ns());
      request.timeout_ms(static_cast<uint32_t>(timeout_s * 1000));
      request.options(grasp);
      dds::fill_mesh_request(job.raw, unit, request);
      {
        std::lock_guard<std::mutex> lock(mutex);
        mine.insert(id);
      }
      if (writer->write(&request) != true) {
        std::cerr << "gbc submit: the request for " << job.file << " could not be written\n";
        return kExitInternalError;
      }
      pending[id] = Pending{job.file, job.load_ms, Clock::now() + timeout + std::chrono::seconds(2)};
      order.push_back(id);
      ++next;
    }
    std::unique_lock<std::mutex> lock(mutex);
    cv.wait_for(lock, std::chrono::milliseconds(50));
    for (auto it = pending.begin(); it != pending.end();) {
      auto r = results.find(it->first);
      if (r != results.end()) {
        done.emplace(it->first, std::move(r->second));
        results.erase(r);
        gbc::msg::MeshRequest key;
        key.request_id(it->first);
        writer->unregister_instance(&key, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
        it = pending.erase(it);
      } else if (Clock::now() > it->second.give_up) {
        gbc::msg::GraspResult t;
        t.request_id(it->first);
        t.object_id(std::filesystem::path(it->second.file).stem().string());
        t.status(gbc::msg::STATUS_TIMEOUT);
        t.failed_stage(gbc::msg::STAGE_TOOL);
        t.reason("timeout");
        t.message("no GraspResult within " + cmd.option("--timeout") + " s (are the services running on domain " +
                  std::to_string(domain) + "?)");
        t.handle_part_id(-1);
        done.emplace(it->first, std::move(t));
        it = pending.erase(it);
      } else {
        ++it;
      }
    }
  }
  participant.delete_reader(result_reader);
  participant.delete_reader(status_reader);

  nlohmann::json list = nlohmann::json::array();
  for (size_t i = 0; i < order.size(); ++i) {
    const gbc::msg::GraspResult& r = done.at(order[i]);
    const Job& job = jobs[i % jobs.size()];
    log << job.file << ": " << status_word(r) << " — " << r.message();
    if (r.status() == gbc::msg::STATUS_OK) {
      log << " (handle part " << r.handle_part_id() << ", " << r.contacts().size() << " contacts, planner "
          << r.trace().plan().instance().to_string() << ", " << r.trace().total_ms() << " ms)";
    }
    log << "\n";
    if (json) list.push_back(grasp_result_json(r, GraspJsonContext{job.file, job.load_ms}));
    const int status = exit_status_of(r);
    if (status != kExitOk && first_failure == kExitOk) first_failure = status;
  }
  if (cmd.has_option("--png-dir")) {
    const std::filesystem::path dir = cmd.option("--png-dir");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    for (size_t i = 0; i < jobs.size() && i < order.size(); ++i) {  // one picture per file
      const gbc::msg::GraspResult& r = done.at(order[i]);
      const std::string path = (dir / (std::filesystem::path(jobs[i].file).stem().string() + ".png")).string();
      try {
        MeshLoadOptions intake;
        intake.unit = unit;
        const LoadedMesh mesh = intake_mesh(jobs[i].raw, intake);  // the segmenter's own intake: same frame
        write_grasp_png(path, mesh.mesh.vertices(), mesh.mesh.faces(), Eigen::VectorXi(), -1, dds::contacts_from(r));
        log << "wrote " << path << "\n";
      } catch (const std::exception& e) {
        std::cerr << "gbc submit: " << path << ": " << e.what() << "\n";
        if (first_failure == kExitOk) first_failure = kExitOutputError;
      }
    }
  }
  if (json) std::cout << (list.size() == 1 ? list[0] : list).dump(2) << "\n";
  return first_failure;
}

}  // namespace gbc::cli
