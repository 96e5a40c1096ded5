#include "dds/sharded_work.h"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "dds/rendezvous.h"

namespace gbc::dds {
namespace {

using Clock = std::chrono::steady_clock;
using Work = ShardedWork<int>;

ShardedWorkOptions options(const std::string& self) {
  ShardedWorkOptions o;
  o.self = self;
  o.stale_after = std::chrono::milliseconds(1000);
  return o;
}

std::unique_ptr<Work> make(const std::string& self) {
  auto w = std::make_unique<Work>(options(self), [](const int& v) { return v > 0; });
  w->set_accepting(true);
  return w;
}

void offer(Work& w, const std::string& id, int value, Clock::time_point deadline) {
  w.offer(id, deadline, [value](int& slot) { slot = value; });
}

TEST(ShardedWork, AloneTakesEverythingOldestFirst) {
  auto wp = make("a");
  Work& w = *wp;
  const auto later = Clock::now() + std::chrono::hours(1);
  offer(w, "r1", 1, later);
  offer(w, "r2", 2, later);
  auto first = w.take();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->id, "r1");
  EXPECT_EQ(w.working_on(), std::vector<std::string>{"r1"});
  w.finish("r1");
  EXPECT_EQ(w.take()->id, "r2");
  EXPECT_FALSE(w.take());
  EXPECT_EQ(w.processed(), 1u);
}

TEST(ShardedWork, PeersSplitByRendezvousAndNoneIsTakenTwice) {
  auto ap = make("a"), bp = make("b");
  Work& a = *ap;
  Work& b = *bp;
  const auto now = Clock::now();
  a.peer_heartbeat("b", true, {}, {}, now);
  b.peer_heartbeat("a", true, {}, {}, now);
  const auto later = now + std::chrono::hours(1);
  std::set<std::string> taken;
  for (int i = 0; i < 100; ++i) {
    const std::string id = "req-" + std::to_string(i);
    offer(a, id, 1, later);
    offer(b, id, 1, later);
  }
  int by_a = 0, by_b = 0;
  while (auto item = a.take(now)) {
    EXPECT_TRUE(taken.insert(item->id).second);
    EXPECT_EQ(rendezvous_owner({"a", "b"}, item->id), 0);
    ++by_a;
  }
  while (auto item = b.take(now)) {
    EXPECT_TRUE(taken.insert(item->id).second) << item->id << " taken twice";
    ++by_b;
  }
  EXPECT_EQ(taken.size(), 100u);
  EXPECT_GT(by_a, 25);
  EXPECT_GT(by_b, 25);
}

TEST(ShardedWork, SurvivorTakesOverADeadPeersUnansweredWork) {
  auto ap = make("a");
  Work& a = *ap;
  const auto t0 = Clock::now();
  // Find requests b owns; b finished two (one of them is answered) and died while working on another.
  std::vector<std::string> owned_by_b;
  for (int i = 0; owned_by_b.size() < 4; ++i) {
    const std::string id = "req-" + std::to_string(i);
    if (rendezvous_owner({"a", "b"}, id) == 1) owned_by_b.push_back(id);
  }
  for (const std::string& id : owned_by_b) offer(a, id, 1, t0 + std::chrono::hours(1));
  a.peer_heartbeat("b", true, {owned_by_b[1]}, {owned_by_b[0], owned_by_b[3]}, t0);
  a.mark_done(owned_by_b[3]);  // its GraspResult is out
  EXPECT_FALSE(a.take(t0)) << "b is alive: its requests are its own";
  EXPECT_FALSE(a.is_done(owned_by_b[0])) << "finished by a live peer is not done";
  EXPECT_EQ(a.pending(), 3u) << "the answered one is dropped, the finished one kept";
  // b stops beating; after stale_after a takes over what b had not finished, and what it had
  // finished without an answer yet (its output may not have reached every reader).
  const auto t1 = t0 + std::chrono::milliseconds(1500);
  std::set<std::string> taken;
  while (auto item = a.take(t1)) taken.insert(item->id);
  EXPECT_EQ(taken, (std::set<std::string>{owned_by_b[0], owned_by_b[1], owned_by_b[2]}));
}

TEST(ShardedWork, ARestartedPeerLosesWhatItsPredecessorClaimed) {
  auto ap = make("a");
  Work& a = *ap;
  const auto t0 = Clock::now();
  std::vector<std::string> owned_by_b;
  for (int i = 0; owned_by_b.size() < 2; ++i) {
    const std::string id = "req-" + std::to_string(i);
    if (rendezvous_owner({"a", "b"}, id) == 1) owned_by_b.push_back(id);
  }
  for (const std::string& id : owned_by_b) offer(a, id, 1, t0 + std::chrono::hours(1));
  a.peer_heartbeat("b", true, {}, {owned_by_b[0]}, t0, 5, "100@host");
  a.peer_heartbeat("b", true, {}, {owned_by_b[0]}, t0 + std::chrono::milliseconds(200), 5, "100@host");
  EXPECT_FALSE(a.take(t0 + std::chrono::milliseconds(200))) << "b finished one and owns the other";
  // b comes back as a new process, still warming up: a owns everything meanwhile, including
  // what the old b had finished (its output went with it).
  a.peer_heartbeat("b", false, {}, {}, t0 + std::chrono::milliseconds(400), 0, "200@host");
  std::set<std::string> taken;
  while (auto item = a.take(t0 + std::chrono::milliseconds(400))) taken.insert(item->id);
  EXPECT_EQ(taken, std::set<std::string>(owned_by_b.begin(), owned_by_b.end()));
}

TEST(ShardedWork, WaitsForReadinessButHandsOutExpiredEntries) {
  auto wp = make("a");
  Work& w = *wp;
  const auto now = Clock::now();
  offer(w, "join", 0, now + std::chrono::seconds(10));  // 0: not ready (half of a join)
  EXPECT_FALSE(w.take(now));
  auto expired = w.take(now + std::chrono::seconds(11));
  ASSERT_TRUE(expired);
  EXPECT_TRUE(expired->expired);
  EXPECT_EQ(expired->id, "join");
}

TEST(ShardedWork, IgnoresDuplicatesOfFinishedRequestsAndRespectsItsLimit) {
  ShardedWorkOptions o = options("a");
  o.max_pending = 2;
  Work w(o, [](const int&) { return true; });
  w.set_accepting(true);
  const auto later = Clock::now() + std::chrono::hours(1);
  offer(w, "r1", 1, later);
  w.finish(w.take()->id);
  EXPECT_FALSE(w.offer("r1", later, [](int&) {})) << "a late duplicate of a finished request";
  EXPECT_TRUE(w.offer("r2", later, [](int&) {}));
  EXPECT_TRUE(w.offer("r3", later, [](int&) {}));
  EXPECT_FALSE(w.offer("r4", later, [](int&) {}));
  EXPECT_EQ(w.refused(), 1u);
}

TEST(ShardedWork, TakesNothingWhileNotAccepting) {
  Work w(options("a"), [](const int&) { return true; });
  offer(w, "r1", 1, Clock::now() + std::chrono::hours(1));
  EXPECT_FALSE(w.take());
  w.set_accepting(true);
  EXPECT_TRUE(w.take());
}

// Requests that `owner` owns over {"a", "b"}.
std::vector<std::string> owned_by(const std::string& owner, std::size_t count) {
  std::vector<std::string> ids;
  for (int i = 0; ids.size() < count; ++i) {
    const std::string id = "req-" + std::to_string(i);
    if ((rendezvous_owner({"a", "b"}, id) == 0 ? "a" : "b") == owner) ids.push_back(id);
  }
  return ids;
}

TEST(ShardedWork, AdoptsWhatAnIdleOwnerDoesNotHold) {
  ShardedWorkOptions o = options("a");
  o.adopt_after = std::chrono::milliseconds(300);
  Work a(o, [](const int& v) { return v > 0; });
  a.set_accepting(true);
  const auto t0 = Clock::now();
  const std::vector<std::string> ids = owned_by("b", 2);
  offer(a, ids[0], 1, t0 + std::chrono::hours(1));  // ready here; b never got it
  offer(a, ids[1], 0, t0 + std::chrono::hours(1));  // not ready here: nothing to adopt
  const auto ms = [t0](int n) { return t0 + std::chrono::milliseconds(n); };
  // b beats with nothing in flight and the same processed count: idle from 100 ms on.
  a.peer_heartbeat("b", true, {}, {}, ms(100), 7);
  a.peer_heartbeat("b", true, {}, {}, ms(200), 7);
  EXPECT_FALSE(a.take(ms(250))) << "idle, but not yet adopt_after since the entry was ready here";
  a.peer_heartbeat("b", true, {}, {}, ms(400), 7);
  auto item = a.take(ms(450));
  ASSERT_TRUE(item) << "b was idle for adopt_after while the entry was ready here: b lacks it";
  EXPECT_EQ(item->id, ids[0]);
  EXPECT_EQ(a.adopted(), 1u);
  EXPECT_EQ(a.working_on(), std::vector<std::string>{ids[0]}) << "the adoption shows in the heartbeat";
  EXPECT_FALSE(a.take(ms(450))) << "the unready entry stays b's";
}

TEST(ShardedWork, DoesNotAdoptFromAnOwnerThatWorkedOrGaveNoCount) {
  ShardedWorkOptions o = options("a");
  o.adopt_after = std::chrono::milliseconds(100);
  const auto t0 = Clock::now();
  const auto ms = [t0](int n) { return t0 + std::chrono::milliseconds(n); };
  const std::string id = owned_by("b", 1).front();
  struct Case {
    const char* what;
    std::vector<std::pair<std::vector<std::string>, std::optional<unsigned long long>>> beats;  // working_on, processed
  };
  const std::vector<Case> cases = {
      {"busy: something in flight at every beat", {{{"x"}, 1}, {{"y"}, 2}, {{"z"}, 3}}},
      {"finished work between quiet beats", {{{}, 1}, {{}, 2}, {{}, 3}}},
      {"no processed count (an older peer)", {{{}, std::nullopt}, {{}, std::nullopt}, {{}, std::nullopt}}},
      {"busy at the latest beat", {{{}, 1}, {{}, 1}, {{"x"}, 1}}},
  };
  for (const Case& c : cases) {
    Work a(o, [](const int& v) { return v > 0; });
    a.set_accepting(true);
    offer(a, id, 1, t0 + std::chrono::hours(1));
    int at = 200;
    for (const auto& [working, processed] : c.beats) {
      a.peer_heartbeat("b", true, working, {}, ms(at), processed);
      at += 200;
    }
    EXPECT_FALSE(a.take(ms(at))) << c.what;
    EXPECT_EQ(a.adopted(), 0u) << c.what;
  }
}

TEST(ShardedWork, HandsBackWorkWhoseOwnerJoinedMeanwhile) {
  auto ap = make("a");
  Work& a = *ap;
  const auto t0 = Clock::now();
  const std::vector<std::string> ids = owned_by("b", 2);
  for (const std::string& id : ids) offer(a, id, 1, t0 + std::chrono::hours(1));
  auto first = a.take(t0);  // b unknown: a owns everything
  ASSERT_TRUE(first);
  EXPECT_FALSE(first->adopted);
  EXPECT_TRUE(a.owns(first->id, t0));
  a.peer_heartbeat("b", true, {}, {}, t0);  // b joins while a works on it
  EXPECT_FALSE(a.owns(first->id, t0));
  EXPECT_EQ(a.owner(first->id, t0), "b");
  const std::string id = first->id;
  a.release(std::move(*first), t0);
  EXPECT_EQ(a.released(), 1u);
  EXPECT_TRUE(a.working_on().empty());
  EXPECT_TRUE(a.finished_recently(t0).empty()) << "handed back, not finished";
  EXPECT_EQ(a.processed(), 0u);
  EXPECT_EQ(a.pending(), 2u) << "held again";
  EXPECT_FALSE(a.is_done(id));
  EXPECT_FALSE(a.take(t0)) << "both are b's now";
  // b leaves: the held entries come back to a, the released one with its payload.
  std::set<std::string> taken;
  while (auto item = a.take(t0 + std::chrono::seconds(2))) {
    EXPECT_EQ(item->payload, 1);
    taken.insert(item->id);
  }
  EXPECT_EQ(taken, std::set<std::string>(ids.begin(), ids.end()));
}

TEST(ShardedWork, DropsHandedBackWorkThatIsDone) {
  auto ap = make("a");
  Work& a = *ap;
  offer(a, "r1", 1, Clock::now() + std::chrono::hours(1));
  auto item = a.take();
  ASSERT_TRUE(item);
  a.mark_done("r1");  // a peer answered it meanwhile
  a.release(std::move(*item));
  EXPECT_EQ(a.pending(), 0u);
  EXPECT_EQ(a.released(), 0u);
  EXPECT_TRUE(a.working_on().empty());
}

TEST(ShardedWork, RelistsADoneRequestAsFinishedOnce) {
  auto wp = make("a");
  Work& w = *wp;
  const auto t0 = Clock::now();
  EXPECT_FALSE(w.relist_finished("r1", t0)) << "not done";
  w.mark_done("r1");
  EXPECT_TRUE(w.finished_recently(t0).empty()) << "done elsewhere is not finished here";
  EXPECT_TRUE(w.relist_finished("r1", t0));
  EXPECT_FALSE(w.relist_finished("r1", t0)) << "listed already";
  EXPECT_EQ(w.finished_recently(t0), std::vector<std::string>{"r1"});
  EXPECT_EQ(w.processed(), 0u) << "relisting is not processing";
  EXPECT_TRUE(w.finished_recently(t0 + std::chrono::seconds(11)).empty()) << "out of the window";
  EXPECT_TRUE(w.relist_finished("r1", t0 + std::chrono::seconds(11))) << "may be listed again after the window";
}

// Heartbeats under ever new instance names (a misbehaving or forged peer) do not grow the peer
// records without bound: silent ones are forgotten after forget_peer_after, and at max_peers the
// longest silent makes room; a live peer keeps its record and its claims throughout.
TEST(ShardedWork, ForgetsSilentPeersAndBoundsItsPeerRecords) {
  ShardedWorkOptions o = options("a");
  o.max_peers = 8;
  o.forget_peer_after = std::chrono::milliseconds(5000);
  Work a(o, [](const int& v) { return v > 0; });
  a.set_accepting(true);
  const auto t0 = Clock::now();
  std::string owned_by_b;
  for (int i = 0; owned_by_b.empty(); ++i) {
    const std::string id = "req-" + std::to_string(i);
    if (rendezvous_owner({"a", "b"}, id) == 1) owned_by_b = id;
  }
  offer(a, owned_by_b, 1, t0 + std::chrono::hours(1));
  for (int i = 0; i < 100; ++i) {
    const auto now = t0 + std::chrono::milliseconds(10 * i);
    a.peer_heartbeat("b", true, {owned_by_b}, {}, now, 0, "1@host");  // b is alive and working on it
    a.peer_heartbeat("forged-" + std::to_string(i), false, {}, {}, now, 0, "x");
    EXPECT_LE(a.peer_records(), 8u) << i;
  }
  const auto late = t0 + std::chrono::milliseconds(990);
  EXPECT_FALSE(a.take(late)) << "b's claim survived the flood";
  // Everyone falls silent: past forget_peer_after only the next sender is held.
  a.peer_heartbeat("c", false, {}, {}, late + std::chrono::milliseconds(6000), 0, "2@host");
  EXPECT_EQ(a.peer_records(), 1u);
  // b's record is gone with its claim (it was dead since stale_after anyway): a takes the work.
  const auto item = a.take(late + std::chrono::milliseconds(6000));
  ASSERT_TRUE(item);
  EXPECT_EQ(item->id, owned_by_b);
}

TEST(ShardedWork, RefusesAnEmptyName) {
  try {
    Work w(ShardedWorkOptions{}, [](const int&) { return true; });
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ShardedWork: the instance name is empty");
  }
}

}  // namespace
}  // namespace gbc::dds
