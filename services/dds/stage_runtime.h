#pragma once

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_set>
#include <utility>
#include <vector>

#include "dds/participant.h"
#include "dds/request_journal.h"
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
  std::string state_dir;               ///< the instance's journal (request_journal.h) goes here; empty: nothing persisted
  bool state_fsync = false;            ///< every journal commit waits for the disk (survives a power loss, slower)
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
/// instances of its outputs, outcome counters, a clean stop on SIGINT / SIGTERM, and with
/// options.state_dir the instance's journal (issue 8; request_journal.h). The work itself is
/// StageRuntime<Payload>.
///
/// A request is *answered* once its GraspResult is out. Every stage learns it from the
/// GraspResult itself, from the `answered` list of every heartbeat and from the `finished` list
/// of every planner's heartbeat (these two cover the results written while this instance was
/// restarting or still discovering its peers: GraspResult is VOLATILE); it then drops the
/// request, unregisters its outputs for it, lists it in its own heartbeat's `answered` for a
/// while and, with a journal, records it (so that after a restart the request is finished work,
/// and the entry stage's stored copy is gone).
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
  /// GraspResult writer passes on_result = false: its instance is unregistered max(10 s, the
  /// grace) after now (unregistering replaces the KEEP_LAST 1 sample, which a slow reader may not
  /// have acknowledged yet: a datagram lost on a loaded host is repaired only after the writer's
  /// next heartbeat, seconds later).
  void track_written(const std::string& id, Clock::time_point deadline, std::function<void()> unregister,
                     bool on_result = true);

  /// The request's GraspResult is out (seen from another planner, or listed as answered by a
  /// peer): see the class comment. Idempotent. The journal records it on its own thread (DDS
  /// listener threads deliver every sample of the participant, heartbeats included, and must not
  /// wait for the disk); journal failures are logged and counted.
  void mark_answered(const std::string& id);

  /// A planner's own answer, before its GraspResult is written: recorded in the journal (if
  /// any) before it returns, so that no restart ever answers the request again. Being written
  /// before the write, a kill in the microseconds between the commit and DataWriter::write (a
  /// synchronous write: its datagrams are out when it returns) loses the answer; written after,
  /// a kill in the commit's millisecond after a reader got the result repeats it, and the kill
  /// of a whole host follows a result a controller saw far more often than it precedes one.
  void journal_own_answer(const std::string& id);

  /// A planner's own answer once its GraspResult is written and delivered (acknowledged, or
  /// given up waiting for): as mark_answered, without the journal (journal_own_answer did it).
  void answered_here(const std::string& id);

  /// The instance's journal, or nullptr without options.state_dir.
  RequestJournal* journal() { return journal_.get(); }

  /// Asks run() to return after the work in hand.
  void request_stop();
  bool stop_requested() const;

  /// Whether the request is finished (its GraspResult seen, or a peer of this stage finished it).
  virtual bool is_done(const std::string& id) const = 0;

  /// Endpoints of gbc/ServiceStatus matched so far (this instance's heartbeat reader and writer,
  /// cumulative: grows when a peer or tool is discovered).
  std::uint64_t status_matches() const;

 protected:
  // Hooks for StageRuntime<Payload>.
  virtual void peer_heartbeat(const gbc::msg::ServiceStatus& status) = 0;
  virtual void peer_gone(const std::string& instance) = 0;
  virtual void request_done(const std::string& id) = 0;
  virtual void fill_work_status(gbc::msg::ServiceStatus& status) = 0;

  /// Lists `id` in the heartbeat's `accepted` ids for the next seconds (the entry stage, once
  /// its journal holds the request).
  void note_accepted(const std::string& id);
  /// Stores an accepted request in the journal on the journal's thread, then note_accepted.
  void journal_accept(const std::string& id, std::int64_t deadline_ns, std::vector<std::uint8_t> data);
  /// Remembers `id` as answered (loaded from the journal); false when it was known already.
  bool remember_answered(const std::string& id);
  /// Drops an answered request: ShardedWork, outputs unregistered, listed as answered.
  void forget_request(const std::string& id);
  /// Lists ids in the heartbeat's `answered` for the next seconds.
  void announce_answered(const std::vector<std::string>& ids);

  /// Starts the heartbeat thread and the status and result readers (call from the derived
  /// constructor, after its own members exist).
  void start();
  /// Stops the heartbeat (after a last one that says accepting = false) and the readers.
  void stop();
  void set_accepting(bool accepting) { accepting_ = accepting; }
  void publish_heartbeat();
  /// The warm-up: listens for warmup_ms, and until discovery has settled (no new ServiceStatus
  /// endpoint for stale_after_ms, at most 10 stale periods): an instance that took work before it
  /// knew its peers would count itself alone and answer what they answer (a restart under load).
  void wait_for_discovery();
  void log_journal_error(const std::string& what) const;
  void log_journal_restored(std::size_t answered, std::size_t replayed, std::size_t undecodable) const;

 private:
  // One write for the journal's thread.
  struct JournalOp {
    bool accept = false;             // accept (else answered)
    std::string id;
    std::int64_t deadline_ns = 0;
    std::vector<std::uint8_t> data;
  };
  void enqueue(JournalOp op);
  void journal_loop();
  void run_journal_op(const JournalOp& op);

 protected:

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
  std::unordered_set<std::string> answered_;   // ids answered (bounded: answered_order_)
  std::deque<std::string> answered_order_;
  std::deque<std::pair<std::string, Clock::time_point>> accepted_;  // for the heartbeat
  std::deque<std::pair<std::string, Clock::time_point>> recently_answered_;  // for the heartbeat
  std::unique_ptr<RequestJournal> journal_;
  std::thread journal_thread_;
  std::mutex journal_mutex_;  // guards the three below
  std::condition_variable journal_cv_;
  std::deque<JournalOp> journal_ops_;
  bool journal_closing_ = false;
  struct Written {
    Clock::time_point expiry;
    std::function<void()> unregister;
    bool on_result = true;
  };
  std::multimap<std::string, Written> written_;
};

