#pragma once

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "dds/participant.h"
#include "dds/sharded_work.h"
#include "gbc/Common.h"
#include "gbc/GraspResult.h"
#include "gbc/ServiceStatus.h"

namespace gbc::dds {

/// How a stage process runs (every field has a --flag in services/dds/service_main.h).
struct StageRuntimeOptions {
  gbc::msg::PipelineStage stage = gbc::msg::STAGE_NONE;  ///< which stage this process is
  std::string instance;                ///< unique instance name; empty: "<stage>-<pid>@<host>"
  ParticipantOptions participant;      ///< domain, QoS file (name is set to the instance)
  int heartbeat_period_ms = 500;       ///< ServiceStatus period, ms
  int stale_after_ms = 2000;           ///< a peer silent this long is dead and its requests move, ms
  int warmup_ms = 1000;                ///< listen this long for peers before taking work, ms
  int default_timeout_ms = 60000;      ///< a request with timeout_ms 0 times out after this, ms
  std::size_t max_pending = 1024;      ///< requests held at most (further ones are refused and logged)
  bool handle_signals = true;          ///< SIGINT / SIGTERM stop run() after the work in hand (drain)
};

/// Nanoseconds since the Unix epoch, this host's wall clock.
std::int64_t wall_clock_ns();

/// "<stage>-<pid>@<host>", e.g. "fitter-4711@robot-pc".
std::string default_instance_name(gbc::msg::PipelineStage stage);

/// Calls `on_sample` for every valid sample taken from a reader and `on_gone` (with the instance
/// handle) for every instance that turned NOT_ALIVE. Taking at once keeps the DDS history small:
/// stages keep what they need in their ShardedWork.
template <class T>
class TakingListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using SampleCallback = std::function<void(T&&, const eprosima::fastdds::dds::SampleInfo&)>;
  using GoneCallback = std::function<void(const eprosima::fastdds::dds::SampleInfo&)>;
  explicit TakingListener(SampleCallback on_sample, GoneCallback on_gone = {})
      : on_sample_(std::move(on_sample)), on_gone_(std::move(on_gone)) {}

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    eprosima::fastdds::dds::SampleInfo info;
    for (;;) {
      T sample;
      if (reader->take_next_sample(&sample, &info) != ReturnCode_t::RETCODE_OK) break;
      if (info.valid_data) {
        on_sample_(std::move(sample), info);
      } else if (on_gone_) {
        on_gone_(info);
      }
    }
  }

 private:
  SampleCallback on_sample_;
  GoneCallback on_gone_;
};

/// What a stage process shares with every other (issue 7): the participant, the heartbeat, the
/// live set of its peers, the end of every request (GraspResult), unregistering finished
/// instances of its outputs, outcome counters, and a clean stop on SIGINT / SIGTERM. The work
/// itself is StageRuntime<Payload>.
class StageRuntimeBase {
 public:
  using Clock = std::chrono::steady_clock;

  /// @throws std::runtime_error when DDS cannot be joined.
  explicit StageRuntimeBase(const StageRuntimeOptions& options);
  virtual ~StageRuntimeBase();
  StageRuntimeBase(const StageRuntimeBase&) = delete;
  StageRuntimeBase& operator=(const StageRuntimeBase&) = delete;

  Participant& participant() { return *participant_; }
  const std::string& instance() const { return instance_; }
  const StageRuntimeOptions& options() const { return options_; }

  /// The steady-clock time of a wall-clock deadline (ns since the epoch; <= 0: now + default timeout).
  Clock::time_point steady_deadline(std::int64_t deadline_ns) const;

  /// A request's wall-clock deadline from its stamp and timeout (0: the default timeout).
  std::int64_t deadline_ns(std::int64_t stamp_ns, std::uint32_t timeout_ms) const;

  /// Counts the outcome of one request (for the heartbeat); `error` is kept when !ok.
  void count_outcome(bool ok, const std::string& error);

  /// Unregisters an output instance once the request's GraspResult is out (when `on_result`) or
  /// its deadline plus a grace (3 x stale_after) passed, so that TRANSIENT_LOCAL history only
  /// holds unfinished requests and a writer's instances stay within its resource limits. The
  /// GraspResult writer passes on_result = false: its instance is unregistered the grace after
  /// now (unregistering replaces the KEEP_LAST 1 sample, which a slow reader may not have
  /// acknowledged in the first milliseconds).
  void track_written(const std::string& id, Clock::time_point deadline, std::function<void()> unregister,
                     bool on_result = true);

  /// Asks run() to return after the work in hand.
  void request_stop();
  bool stop_requested() const;

  /// Whether the request is finished (its GraspResult seen, or a peer of this stage finished it).
  virtual bool is_done(const std::string& id) const = 0;

