#pragma once

// Several "hosts" on one machine for the multi-host tests: one Linux network namespace per host,
// each with its loopback up and one veth link ("gbc0", 10.77.<subnet>.<10 + i>/24, a multicast
// route) whose other end is a port of a bridge living in a namespace of its own. Nothing of the
// root namespace is touched: every veth pair is created directly inside the namespaces
// (`ip -n NS link add ... peer ... netns OTHER`).
//
// Names are "gbc-mh-<pid>-<host>" so that parallel runs never collide. Clean-up happens however
// the test ends: the destructor kills every process left in the namespaces and deletes them; a
// fatal signal (SIGINT, SIGTERM, SIGABRT, SIGSEGV, ...) unmounts and unlinks the namespace files
// from a signal handler (async-signal-safe umount2 + unlink, what `ip netns del` does; the
// children die with the test, PR_SET_PDEATHSIG); and namespaces left by a run that was SIGKILLed
// (a ctest timeout) are deleted by the next run, once their pid no longer runs (remove_stale).
//
// Creating namespaces needs root (CAP_SYS_ADMIN and CAP_NET_ADMIN): unavailable_reason() says
// why they cannot be made here, for a GTEST_SKIP.

#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

namespace gbc_test {

class VirtualNetwork {
 public:
  /// Empty when this process can create network namespaces; otherwise why not (not root, no `ip`,
  /// `ip netns add` refused with its message).
  static std::string unavailable_reason();

  /// Deletes the gbc-mh-* namespaces of earlier runs whose process is gone (a SIGKILLed test),
  /// after killing what still runs in them. Returns how many were deleted.
  static int remove_stale();

  /// Creates the bridge namespace and one namespace per host (names: letters, digits, '-', at most
  /// 20 characters, unique). Host i gets 10.77.<subnet>.<10 + i>. @throws std::runtime_error with
  /// the failing command and its output (everything created so far is removed again).
  explicit VirtualNetwork(const std::vector<std::string>& hosts, int subnet = 1);
  ~VirtualNetwork();
  VirtualNetwork(const VirtualNetwork&) = delete;
  VirtualNetwork& operator=(const VirtualNetwork&) = delete;

  /// The namespace of `host` ("gbc-mh-<pid>-<host>"). @throws std::out_of_range for an unknown host.
  const std::string& namespace_of(const std::string& host) const;
  /// The host's IPv4 address ("10.77.1.12").
  const std::string& address(const std::string& host) const;
  /// argv prefix that runs a program in the host's namespace: {"/usr/sbin/ip", "netns", "exec", NS}
  /// (ip execs the program: the child's pid stays the program's).
  std::vector<std::string> launcher(const std::string& host) const;

  /// Brings the host's link down: its processes keep running but nothing they send arrives and
  /// nothing reaches them (a host that vanished without a goodbye).
  void unplug(const std::string& host);
  /// The pids of every process in the host's namespace.
  std::vector<pid_t> pids(const std::string& host) const;
  /// Sends `signal` to every process in the host's namespace; returns how many got it.
  int signal_all(const std::string& host, int signal);
  /// Whether process `pid` runs in the host's namespace.
  bool runs_in(pid_t pid, const std::string& host) const;

  /// Moves the calling thread into a host's namespace for its lifetime (setns); sockets and
  /// threads it creates meanwhile (a DDS participant's) belong to that host. Back on destruction.
  class Entered {
   public:
    ~Entered();
    Entered(Entered&& other) noexcept;
    Entered(const Entered&) = delete;
    Entered& operator=(const Entered&) = delete;
    Entered& operator=(Entered&&) = delete;

   private:
    friend class VirtualNetwork;
    explicit Entered(int previous_fd) : previous_fd_(previous_fd) {}
    int previous_fd_ = -1;
  };
  /// Enters the host's namespace (see Entered). @throws std::runtime_error when setns fails.
  Entered enter(const std::string& host) const;

 private:
  struct Host {
    std::string ns;
    std::string address;
  };
  void add_namespace(const std::string& ns);
  void remove_all() noexcept;

  std::string prefix_;
  std::string bridge_ns_;
  std::vector<std::string> created_;  // namespaces made so far, in order
  std::map<std::string, Host> hosts_;
};

}  // namespace gbc_test