/// How the entry stage stores its requests in the journal: the payload as bytes and back.
template <class Payload>
struct JournalCodec {
  std::function<std::vector<std::uint8_t>(Payload&)> encode;                     ///< e.g. serialize_sample
  std::function<bool(const std::vector<std::uint8_t>&, Payload&)> decode;       ///< false: undecodable
};

/// A stage's runtime with its ShardedWork: listeners offer inputs (offer, or accept at the entry
/// stage), run() takes the requests this instance owns and calls `process` on each, until stopped.
///
/// With a journal (options.state_dir) the answered ids stored in it are finished work from the
/// start, and the entry stage (the one constructed with a JournalCodec) stores every request it
/// accepts and, at construction, offers every stored one again (they re-run the whole pipeline:
/// the stages are deterministic, the planners drop what they know is answered, and a request
/// dropped as answered is listed in the planner's heartbeat so that the entry stage forgets it).
template <class Payload>
class StageRuntime : public StageRuntimeBase {
 public:
  using Work = ShardedWork<Payload>;
  using Item = typename Work::Item;

  /// @param ready when an entry has what `process` needs (e.g. both inputs of a join).
  /// @param codec the entry stage's (see accept); empty for the other stages.
  StageRuntime(const StageRuntimeOptions& options, std::function<bool(const Payload&)> ready,
               JournalCodec<Payload> codec = {})
      : StageRuntimeBase(options), work_(work_options(options, instance()), std::move(ready)), codec_(std::move(codec)) {
    restore();
    start();
  }
  ~StageRuntime() override { stop(); }

  /// Merges an input (see ShardedWork::offer). A planner offered a request it knows is answered
  /// lists it as finished again, so that the upstream stages (and journals) let it go.
  bool offer(const std::string& id, std::int64_t deadline_ns, const std::function<void(Payload&)>& merge) {
    if (work_.offer(id, steady_deadline(deadline_ns), merge)) return true;
    if (options().stage == gbc::msg::STAGE_PLAN) work_.relist_finished(id);
    return false;
  }

