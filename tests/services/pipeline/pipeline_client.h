#pragma once

// The client side of the multi-process tests: MeshRequest samples built in the test, a writer on
// gbc/MeshRequest and a reader on gbc/GraspResult that keeps *every* sample it gets (KEEP_ALL, so
// that a duplicate result for a request is counted, not folded into one per-instance slot).

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdlib>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "dds/mesh_request_convert.h"
#include "dds/participant.h"
#include "dds/stage_runtime.h"
#include "gbc/GraspResult.h"
#include "gbc/MeshRequest.h"
#include "mesh/read_mesh_file.h"
#include "service_processes.h"

namespace gbc_test {

/// A request id unique across processes and runs ("<tag>-<pid>-<n>-<random>", < 64 characters).
inline std::string make_request_id(const std::string& tag) {
  static std::atomic<unsigned> counter{0};
  static std::mt19937_64 rng{std::random_device{}()};
  char text[64];
  std::snprintf(text, sizeof text, "%.16s-%d-%u-%08llx", tag.c_str(), static_cast<int>(::getpid()), counter++,
                static_cast<unsigned long long>(rng() & 0xffffffffULL));
  return text;
}

/// A request for a mesh file as `gbc submit` builds it (read_mesh_file + fill_mesh_request).
inline gbc::msg::MeshRequest request_for_file(const std::string& file, std::uint32_t timeout_ms = 120000) {
  gbc::msg::MeshRequest request;
  gbc::dds::fill_mesh_request(gbc::read_mesh_file(file, gbc::MeshLoadOptions{}), gbc::LengthUnit::kAuto, request);
  request.object_id(fs::path(file).stem().string());
  request.timeout_ms(timeout_ms);
  return request;
}

/// Gives `request` a fresh id and stamp.
inline void restamp(gbc::msg::MeshRequest& request, const std::string& tag) {
  request.request_id(make_request_id(tag));
  request.stamp_ns(gbc::dds::wall_clock_ns());
}

/// Runs `gbc ARGS` through the shell, stdout/stderr into files; returns the exit status (-1 if
/// it did not exit normally).
inline int run_gbc(const std::string& args, const fs::path& out, const fs::path& err) {
  const std::string command = std::string("'") + GBC_CLI_PATH + "' " + args + " >'" + out.string() + "' 2>'" +
                              err.string() + "'";
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

/// A writer on gbc/MeshRequest with the service QoS (TRANSIENT_LOCAL, KEEP_LAST 1 per request).
class RequestSender {
 public:
  explicit RequestSender(gbc::dds::Participant& participant)
      : writer_(participant.create_writer(gbc::dds::Topic::kMeshRequest)) {}

  /// Waits until `readers` readers (the segmenters) match.
  bool wait_matched(int readers, std::chrono::milliseconds timeout) {
    const auto until = Clock::now() + timeout;
    eprosima::fastdds::dds::PublicationMatchedStatus matched;
    while (Clock::now() < until) {
      if (writer_->get_publication_matched_status(matched) == ReturnCode_t::RETCODE_OK && matched.current_count >= readers) {
        return true;
      }
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }

  /// Writes `request` (retrying for up to 10 s while the writer's history is full).
  bool send(gbc::msg::MeshRequest& request) {
    const auto until = Clock::now() + 10s;
    while (!writer_->write(&request)) {
      if (Clock::now() > until) return false;
      std::this_thread::sleep_for(50ms);
    }
    return true;
  }

  /// Unregisters a request whose result is in (as gbc submit does): its TRANSIENT_LOCAL history goes.
  void finished(const std::string& id) {
    gbc::msg::MeshRequest key;
    key.request_id(id);
    writer_->unregister_instance(&key, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
  }

 private:
  eprosima::fastdds::dds::DataWriter* writer_;
};

/// Every GraspResult sample seen on the domain, by request id, with when it arrived.
class ResultCollector {
 public:
  struct Received {
    gbc::msg::GraspResult result;
    Clock::time_point at;
  };

  explicit ResultCollector(gbc::dds::Participant& participant)
      : participant_(participant),
        listener_([this](gbc::msg::GraspResult&& r, const eprosima::fastdds::dds::SampleInfo&) {
          const auto now = Clock::now();
          std::lock_guard<std::mutex> lock(mutex_);
          results_[r.request_id().to_string()].push_back(Received{std::move(r), now});
          ++samples_;
          cv_.notify_all();
        }) {
    eprosima::fastdds::dds::DataReaderQos qos = participant_.reader_qos(gbc::dds::Topic::kGraspResult);
    qos.history().kind = eprosima::fastdds::dds::KEEP_ALL_HISTORY_QOS;
    qos.resource_limits().max_samples = 8192;
    qos.resource_limits().max_instances = 1024;
    qos.resource_limits().max_samples_per_instance = 8;
    reader_ = participant_.create_reader(gbc::dds::Topic::kGraspResult, qos, &listener_);
  }
  ~ResultCollector() { participant_.delete_reader(reader_); }
  ResultCollector(const ResultCollector&) = delete;
  ResultCollector& operator=(const ResultCollector&) = delete;

  /// Waits until `writers` writers (the planners) match.
  bool wait_matched(int writers, std::chrono::milliseconds timeout) {
    const auto until = Clock::now() + timeout;
    eprosima::fastdds::dds::SubscriptionMatchedStatus matched;
    while (Clock::now() < until) {
      if (reader_->get_subscription_matched_status(matched) == ReturnCode_t::RETCODE_OK && matched.current_count >= writers) {
        return true;
      }
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }

  /// Waits until every id in `ids` has a result (or the timeout passes).
  bool wait_for(const std::vector<std::string>& ids, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] {
      for (const std::string& id : ids) {
        if (results_.count(id) == 0) return false;
      }
      return true;
    });
  }

  /// Waits until results for at least `count` distinct ids are in, or `timeout`.
  bool wait_for_count(std::size_t count, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return results_.size() >= count; });
  }

  /// The first result of `id`, if any.
  std::optional<Received> first(const std::string& id) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = results_.find(id);
    if (it == results_.end() || it->second.empty()) return std::nullopt;
    return it->second.front();
  }