 protected:
  // Hooks for StageRuntime<Payload>.
  virtual void peer_heartbeat(const gbc::msg::ServiceStatus& status) = 0;
  virtual void peer_gone(const std::string& instance) = 0;
  virtual void request_done(const std::string& id) = 0;
  virtual void fill_work_status(gbc::msg::ServiceStatus& status) = 0;

  /// Starts the heartbeat thread and the status and result readers (call from the derived
  /// constructor, after its own members exist).
  void start();
  /// Stops the heartbeat (after a last one that says accepting = false) and the readers.
  void stop();
  void set_accepting(bool accepting) { accepting_ = accepting; }
  void publish_heartbeat();

 private:
  void heartbeat_loop();

  StageRuntimeOptions options_;
  std::string instance_;
  std::unique_ptr<Participant> participant_;
  eprosima::fastdds::dds::DataWriter* status_writer_ = nullptr;
  std::unique_ptr<TakingListener<gbc::msg::ServiceStatus>> status_listener_;
  std::unique_ptr<TakingListener<gbc::msg::GraspResult>> result_listener_;
  eprosima::fastdds::dds::DataReader* status_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* result_reader_ = nullptr;
  std::thread heartbeat_thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> accepting_{false};
  std::atomic<bool> stop_{false};
  const Clock::time_point started_ = Clock::now();

  mutable std::mutex mutex_;  // guards everything below
  std::uint64_t sequence_ = 0;
  std::uint64_t failed_ = 0;
  std::string last_error_;
  std::int64_t last_error_ns_ = 0;
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, std::string> peer_handles_;
  struct Written {
    Clock::time_point expiry;
    std::function<void()> unregister;
    bool on_result = true;
  };
  std::multimap<std::string, Written> written_;
};

/// A stage's runtime with its ShardedWork: listeners offer inputs (offer), run() takes the
/// requests this instance owns and calls `process` on each, until stopped.
template <class Payload>
class StageRuntime : public StageRuntimeBase {
 public:
  using Work = ShardedWork<Payload>;
  using Item = typename Work::Item;

  /// @param ready when an entry has what `process` needs (e.g. both inputs of a join).
  StageRuntime(const StageRuntimeOptions& options, std::function<bool(const Payload&)> ready)
      : StageRuntimeBase(options), work_(work_options(options, instance()), std::move(ready)) {
    start();
  }
  ~StageRuntime() override { stop(); }

  /// Merges an input (see ShardedWork::offer); a refusal because the stage is full is logged.
  bool offer(const std::string& id, std::int64_t deadline_ns, const std::function<void(Payload&)>& merge) {
    return work_.offer(id, steady_deadline(deadline_ns), merge);
  }

  bool is_done(const std::string& id) const override { return work_.is_done(id); }

  /// Takes and processes owned requests until request_stop() or a signal; `process` must write
  /// the stage's output (or a failure) for the item. Returns after the work in hand.
  void run(const std::function<void(Item&)>& process) {
    const auto warm_until = Clock::now() + std::chrono::milliseconds(options().warmup_ms);
    while (!stop_requested() && Clock::now() < warm_until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    work_.set_accepting(true);
    set_accepting(true);
    publish_heartbeat();
    while (!stop_requested()) {
      std::optional<Item> item = work_.take();
      if (!item) {
        work_.wait(std::chrono::milliseconds(50));
        continue;
      }
      process(*item);
      work_.finish(item->id);
    }
    work_.set_accepting(false);
    set_accepting(false);
    publish_heartbeat();
  }

  Work& work() { return work_; }

 protected:
  void peer_heartbeat(const gbc::msg::ServiceStatus& s) override {
    std::vector<std::string> working, finished;
    for (const auto& id : s.working_on()) working.push_back(id.to_string());
    for (const auto& id : s.finished()) finished.push_back(id.to_string());
    if (s.stage() == options().stage) {
      work_.peer_heartbeat(s.instance().to_string(), s.accepting(), std::move(working), finished);
    }
  }
  void peer_gone(const std::string& name) override { work_.peer_gone(name); }
  void request_done(const std::string& id) override { work_.mark_done(id); }
  void fill_work_status(gbc::msg::ServiceStatus& s) override {
    std::vector<gbc::msg::RequestId> working, finished;
    for (const std::string& id : work_.working_on()) working.emplace_back(id);
    for (const std::string& id : work_.finished_recently()) finished.emplace_back(id);
    s.in_flight(static_cast<std::uint32_t>(working.size()));
    s.working_on(std::move(working));
    s.finished(std::move(finished));
    s.pending(static_cast<std::uint32_t>(work_.pending()));
    s.processed(work_.processed());
  }

 private:
  static ShardedWorkOptions work_options(const StageRuntimeOptions& o, const std::string& self) {
    ShardedWorkOptions w;
    w.self = self;
    w.stale_after = std::chrono::milliseconds(o.stale_after_ms);
    w.max_pending = o.max_pending;
    return w;
  }
  Work work_;
};

}  // namespace gbc::dds
