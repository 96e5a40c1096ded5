#pragma once

// The PKI-DH handshakes of a secured participant, watched. Fast DDS 2.9.1 leaves about 3 % of
// the pairs of secured participants that start at about the same time unauthenticated for good:
// each side keeps receiving the other's (unprotected) participant announcements, but the
// handshake never completes, no error is logged and nothing retries (2.9 has no handshake
// resend settings, and ignore_participant is not implemented). A HandshakeWatch is the
// participant's listener: it records when each peer was first announced and whether it was
// authorized or refused, and its guard warns about the peers announced for longer than a grace
// period without either (stalled) and, if asked (HandshakeStallAction::kRestartProcess), restarts
// the process: a new participant makes fresh handshakes, the only way to heal the pair in 2.9.

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dds/participant_security.h"

namespace gbc::dds {

/// One remote participant as a HandshakeWatch saw it.
struct WatchedPeer {
  std::string guid_prefix;  ///< its GUID prefix, "01.0f.2a...." (12 bytes, hex)
  std::string name;         ///< its participant name (the instance name, "fitter-1@host"); may be ""
  bool authorized = false;  ///< Fast DDS reported it AUTHORIZED (handshake done)
  bool rejected = false;    ///< Fast DDS reported it UNAUTHORIZED (another CA, a bad grant): not a stall
  bool secured = true;      ///< it announced an identity token (an unsecured peer never handshakes: not a stall)
  bool succeeds_pending = false;  ///< announced under the name of a participant whose handshake with us was
                                  ///< still pending when it vanished (or is still pending): its restart
  std::chrono::steady_clock::time_point announced;  ///< when its first announcement was seen
  std::chrono::steady_clock::time_point authorized_at;  ///< when it was authorized (if it was)

  /// A secured peer neither authorized nor rejected: its handshake has not ended (yet).
  bool pending() const { return secured && !authorized && !rejected; }
};

/// When a participant (created at `own_start`, GUID prefix `own_prefix`; `restarted`: its
/// process restarted for a stalled handshake) acts on a stalled `peer`, as time after the peer's
/// announcement. Of two gbc participants stalled on each other one acts first, the other only if
/// that did not heal the pair (its restarted peer's old participant must first expire, a lease):
///   - a peer announced within `grace` of our start, when we restarted (we are the newcomer):
///     `grace`;
///   - such a peer otherwise (both started together, or we are the newcomer): `grace` when our
///     GUID prefix is the greater, 3 x `grace` when it is the smaller;
///   - a peer announced later (it is the newcomer and acts first): 5 x `grace`; but 2 x `grace`
///     when it succeeds a participant of its name whose handshake with us was pending
///     (WatchedPeer::succeeds_pending): it restarted, likely for us, and a participant never
///     restarts twice for the same peer, so if the fresh pair stalls again it is our turn.
std::chrono::steady_clock::duration stall_wait(const WatchedPeer& peer, const std::string& own_prefix,
                                               std::chrono::steady_clock::time_point own_start, bool restarted,
                                               std::chrono::steady_clock::duration grace);

/// The DomainParticipantListener of a secured participant that watches its handshakes, and its
/// guard thread that acts on the stalled ones (SecurityOptions::on_stall). Thread safe (Fast DDS
/// calls it from its own threads).
class HandshakeWatch : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  HandshakeWatch() = default;
  ~HandshakeWatch() override;  // stops the guard
  HandshakeWatch(const HandshakeWatch&) = delete;
  HandshakeWatch& operator=(const HandshakeWatch&) = delete;

  /// Starts the guard of the participant named `own_name` with GUID prefix `own_prefix`, created
  /// at `own_start`: every 250 ms it takes the peers due() with grace `options.stall_seconds`;
  /// for each one it writes one warning on stderr (naming both participants and the peer's GUID
  /// prefix) and, with HandshakeStallAction::kRestartProcess, restarts the process
  /// (restart_process_for_handshake) unless it restarted for that same peer before (a peer that
  /// refuses our certificate, e.g. of another CA, never answers the handshake we start: to us it
  /// looks stalled) or kMaxHandshakeRestarts times in a row already; then it only warns. `options.stall_seconds` > 0 (Participant checks it).
  void start_guard(const std::string& own_prefix, const std::string& own_name,
                   std::chrono::steady_clock::time_point own_start, const SecurityOptions& options);

  /// Stops the guard (joins it); no-op when it does not run. Call before deleting the participant.
  void stop_guard();

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant* participant,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

  /// The secured peers announced at least `grace` before `now` and neither authorized nor rejected.
  std::vector<WatchedPeer> stalled(std::chrono::steady_clock::duration grace,
                                   std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now()) const;

  /// The stalled peers a participant (`own_prefix`, created at `own_start`, `restarted` as in
  /// stall_wait) should act on at `now`: those announced at least stall_wait(...) before `now`
  /// and neither authorized nor rejected.
  std::vector<WatchedPeer> due(const std::string& own_prefix, std::chrono::steady_clock::time_point own_start,
                               bool restarted, std::chrono::steady_clock::duration grace,
                               std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now()) const;

  /// Every peer seen and not removed since, in GUID order.
  std::vector<WatchedPeer> peers() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, WatchedPeer> peers_;  // by GUID prefix
  // Names of peers removed while their handshake with us was pending, and when (bounded, aged).
  std::map<std::string, std::chrono::steady_clock::time_point> vanished_pending_;
  std::mutex guard_mutex_;
  std::condition_variable guard_wake_;
  bool stopping_ = false;
  std::thread guard_;
};

/// How many times this process restarted in a row for a stalled handshake (GBC_HANDSHAKE_RESTARTS).
int handshake_restarts();

/// The GUID prefixes of the peers this process restarted for, in a row (GBC_HANDSHAKE_RESTARTED_FOR).
std::vector<std::string> handshake_restarted_for();

/// Executes this process again (/proc/self/exe with /proc/self/cmdline, the same environment plus
/// GBC_HANDSHAKE_RESTARTS = handshake_restarts() + 1 and `peer_prefix` appended to
/// GBC_HANDSHAKE_RESTARTED_FOR, every descriptor but 0-2 closed). Returns only when exec failed,
/// with the reason.
std::string restart_process_for_handshake(const std::string& peer_prefix);

}  // namespace gbc::dds
