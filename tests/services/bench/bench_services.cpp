// bench_services: the benchmarks of issue 7 ("Benchmarks (not ctests)"). Prints tables, asserts
// nothing (timings on a shared 2-core machine are not pass/fail material).
//
//  1. Latency: the four services as separate processes (write MeshRequest -> GraspResult received)
//     against the in-process pipeline on the same mesh with the same options, interleaved run by
//     run (the same code the services run: intake_mesh, segment_mesh, plan_object with the
//     StageConfig defaults every service uses without --config), on the synthetic mug, the Hammer
//     of the workshop tools and a 200k-vertex mug; the stage split from the result's trace.
//  2. Throughput: a stream of mixed objects with a window of requests in flight, with one and with
//     two instances of every stage.
//  3. Memory: VmRSS of every service after start, after 100 requests and over a soak.
//  4. Load (issue 8, --only load): 1,000 requests written at a fixed rate (open loop: the rate does
//     not wait for answers), the rate 90 % of what a closed-loop probe sustained, once without and
//     once with the services' journal (--state-dir): sent, answered, lost, duplicates, p50 / p99
//     latency, and the memory of every service at the start, the middle and the end.
//
// The services are child processes (tests/services/pipeline/service_processes.h) with their
// default timings, on --domain (default 90), with the participant profile of --profiles
// (default deploy/dds/local.xml: SHM + loopback UDP, what a user runs on one host), which this
// program sets through SKIP_DEFAULT_XML_FILE / FASTRTPS_DEFAULT_PROFILES_FILE before any
// participant exists (the children inherit it).
#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench_stats.h"
#include "classify/handle_classifier.h"
#include "command_line.h"
#include "config/stage_config.h"
#include "dds/mesh_request_convert.h"
#include "mesh/intake_mesh.h"
#include "pipeline/plan_object.h"
#include "pipeline/segment_mesh.h"
#include "pipeline_client.h"
#include "planner/plan_request.h"
#include "process_memory.h"
#include "service_processes.h"

namespace {

namespace fs = std::filesystem;
using gbc_test::Clock;
using gbc_test::median;
using gbc_test::percentile;
using namespace std::chrono_literals;

const char* const kStages[] = {"segmenter", "fitter", "classifier", "planner"};

// The services' own defaults (services/dds/stage_runtime.h), given after the tests' fast timings
// that ServicePipeline::start passes (the last occurrence of a flag wins): the bench measures
// what a user runs.
const std::vector<std::string> kUserTimings = {"--heartbeat-ms", "500", "--stale-ms", "2000", "--warmup-ms", "1000"};

double ms_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

// A field of /proc/<pid>/status in kB (VmRSS, VmHWM), -1 when unreadable.
long long proc_status_kb(pid_t pid, const std::string& field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(field + ":", 0) == 0) return std::atoll(line.c_str() + field.size() + 1);
  }
  return -1;
}

