#pragma once

// Multi-process tests of the gbc services: starts the stage executables (gbc-segmenter, ...) as
// child processes of the test, knows when each is serving (its ServiceStatus says accepting), and
// cleans every child up however the test ends (RAII: SIGTERM, then SIGKILL after a grace period;
// the children also get SIGKILL if the test process dies, PR_SET_PDEATHSIG).
//
// Children inherit the test's environment: SKIP_DEFAULT_XML_FILE=1 and
// FASTRTPS_DEFAULT_PROFILES_FILE=GBC_TEST_DDS_PROFILES (loopback UDP only), which
// tests/dds/dds_test_main.cpp sets before any test runs. Each child writes stdout and stderr to
// <name>.log in the test's binary dir (kept after the test, for reading a failure).
//
// The binaries come from CMake: GBC_SEGMENTER_PATH, GBC_FITTER_PATH, GBC_CLASSIFIER_PATH,
// GBC_PLANNER_PATH ($<TARGET_FILE:...>), see tests/services/pipeline/CMakeLists.txt.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "dds/participant.h"
#include "dds/stage_runtime.h"
#include "gbc/ServiceStatus.h"

namespace gbc_test {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

/// The executable of a stage: "segmenter", "fitter", "classifier" or "planner".
inline std::string service_binary(const std::string& stage) {
  if (stage == "segmenter") return GBC_SEGMENTER_PATH;
  if (stage == "fitter") return GBC_FITTER_PATH;
  if (stage == "classifier") return GBC_CLASSIFIER_PATH;
  if (stage == "planner") return GBC_PLANNER_PATH;
  throw std::invalid_argument("service_binary: no stage '" + stage + "'");
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The last `max_chars` characters of a file (a log's tail for a failure message).
inline std::string tail_of(const fs::path& path, std::size_t max_chars = 3000) {
  const std::string text = read_text(path);
  return text.size() <= max_chars ? text : "..." + text.substr(text.size() - max_chars);
}

/// One child process (fork + exec), its output in a log file. Stopped on destruction.
class ChildProcess {
 public:
  /// Starts argv[0] with argv; stdout and stderr go to `log` (truncated). @throws std::runtime_error.
  ChildProcess(std::vector<std::string> argv, fs::path log) : argv_(std::move(argv)), log_(std::move(log)) {
    if (argv_.empty()) throw std::runtime_error("ChildProcess: empty argv");
    // Everything the child needs is prepared before fork(): between fork and exec only
    // async-signal-safe calls (the test process has DDS threads).
    std::vector<char*> args;
    for (std::string& a : argv_) args.push_back(a.data());
    args.push_back(nullptr);
    const int fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("ChildProcess: cannot open the log file " + log_.string());
    const pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // the test died (ctest timeout, crash): no orphans
      if (::getppid() != parent) ::_exit(127);
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      const int null_in = ::open("/dev/null", O_RDONLY);
      if (null_in >= 0) ::dup2(null_in, STDIN_FILENO);
      ::execv(args[0], args.data());
      static const char failed[] = "ChildProcess: execv failed\n";
      [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, failed, sizeof failed - 1);
      ::_exit(127);
    }
    ::close(fd);
    if (pid_ < 0) throw std::runtime_error("ChildProcess: fork failed for " + argv_[0]);
  }
  ~ChildProcess() { stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  const fs::path& log() const { return log_; }

  /// Whether the process still runs (reaps it when it has exited).
  bool running() {
    if (reaped_) return false;
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      status_ = status;
      return false;
    }
    return r == 0;
  }

  /// SIGKILL now and reap (a crash, as far as its peers can tell).
  void kill() {
    if (!running()) return;
    ::kill(pid_, SIGKILL);
    wait_for_exit(10s);
  }

  /// SIGTERM (the services drain and exit 0), SIGKILL after `grace`. Returns how it ended.
  std::string stop(std::chrono::milliseconds grace = 5000ms) {
    if (running()) {
      ::kill(pid_, SIGTERM);
      if (!wait_for_exit(grace)) {
        std::cerr << "[service_processes] " << argv_[0] << " (pid " << pid_ << ") ignored SIGTERM for "
                  << grace.count() << " ms: SIGKILL\n";
        ::kill(pid_, SIGKILL);
        wait_for_exit(10s);
      }
    }
    return how_it_ended();
  }

  /// "exit 0", "signal 9", or "running".
  std::string how_it_ended() const {
    if (!reaped_) return "running";
    if (WIFEXITED(status_)) return "exit " + std::to_string(WEXITSTATUS(status_));
    if (WIFSIGNALED(status_)) return "signal " + std::to_string(WTERMSIG(status_));
    return "status " + std::to_string(status_);
  }

  /// Waits up to `limit` for the child to exit (reaping it); true when it has.
  bool wait_for_exit(std::chrono::milliseconds limit) {
    const auto until = Clock::now() + limit;
    while (running()) {
      if (Clock::now() > until) return false;
      std::this_thread::sleep_for(10ms);
    }
    return true;
  }

 private:
  std::vector<std::string> argv_;
  fs::path log_;
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
};

/// The latest ServiceStatus of every instance on a domain (a reader of gbc/ServiceStatus).
class StatusWatcher {
 public:
  explicit StatusWatcher(gbc::dds::Participant& participant)
      : participant_(participant),
        listener_([this](gbc::msg::ServiceStatus&& s, const eprosima::fastdds::dds::SampleInfo&) {
          std::lock_guard<std::mutex> lock(mutex_);
          latest_[s.instance().to_string()] = std::move(s);
          cv_.notify_all();
        }) {
    reader_ = participant_.create_reader(gbc::dds::Topic::kServiceStatus, &listener_);
  }
  ~StatusWatcher() { participant_.delete_reader(reader_); }
  StatusWatcher(const StatusWatcher&) = delete;
  StatusWatcher& operator=(const StatusWatcher&) = delete;

  /// Whether `instance`'s latest heartbeat says accepting.
  bool accepting(const std::string& instance) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = latest_.find(instance);
    return it != latest_.end() && it->second.accepting();
  }

  std::optional<gbc::msg::ServiceStatus> latest(const std::string& instance) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = latest_.find(instance);
    if (it == latest_.end()) return std::nullopt;
    return it->second;
  }

