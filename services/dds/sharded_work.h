#pragma once

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>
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
  std::chrono::milliseconds adopt_after{2000};            ///< an owner idle this long after an entry was ready here lacks it (see take)
  std::chrono::milliseconds forget_peer_after{60000};     ///< a peer silent this long is forgotten (it counted as dead after stale_after already)
  std::size_t max_peers = 1024;                           ///< peer records kept at most; beyond, the longest-silent is forgotten (heartbeats under ever new names cannot grow memory)
};

/// The bookkeeping that lets any number of instances of one stage share a stream of requests
/// with no coordinator (DESIGN.md, issue 7 "scale out per stage"):
///  - every instance holds every request it has read (an entry keyed by request id);
///  - the owner of a request is the rendezvous_owner of its id over the live instances of the
///    stage (self plus the peers whose heartbeat is younger than stale_after and who accept
///    work); only the owner works on it;
///  - an instance never starts a request that a live peer lists as working_on or finished, nor one
///    that is done (mark_done: its GraspResult is out), so a takeover never repeats work whose
///    output a live writer still holds;
///  - when a peer dies its heartbeats stop, it leaves the live set after stale_after, and its
///    unfinished requests re-hash to the survivors, which still hold them; so do the requests it
///    finished that are not answered yet (its output for them may not have reached every reader,
///    and its writer's history is gone): they are redone, the duplicates downstream are dropped
///    (ShardedWork::offer, the planner). A restart counts as a death: a heartbeat with another
///    incarnation (ServiceStatus pid and host) ends the previous one's claims.
/// Entries past their deadline are handed to the owner as expired (for a TIMEOUT result).
/// Orphans: the owner may not hold an entry this instance holds, when the writer it came from
/// restarted (losing its TRANSIENT_LOCAL history) before the owner (re)joined. An entry owned by a
/// live peer is therefore adopted (taken here) once that peer has been *provably idle* from before
/// until at least adopt_after after the entry became ready here, or over two heartbeats after
/// that: heartbeats in a row with nothing in flight and the same processed count (so it finished
/// nothing in between) while accepting; an owner holding the entry ready would have taken it. The adoption
/// shows in this instance's working_on, so the owner skips the entry should it still arrive.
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
    bool adopted = false;     ///< taken although a live peer owned it (an orphan, see the class comment)
    Clock::time_point deadline{};  ///< the entry's (for release)
    unsigned long long order = 0;  ///< the entry's age rank (for release)
    bool release = false;     ///< set by the worker: hand it back (release) instead of finishing it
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
      it = entries_.emplace(id, Entry{deadline, Payload{}, next_order_++, std::nullopt}).first;
    }
    merge(it->second.payload);
    if (!it->second.ready_since && ready_(it->second.payload)) it->second.ready_since = Clock::now();
    cv_.notify_all();
    return true;
  }

  /// The request is done (its GraspResult is out, or this is how a caller says so): drop its
  /// entry and ignore it from now on.
  void mark_done(const std::string& id) {
    std::lock_guard<std::mutex> lock(mutex_);
    remember_done(id);
    entries_.erase(id);
    finished_by_.erase(id);
  }

  /// A heartbeat of a peer of the same stage, received now. `processed` is its processed count
  /// (ServiceStatus.processed); without it (nullopt) the peer is never taken as idle (see take).
  /// `incarnation` tells a restarted process from its predecessor (e.g. "pid@host"); the
  /// requests a previous incarnation finished and that are not done become work again.
  void peer_heartbeat(const std::string& instance, bool accepting, std::vector<std::string> working_on,
                      const std::vector<std::string>& finished, Clock::time_point now = Clock::now(),
                      std::optional<unsigned long long> processed = std::nullopt, const std::string& incarnation = "") {
    if (instance == options_.self) return;
    std::lock_guard<std::mutex> lock(mutex_);
    forget_silent_peers(now, instance);
    Peer& p = peers_[instance];
    if (p.incarnation != incarnation) {  // a new process under the same name: the old one is gone
      p.incarnation = incarnation;
      p.quiet_at.reset();
      p.idle_since.reset();
    }
    // Idle over [previous heartbeat, this one]: nothing in flight at either end and nothing
    // finished in between.
    const bool quiet = accepting && working_on.empty() && processed.has_value();
    if (quiet && p.quiet_at && p.quiet_processed == *processed) {
      if (!p.idle_since) p.idle_since = p.quiet_at;
    } else {
      p.idle_since.reset();
    }
    if (quiet) {
      if (!p.quiet_at || p.quiet_processed != *processed) p.quiet_at = now;
      p.quiet_processed = *processed;
    } else {
      p.quiet_at.reset();
    }
    p.last_heartbeat = now;
    p.accepting = accepting;
    p.working_on = std::set<std::string>(working_on.begin(), working_on.end());
    for (const std::string& id : finished) {
      if (done_.count(id) != 0) continue;
      auto [it, added] = finished_by_.try_emplace(id, Finisher{instance, incarnation});
      if (added) {
        finished_by_order_.push_back(id);
        while (finished_by_order_.size() > options_.done_memory) {
          finished_by_.erase(finished_by_order_.front());
          finished_by_order_.pop_front();
        }
      } else {
        it->second = Finisher{instance, incarnation};
      }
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

  /// The next request this instance should work on: not started here, not claimed by a live
  /// peer, ready or expired, and owned (or adopted: see the class comment); oldest first. Marks
  /// it started (see working_on).
  std::optional<Item> take(Clock::time_point now = Clock::now()) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!accepting_) return std::nullopt;
    const std::vector<std::string> live = live_locked(now);
    const std::set<std::string> claimed = claimed_locked(now);
    typename std::map<std::string, Entry>::iterator best = entries_.end();
    bool best_adopted = false;
    std::vector<std::string> forgotten;
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      const bool expired = now >= it->second.deadline;
      if (claimed.count(it->first) != 0 || finished_by_live_locked(it->first, now)) {
        if (now >= it->second.deadline + options_.retention_grace) forgotten.push_back(it->first);
        continue;
      }
      if (!expired && !ready_(it->second.payload)) continue;
      const std::string& owner = live[static_cast<size_t>(rendezvous_owner(live, it->first))];
      const bool adopted = owner != options_.self;
      if (adopted && !orphaned_locked(owner, it->second)) {
        if (now >= it->second.deadline + options_.retention_grace) forgotten.push_back(it->first);
        continue;
      }
      if (best == entries_.end() || it->second.order < best->second.order) {
        best = it;
        best_adopted = adopted;
      }
    }
    for (const std::string& id : forgotten) entries_.erase(id);
    if (best == entries_.end()) return std::nullopt;
    Item item{best->first, std::move(best->second.payload), now >= best->second.deadline, best_adopted,
              best->second.deadline, best->second.order, false};
    started_.insert(best->first);
    entries_.erase(best);
    if (best_adopted) ++adopted_;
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
    list_finished(id, now);
    ++processed_;
    cv_.notify_all();
  }

  /// Hands a taken request back unfinished (not listed as finished, not done): its entry is held
  /// again with its payload, deadline and age, for whoever owns it now (take). Dropped instead
  /// when it became done meanwhile.
  void release(Item&& item, Clock::time_point now = Clock::now()) {
    std::lock_guard<std::mutex> lock(mutex_);
    started_.erase(item.id);
    if (done_.count(item.id) == 0) {
      entries_[item.id] = Entry{item.deadline, std::move(item.payload), item.order, now};
      ++released_;
    }
    cv_.notify_all();
  }

  /// Whether this instance is the owner of `id` among the live instances it sees now.
  bool owns(const std::string& id, Clock::time_point now = Clock::now()) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::vector<std::string> live = live_locked(now);
    return live[static_cast<size_t>(rendezvous_owner(live, id))] == options_.self;
  }

  /// The owner of `id` among the live instances this instance sees now.
  std::string owner(const std::string& id, Clock::time_point now = Clock::now()) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::vector<std::string> live = live_locked(now);
    return live[static_cast<size_t>(rendezvous_owner(live, id))];
  }

  /// Lists a request that is done (mark_done) in finished_recently again without working on it,
  /// e.g. a planner that is offered a request it knows is answered tells the upstream stages so.
  /// Returns false (and does nothing) when `id` is not done or is listed already.
  bool relist_finished(const std::string& id, Clock::time_point now = Clock::now()) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_.count(id) == 0 || listed_.count(id) != 0) return false;
    list_finished(id, now);
    return true;
  }

  /// Whether `id` is done (mark_done) or finished here (finish). A live peer's finished list
  /// only keeps this instance from starting it (take), as long as that peer lives.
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
    while (!finished_.empty() && now - finished_.front().second > options_.finished_window) {
      auto listed = listed_.find(finished_.front().first);
      if (listed != listed_.end() && --listed->second == 0) listed_.erase(listed);
      finished_.pop_front();
    }
    std::vector<std::string> out;
    out.reserve(finished_.size());
    for (const auto& f : finished_) out.push_back(f.first);
    return out;
  }

  /// Peer records held (live or not yet forgotten: see forget_peer_after, max_peers).
  std::size_t peer_records() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return peers_.size();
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
  /// Entries taken although a live peer owned them (orphans adopted, see the class comment).
  std::size_t adopted() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return adopted_;
  }
  /// Entries handed back unfinished (release).
  std::size_t released() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return released_;
  }

 private:
  struct Entry {
    Clock::time_point deadline;
    Payload payload;
    unsigned long long order = 0;
    std::optional<Clock::time_point> ready_since;  // when ready_ first held here
  };
  struct Peer {
    Clock::time_point last_heartbeat;
    bool accepting = false;
    std::set<std::string> working_on;
    std::optional<Clock::time_point> quiet_at;      // the latest heartbeat with nothing in flight, if the latest was so
    unsigned long long quiet_processed = 0;         // its processed count
    std::optional<Clock::time_point> idle_since;    // idle without a break from then to the latest heartbeat
    std::string incarnation;                        // which process under that name
  };
  struct Finisher {
    std::string instance;
    std::string incarnation;
  };

  // Before a heartbeat of `arriving` is recorded: drops peers silent for forget_peer_after (they
  // are dead since stale_after; a later heartbeat under the name starts a new record, as a new
  // incarnation would), and, should the arriving name be new with max_peers held, the longest
  // silent. A forgotten peer's finished ids fall back to "not listed by a live peer", as they do
  // once it is stale.
  void forget_silent_peers(Clock::time_point now, const std::string& arriving) {
    for (auto it = peers_.begin(); it != peers_.end();) {
      it = now - it->second.last_heartbeat > options_.forget_peer_after ? peers_.erase(it) : std::next(it);
    }
    if (peers_.size() < options_.max_peers || peers_.count(arriving) != 0 || peers_.empty()) return;
    auto oldest = peers_.begin();
    for (auto it = peers_.begin(); it != peers_.end(); ++it) {
      if (it->second.last_heartbeat < oldest->second.last_heartbeat) oldest = it;
    }
    peers_.erase(oldest);
  }

  // Whether `owner` (a live peer) provably lacks `entry`: idle without a break over at least two
  // heartbeats, the latest of them adopt_after or more after the entry was ready (or expired)
  // here. The entry reached the owner within adopt_after of reaching this instance (the same
  // writer's sample), so the owner was idle while holding it, which an owner never is.
  bool orphaned_locked(const std::string& owner, const Entry& entry) const {
    auto p = peers_.find(owner);
    if (p == peers_.end() || !p->second.idle_since || !(p->second.last_heartbeat > *p->second.idle_since)) return false;
    const Clock::time_point since = entry.ready_since ? std::min(*entry.ready_since, entry.deadline) : entry.deadline;
    return p->second.last_heartbeat >= since + options_.adopt_after;
  }

  // Whether a peer that is live (heartbeat within stale_after), in the incarnation that listed
  // it, finished `id`.
  bool finished_by_live_locked(const std::string& id, Clock::time_point now) const {
    auto f = finished_by_.find(id);
    if (f == finished_by_.end()) return false;
    auto p = peers_.find(f->second.instance);
    return p != peers_.end() && p->second.incarnation == f->second.incarnation &&
           now - p->second.last_heartbeat < options_.stale_after;
  }

  void list_finished(const std::string& id, Clock::time_point now) {
    finished_.emplace_back(id, now);
    ++listed_[id];
  }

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
  std::unordered_map<std::string, int> listed_;  // ids in finished_ and how often
  std::map<std::string, Peer> peers_;
  std::unordered_map<std::string, Finisher> finished_by_;  // ids a peer finished, not done yet
  std::deque<std::string> finished_by_order_;
  bool accepting_ = false;
  unsigned long long next_order_ = 0;
  std::size_t refused_ = 0;
  std::size_t processed_ = 0;
  std::size_t adopted_ = 0;
  std::size_t released_ = 0;
};

}  // namespace gbc::dds
