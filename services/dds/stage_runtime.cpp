#include "dds/stage_runtime.h"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>

#include "dds/service_main.h"
#include "dds/stop_signal.h"

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <stdexcept>

namespace gbc::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

// How long an accepted or answered id is listed in the heartbeats: as long as ShardedWork lists a
// finished one (its finished_window), longer than a restart takes to discover its peers.
const auto kListedWindow = ShardedWorkOptions{}.finished_window;
// Answered ids remembered in memory: as many as ShardedWork remembers finished ones (done_memory);
// the journal keeps as many (RequestJournalOptions::answered_memory), so a restart restores them all.
const std::size_t kAnsweredMemory = ShardedWorkOptions{}.done_memory;

const char* stage_word(gbc::msg::PipelineStage stage) {
  switch (stage) {
    case gbc::msg::STAGE_SEGMENT: return "segmenter";
    case gbc::msg::STAGE_FIT: return "fitter";
    case gbc::msg::STAGE_CLASSIFY: return "classifier";
    case gbc::msg::STAGE_PLAN: return "planner";
    case gbc::msg::STAGE_TOOL: return "tool";
    case gbc::msg::STAGE_NONE: break;
  }
  return "service";
}

std::string host_name() {
  char buffer[256] = {};
  if (gethostname(buffer, sizeof buffer - 1) != 0) return "localhost";
  return buffer;
}

}  // namespace

std::int64_t wall_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string default_instance_name(gbc::msg::PipelineStage stage) {
  return std::string(stage_word(stage)) + "-" + std::to_string(getpid()) + "@" + host_name();
}

StageRuntimeBase::StageRuntimeBase(const StageRuntimeOptions& options)
    : options_(options), instance_(options.instance.empty() ? default_instance_name(options.stage) : options.instance) {
  if (instance_.size() > 64) throw std::runtime_error("instance name '" + instance_ + "' is longer than 64 characters");
  if (options_.heartbeat_period_ms < 10 || options_.stale_after_ms <= options_.heartbeat_period_ms) {
    throw std::runtime_error("heartbeat period " + std::to_string(options_.heartbeat_period_ms) +
                             " ms must be >= 10 and below the stale time " + std::to_string(options_.stale_after_ms) +
                             " ms");
  }
  if (!options_.state_dir.empty()) {
    // The journal is found again by the instance name; the default one holds the process id.
    if (options_.instance.empty()) {
      throw std::runtime_error("a state directory (" + options_.state_dir +
                               ") needs a stable instance name (--instance NAME): the default '" + instance_ +
                               "' changes with every process");
    }
    RequestJournalOptions j;
    j.directory = options_.state_dir;
    j.instance = instance_;
    j.fsync = options_.state_fsync;
    j.answered_memory = kAnsweredMemory;
    journal_ = std::make_unique<RequestJournal>(j);
    journal_thread_ = std::thread([this] { journal_loop(); });
  }
  if (options_.handle_signals) install_stop_signals();
  ParticipantOptions p = options_.participant;
  p.name = instance_;
  participant_ = std::make_unique<Participant>(p);
}

StageRuntimeBase::~StageRuntimeBase() {
  stop();
  if (journal_thread_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(journal_mutex_);
      journal_closing_ = true;
    }
    journal_cv_.notify_all();
    journal_thread_.join();  // after the writes still queued
  }
}

void StageRuntimeBase::enqueue(JournalOp op) {
  std::unique_lock<std::mutex> lock(journal_mutex_);
  // A disk far slower than the stream: hold the sender back rather than queue without bound.
  journal_cv_.wait(lock, [this] { return journal_ops_.size() < 4096 || journal_closing_; });
  journal_ops_.push_back(std::move(op));
  journal_cv_.notify_all();
}

void StageRuntimeBase::journal_loop() {
  std::unique_lock<std::mutex> lock(journal_mutex_);
  for (;;) {
    journal_cv_.wait(lock, [this] { return !journal_ops_.empty() || journal_closing_; });
    if (journal_ops_.empty()) return;  // closing, all written
    JournalOp op = std::move(journal_ops_.front());
    journal_ops_.pop_front();
    journal_cv_.notify_all();
    lock.unlock();
    run_journal_op(op);
    lock.lock();
  }
}

void StageRuntimeBase::run_journal_op(const JournalOp& op) {
  try {
    if (!op.accept) {
      journal_->answered(op.id);
    } else if (journal_->accept(op.id, op.deadline_ns, op.data)) {
      note_accepted(op.id);
    }
  } catch (const std::exception& e) {
    count_outcome(false, e.what());
    log_journal_error(e.what());
  }
}

void StageRuntimeBase::journal_accept(const std::string& id, std::int64_t deadline_ns, std::vector<std::uint8_t> data) {
  if (!journal_) return;
  JournalOp op;
  op.accept = true;
  op.id = id;
  op.deadline_ns = deadline_ns;
  op.data = std::move(data);
  enqueue(std::move(op));
}

