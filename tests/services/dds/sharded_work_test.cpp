#include "dds/sharded_work.h"

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>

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

TEST(ShardedWork, SurvivorTakesOverADeadPeersUnfinishedWorkButNotItsFinishedWork) {
  auto ap = make("a");
  Work& a = *ap;
  const auto t0 = Clock::now();
  // Find requests b owns; b finished one and died while working on another.
  std::vector<std::string> owned_by_b;
  for (int i = 0; owned_by_b.size() < 3; ++i) {
    const std::string id = "req-" + std::to_string(i);
    if (rendezvous_owner({"a", "b"}, id) == 1) owned_by_b.push_back(id);
  }
  for (const std::string& id : owned_by_b) offer(a, id, 1, t0 + std::chrono::hours(1));
  a.peer_heartbeat("b", true, {owned_by_b[1]}, {owned_by_b[0]}, t0);
  EXPECT_FALSE(a.take(t0)) << "b is alive: its requests are its own";
  EXPECT_EQ(a.pending(), 2u) << "the finished one is dropped";
  // b stops beating; after stale_after a takes over what b had not finished.
  const auto t1 = t0 + std::chrono::milliseconds(1500);
  std::set<std::string> taken;
  while (auto item = a.take(t1)) taken.insert(item->id);
  EXPECT_EQ(taken, (std::set<std::string>{owned_by_b[1], owned_by_b[2]}));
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