  /// The entry stage's offer of a whole request: held (ShardedWork::offer), then, with a journal
  /// and a codec, stored (on the journal's thread); once the journal has committed it the
  /// request is *accepted* (listed in the heartbeat's `accepted` ids). A request already finished
  /// or started here is ignored. Returns whether it is held. Journal failures are logged and
  /// counted (the request is then held but not accepted: a client keeps its own copy until it
  /// sees the id accepted).
  bool accept(const std::string& id, std::int64_t deadline_ns, Payload&& payload) {
    if (work_.is_done(id)) return false;
    std::vector<std::uint8_t> bytes;
    const bool journaled = journal() != nullptr && codec_.encode;
    if (journaled) bytes = codec_.encode(payload);
    if (!work_.offer(id, steady_deadline(deadline_ns), [&payload](Payload& slot) { slot = std::move(payload); })) {
      return false;
    }
    if (journaled) journal_accept(id, deadline_ns, std::move(bytes));
    return true;
  }

  bool is_done(const std::string& id) const override { return work_.is_done(id); }

  /// Takes and processes owned requests until request_stop() or a signal; `process` must write
  /// the stage's output (or a failure) for the item, or set item.release to hand it back
  /// unfinished (ShardedWork::release). Returns after the work in hand.
  void run(const std::function<void(Item&)>& process) {
    wait_for_discovery();
    set_accepting(true);  // peers give this instance its share from this heartbeat on
    publish_heartbeat();
    // Until a peer sees that heartbeat it may still start requests this instance owns; its next
    // heartbeat lists them (working_on). Take nothing before those arrive, or a joining instance
    // (a restart) would start the same request a second time. Alone, there is nothing to wait for.
    const auto claims_in = Clock::now() + (work_.live_instances().size() > 1
                                               ? 2 * std::chrono::milliseconds(options().heartbeat_period_ms) +
                                                     std::chrono::milliseconds(100)
                                               : std::chrono::milliseconds(0));
    while (!stop_requested() && Clock::now() < claims_in) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    work_.set_accepting(true);
    while (!stop_requested()) {
      std::optional<Item> item = work_.take();
      if (!item) {
        work_.wait(std::chrono::milliseconds(50));
        continue;
      }
      process(*item);
      if (item->release) {
        work_.release(std::move(*item));
      } else {
        work_.finish(item->id);
      }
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
      work_.peer_heartbeat(s.instance().to_string(), s.accepting(), std::move(working), finished, Work::Clock::now(),
                           s.processed(), std::to_string(s.pid()) + "@" + s.host());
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
    // Middle stages adopt soon: a duplicate there is dropped downstream, and it regenerates inputs
    // lost with a restarted writer's history. A planner's duplicate reaches the controllers: it
    // adopts only as the last resort (its inputs are regenerated upstream, see StageRuntime).
    w.adopt_after = std::chrono::milliseconds(o.stale_after_ms) * (o.stage == gbc::msg::STAGE_PLAN ? 5 : 1);
    w.max_pending = o.max_pending;
    return w;
  }

  // The journal's answered ids are finished work; the entry stage holds its stored requests again.
  // The newest answered ids are announced again: a peer killed with this instance may know less
  // (a planner killed before it recorded its last answers, an entry stage killed before it saw
  // them) and would otherwise re-run them, or time a join out that nobody completes.
  void restore() {
    if (journal() == nullptr) return;
    std::size_t answered = 0, replayed = 0, undecodable = 0;
    const std::vector<std::string> ids = journal()->answered_ids();
    for (const std::string& id : ids) {
      if (remember_answered(id)) ++answered;
      work_.mark_done(id);
    }
    constexpr std::size_t kAnnounced = 256;
    announce_answered(std::vector<std::string>(ids.end() - static_cast<long>(std::min(ids.size(), kAnnounced)), ids.end()));
    if (codec_.decode) {
      for (JournaledRequest& r : journal()->unanswered()) {
        Payload payload{};
        if (!codec_.decode(r.data, payload)) {
          ++undecodable;
          continue;
        }
        if (work_.offer(r.id, steady_deadline(r.deadline_ns), [&payload](Payload& slot) { slot = std::move(payload); })) {
          note_accepted(r.id);
          ++replayed;
        }
      }
    }
    log_journal_restored(answered, replayed, undecodable);
  }

  Work work_;
  JournalCodec<Payload> codec_;
};

}  // namespace gbc::dds