void StageRuntimeBase::start() {
  status_writer_ = participant_->create_writer(Topic::kServiceStatus);
  status_listener_ = std::make_unique<TakingListener<gbc::msg::ServiceStatus>>(
      [this](gbc::msg::ServiceStatus&& s, const fdds::SampleInfo& info) {
        const std::string name = s.instance().to_string();
        if (name == instance_) return;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          peer_handles_[info.instance_handle] = name;
        }
        peer_heartbeat(s);
        for (const auto& id : s.answered()) mark_answered(id.to_string());
        // A planner lists a request as finished once its GraspResult is out (or known to be).
        if (s.stage() == gbc::msg::STAGE_PLAN) {
          for (const auto& id : s.finished()) mark_answered(id.to_string());
        }
      },
      [this](const fdds::SampleInfo& info) {
        std::string name;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          auto it = peer_handles_.find(info.instance_handle);
          if (it == peer_handles_.end()) return;
          name = it->second;
          peer_handles_.erase(it);
        }
        peer_gone(name);
      });
  status_reader_ = participant_->create_reader(Topic::kServiceStatus, status_listener_.get());
  result_listener_ = std::make_unique<TakingListener<gbc::msg::GraspResult>>(
      [this](gbc::msg::GraspResult&& r, const fdds::SampleInfo&) {
        // A planner's own results are its worker's business (answered_here, once delivered).
        if (r.trace().plan().instance().to_string() == instance_) return;
        mark_answered(r.request_id().to_string());
      });
  result_reader_ = participant_->create_reader(Topic::kGraspResult, result_listener_.get());
  running_ = true;
  heartbeat_thread_ = std::thread([this] { heartbeat_loop(); });
}

void StageRuntimeBase::stop() {
  if (!running_.exchange(false)) return;
  if (heartbeat_thread_.joinable()) heartbeat_thread_.join();
  participant_->delete_reader(status_reader_);
  participant_->delete_reader(result_reader_);
  status_reader_ = result_reader_ = nullptr;
  if (status_writer_ != nullptr) {
    gbc::msg::ServiceStatus key;
    key.instance(instance_);
    status_writer_->unregister_instance(&key, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
  }
}

StageRuntimeBase::Clock::time_point StageRuntimeBase::steady_deadline(std::int64_t deadline_ns) const {
  const auto now = Clock::now();
  if (deadline_ns <= 0) return now + std::chrono::milliseconds(options_.default_timeout_ms);
  return now + std::chrono::nanoseconds(deadline_ns - wall_clock_ns());
}

std::int64_t StageRuntimeBase::deadline_ns(std::int64_t stamp_ns, std::uint32_t timeout_ms) const {
  const std::int64_t start = stamp_ns > 0 ? stamp_ns : wall_clock_ns();
  const std::int64_t timeout = timeout_ms > 0 ? timeout_ms : options_.default_timeout_ms;
  return start + timeout * 1'000'000LL;
}

void StageRuntimeBase::count_outcome(bool ok, const std::string& error) {
  if (ok) return;
  std::lock_guard<std::mutex> lock(mutex_);
  ++failed_;
  last_error_ = error;
  last_error_ns_ = wall_clock_ns();
}

void StageRuntimeBase::track_written(const std::string& id, Clock::time_point deadline,
                                     std::function<void()> unregister, bool on_result) {
  // A result is kept for a fixed grace after its write (long enough for reliable delivery to
  // every live reader), not until the request's deadline: with long timeouts and a high rate the
  // writer's instance limit would otherwise fill and refuse results.
  const auto grace = std::chrono::milliseconds(options_.stale_after_ms) * 3;
  const Clock::time_point expiry =
      on_result ? deadline + grace : Clock::now() + std::max<Clock::duration>(grace, std::chrono::seconds(10));
  std::lock_guard<std::mutex> lock(mutex_);
  written_.emplace(id, Written{expiry, std::move(unregister), on_result});
}

bool StageRuntimeBase::remember_answered(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!answered_.insert(id).second) return false;
  answered_order_.push_back(id);
  while (answered_order_.size() > kAnsweredMemory) {
    answered_.erase(answered_order_.front());
    answered_order_.pop_front();
  }
  return true;
}

