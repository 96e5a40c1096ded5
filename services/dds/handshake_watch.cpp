#include "dds/handshake_watch.h"

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>

namespace gbc::dds {

namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::string prefix_text(const rtps::GuidPrefix_t& prefix) {
  std::ostringstream text;
  text << prefix;
  return text.str();
}

// How long the name of a peer that vanished with its handshake pending marks its successor, and
// how many such names are kept (a restart takes a second or two; ever new names must not grow it).
constexpr std::chrono::seconds kVanishedPendingMemory{60};
constexpr std::size_t kMaxVanishedPending = 1024;

// A restart after this much time running is not "in a row" with the previous one.
constexpr std::chrono::seconds kRestartsInARow{120};

const auto kProcessStart = std::chrono::steady_clock::now();

}  // namespace

int handshake_restarts() {
  const char* value = std::getenv("GBC_HANDSHAKE_RESTARTS");
  if (value == nullptr) return 0;
  char* end = nullptr;
  const long n = std::strtol(value, &end, 10);
  return end != value && n > 0 && n < 1000 ? static_cast<int>(n) : 0;
}

std::vector<std::string> handshake_restarted_for() {
  std::vector<std::string> prefixes;
  const char* value = std::getenv("GBC_HANDSHAKE_RESTARTED_FOR");
  if (value == nullptr) return prefixes;
  std::istringstream list(value);
  std::string prefix;
  while (std::getline(list, prefix, ',')) {
    if (!prefix.empty()) prefixes.push_back(prefix);
  }
  return prefixes;
}

std::string restart_process_for_handshake(const std::string& peer_prefix) {
  std::ifstream file("/proc/self/cmdline", std::ios::binary);
  const std::string cmdline((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (cmdline.empty()) return "cannot read /proc/self/cmdline";
  std::vector<std::string> args;
  for (std::size_t at = 0; at < cmdline.size();) {
    const std::size_t end = cmdline.find('\0', at);
    args.push_back(cmdline.substr(at, end == std::string::npos ? std::string::npos : end - at));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int restarts = std::chrono::steady_clock::now() - kProcessStart < kRestartsInARow ? handshake_restarts() : 0;
  ::setenv("GBC_HANDSHAKE_RESTARTS", std::to_string(restarts + 1).c_str(), 1);
  const char* before = std::getenv("GBC_HANDSHAKE_RESTARTED_FOR");
  std::string peers = restarts > 0 && before != nullptr ? before : "";  // a new row forgets the old peers
  peers += (peers.empty() ? "" : ",") + peer_prefix;
  ::setenv("GBC_HANDSHAKE_RESTARTED_FOR", peers.c_str(), 1);
  // Fast DDS' sockets and files must not live on in the new image (they are not close-on-exec).
  if (DIR* fds = ::opendir("/proc/self/fd")) {
    const int own = ::dirfd(fds);
    while (const dirent* entry = ::readdir(fds)) {
      const int fd = std::atoi(entry->d_name);
      if (fd > 2 && fd != own) ::fcntl(fd, F_SETFD, FD_CLOEXEC);
    }
    ::closedir(fds);
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  ::execv("/proc/self/exe", argv.data());
  return std::string("exec /proc/self/exe failed: ") + std::strerror(errno);
}

HandshakeWatch::~HandshakeWatch() { stop_guard(); }

void HandshakeWatch::start_guard(const std::string& own_prefix, const std::string& own_name,
                                 std::chrono::steady_clock::time_point own_start, const SecurityOptions& options) {
  const auto grace = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options.stall_seconds));
  const HandshakeStallAction action = options.on_stall;
  const bool restarted = handshake_restarts() > 0;
  const std::vector<std::string> restarted_for = handshake_restarted_for();
  guard_ = std::thread([this, own_prefix, own_name, own_start, restarted, restarted_for, grace, action] {
    std::set<std::string> warned;
    std::unique_lock<std::mutex> lock(guard_mutex_);
    while (!guard_wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stopping_; })) {
      for (const WatchedPeer& peer : due(own_prefix, own_start, restarted, grace)) {
        if (!warned.insert(peer.guid_prefix).second) continue;
        const double waited =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - peer.announced).count();
        std::ostringstream why;
        why << own_name << ": warning: DDS Security: no PKI-DH handshake with participant '" << peer.name << "' ("
            << peer.guid_prefix << ") " << std::fixed << std::setprecision(1) << waited
            << " s after its announcement (Fast DDS 2.9 left it stalled: the two exchange nothing until one of them "
               "restarts)";
        if (action == HandshakeStallAction::kRestartProcess) {
          const int restarts = handshake_restarts();
          const bool in_a_row = std::chrono::steady_clock::now() - kProcessStart < kRestartsInARow;
          const bool again = in_a_row && std::find(restarted_for.begin(), restarted_for.end(), peer.guid_prefix) !=
                                             restarted_for.end();
          if (again) {
            // A random stall seldom strikes the same peer twice; a peer whose replier refused us
            // (another CA) or that never answers looks the same to us: restarting will not help.
            why << "; not restarting: it stalled with this peer before the last restart too (a peer of another CA, "
                   "or one that never answers, looks the same)";
          } else if (restarts < kMaxHandshakeRestarts || !in_a_row) {
            std::cerr << why.str() << "; restarting this process for a fresh handshake" << std::endl;
            const std::string failed = restart_process_for_handshake(peer.guid_prefix);
            std::cerr << own_name << ": warning: cannot restart: " << failed << std::endl;
            continue;
          } else {
            why << "; not restarting: restarted " << restarts << " times in a row already";
          }
        }
        std::cerr << why.str() << std::endl;
      }
    }
  });
}

