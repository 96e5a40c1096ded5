// bench_security: the latency cost of DDS Security (issue 8). Two pipelines of the four services
// run at once, one plain (--domain, default 93) and one with --secure (--domain + 1), with the
// services' default timings and the participant profile of --profiles (default
// deploy/dds/local.xml: SHM + loopback UDP, what a user runs on one host). Requests go one at a
// time, alternating plain / secured (the order flips every round) so that both see the same
// machine load; the latency is this client's: MeshRequest written -> GraspResult received.
// Prints a table of medians, p90 and the ratio secured / plain; asserts nothing.
//
// Objects: the synthetic mug and hammer (gbc generate), with --large-requests N also a 200k-vertex
// mug (~10 MB a MeshRequest: where encrypting the payloads costs most). Identities: deploy/security/
// make-identities.sh into a scratch directory. This process holds one plain and one secured
// participant (the tools identity), on different domains.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench_stats.h"
#include "command_line.h"
#include "pipeline_client.h"
#include "security_files.h"
#include "service_processes.h"

namespace {

namespace fs = std::filesystem;
using gbc_test::Clock;
using gbc_test::median;
using gbc_test::percentile;
using namespace std::chrono_literals;

const char* const kStages[] = {"segmenter", "fitter", "classifier", "planner"};

// One pipeline: its four services, this program's participant on its domain, a sender and a collector.
struct Pipeline {
  std::string label;
  int domain = 0;
  std::vector<std::unique_ptr<gbc_test::ChildProcess>> services;
  std::unique_ptr<gbc::dds::Participant> participant;
  std::unique_ptr<gbc_test::StatusWatcher> status;
  std::unique_ptr<gbc_test::RequestSender> sender;
  std::unique_ptr<gbc_test::ResultCollector> results;
  double ready_s = 0;  // from starting the services to every one accepting and matched, as this client saw it

  Pipeline(std::string name, int d, const std::string& secure_dir, const fs::path& log_dir) : label(std::move(name)), domain(d) {
    gbc::dds::ParticipantOptions options;
    options.domain = domain;
    options.name = "bench-security-" + label;
    if (!secure_dir.empty()) options.security = {secure_dir, "tools"};
    participant = std::make_unique<gbc::dds::Participant>(options);
    status = std::make_unique<gbc_test::StatusWatcher>(*participant);
    sender = std::make_unique<gbc_test::RequestSender>(*participant);
    results = std::make_unique<gbc_test::ResultCollector>(*participant);
    for (const char* stage : kStages) {
      std::vector<std::string> argv = {gbc_test::service_binary(stage), "--domain", std::to_string(domain), "--instance",
                                       std::string(stage) + "-" + label};
      if (!secure_dir.empty()) {
        argv.push_back("--secure");
        argv.push_back(secure_dir);
      }
      services.push_back(std::make_unique<gbc_test::ChildProcess>(argv, log_dir / ("bench_security_" + label + "_" + stage + ".log")));
    }
  }

  std::vector<std::string> instances() const {
    std::vector<std::string> names;
    for (const char* stage : kStages) names.push_back(std::string(stage) + "-" + label);
    return names;
  }