void StageRuntimeBase::forget_request(const std::string& id) {
  request_done(id);
  std::vector<std::function<void()>> unregister;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    recently_answered_.emplace_back(id, Clock::now());
    auto range = written_.equal_range(id);
    for (auto it = range.first; it != range.second;) {
      if (it->second.on_result) {
        unregister.push_back(std::move(it->second.unregister));
        it = written_.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (auto& u : unregister) u();
}

void StageRuntimeBase::announce_answered(const std::vector<std::string>& ids) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  for (const std::string& id : ids) recently_answered_.emplace_back(id, now);
}

void StageRuntimeBase::mark_answered(const std::string& id) {
  // Heartbeats list every answered id for seconds: only the first mention does work.
  if (!remember_answered(id)) return;
  forget_request(id);
  if (!journal_) return;
  JournalOp op;
  op.id = id;
  enqueue(std::move(op));
}

void StageRuntimeBase::journal_own_answer(const std::string& id) {
  if (!journal_) return;
  JournalOp op;
  op.id = id;
  run_journal_op(op);  // idempotent, on this thread: committed when it returns
}

void StageRuntimeBase::answered_here(const std::string& id) {
  if (remember_answered(id)) forget_request(id);
}

void StageRuntimeBase::note_accepted(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  accepted_.emplace_back(id, Clock::now());
}

void StageRuntimeBase::log_journal_error(const std::string& what) const { log_line(instance_, what); }

void StageRuntimeBase::log_journal_restored(std::size_t answered, std::size_t replayed, std::size_t undecodable) const {
  std::string text = "journal " + journal_->path() + ": " + std::to_string(answered) + " answered ids";
  if (replayed > 0 || undecodable > 0) text += ", " + std::to_string(replayed) + " accepted requests held again";
  if (undecodable > 0) text += ", " + std::to_string(undecodable) + " stored requests undecodable (skipped)";
  log_line(instance_, text);
}

std::uint64_t StageRuntimeBase::status_matches() const {
  std::uint64_t n = 0;
  fdds::SubscriptionMatchedStatus readers;
  if (status_reader_ != nullptr && status_reader_->get_subscription_matched_status(readers) == ReturnCode_t::RETCODE_OK) {
    n += static_cast<std::uint64_t>(readers.total_count);
  }
  fdds::PublicationMatchedStatus writers;
  if (status_writer_ != nullptr && status_writer_->get_publication_matched_status(writers) == ReturnCode_t::RETCODE_OK) {
    n += static_cast<std::uint64_t>(writers.total_count);
  }
  return n;
}

void StageRuntimeBase::wait_for_discovery() {
  const auto start = Clock::now();
  const auto warm_until = start + std::chrono::milliseconds(options_.warmup_ms);
  const auto settle = std::chrono::milliseconds(options_.stale_after_ms);
  const auto give_up = warm_until + 10 * settle;
  std::uint64_t matches = status_matches();
  auto changed = start;
  while (!stop_requested()) {
    const auto now = Clock::now();
    const std::uint64_t m = status_matches();
    if (m != matches) {
      matches = m;
      changed = now;
    }
    if (now >= warm_until && (now - changed >= settle || now >= give_up)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void StageRuntimeBase::request_stop() { stop_ = true; }

bool StageRuntimeBase::stop_requested() const { return stop_ || stop_signalled(); }

void StageRuntimeBase::publish_heartbeat() {
  gbc::msg::ServiceStatus s;
  s.instance(instance_);
  s.stage(options_.stage);
  s.stamp_ns(wall_clock_ns());
  s.heartbeat_period_ms(static_cast<std::uint32_t>(options_.heartbeat_period_ms));
  s.accepting(accepting_);
  fill_work_status(s);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = Clock::now();
    const auto listed = [now](std::deque<std::pair<std::string, Clock::time_point>>& ids) {
      while (!ids.empty() && now - ids.front().second > kListedWindow) ids.pop_front();
      std::vector<gbc::msg::RequestId> out;
      out.reserve(ids.size());
      for (const auto& a : ids) out.emplace_back(a.first);
      return out;
    };
    s.accepted(listed(accepted_));
    s.answered(listed(recently_answered_));
    s.sequence_number(++sequence_);
    s.failed(failed_);
    s.last_error(last_error_);
    s.last_error_stamp_ns(last_error_ns_);
  }
  s.uptime_s(std::chrono::duration<double>(Clock::now() - started_).count());
  static const std::string host = host_name();
  s.host(host);
  s.pid(static_cast<std::uint32_t>(getpid()));
  s.version(GBC_VERSION);
  if (status_writer_ != nullptr) status_writer_->write(&s);
}

void StageRuntimeBase::heartbeat_loop() {
  auto next = Clock::now();
  while (running_) {
    if (Clock::now() >= next) {
      publish_heartbeat();
      // Unregister outputs whose request's result never came (timed out upstream of us).
      std::vector<std::function<void()>> expired;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto now = Clock::now();
        for (auto it = written_.begin(); it != written_.end();) {
          if (now >= it->second.expiry) {
            expired.push_back(std::move(it->second.unregister));
            it = written_.erase(it);
          } else {
            ++it;
          }
        }
      }
      for (auto& u : expired) u();
      next += std::chrono::milliseconds(options_.heartbeat_period_ms);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace gbc::dds
