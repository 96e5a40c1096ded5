#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "dds/rendezvous.h"

namespace gbc::dds {

/// Options of ShardedWork.
struct ShardedWorkOptions {
  std::string self;                                       ///< this instance's name (ServiceStatus.instance)
  std::chrono::milliseconds stale_after{2000};            ///< a peer without a heartbeat for this long is dead
  std::chrono::milliseconds finished_window{10000};       ///< how long this instance lists a finished id in its heartbeats
  std::chrono::milliseconds retention_grace{5000};        ///< a peer-owned entry is dropped this long after its deadline
  std::size_t max_pending = 1024;                         ///< entries held at most; further offers are refused (counted)
  std::size_t done_memory = 16384;                        ///< finished ids remembered, so late duplicates are ignored
};

/// The bookkeeping that lets any number of instances of one stage share a stream of requests
/// with no coordinator (DESIGN.md, issue 7 "scale out per stage"):
///  - every instance holds every request it has read (an entry keyed by request id);
///  - the owner of a request is the rendezvous_owner of its id over the live instances of the
///    stage (self plus the peers whose heartbeat is younger than stale_after and who accept
///    work); only the owner works on it;
///  - an instance never starts a request that a live peer lists as working_on or finished, nor one
///    it has seen finished anywhere (mark_done), so a takeover never repeats finished work;
///  - when a peer dies its heartbeats stop, it leaves the live set after stale_after, and its
///    unfinished requests re-hash to the survivors, which still hold them.
/// Entries past their deadline are handed to the owner as expired (for a TIMEOUT result).
/// Thread-safe; DDS listeners offer and mark, one or more workers take and finish.
/// @tparam Payload what the stage keeps per request (its input samples); `ready` says when an
///         entry can be worked on (e.g. the planner's join has both of its inputs).
template <class Payload>
class ShardedWork {
 public:
  using Clock = std::chrono::steady_clock;

  struct Item {
    std::string id;
    Payload payload;          ///< moved out of the entry
    bool expired = false;     ///< the deadline passed before the work started: answer with a timeout
  };

  /// @throws std::invalid_argument if options.self is empty.
  ShardedWork(ShardedWorkOptions options, std::function<bool(const Payload&)> ready)
      : options_(std::move(options)), ready_(std::move(ready)) {
    if (options_.self.empty()) throw std::invalid_argument("ShardedWork: the instance name is empty");
  }