  std::map<std::string, std::vector<Received>> all() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return results_;
  }

  std::size_t distinct() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return results_.size();
  }

  std::size_t samples() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_;
  }

 private:
  gbc::dds::Participant& participant_;
  gbc::dds::TakingListener<gbc::msg::GraspResult> listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::map<std::string, std::vector<Received>> results_;
  std::size_t samples_ = 0;
};

/// Sends copies of `base`, each with a fresh id (tag `tag`) and object id "sphere-<n>", until
/// `ids` holds `total` requests or `outstanding` holds `window`; every id sent goes into both.
/// Returns false when a write fails (ids.size() is then the request that failed).
inline bool top_up(RequestSender& sender, const gbc::msg::MeshRequest& base, const std::string& tag,
                   std::size_t total, std::size_t window, std::vector<std::string>& ids,
                   std::set<std::string>& outstanding) {
  while (ids.size() < total && outstanding.size() < window) {
    gbc::msg::MeshRequest request = base;
    restamp(request, tag);
    request.object_id("sphere-" + std::to_string(ids.size()));
    if (!sender.send(request)) return false;
    ids.push_back(request.request_id().to_string());
    outstanding.insert(ids.back());
  }
  return true;
}

/// Drops from `outstanding` (request ids) every id that `results` has a result for, and tells
/// `sender` each one is finished (its TRANSIENT_LOCAL history goes, as gbc submit does); the ids
/// still unanswered stay. Returns how many were dropped.
inline std::size_t drop_answered(std::set<std::string>& outstanding, const ResultCollector& results,
                                 RequestSender& sender) {
  std::size_t dropped = 0;
  for (auto it = outstanding.begin(); it != outstanding.end();) {
    if (results.first(*it)) {
      sender.finished(*it);
      it = outstanding.erase(it);
      ++dropped;
    } else {
      ++it;
    }
  }
  return dropped;
}

inline const char* status_name(gbc::msg::ResultStatus s) {
  switch (s) {
    case gbc::msg::STATUS_OK: return "OK";
    case gbc::msg::STATUS_NO_GRASP: return "NO_GRASP";
    case gbc::msg::STATUS_INVALID_INPUT: return "INVALID_INPUT";
    case gbc::msg::STATUS_TIMEOUT: return "TIMEOUT";
    case gbc::msg::STATUS_INTERNAL_ERROR: return "INTERNAL_ERROR";
  }
  return "?";
}

}  // namespace gbc_test