// User + system CPU seconds of a process (/proc/<pid>/stat), -1 when unreadable.
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t close = text.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream fields(text.substr(close + 2));
  std::string f;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {  // field 3 is the state; 14 utime, 15 stime
    if (i == 14) utime = std::stoull(f);
    if (i == 15) stime = std::stoull(f);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

// One benchmark object: its file, the request built from it as `gbc submit` builds it, and the
// mesh the segmenter will see (the request's arrays: float-rounded), for the in-process run.
struct BenchObject {
  std::string name;
  std::string file;
  gbc::msg::MeshRequest request;
  gbc::RawMesh wire_mesh;
  long long vertices = 0;
};

BenchObject make_object(const std::string& name, const std::string& file, gbc::LengthUnit unit, std::uint32_t timeout_ms) {
  BenchObject o;
  o.name = name;
  o.file = file;
  const gbc::RawMesh raw = gbc::read_mesh_file(file, gbc::MeshLoadOptions{});
  gbc::dds::fill_mesh_request(raw, unit, o.request);
  o.request.object_id(name);
  o.request.timeout_ms(timeout_ms);
  o.wire_mesh = gbc::dds::raw_mesh_from_request(o.request);
  o.vertices = raw.vertices.rows();
  return o;
}

// `gbc generate NAME [extra] --out DIR/FILE.ply`.
std::string generate(const fs::path& dir, const std::string& name, const std::string& file_stem, const std::string& extra = "") {
  const fs::path file = dir / (file_stem + ".ply");
  if (gbc_test::run_gbc("generate " + name + " " + extra + " --out '" + file.string() + "'", dir / "generate.out",
                        dir / "generate.err") != 0) {
    throw std::runtime_error("gbc generate " + name + " failed: " + gbc_test::read_text(dir / "generate.err"));
  }
  return file.string();
}

// ---- in-process pipeline ---------------------------------------------------------------------

struct LocalRun {
  double total_ms = 0, segment_ms = 0, fit_ms = 0, classify_ms = 0, plan_ms = 0;
  bool certified = false;
  int handle = -1;
  std::size_t contacts = 0;
  double quality = 0;
};

// What the four services do, in one process: the segmenter's intake and segment_mesh, the
// fitter's and classifier's find_mesh_handle and the planner's plan_on_handle (plan_object on
// the given segmentation), with the options the services use without --config.
LocalRun run_local(const gbc::RawMesh& raw, const gbc::StageConfig& config, const gbc::HandleClassifier& classifier) {
  LocalRun out;
  const auto t0 = Clock::now();
  const gbc::LoadedMesh mesh = gbc::intake_mesh(raw, gbc::MeshLoadOptions{});  // the segmenter's intake
  const Eigen::MatrixXd& v = mesh.mesh.vertices();
  const Eigen::MatrixXi& f = mesh.mesh.faces();
  gbc::MeshSegmentation segmentation = gbc::segment_mesh(v, f, config.segmenter);
  const auto t1 = Clock::now();
  gbc::PlanObjectOptions options;
  static_cast<gbc::HandlePlanOptions&>(options) =
      gbc::services::request_plan_options(config.planner, gbc::msg::GraspOptions{}, v);
  options.handle.segmentation = config.segmenter.chen;
  options.handle.fit = config.fitter;
  const gbc::PlanObjectResult r = gbc::plan_object(v, f, mesh.normals, std::move(segmentation), classifier, options);
  const auto t2 = Clock::now();
  out.total_ms = ms_between(t0, t2);
  out.segment_ms = ms_between(t0, t1);
  out.fit_ms = r.timings_ms.fitting;
  out.classify_ms = r.timings_ms.classification;
  out.plan_ms = r.timings_ms.mass_properties + r.timings_ms.planning + r.timings_ms.verification;
  out.certified = r.certified();
  out.handle = r.handle.choice.handle;
  out.contacts = r.grasp.contacts.size();
  out.quality = r.grasp.ferrari_canny;
  return out;
}

// ---- the services ----------------------------------------------------------------------------

// Starts `copies` instances of every stage ("segmenter-1", ...) and waits until all accept work.
std::vector<std::string> start_stages(gbc_test::ServicePipeline& pipeline, int copies) {
  std::vector<std::string> names;
  for (const char* stage : kStages) {
    for (int k = 1; k <= copies; ++k) {
      const std::string name = std::string(stage) + "-" + std::to_string(k);
      pipeline.start(stage, name, kUserTimings);
      names.push_back(name);
    }
  }
  const ::testing::AssertionResult ok = pipeline.wait_accepting(names, 120s);
  if (!ok) throw std::runtime_error(std::string("the services did not come up: ") + ok.message());
  return names;
}

struct Client {
  gbc_test::RequestSender sender;
  gbc_test::ResultCollector collector;
  Client(gbc::dds::Participant& p, int copies) : sender(p), collector(p) {
    if (!sender.wait_matched(copies, 30s)) throw std::runtime_error("the segmenters' MeshRequest readers did not match");
    if (!collector.wait_matched(copies, 30s)) throw std::runtime_error("the planners' GraspResult writers did not match");
  }
};

struct RemoteRun {
  double total_ms = 0;
  gbc::msg::GraspResult result;
};

// One request at a time: write -> its GraspResult received.
RemoteRun run_remote(Client& client, BenchObject& object, const std::string& tag) {
  gbc_test::restamp(object.request, tag);
  const std::string id = object.request.request_id().to_string();
  const auto t0 = Clock::now();
  if (!client.sender.send(object.request)) throw std::runtime_error("the request for " + object.name + " could not be written");
  if (!client.collector.wait_for({id}, std::chrono::milliseconds(object.request.timeout_ms()) + 10s)) {
    throw std::runtime_error("no GraspResult for " + object.name + " (" + id + ")");
  }
  const auto received = client.collector.first(id);
  client.sender.finished(id);
  return RemoteRun{ms_between(t0, received->at), received->result};
}

struct StreamResult {
  std::size_t requests = 0;
  double seconds = 0;
  std::vector<double> latencies_ms;
  std::map<std::string, int> statuses;
  std::map<std::string, int> instances;  // stage instance -> requests it handled (from the traces)
  int lost = 0;
};

// `count` requests cycling through `mix`, at most `window` in flight.
StreamResult run_stream(Client& client, std::vector<BenchObject*>& mix, std::size_t count, std::size_t window,
                        const std::string& tag) {
  StreamResult out;
  out.requests = count;
  std::map<std::string, Clock::time_point> pending;
  const std::size_t base = client.collector.distinct();
  const auto give_up = std::chrono::milliseconds(mix.front()->request.timeout_ms()) + 10s;
  std::size_t next = 0, done = 0;
  const auto start = Clock::now();
  auto last = start;
  while (done < count) {
    while (next < count && pending.size() < window) {
      BenchObject& o = *mix[next % mix.size()];
      gbc_test::restamp(o.request, tag);
      const std::string id = o.request.request_id().to_string();
      const auto t = Clock::now();
      if (!client.sender.send(o.request)) throw std::runtime_error("a request of the stream could not be written");
      pending.emplace(id, t);
      ++next;
    }
    client.collector.wait_for_count(base + done + 1, 20ms);
    const auto now = Clock::now();
    for (auto it = pending.begin(); it != pending.end();) {
      const auto r = client.collector.first(it->first);
      if (r) {
        out.latencies_ms.push_back(ms_between(it->second, r->at));
        ++out.statuses[gbc_test::status_name(r->result.status())];
        const auto& tr = r->result.trace();
        for (const auto* rec : {&tr.segment(), &tr.fit(), &tr.classify(), &tr.plan()}) {
          if (rec->instance().size() > 0) ++out.instances[rec->instance().to_string()];
        }
        last = std::max(last, r->at);
        client.sender.finished(it->first);
        it = pending.erase(it);
        ++done;
      } else if (now - it->second > give_up) {  // the services owe a TIMEOUT result by then
        ++out.lost;
        client.sender.finished(it->first);
        it = pending.erase(it);
        ++done;
      } else {
        ++it;
      }
    }
  }
  out.seconds = std::chrono::duration<double>(last - start).count();
  return out;
}

std::string statuses_text(const std::map<std::string, int>& statuses, int lost) {
  std::string text;
  for (const auto& [name, n] : statuses) text += (text.empty() ? "" : ", ") + name + " " + std::to_string(n);
  if (lost > 0) text += ", NO RESULT " + std::to_string(lost);
  return text;
}

// ---- 1. latency ------------------------------------------------------------------------------

void bench_latency(std::vector<BenchObject>& objects, int runs, const gbc::StageConfig& config,
                   const gbc::HandleClassifier& classifier, Client& client) {
  std::printf("\n== 1. Latency: distributed (4 service processes) over in-process (plan_object), one request at a time ==\n");
  std::printf("%d runs per object after 1 warm-up run (excluded); in-process and distributed runs alternate. Medians, ms.\n", runs);
  std::printf("in-process: intake_mesh + segment_mesh + plan_object on the request's own arrays, same options as the services.\n");
  std::printf("distributed: DataWriter::write(MeshRequest) -> GraspResult in this process' listener; stage columns are the\n"
              "trace's elapsed_ms (compute inside each service, from taking its input to writing its output); transport =\n"
              "total - sum of the 4 stages (serialization, SHM/UDP, discovery-free delivery, queues, the planner's join).\n\n");
  struct Row {
    std::string name;
    long long vertices;
    double local, remote, local_min, remote_min, seg, fit, cls, plan, sum, transport, l_seg, l_fit, l_cls, l_plan, l_sum;
    std::string same;
  };
  std::vector<Row> rows;
  for (BenchObject& o : objects) {
    std::vector<double> local, remote, seg, fit, cls, plan, sum, transport, l_seg, l_fit, l_cls, l_plan, l_sum;
    bool same = true;
    std::string status;
    for (int i = 0; i <= runs; ++i) {
      const LocalRun l = run_local(o.wire_mesh, config, classifier);
      const RemoteRun r = run_remote(client, o, "lat-" + o.name);
      const auto& t = r.result.trace();
      const bool ok = r.result.status() == gbc::msg::STATUS_OK;
      same = same && ok == l.certified && r.result.handle_part_id() == l.handle &&
             r.result.contacts().size() == l.contacts &&
             (!ok || std::fabs(r.result.quality().ferrari_canny() - l.quality) <= 1e-9 * std::max(1e-300, std::fabs(l.quality)));
      status = gbc_test::status_name(r.result.status());
      if (i == 0) continue;  // warm-up
      local.push_back(l.total_ms);
      remote.push_back(r.total_ms);
      const double s = t.segment().elapsed_ms() + t.fit().elapsed_ms() + t.classify().elapsed_ms() + t.plan().elapsed_ms();
      seg.push_back(t.segment().elapsed_ms());
      fit.push_back(t.fit().elapsed_ms());
      cls.push_back(t.classify().elapsed_ms());
      plan.push_back(t.plan().elapsed_ms());
      sum.push_back(s);
      transport.push_back(r.total_ms - s);
      l_seg.push_back(l.segment_ms);
      l_fit.push_back(l.fit_ms);
      l_cls.push_back(l.classify_ms);
      l_plan.push_back(l.plan_ms);
      l_sum.push_back(l.segment_ms + l.fit_ms + l.classify_ms + l.plan_ms);
    }
    rows.push_back(Row{o.name, o.vertices, median(local), median(remote), *std::min_element(local.begin(), local.end()),
                       *std::min_element(remote.begin(), remote.end()), median(seg), median(fit), median(cls), median(plan),
                       median(sum), median(transport), median(l_seg), median(l_fit), median(l_cls), median(l_plan),
                       median(l_sum), (same ? "yes (" : "NO (") + status + ")"});
    std::fprintf(stderr, "bench_services: latency of %s done\n", o.name.c_str());
  }
  std::printf("%-12s %8s %8s %8s %6s | %8s %8s %6s | %8s %8s %8s %8s %8s %9s | %s\n", "", "", "median", "", "", "min",
              "", "", "services", "", "", "", "", "", "");
  std::printf("%-12s %8s %8s %8s %6s | %8s %8s %6s | %8s %8s %8s %8s %8s %9s | %s\n", "object", "vertices", "in-proc",
              "distrib", "ratio", "in-proc", "distrib", "ratio", "segment", "fit", "classify", "plan", "stages", "transport",
              "same grasp");
  for (const Row& r : rows) {
    std::printf("%-12s %8lld %8.1f %8.1f %5.2fx | %8.1f %8.1f %5.2fx | %8.1f %8.1f %8.2f %8.1f %8.1f %9.1f | %s\n",
                r.name.c_str(), r.vertices, r.local, r.remote, r.remote / r.local, r.local_min, r.remote_min,
                r.remote_min / r.local_min, r.seg, r.fit, r.cls, r.plan, r.sum, r.transport, r.same.c_str());
  }
  std::printf("\nthe same stages in-process (medians, ms; segment includes the intake, as in the segmenter service), and where\n"
              "the distributed total goes: (services' stage compute - in-process stage compute) + transport\n");
  std::printf("%-12s %8s %8s %8s %8s %8s | %15s %15s %10s\n", "object", "segment", "fit", "classify", "plan", "stages",
              "stages svc/in", "extra compute", "transport");
  for (const Row& r : rows) {
    std::printf("%-12s %8.1f %8.1f %8.2f %8.1f %8.1f | %14.2fx %12.1f ms %7.1f ms\n", r.name.c_str(), r.l_seg, r.l_fit,
                r.l_cls, r.l_plan, r.l_sum, r.sum / r.l_sum, r.sum - r.l_sum, r.transport);
  }
  for (const Row& r : rows) {
    if (r.name.rfind("Hammer", 0) == 0) {
      std::printf("\nissue 7 aim on the Hammer: distributed <= 1.2x in-process; measured %.2fx on the medians (%s), %.2fx on the "
                  "minima\n",
                  r.remote / r.local, r.remote / r.local <= 1.2 ? "met" : "NOT met", r.remote_min / r.local_min);
    }
  }
}

// ---- 2. throughput ---------------------------------------------------------------------------

void bench_throughput(std::vector<BenchObject>& mix_objects, std::size_t stream, std::size_t window, int domain,
                      std::optional<gbc_test::ServicePipeline>& one_x, std::optional<Client>& one_x_client) {
  std::printf("\n== 2. Throughput: a stream of %zu mixed objects, window of %zu requests in flight ==\n", stream, window);
  std::printf("mix (in this order, cycled):");
  for (const BenchObject& o : mix_objects) std::printf(" %s (%lld v)", o.name.c_str(), o.vertices);
  std::printf("\nlatency = write -> GraspResult of each request (includes queueing behind the window). One warm-up pass over\n"
              "the mix first (excluded). CPU s = user + system CPU of each service during the stream (/proc/<pid>/stat).\n");
  std::printf("NOTE: this machine has %ld core(s), shared with other work (load average %s at start). Each service\n"
              "works on one request at a time, so 1x is bounded by its slowest stage on one core; 2x can at best use the\n"
              "second core for that stage: with 2 cores, 2x instances cannot be faster than the 2-core ceiling below\n"
              "(total service CPU per request / 2), and more instances than cores only add sharding and heartbeat cost.\n\n",
              ::sysconf(_SC_NPROCESSORS_ONLN), load_average().c_str());
  std::vector<BenchObject*> mix;
  for (BenchObject& o : mix_objects) mix.push_back(&o);

  struct Row {
    int copies;
    StreamResult r;
    std::map<std::string, double> cpu;
  };
  std::vector<Row> rows;
  for (int copies : {1, 2}) {
    std::optional<gbc_test::ServicePipeline> fresh;
    std::optional<Client> fresh_client;
    gbc_test::ServicePipeline* pipeline = nullptr;
    Client* client = nullptr;
    std::vector<std::string> names;
    if (copies == 1 && one_x) {
      pipeline = &*one_x;
      client = &*one_x_client;
      for (const char* stage : kStages) names.push_back(std::string(stage) + "-1");
    } else {
      // The 1x pipeline goes first: both cores for the 2x one.
      one_x_client.reset();
      one_x.reset();
      fresh.emplace(domain, "bench_" + std::to_string(copies) + "x");
      names = start_stages(*fresh, copies);
      fresh_client.emplace(fresh->participant(), copies);
      pipeline = &*fresh;
      client = &*fresh_client;
    }
    run_stream(*client, mix, mix.size(), window, "warm");
    std::map<std::string, double> cpu0;
    for (const std::string& n : names) cpu0[n] = cpu_seconds(pipeline->process(n).pid());
    Row row{copies, run_stream(*client, mix, stream, window, "tput" + std::to_string(copies)), {}};
    for (const std::string& n : names) row.cpu[n] = cpu_seconds(pipeline->process(n).pid()) - cpu0[n];
    rows.push_back(std::move(row));
  }
  std::printf("%-10s %9s %9s %11s %11s %11s | %s\n", "instances", "requests", "seconds", "requests/s", "median ms", "p99 ms",
              "results");
  for (const Row& row : rows) {
    std::printf("%-10s %9zu %9.2f %11.2f %11.1f %11.1f | %s\n", (std::to_string(row.copies) + "x").c_str(), row.r.requests,
                row.r.seconds, static_cast<double>(row.r.requests) / row.r.seconds, median(row.r.latencies_ms),
                percentile(row.r.latencies_ms, 99), statuses_text(row.r.statuses, row.r.lost).c_str());
  }
  if (rows.size() == 2) {
    const double a = static_cast<double>(rows[0].r.requests) / rows[0].r.seconds;
    const double b = static_cast<double>(rows[1].r.requests) / rows[1].r.seconds;
    std::printf("2x / 1x requests/s: %.2f\n", b / a);
  }
  std::printf("\nper instance during the stream: requests handled (from the traces) and CPU seconds\n");
  for (const Row& row : rows) {
    std::printf("%dx:", row.copies);
    double total = 0;
    for (const auto& [name, cpu] : row.cpu) {
      const auto it = row.r.instances.find(name);
      std::printf("  %s %d req %.1f s", name.c_str(), it == row.r.instances.end() ? 0 : it->second, cpu);
      total += cpu;
    }
    std::printf("\n    services' CPU total %.1f s over %.1f s wall = %.2f cores busy\n", total, row.r.seconds, total / row.r.seconds);
  }
  if (!rows.empty()) {
    // Ceilings from the 1x stream's CPU per request.
    const Row& one = rows.front();
    const double n = static_cast<double>(one.r.requests);
    std::map<std::string, double> stage_cpu;
    double total = 0;
    for (const auto& [name, cpu] : one.cpu) {
      stage_cpu[name.substr(0, name.find('-'))] += cpu;
      total += cpu;
    }
    const auto slowest = std::max_element(stage_cpu.begin(), stage_cpu.end(),
                                          [](const auto& a, const auto& b) { return a.second < b.second; });
    const long cores = ::sysconf(_SC_NPROCESSORS_ONLN);
    std::printf("ceilings from the 1x CPU per request: one instance per stage <= %.1f requests/s (the %s, %.1f ms CPU per "
                "request); %ld cores <= %.1f requests/s (%.1f ms CPU per request over all stages)\n",
                n / slowest->second, slowest->first.c_str(), 1e3 * slowest->second / n, cores,
                static_cast<double>(cores) * n / total, 1e3 * total / n);
  }
}

// ---- 3. memory -------------------------------------------------------------------------------

void bench_memory(BenchObject& small, std::size_t soak, std::size_t window, int domain) {
  std::printf("\n== 3. Memory: RSS of each service (/proc/<pid>/status), fresh 1x pipeline, stream of %s (%lld v), "
              "window %zu, request timeout %.0f s ==\n",
              small.name.c_str(), small.vertices, window, small.request.timeout_ms() / 1e3);
  std::printf("VmRSS = all resident pages, including the touched part of the 64 MB Fast DDS SHM segment of local.xml;\n"
              "RssAnon = private heap and stacks (what a leak grows). MB; 'start' is 1 s after the services accepted work.\n"
              "Each service keeps a finished request's DDS instances (and the planner its GraspResult sample) until the\n"
              "request's deadline + 3 x stale-ms (here %.0f s + 6 s), so RSS rises until rate x that time requests, then\n"
              "stays flat (a leak would keep rising).\n\n",
              small.request.timeout_ms() / 1e3);
  gbc_test::ServicePipeline pipeline(domain, "bench_memory");
  const std::vector<std::string> names = start_stages(pipeline, 1);
  std::this_thread::sleep_for(1s);
  std::vector<std::size_t> checkpoints = {0, 100};
  for (std::size_t c = 250; c < soak; c += 250) checkpoints.push_back(c);
  if (soak > 100) checkpoints.push_back(soak);
  struct Rss {
    long long rss = -1, anon = -1;
  };
  std::map<std::size_t, std::map<std::string, Rss>> rss;
  std::map<std::string, int> statuses;
  int lost = 0;
  std::vector<double> latencies;
  std::vector<BenchObject*> mix = {&small};
  std::size_t sent = 0;
  const auto t0 = Clock::now();
  for (std::size_t c : checkpoints) {
    if (c > sent) {
      // A fresh client per chunk (<= 250 requests): the collector keeps every result it sees.
      Client client(pipeline.participant(), 1);
      const StreamResult r = run_stream(client, mix, c - sent, window, "soak");
      for (const auto& [k, n] : r.statuses) statuses[k] += n;
      lost += r.lost;
      latencies.insert(latencies.end(), r.latencies_ms.begin(), r.latencies_ms.end());
      sent = c;
    }
    for (const std::string& n : names) {
      const pid_t pid = pipeline.process(n).pid();
      rss[c][n] = Rss{proc_status_kb(pid, "VmRSS"), proc_status_kb(pid, "RssAnon")};
    }
    std::fprintf(stderr, "bench_services: soak at %zu requests\n", c);
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  const auto mb = [](long long kb) { return static_cast<double>(kb) / 1024.0; };
  std::printf("%-10s", "requests");
  for (const std::string& n : names) std::printf(" %21s", (n + " RSS (anon)").c_str());
  std::printf("\n");
  for (std::size_t c : checkpoints) {
    std::printf("%-10s", c == 0 ? "start" : std::to_string(c).c_str());
    for (const std::string& n : names) std::printf(" %12.1f (%6.1f)", mb(rss[c][n].rss), mb(rss[c][n].anon));
    std::printf("\n");
  }
  const std::size_t last = checkpoints.back();
  if (last > 100) {
    std::printf("%-10s", "growth");
    for (const std::string& n : names) {
      std::printf(" %+12.1f (%+6.1f)", mb(rss[last][n].rss - rss[100][n].rss), mb(rss[last][n].anon - rss[100][n].anon));
    }
    std::printf("   MB from 100 to %zu requests\n", last);
    std::printf("%-10s", "per req");
    for (const std::string& n : names) {
      std::printf(" %12.2f (%6.2f)", static_cast<double>(rss[last][n].rss - rss[100][n].rss) / static_cast<double>(last - 100),
                  static_cast<double>(rss[last][n].anon - rss[100][n].anon) / static_cast<double>(last - 100));
    }
    std::printf("   kB per request over that span\n");
  }
  std::printf("%-10s", "VmHWM");
  for (const std::string& n : names) std::printf(" %12.1f         ", mb(proc_status_kb(pipeline.process(n).pid(), "VmHWM")));
  std::printf("   (peak RSS)\n");
  std::printf("%zu requests in %.1f s (%.1f requests/s), latency median %.1f ms, p99 %.1f ms; results: %s\n", last, seconds,
              static_cast<double>(last) / seconds, median(latencies), percentile(latencies, 99),
              statuses_text(statuses, lost).c_str());
  std::printf("per-request state expires after about %.0f requests at this rate (rate x (timeout + 6 s)); RSS should be flat "
              "from there on\n",
              static_cast<double>(last) / seconds * (small.request.timeout_ms() / 1e3 + 6.0));
  const auto ended = pipeline.stop_all();
  std::printf("shutdown (SIGTERM):");
  for (const auto& [instance, how] : ended) std::printf(" %s %s;", instance.c_str(), how.c_str());
  std::printf("\n");
}

// ---- 4. load ---------------------------------------------------------------------------------

struct LoadMemory {
  long long rss = -1, priv = -1;  // kB: VmRSS, private (smaps_rollup)
};

struct LoadRun {
  std::string label;
  double target_rate = 0;     // requests/s asked for
  double sent_rate = 0;       // requests/s achieved by the writer
  double answer_rate = 0;     // answered / (last answer - first write)
  std::size_t sent = 0, answered = 0, lost = 0, duplicates = 0, stalls = 0;
  std::vector<double> latencies_ms;
  std::map<std::string, LoadMemory> memory[3];  // start, middle, end
};

std::map<std::string, LoadMemory> read_memory(gbc_test::ServicePipeline& pipeline, const std::vector<std::string>& names) {
  std::map<std::string, LoadMemory> out;
  for (const std::string& n : names) {
    const pid_t pid = pipeline.process(n).pid();
    out[n] = LoadMemory{proc_status_kb(pid, "VmRSS"), gbc_test::private_memory_kb(pid)};
  }
  return out;
}

// `count` requests of `object` written at `rate` per second (open loop) into `pipeline`, then up
// to `drain` for the last answers. A write that finds the request writer full (64 unanswered
// requests) waits, which is counted as a stall: the rate was above what the services sustain.
LoadRun run_load(gbc_test::ServicePipeline& pipeline, const std::vector<std::string>& names, BenchObject& object,
                 std::size_t count, double rate, const std::string& label, std::chrono::seconds drain) {
  LoadRun out;
  out.label = label;
  out.target_rate = rate;
  Client client(pipeline.participant(), 1);
  std::map<std::string, Clock::time_point> pending;  // id -> written at
  std::vector<std::string> ids;
  out.memory[0] = read_memory(pipeline, names);
  const auto start = Clock::now();
  auto last_write = start, last_answer = start;
  bool middle = false;
  const auto collect = [&] {
    for (auto it = pending.begin(); it != pending.end();) {
      const auto r = client.collector.first(it->first);
      if (!r) {
        ++it;
        continue;
      }
      out.latencies_ms.push_back(ms_between(it->second, r->at));
      last_answer = std::max(last_answer, r->at);
      client.sender.finished(it->first);
      it = pending.erase(it);
      ++out.answered;
    }
    if (!middle && out.answered >= count / 2) {
      out.memory[1] = read_memory(pipeline, names);
      middle = true;
    }
  };
  for (std::size_t i = 0; i < count; ++i) {
    const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(i / rate));
    while (Clock::now() < due) {
      collect();
      std::this_thread::sleep_until(std::min(due, Clock::now() + 5ms));
    }
    gbc_test::restamp(object.request, "load");
    const std::string id = object.request.request_id().to_string();
    const auto t = Clock::now();
    if (pending.size() >= 64) ++out.stalls;  // the writer keeps 64 unanswered requests: send() waits
    if (!client.sender.send(object.request)) throw std::runtime_error("a request of the load could not be written in 10 s");
    pending.emplace(id, t);
    ids.push_back(id);
    last_write = Clock::now();
  }
  out.sent = count;
  out.sent_rate = static_cast<double>(count - 1) / std::chrono::duration<double>(last_write - start).count();
  const auto give_up = Clock::now() + drain;
  while (!pending.empty() && Clock::now() < give_up) {
    client.collector.wait_for_count(client.collector.distinct() + 1, 20ms);
    collect();
  }
  std::this_thread::sleep_for(2s);  // late duplicates; memory after the last answers
  out.lost = pending.size();
  for (const auto& [id, received] : client.collector.all()) {
    if (received.size() > 1) out.duplicates += received.size() - 1;
  }
  out.answer_rate = static_cast<double>(out.answered) / std::chrono::duration<double>(last_answer - start).count();
  if (!middle) out.memory[1] = read_memory(pipeline, names);
  out.memory[2] = read_memory(pipeline, names);
  for (const auto& [id, t] : pending) client.sender.finished(id);
  return out;
}

void bench_load(BenchObject& object, std::size_t count, double rate, int domain, const fs::path& work_dir) {
  std::printf("\n== 4. Load: %zu requests of %s (%lld v) written at a fixed rate (open loop), 1x pipeline, request "
              "timeout %.0f s ==\n",
              count, object.name.c_str(), object.vertices, object.request.timeout_ms() / 1e3);
  std::printf("rate: given by --load-rate, or 90 %% of what a closed-loop probe (200 requests, 16 in flight) sustained.\n"
              "latency = write -> GraspResult; lost = no result %s after the last write; duplicates = GraspResult\n"
              "samples beyond the first per request (a KEEP_ALL reader). Memory: VmRSS / private (smaps_rollup), MB, of\n"
              "each service at the first write, at %zu answers and 2 s after the last answer. 'journal' runs every\n"
              "service with --state-dir (synchronous=NORMAL commits). Machine: %ld core(s), load average %s.\n\n",
              "60 s", count / 2, ::sysconf(_SC_NPROCESSORS_ONLN), load_average().c_str());
  std::vector<LoadRun> runs;
  std::vector<std::string> names;
  double probe_rate = 0;
  for (const bool journal : {false, true}) {
    gbc_test::ServicePipeline pipeline(domain, journal ? "bench_load_journal" : "bench_load");
    names.clear();
    for (const char* stage : kStages) {
      const std::string name = std::string(stage) + "-1";
      std::vector<std::string> flags = kUserTimings;
      if (journal) {
        const fs::path state = work_dir / "state";
        fs::remove_all(state);
        for (const char* f : {"--state-dir", state.c_str()}) flags.emplace_back(f);
      }
      pipeline.start(stage, name, flags);
      names.push_back(name);
    }
    const ::testing::AssertionResult up = pipeline.wait_accepting(names, 120s);
    if (!up) throw std::runtime_error(std::string("the services did not come up: ") + up.message());
    std::vector<BenchObject*> mix = {&object};
    {
      Client client(pipeline.participant(), 1);
      const StreamResult probe = run_stream(client, mix, journal ? 50 : 200, 16, "probe");  // warm-up (and probe)
      if (!journal) {
        probe_rate = static_cast<double>(probe.requests) / probe.seconds;
        std::printf("probe (closed loop, 16 in flight, %zu requests): %.1f requests/s, p50 %.1f ms, p99 %.1f ms\n",
                    probe.requests, probe_rate, median(probe.latencies_ms), percentile(probe.latencies_ms, 99));
        std::fflush(stdout);
      }
    }
    const double r = rate > 0 ? rate : 0.9 * probe_rate;
    runs.push_back(run_load(pipeline, names, object, count, r, journal ? "journal" : "no journal", 60s));
    std::fprintf(stderr, "bench_services: load (%s) done\n", runs.back().label.c_str());
    pipeline.stop_all();
  }
  std::printf("\n%-11s %8s %8s %8s %6s %9s %5s %5s %6s %8s %8s %8s\n", "services", "rate", "sent/s", "answer/s", "sent",
              "answered", "lost", "dup", "stalls", "p50 ms", "p99 ms", "max ms");
  for (const LoadRun& r : runs) {
    std::printf("%-11s %8.1f %8.1f %8.1f %6zu %9zu %5zu %5zu %6zu %8.1f %8.1f %8.1f\n", r.label.c_str(), r.target_rate,
                r.sent_rate, r.answer_rate, r.sent, r.answered, r.lost, r.duplicates, r.stalls, median(r.latencies_ms),
                percentile(r.latencies_ms, 99),
                r.latencies_ms.empty() ? std::nan("") : *std::max_element(r.latencies_ms.begin(), r.latencies_ms.end()));
  }
  const auto mb = [](long long kb) { return static_cast<double>(kb) / 1024.0; };
  std::printf("\nmemory, MB: VmRSS / private at start -> middle -> end (end - start of private)\n");
  for (const LoadRun& r : runs) {
    for (const std::string& n : names) {
      const LoadMemory& a = r.memory[0].at(n);
      const LoadMemory& b = r.memory[1].at(n);
      const LoadMemory& c = r.memory[2].at(n);
      std::printf("%-11s %-13s %6.1f / %5.1f -> %6.1f / %5.1f -> %6.1f / %5.1f   (%+.1f)\n", r.label.c_str(), n.c_str(),
                  mb(a.rss), mb(a.priv), mb(b.rss), mb(b.priv), mb(c.rss), mb(c.priv), mb(c.priv - a.priv));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  gbc::cli::CommandLine cmd(
      "bench_services [--runs N] [--stream N] [--window K] [--soak N] [--timeout S] [--domain D] [--profiles FILE] "
      "[--only LIST] [--load N] [--load-rate R] [--load-domain D]",
      "Benchmarks of the gbc services (issue 7): 1. latency of the four services as separate processes over the "
      "in-process pipeline (plan_object) on the synthetic mug, the workshop Hammer (" GBC_SHARED_DIR
      "/data/workshop-tools/Hammer/mesh.ply, millimetres; skipped when absent) and a 200k-vertex mug, with the "
      "per-stage split from the result's trace; 2. throughput on a stream of mixed objects with one and with two "
      "instances of every stage; 3. VmRSS of each service after start, after 100 requests and over a soak; 4. (--only "
      "load) 1,000 requests at a fixed rate, without and with the services' journal: lost, duplicates, p50/p99, memory. "
      "Prints tables; asserts nothing. Service logs go to " GBC_TEST_BINARY_DIR "/bench_*.log.");
  cmd.add_option("--runs", "N", "timed runs per object in the latency table (after one warm-up run)", "7");
  cmd.add_option("--large-vertices", "V", "vertex count of the large object (gbc generate mug --vertices V)", "200000");
  cmd.add_option("--stream", "N", "requests in the throughput stream", "100");
  cmd.add_option("--window", "K", "requests in flight at once (throughput and soak)", "16");
  cmd.add_option("--soak", "N", "requests of the memory soak, RSS every 250 (0 or <= 100: no soak, RSS after start and "
                                "after 100 requests only)", "1000");
  cmd.add_option("--timeout", "S", "timeout_ms of every request, seconds (gbc submit's default)", "60");
  cmd.add_option("--soak-timeout", "S", "timeout_ms of the soak's requests, seconds: the services keep per-request DDS state "
                                       "until timeout + 3 x stale (6 s), so a short one reaches the steady state within the soak",
                 "10");
  cmd.add_option("--domain", "D", "DDS domain of the services and of this program", "90");
  cmd.add_option("--profiles", "FILE.xml", "Fast DDS participant profiles (FASTRTPS_DEFAULT_PROFILES_FILE for this program "
                                            "and the services)", GBC_BENCH_DEFAULT_PROFILES);
  cmd.add_option("--only", "LIST", "comma-separated subset of latency,throughput,memory,load (load is not in the default)",
                 "latency,throughput,memory");
  cmd.add_option("--load", "N", "requests of the load run", "1000");
  cmd.add_option("--load-rate", "R", "requests/s of the load run (0: 90 % of what a closed-loop probe sustains)", "0");
  cmd.add_option("--load-domain", "D", "DDS domain of the load run", "92");
  cmd.add_option("--work-dir", "DIR", "where the generated meshes go (removed afterwards)",
                 std::string(GBC_TEST_BINARY_DIR) + "/bench_tmp");
  try {
    cmd.parse(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const gbc::cli::UsageError& e) {
    std::cerr << "bench_services: " << e.what() << "\n" << cmd.usage() << "\n";
    return 2;
  }
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return 0;
  }
  const long long runs = cmd.integer_option("--runs"), large = cmd.integer_option("--large-vertices");
  const long long stream = cmd.integer_option("--stream"), window = cmd.integer_option("--window");
  const long long soak = cmd.integer_option("--soak"), domain = cmd.integer_option("--domain");
  if (runs < 1 || stream < 1 || window < 1 || window > 64 || soak < 0 || domain < 0 || domain > 232 || large < 1000) {
    std::cerr << "bench_services: --runs, --stream >= 1, --window in [1, 64], --soak >= 0, --domain in [0, 232], "
                 "--large-vertices >= 1000\n";
    return 2;
  }
  const double timeout_s = cmd.number_option("--timeout");
  if (!(timeout_s >= 1 && timeout_s <= 3600)) {
    std::cerr << "bench_services: --timeout must be in [1, 3600] s\n";
    return 2;
  }
  const double soak_timeout_s = cmd.number_option("--soak-timeout");
  if (!(soak_timeout_s >= 1 && soak_timeout_s <= 3600)) {
    std::cerr << "bench_services: --soak-timeout must be in [1, 3600] s\n";
    return 2;
  }
  const std::string only = "," + cmd.option("--only") + ",";
  const bool do_latency = only.find(",latency,") != std::string::npos;
  const bool do_throughput = only.find(",throughput,") != std::string::npos;
  const bool do_memory = only.find(",memory,") != std::string::npos;
  const bool do_load = only.find(",load,") != std::string::npos;
  const long long load_count = cmd.integer_option("--load"), load_domain = cmd.integer_option("--load-domain");
  const double load_rate = cmd.number_option("--load-rate");
  if (load_count < 10 || load_domain < 0 || load_domain > 232 || !(load_rate >= 0 && load_rate <= 10000)) {
    std::cerr << "bench_services: --load >= 10, --load-domain in [0, 232], --load-rate in [0, 10000]\n";
    return 2;
  }
  const std::string profiles = fs::absolute(cmd.option("--profiles")).string();
  if (!fs::exists(profiles)) {
    std::cerr << "bench_services: no profiles file " << profiles << "\n";
    return 2;
  }
  // Before any participant (this program's and, inherited, the services').
  ::setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", profiles.c_str(), 1);

  try {
    const fs::path dir = fs::path(cmd.option("--work-dir")) / std::to_string(::getpid());
    fs::create_directories(dir);
    utsname host{};
    ::uname(&host);
    std::printf("bench_services (gbc %s) on %s, %ld core(s), load average %s\n", GBC_VERSION, host.nodename,
                ::sysconf(_SC_NPROCESSORS_ONLN), load_average().c_str());
    std::printf("profiles %s, domain %lld; services with their default timings (heartbeat 500 ms, stale 2 s, warm-up 1 s);\n"
                "request timeout %g s\n",
                profiles.c_str(), domain, timeout_s);
    std::fflush(stdout);

    const gbc::StageConfig config;  // what every service runs without --config
    const gbc::HandleClassifier classifier = gbc::HandleClassifier::load(GBC_DEFAULT_HANDLE_MODEL);
    const auto kTimeoutMs = static_cast<std::uint32_t>(timeout_s * 1000);

    std::optional<gbc_test::ServicePipeline> one_x;
    std::optional<Client> one_x_client;
    if (do_latency || do_throughput) {
      one_x.emplace(static_cast<int>(domain), "bench_1x");
      start_stages(*one_x, 1);
      one_x_client.emplace(one_x->participant(), 1);
    }
    if (do_latency) {
      std::vector<BenchObject> objects;
      objects.push_back(make_object("mug", generate(dir, "mug", "mug"), gbc::LengthUnit::kAuto, kTimeoutMs));
      const std::string hammer = std::string(GBC_SHARED_DIR) + "/data/workshop-tools/Hammer/mesh.ply";
      if (fs::exists(hammer)) {
        objects.push_back(make_object("Hammer (mm)", hammer, gbc::LengthUnit::kMillimetre, kTimeoutMs));
      } else {
        std::printf("note: %s is absent: the Hammer row is skipped\n", hammer.c_str());
      }
      const std::string big = generate(dir, "mug", "mug_large", "--vertices " + std::to_string(large));
      objects.push_back(make_object("mug " + std::to_string(large / 1000) + "k", big, gbc::LengthUnit::kAuto, kTimeoutMs));
      bench_latency(objects, static_cast<int>(runs), config, classifier, *one_x_client);
      std::fflush(stdout);
    }
    if (do_throughput) {
      std::vector<BenchObject> mix;
      for (const char* name : {"mug", "bottle", "hammer", "sphere_762", "screwdriver", "spoon", "pan", "wine_glass"}) {
        mix.push_back(make_object(name, generate(dir, name, name), gbc::LengthUnit::kAuto, kTimeoutMs));
      }
      bench_throughput(mix, static_cast<std::size_t>(stream), static_cast<std::size_t>(window), static_cast<int>(domain),
                       one_x, one_x_client);
      std::fflush(stdout);
    }
    one_x_client.reset();
    one_x.reset();
    if (do_memory) {
      BenchObject small = make_object("sphere_762", generate(dir, "sphere_762", "sphere_762"), gbc::LengthUnit::kAuto,
                                      static_cast<std::uint32_t>(soak_timeout_s * 1000));
      bench_memory(small, static_cast<std::size_t>(soak), static_cast<std::size_t>(window), static_cast<int>(domain));
    }
    if (do_load) {
      BenchObject small = make_object("sphere_762", generate(dir, "sphere_762", "sphere_762_load"), gbc::LengthUnit::kAuto,
                                      60000);
      bench_load(small, static_cast<std::size_t>(load_count), load_rate, static_cast<int>(load_domain), dir);
    }
    std::error_code ec;
    fs::remove_all(dir, ec);
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::cerr << "bench_services: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