  // Sends one request and waits for its result; the latency in ms, or NaN with `why` set.
  double run(gbc::msg::MeshRequest& request, std::chrono::seconds timeout, std::string& why) {
    gbc_test::restamp(request, "bench-" + label);
    const std::string id = request.request_id().to_string();
    const auto t0 = Clock::now();
    if (!sender->send(request)) {
      why = "the writer refused the request";
      return std::nan("");
    }
    if (!results->wait_for({id}, timeout)) {
      why = "no result within " + std::to_string(timeout.count()) + " s";
      return std::nan("");
    }
    const auto received = results->first(id);
    sender->finished(id);
    if (received->result.status() != gbc::msg::STATUS_OK) {
      why = "status " + std::string(gbc_test::status_name(received->result.status())) + ": " + received->result.message();
      return std::nan("");
    }
    return std::chrono::duration<double, std::milli>(received->at - t0).count();
  }
};

int bench(int argc, char** argv) {
  gbc::cli::CommandLine cmd("bench_security [--requests N] [--domain D] [--profiles FILE.xml]",
                            "Latency of the four services with and without DDS Security (--secure), the synthetic mug and "
                            "hammer, requests one at a time alternating between the two pipelines. Prints a table; asserts "
                            "nothing. Service logs go to " GBC_TEST_BINARY_DIR "/bench_security_*.log.");
  cmd.add_option("--requests", "N", "timed requests per object and pipeline (after 2 warm-up ones)", "30");
  cmd.add_option("--domain", "D", "DDS domain of the plain pipeline (the secured one uses D + 1)", "93");
  cmd.add_option("--profiles", "FILE.xml", "Fast DDS participant profiles for this program and the services",
                 GBC_BENCH_DEFAULT_PROFILES);
  cmd.add_option("--timeout", "S", "give up on a request after S seconds", "60");
  cmd.add_option("--large-requests", "N", "also N timed requests of a 200k-vertex mug (~10 MB; 0: none)", "0");
  cmd.parse(std::vector<std::string>(argv + 1, argv + argc));
  if (cmd.help_requested()) {
    std::cout << cmd.help();
    return 0;
  }
  const long long requests = cmd.integer_option("--requests");
  const int domain = static_cast<int>(cmd.integer_option("--domain"));
  if (requests < 1) throw gbc::cli::UsageError("--requests must be >= 1, got " + cmd.option("--requests"));
  if (domain < 0 || domain > 231) throw gbc::cli::UsageError("--domain must be in [0, 231], got " + cmd.option("--domain"));
  const auto timeout = std::chrono::seconds(cmd.integer_option("--timeout"));
  const std::string profiles = cmd.option("--profiles");
  ::setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", profiles.c_str(), 1);

  gbc_security_test::ScratchDir scratch("bench");
  const fs::path ids = scratch / "ids";
  if (!gbc_security_test::make_identities(ids)) throw std::runtime_error("make-identities.sh failed");
  std::vector<std::pair<std::string, gbc::msg::MeshRequest>> objects;
  const long long large_requests = cmd.integer_option("--large-requests");
  if (large_requests < 0) throw gbc::cli::UsageError("--large-requests must be >= 0, got " + cmd.option("--large-requests"));
  std::map<std::string, long long> runs;  // timed requests per object
  const auto add_object = [&](const std::string& name, const std::string& generate, long long n) {
    const fs::path file = scratch / (name + ".ply");
    if (gbc_test::run_gbc("generate " + generate + " --out '" + file.string() + "'", scratch / "gen.out", scratch / "gen.err") != 0) {
      throw std::runtime_error("gbc generate " + generate + " failed: " + gbc_test::read_text(scratch / "gen.err"));
    }
    objects.emplace_back(name, gbc_test::request_for_file(file.string(), static_cast<std::uint32_t>(timeout.count() * 1000)));
    runs[name] = n;
  };
  add_object("mug", "mug", requests);
  add_object("hammer", "hammer", requests);
  if (large_requests > 0) add_object("mug-200k", "mug --vertices 200000", large_requests);

  // A pipeline is ready when this client hears every service and a first mug comes back; otherwise
  // it is started again (Fast DDS 2.9 leaves a few percent of the secured participant pairs that
  // start together unauthenticated: a stage that never hears its peer).
  const fs::path logs(GBC_TEST_BINARY_DIR);
  std::map<std::string, int> restarts;
  const auto start = [&](const std::string& label, int d, const std::string& secure_dir) {
    for (int attempt = 1;; ++attempt) {
      const auto started = Clock::now();
      auto p = std::make_unique<Pipeline>(label, d, secure_dir, logs);
      std::string why = "not every service heard after 45 s";
      bool ready = p->status->wait_accepting(p->instances(), 45s, {}) && p->sender->wait_matched(1, 15s) &&
                   p->results->wait_matched(1, 15s);
      if (ready) {
        p->ready_s = std::chrono::duration<double>(Clock::now() - started).count();
        gbc::msg::MeshRequest first = objects.front().second;
        ready = !std::isnan(p->run(first, 20s, why));
      }
      if (ready) return p;
      if (attempt == 3) throw std::runtime_error(label + " pipeline: " + why + ", 3 starts in a row");
      std::fprintf(stderr, "%s pipeline: %s; starting it again\n", label.c_str(), why.c_str());
      ++restarts[label];
    }
  };
  const std::unique_ptr<Pipeline> plain_pipeline = start("plain", domain, "");
  const std::unique_ptr<Pipeline> secure_pipeline = start("secure", domain + 1, ids.string());
  Pipeline& plain = *plain_pipeline;
  Pipeline& secure = *secure_pipeline;

  std::map<std::string, std::map<std::string, std::vector<double>>> ms;  // object -> pipeline -> latencies
  std::map<std::string, int> failed;
  const long long warmup = 2;
  for (long long round = 0; round < warmup + std::max(requests, large_requests); ++round) {
    for (auto& [name, request] : objects) {
      if (round >= warmup + runs[name]) continue;
      Pipeline* order[2] = {&plain, &secure};
      if (round % 2 == 1) std::swap(order[0], order[1]);
      for (Pipeline* p : order) {
        std::string why;
        const double latency = p->run(request, timeout, why);
        if (std::isnan(latency)) {
          ++failed[p->label];
          std::fprintf(stderr, "%s %s round %lld: %s\n", p->label.c_str(), name.c_str(), round, why.c_str());
        } else if (round >= warmup) {
          ms[name][p->label].push_back(latency);
        }
      }
    }
  }

  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  std::printf("bench_security on %s, %ld cores, profiles %s; %lld timed requests per object and pipeline, one at a time,\n"
              "alternating plain (domain %d) / secured (domain %d: PKI-DH, Access-Permissions, AES-GCM-GMAC; rtps SIGN,\n"
              "submessages and payloads ENCRYPT)\n\n",
              host, ::sysconf(_SC_NPROCESSORS_ONLN), profiles.c_str(), requests, plain.domain, secure.domain);
  std::printf("%-9s %14s %14s %10s %12s %12s\n", "object", "plain p50 ms", "secure p50 ms", "ratio", "plain p90", "secure p90");
  for (const auto& [name, request] : objects) {
    (void)request;
    const auto& a = ms[name]["plain"];
    const auto& b = ms[name]["secure"];
    std::printf("%-9s %14.1f %14.1f %9.2fx %12.1f %12.1f   (n = %zu / %zu)\n", name.c_str(), median(a), median(b),
                median(b) / median(a), percentile(a, 90), percentile(b, 90), a.size(), b.size());
  }
  std::printf("\nstart to every service accepting and matched with this client: plain %.1f s, secured %.1f s\n"
              "pipelines started again because a first mug did not come back: plain %d, secured %d\n",
              plain.ready_s, secure.ready_s, restarts["plain"], restarts["secure"]);
  std::printf("failed requests: plain %d, secured %d\n", failed["plain"], failed["secure"]);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return bench(argc, argv);
  } catch (const gbc::cli::UsageError& e) {
    std::cerr << "bench_security: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_security: " << e.what() << "\n";
    return 1;
  }
}