  /// Waits until every instance is accepting, `give_up()` returns true, or the timeout passes.
  bool wait_accepting(const std::vector<std::string>& instances, std::chrono::milliseconds timeout,
                      const std::function<bool()>& give_up) const {
    const auto until = Clock::now() + timeout;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      bool all = true;
      for (const std::string& name : instances) {
        auto it = latest_.find(name);
        if (it == latest_.end() || !it->second.accepting()) all = false;
      }
      if (all) return true;
      if (Clock::now() > until) return false;
      lock.unlock();
      const bool stop = give_up && give_up();
      lock.lock();
      if (stop) return false;
      cv_.wait_for(lock, 50ms);
    }
  }

 private:
  gbc::dds::Participant& participant_;
  gbc::dds::TakingListener<gbc::msg::ServiceStatus> listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::map<std::string, gbc::msg::ServiceStatus> latest_;
};

/// Fast DDS shared-memory files (/dev/shm/fastrtps_*).
inline std::set<std::string> fastdds_shm_files() {
  std::set<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/dev/shm", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("fastrtps_", 0) == 0) files.insert(entry.path().string());
  }
  return files;
}

/// Whether any live process maps or holds open `path` (/proc/<pid>/maps and fd/).
inline bool file_in_use(const std::string& path) {
  std::error_code ec;
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename().string();
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream maps(proc.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      if (line.find(path) != std::string::npos) return true;
    }
    std::error_code fd_ec;
    for (const auto& fd : fs::directory_iterator(proc.path() / "fd", fd_ec)) {
      std::error_code link_ec;
      if (fs::read_symlink(fd.path(), link_ec).string() == path) return true;
    }
  }
  return false;
}

/// The services of one test on its own domain, and the test's own participant on it. Stops every
/// child on destruction (also when an assertion failed), then removes Fast DDS shared-memory files
/// that appeared meanwhile and that no live process uses (none should: the test profile is UDP).
class ServicePipeline {
 public:
  /// Fast timings for tests: heartbeats every 200 ms, a silent peer is dead after 1 s, and
  /// 0.6 s of listening for peers before taking work.
  static std::vector<std::string> fast_timings() {
    return {"--heartbeat-ms", "200", "--stale-ms", "1000", "--warmup-ms", "600"};
  }