  /// Merges an input for `id` into its entry (creating it with `deadline`). Ignored, returning
  /// false, when the id is finished or started here, or when max_pending entries are held.
  bool offer(const std::string& id, Clock::time_point deadline, const std::function<void(Payload&)>& merge) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_.count(id) != 0 || started_.count(id) != 0) return false;
    auto it = entries_.find(id);
    if (it == entries_.end()) {
      if (entries_.size() >= options_.max_pending) {
        ++refused_;
        return false;
      }
      it = entries_.emplace(id, Entry{deadline, Payload{}, next_order_++}).first;
    }
    merge(it->second.payload);
    cv_.notify_all();
    return true;
  }

  /// The request is finished (by anyone): drop its entry and ignore it from now on.
  void mark_done(const std::string& id) {
    std::lock_guard<std::mutex> lock(mutex_);
    remember_done(id);
    entries_.erase(id);
  }

  /// A heartbeat of a peer of the same stage, received now.
  void peer_heartbeat(const std::string& instance, bool accepting, std::vector<std::string> working_on,
                      const std::vector<std::string>& finished, Clock::time_point now = Clock::now()) {
    if (instance == options_.self) return;
    std::lock_guard<std::mutex> lock(mutex_);
    Peer& p = peers_[instance];
    p.last_heartbeat = now;
    p.accepting = accepting;
    p.working_on = std::set<std::string>(working_on.begin(), working_on.end());
    for (const std::string& id : finished) {
      remember_done(id);
      entries_.erase(id);
    }
    cv_.notify_all();
  }

  /// A peer left (its writer is gone or it said goodbye): it is no longer live.
  void peer_gone(const std::string& instance) {
    std::lock_guard<std::mutex> lock(mutex_);
    peers_.erase(instance);
    cv_.notify_all();
  }

  /// Whether this instance takes work (false while warming up and while draining).
  void set_accepting(bool accepting) {
    std::lock_guard<std::mutex> lock(mutex_);
    accepting_ = accepting;
    cv_.notify_all();
  }

  /// The next request this instance should work on: owned, not started here, not claimed by a
  /// live peer, and ready or expired; oldest first. Marks it started (see working_on).
  std::optional<Item> take(Clock::time_point now = Clock::now()) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!accepting_) return std::nullopt;
    const std::vector<std::string> live = live_locked(now);
    const std::set<std::string> claimed = claimed_locked(now);
    typename std::map<std::string, Entry>::iterator best = entries_.end();
    std::vector<std::string> forgotten;
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      const bool expired = now >= it->second.deadline;
      if (claimed.count(it->first) != 0) continue;
      if (live[static_cast<size_t>(rendezvous_owner(live, it->first))] != options_.self) {
        if (now >= it->second.deadline + options_.retention_grace) forgotten.push_back(it->first);
        continue;
      }
      if (!expired && !ready_(it->second.payload)) continue;
      if (best == entries_.end() || it->second.order < best->second.order) best = it;
    }
    for (const std::string& id : forgotten) entries_.erase(id);
    if (best == entries_.end()) return std::nullopt;
    Item item{best->first, std::move(best->second.payload), now >= best->second.deadline};
    started_.insert(best->first);
    entries_.erase(best);
    return item;
  }

  /// Blocks until something may have changed (an offer, a heartbeat, a finish) or `timeout`.
  void wait(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout);
  }

  /// Wakes every waiting worker (shutdown).
  void notify() { cv_.notify_all(); }

  /// Work on `id` is finished here (its output written): listed in finished_recently.
  void finish(const std::string& id, Clock::time_point now = Clock::now()) {
    std::lock_guard<std::mutex> lock(mutex_);
    started_.erase(id);
    remember_done(id);
    entries_.erase(id);
    finished_.emplace_back(id, now);
    ++processed_;
    cv_.notify_all();
  }

  /// Whether `id` is finished, here or anywhere (mark_done, a peer's finished list, finish).
  bool is_done(const std::string& id) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return done_.count(id) != 0;
  }

  /// Ids started here and not yet finished.
  std::vector<std::string> working_on() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return {started_.begin(), started_.end()};
  }

  /// Ids finished here within finished_window (for the heartbeat).
  std::vector<std::string> finished_recently(Clock::time_point now = Clock::now()) {
    std::lock_guard<std::mutex> lock(mutex_);
    while (!finished_.empty() && now - finished_.front().second > options_.finished_window) finished_.pop_front();
    std::vector<std::string> out;
    out.reserve(finished_.size());
    for (const auto& f : finished_) out.push_back(f.first);
    return out;
  }

  /// The live instances of the stage as this instance sees them (self included when accepting).
  std::vector<std::string> live_instances(Clock::time_point now = Clock::now()) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return live_locked(now);
  }

  std::size_t pending() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return entries_.size();
  }
  std::size_t refused() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return refused_;
  }
  std::size_t processed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return processed_;
  }

 private:
  struct Entry {
    Clock::time_point deadline;
    Payload payload;
    unsigned long long order = 0;
  };
  struct Peer {
    Clock::time_point last_heartbeat;
    bool accepting = false;
    std::set<std::string> working_on;
  };

  // Self is always part of the live set used for ownership, so that a draining or warming-up
  // instance does not hand its share to peers that would then duplicate its in-flight work.
  std::vector<std::string> live_locked(Clock::time_point now) const {
    std::vector<std::string> live{options_.self};
    for (const auto& [name, p] : peers_) {
      if (p.accepting && now - p.last_heartbeat < options_.stale_after) live.push_back(name);
    }
    return live;
  }

  std::set<std::string> claimed_locked(Clock::time_point now) const {
    std::set<std::string> claimed;
    for (const auto& [name, p] : peers_) {
      if (now - p.last_heartbeat < options_.stale_after) claimed.insert(p.working_on.begin(), p.working_on.end());
    }
    return claimed;
  }

  void remember_done(const std::string& id) {
    if (!done_.insert(id).second) return;
    done_order_.push_back(id);
    while (done_order_.size() > options_.done_memory) {
      done_.erase(done_order_.front());
      done_order_.pop_front();
    }
  }

  ShardedWorkOptions options_;
  std::function<bool(const Payload&)> ready_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::map<std::string, Entry> entries_;
  std::set<std::string> started_;
  std::unordered_set<std::string> done_;
  std::deque<std::string> done_order_;
  std::deque<std::pair<std::string, Clock::time_point>> finished_;
  std::map<std::string, Peer> peers_;
  bool accepting_ = false;
  unsigned long long next_order_ = 0;
  std::size_t refused_ = 0;
  std::size_t processed_ = 0;
};

}  // namespace gbc::dds