void HandshakeWatch::stop_guard() {
  {
    std::lock_guard<std::mutex> lock(guard_mutex_);
    stopping_ = true;
  }
  guard_wake_.notify_all();
  if (guard_.joinable()) guard_.join();
}

void HandshakeWatch::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                              rtps::ParticipantDiscoveryInfo&& info) {
  const std::string key = prefix_text(info.info.m_guid.guidPrefix);
  std::lock_guard<std::mutex> lock(mutex_);
  switch (info.status) {
    case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
    case rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT: {
      const auto now = std::chrono::steady_clock::now();
      auto [it, added] = peers_.try_emplace(key);
      if (added) {
        it->second.guid_prefix = key;
        it->second.announced = now;
      }
      it->second.name = info.info.m_participantName.to_string();
      it->second.secured = !info.info.identity_token_.class_id().empty();
      if (added && !it->second.name.empty()) {
        const std::string& name = it->second.name;
        const auto gone = vanished_pending_.find(name);
        it->second.succeeds_pending =
            (gone != vanished_pending_.end() && now - gone->second < kVanishedPendingMemory) ||
            std::any_of(peers_.begin(), peers_.end(), [&](const auto& other) {
              return other.first != key && other.second.name == name && other.second.pending();
            });
      }
      break;
    }
    case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
    case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT: {
      const auto it = peers_.find(key);
      if (it == peers_.end()) break;
      const WatchedPeer& peer = it->second;
      if (peer.pending() && !peer.name.empty()) {
        const auto now = std::chrono::steady_clock::now();
        for (auto old = vanished_pending_.begin(); old != vanished_pending_.end();) {
          old = now - old->second >= kVanishedPendingMemory ? vanished_pending_.erase(old) : std::next(old);
        }
        if (vanished_pending_.size() < kMaxVanishedPending) vanished_pending_[peer.name] = now;
      }
      peers_.erase(it);
      break;
    }
  }
}

void HandshakeWatch::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                                 rtps::ParticipantAuthenticationInfo&& info) {
  const std::string key = prefix_text(info.guid.guidPrefix);
  std::lock_guard<std::mutex> lock(mutex_);
  auto [it, added] = peers_.try_emplace(key);
  if (added) {
    it->second.guid_prefix = key;
    it->second.announced = std::chrono::steady_clock::now();
  }
  if (info.status == rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
    if (!it->second.authorized) it->second.authorized_at = std::chrono::steady_clock::now();
    it->second.authorized = true;
  } else {
    it->second.rejected = true;
  }
}

std::vector<WatchedPeer> HandshakeWatch::stalled(std::chrono::steady_clock::duration grace,
                                                 std::chrono::steady_clock::time_point now) const {
  std::vector<WatchedPeer> found;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [key, peer] : peers_) {
    if (peer.pending() && now - peer.announced >= grace) found.push_back(peer);
  }
  return found;
}

std::vector<WatchedPeer> HandshakeWatch::peers() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<WatchedPeer> all;
  for (const auto& [key, peer] : peers_) all.push_back(peer);
  return all;
}

std::vector<WatchedPeer> HandshakeWatch::due(const std::string& own_prefix, std::chrono::steady_clock::time_point own_start,
                                             bool restarted, std::chrono::steady_clock::duration grace,
                                             std::chrono::steady_clock::time_point now) const {
  std::vector<WatchedPeer> found;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [key, peer] : peers_) {
    if (peer.pending() && now - peer.announced >= stall_wait(peer, own_prefix, own_start, restarted, grace)) {
      found.push_back(peer);
    }
  }
  return found;
}

std::chrono::steady_clock::duration stall_wait(const WatchedPeer& peer, const std::string& own_prefix,
                                               std::chrono::steady_clock::time_point own_start, bool restarted,
                                               std::chrono::steady_clock::duration grace) {
  if (peer.announced - own_start > grace) return peer.succeeds_pending ? 2 * grace : 5 * grace;
  if (restarted) return grace;
  return own_prefix > peer.guid_prefix ? grace : 3 * grace;
}

}  // namespace gbc::dds