  /// @param name prefix of the log files ("<name>_<instance>.log" in GBC_TEST_BINARY_DIR).
  ServicePipeline(int domain, std::string name) : domain_(domain), name_(std::move(name)), shm_before_(fastdds_shm_files()) {
    gbc::dds::ParticipantOptions options;
    options.domain = domain_;
    options.name = "test-" + name_ + "-" + std::to_string(::getpid());
    participant_ = std::make_unique<gbc::dds::Participant>(options);
    status_ = std::make_unique<StatusWatcher>(*participant_);
  }

  ~ServicePipeline() {
    stop_all();
    status_.reset();
    participant_.reset();
    for (const std::string& file : fastdds_shm_files()) {
      if (shm_before_.count(file) != 0 || file_in_use(file)) continue;
      std::error_code ec;
      fs::remove(file, ec);
      std::cerr << "[service_processes] removed a Fast DDS shared-memory file left behind: " << file << "\n";
    }
  }
  ServicePipeline(const ServicePipeline&) = delete;
  ServicePipeline& operator=(const ServicePipeline&) = delete;

  int domain() const { return domain_; }
  gbc::dds::Participant& participant() { return *participant_; }
  StatusWatcher& status() { return *status_; }

  /// Starts `stage` ("segmenter", ...) as instance `instance` with the fast timings and `extra` flags.
  /// `launcher` goes before the executable, e.g. {"/usr/sbin/ip", "netns", "exec", NAME} (it must exec it, so
  /// that the child's pid is the service's).
  ChildProcess& start(const std::string& stage, const std::string& instance, const std::vector<std::string>& extra = {},
                      const std::vector<std::string>& launcher = {}) {
    std::vector<std::string> argv = launcher;
    for (const std::string& a : {service_binary(stage), std::string("--domain"), std::to_string(domain_),
                                 std::string("--instance"), instance}) {
      argv.push_back(a);
    }
    for (const std::string& a : fast_timings()) argv.push_back(a);
    for (const std::string& a : extra) argv.push_back(a);
    const fs::path log = fs::path(GBC_TEST_BINARY_DIR) / (name_ + "_" + instance + ".log");
    auto child = std::make_unique<ChildProcess>(argv, log);
    ChildProcess& ref = *child;
    order_.push_back(instance);
    children_[instance] = std::move(child);
    return ref;
  }

  ChildProcess& process(const std::string& instance) { return *children_.at(instance); }

  /// Waits until every named instance says accepting in its heartbeat; fails at once, with the
  /// log's tail, when one of them exits.
  ::testing::AssertionResult wait_accepting(const std::vector<std::string>& instances,
                                            std::chrono::milliseconds timeout = 60s) {
    std::string dead;
    const bool ok = status_->wait_accepting(instances, timeout, [&] {
      for (const std::string& name : instances) {
        auto it = children_.find(name);
        if (it != children_.end() && !it->second->running()) {
          dead = name;
          return true;
        }
      }
      return false;
    });
    if (ok) return ::testing::AssertionSuccess();
    auto failure = ::testing::AssertionFailure();
    if (!dead.empty()) {
      ChildProcess& c = *children_.at(dead);
      return failure << dead << " ended (" << c.how_it_ended() << ") before accepting work; its log "
                     << c.log() << ":\n" << tail_of(c.log());
    }
    failure << "not every instance was accepting after " << timeout.count() << " ms:";
    for (const std::string& name : instances) {
      if (!status_->accepting(name)) {
        failure << " " << name;
        auto it = children_.find(name);
        if (it != children_.end()) failure << " (log " << it->second->log() << ":\n" << tail_of(it->second->log(), 1500) << ")";
      }
    }
    return failure;
  }

  /// Stops every child, the last started first; says how each ended.
  std::map<std::string, std::string> stop_all() {
    std::map<std::string, std::string> ended;
    for (auto it = order_.rbegin(); it != order_.rend(); ++it) {
      auto c = children_.find(*it);
      if (c != children_.end()) ended[*it] = c->second->stop();
    }
    return ended;
  }

 private:
  int domain_;
  std::string name_;
  std::set<std::string> shm_before_;
  std::unique_ptr<gbc::dds::Participant> participant_;
  std::unique_ptr<StatusWatcher> status_;
  std::vector<std::string> order_;
  std::map<std::string, std::unique_ptr<ChildProcess>> children_;
};

}  // namespace gbc_test
