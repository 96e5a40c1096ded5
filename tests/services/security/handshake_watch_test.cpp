// HandshakeWatch (services/dds/handshake_watch.h) without a network: which announced peers count
// as stalled, and which of two gbc participants stalled on each other acts first.
#include "dds/handshake_watch.h"

#include <gtest/gtest.h>

#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>

#include <string>
#include <vector>

namespace {

namespace rtps = eprosima::fastrtps::rtps;
using gbc::dds::HandshakeWatch;
using gbc::dds::WatchedPeer;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// A peer announcement as Fast DDS reports it: GUID prefix 01.01....01.<last>, name `name`, with
// a PKI-DH identity token unless `secured` is false.
void announce(HandshakeWatch& watch, unsigned char last, const std::string& name,
              rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS status = rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT,
              bool secured = true) {
  rtps::ParticipantProxyData data{rtps::RTPSParticipantAllocationAttributes()};
  if (secured) data.identity_token_.class_id("DDS:Auth:PKI-DH:1.0");
  for (auto& b : data.m_guid.guidPrefix.value) b = 1;
  data.m_guid.guidPrefix.value[11] = last;
  data.m_guid.entityId = rtps::c_EntityId_RTPSParticipant;
  data.m_participantName = name;
  rtps::ParticipantDiscoveryInfo info(data);
  info.status = status;
  watch.on_participant_discovery(nullptr, std::move(info));
}

void authenticate(HandshakeWatch& watch, unsigned char last, bool authorized) {
  rtps::ParticipantAuthenticationInfo info;
  for (auto& b : info.guid.guidPrefix.value) b = 1;
  info.guid.guidPrefix.value[11] = last;
  info.status = authorized ? rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT
                           : rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT;
  watch.onParticipantAuthentication(nullptr, std::move(info));
}

std::vector<std::string> names(const std::vector<WatchedPeer>& peers) {
  std::vector<std::string> out;
  for (const auto& p : peers) out.push_back(p.name);
  return out;
}

TEST(HandshakeWatch, OnlyPeersAnnouncedLongerThanTheGraceWithoutAuthorizationAreStalled) {
  HandshakeWatch watch;
  announce(watch, 2, "fitter-1");
  announce(watch, 3, "planner-1");
  announce(watch, 4, "rogue");
  announce(watch, 5, "gone");
  announce(watch, 6, "unsecured", rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT, false);
  authenticate(watch, 3, true);
  authenticate(watch, 4, false);  // another CA: refused, not stalled
  announce(watch, 5, "gone", rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT);
  EXPECT_TRUE(watch.stalled(6s).empty());  // nobody waited 6 s yet
  EXPECT_EQ(names(watch.stalled(6s, Clock::now() + 7s)), std::vector<std::string>{"fitter-1"});
  EXPECT_EQ(names(watch.peers()), (std::vector<std::string>{"fitter-1", "planner-1", "rogue", "unsecured"}));
}

TEST(HandshakeWatch, OfTwoParticipantsStartedTogetherTheGreaterGuidActsFirst) {
  const auto start = Clock::now() - 1s;
  HandshakeWatch watch;
  announce(watch, 2, "peer");  // 01...01.02
  const std::string greater = "01.01.01.01.01.01.01.01.01.01.01.09", smaller = "01.01.01.01.01.01.01.01.01.01.01.00";
  EXPECT_TRUE(watch.due(greater, start, false, 6s, Clock::now() + 5s).empty());
  EXPECT_EQ(names(watch.due(greater, start, false, 6s, Clock::now() + 7s)), std::vector<std::string>{"peer"});
  // The peer restarts first; its old participant must expire before we would act.
  EXPECT_TRUE(watch.due(smaller, start, false, 6s, Clock::now() + 17s).empty());
  EXPECT_EQ(names(watch.due(smaller, start, false, 6s, Clock::now() + 19s)), std::vector<std::string>{"peer"});
  // Once restarted, a participant acts first whatever the GUIDs: it is the newcomer now.
  EXPECT_EQ(names(watch.due(smaller, start, true, 6s, Clock::now() + 7s)), std::vector<std::string>{"peer"});
}

TEST(HandshakeWatch, ANewcomerStalledOnAnOldParticipantActsBeforeIt) {
  HandshakeWatch watch;
  announce(watch, 2, "newcomer");
  // We started 60 s before the newcomer appeared: it is the one to restart (it saw us at once);
  // we wait 5 x 6 s whatever the GUIDs.
  const std::string greater = "01.01.01.01.01.01.01.01.01.01.01.09";
  EXPECT_TRUE(watch.due(greater, Clock::now() - 60s, false, 6s, Clock::now() + 29s).empty());
  EXPECT_EQ(names(watch.due(greater, Clock::now() - 60s, false, 6s, Clock::now() + 31s)),
            std::vector<std::string>{"newcomer"});
}

TEST(HandshakeWatch, ARestartedPeerThatStallsWithUsAgainLeavesTheNextRestartToUs) {
  // p2 (greater GUID) restarted for its stall with us; its fresh participant stalled with us too
  // and will not restart a second time for us. Its old participant vanished pending: we act after
  // 2 x 6 s, not after the 5 x 6 s a newcomer gets (a CI run of the handshake test waited those
  // 30 s and missed its round).
  const std::string own = "01.01.01.01.01.01.01.01.01.01.01.00";
  const auto start = Clock::now() - 60s;
  HandshakeWatch watch;
  announce(watch, 2, "p2");
  announce(watch, 2, "p2", rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT);
  announce(watch, 3, "p2");
  announce(watch, 4, "p3");  // a newcomer of another name keeps 5 x grace
  EXPECT_TRUE(watch.due(own, start, false, 6s, Clock::now() + 11s).empty());
  EXPECT_EQ(names(watch.due(own, start, false, 6s, Clock::now() + 13s)), std::vector<std::string>{"p2"});
  EXPECT_EQ(names(watch.due(own, start, false, 6s, Clock::now() + 31s)), (std::vector<std::string>{"p2", "p3"}));

  // The same while the old participant's lease still runs (both announced, the old one pending).
  HandshakeWatch before_expiry;
  announce(before_expiry, 2, "p2");
  announce(before_expiry, 3, "p2");
  EXPECT_EQ(names(before_expiry.due(own, start, false, 6s, Clock::now() + 13s)), std::vector<std::string>{"p2"});
  const auto peers = before_expiry.peers();
  ASSERT_EQ(peers.size(), 2u);
  EXPECT_FALSE(peers[0].succeeds_pending);  // the old participant keeps its 5 x grace
  EXPECT_TRUE(peers[1].succeeds_pending);

  // A peer that vanished after its handshake with us was done restarted for someone else: its
  // successor is an ordinary newcomer.
  HandshakeWatch healthy;
  announce(healthy, 2, "p2");
  authenticate(healthy, 2, true);
  announce(healthy, 2, "p2", rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT);
  announce(healthy, 3, "p2");
  EXPECT_TRUE(healthy.due(own, start, false, 6s, Clock::now() + 29s).empty());
}

TEST(HandshakeWatch, AuthorizedPeerIsNeverDue) {
  HandshakeWatch watch;
  announce(watch, 2, "planner-1");
  authenticate(watch, 2, true);
  EXPECT_TRUE(watch.due("01.01.01.01.01.01.01.01.01.01.01.09", Clock::now(), true, 1s, Clock::now() + 60s).empty());
}

}  // namespace
