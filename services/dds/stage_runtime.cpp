#include "dds/stage_runtime.h"

#include "dds/stop_signal.h"

#include <unistd.h>

#include <iostream>
#include <stdexcept>

namespace gbc::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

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
  if (options_.handle_signals) install_stop_signals();
  ParticipantOptions p = options_.participant;
  p.name = instance_;
  participant_ = std::make_unique<Participant>(p);
}

StageRuntimeBase::~StageRuntimeBase() { stop(); }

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
        const std::string id = r.request_id().to_string();
        request_done(id);
        std::vector<std::function<void()>> unregister;
        {
          std::lock_guard<std::mutex> lock(mutex_);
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
  const Clock::time_point expiry = on_result ? deadline + grace : Clock::now() + grace;
  std::lock_guard<std::mutex> lock(mutex_);
  written_.emplace(id, Written{expiry, std::move(unregister), on_result});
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
