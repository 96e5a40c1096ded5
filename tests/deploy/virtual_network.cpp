#include "virtual_network.h"

#include <errno.h>
#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace gbc_test {

namespace {

namespace fs = std::filesystem;

// Where `ip netns` keeps its namespace files (iproute2's NETNS_RUN_DIR).
constexpr const char* kNetnsDir = "/var/run/netns";
constexpr const char* kPrefix = "gbc-mh-";

std::string ip_program() {
  for (const char* candidate : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (::access(candidate, X_OK) == 0) return candidate;
  }
  return {};
}

struct CommandResult {
  int status = -1;  // exit status, -1 when it did not exit normally
  std::string output;  // stdout and stderr
};

CommandResult run(const std::string& command) {
  CommandResult result;
  // stderr into the pipe for the whole script (a trailing " 2>&1" would break a here-document).
  FILE* pipe = ::popen(("exec 2>&1\n" + command).c_str(), "r");
  if (pipe == nullptr) {
    result.output = "popen failed: " + std::string(std::strerror(errno));
    return result;
  }
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int raw = ::pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return result;
}

std::string run_or_throw(const std::string& command) {
  CommandResult r = run(command);
  if (r.status != 0) {
    throw std::runtime_error("VirtualNetwork: `" + command + "` failed (status " + std::to_string(r.status) + "): " +
                             r.output);
  }
  return r.output;
}

// `ip -n NS -batch -` with `lines` on its standard input (one ip process for several commands).
void batch_or_throw(const std::string& ns, const std::vector<std::string>& lines) {
  std::string command = ip_program() + " -n " + ns + " -batch - <<'GBC_EOF'\n";
  for (const std::string& line : lines) command += line + "\n";
  command += "GBC_EOF";
  run_or_throw(command);
}

// Namespace files registered for the fatal-signal handler: fixed storage, no allocation in it.
constexpr int kMaxRegistered = 64;
char g_paths[kMaxRegistered][192];
volatile sig_atomic_t g_used[kMaxRegistered];
std::mutex g_registry_mutex;
constexpr int kFatalSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL};
struct sigaction g_previous[NSIG];

extern "C" void remove_namespaces_on_signal(int signal) {
  for (int i = 0; i < kMaxRegistered; ++i) {
    if (g_used[i] == 0) continue;
    ::umount2(g_paths[i], MNT_DETACH);
    ::unlink(g_paths[i]);
  }
  ::sigaction(signal, &g_previous[signal], nullptr);
  ::raise(signal);  // delivered once this handler returns: the previous disposition (default: die)
}

void install_signal_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction action {};
    action.sa_handler = remove_namespaces_on_signal;
    sigemptyset(&action.sa_mask);
    for (int s : kFatalSignals) ::sigaction(s, &action, &g_previous[s]);
  });
}

void register_path(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_registry_mutex);
  for (int i = 0; i < kMaxRegistered; ++i) {
    if (g_used[i] != 0) continue;
    std::snprintf(g_paths[i], sizeof g_paths[i], "%s", path.c_str());
    g_used[i] = 1;
    return;
  }
  throw std::runtime_error("VirtualNetwork: more than 64 namespaces at once");
}

void unregister_path(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_registry_mutex);
  for (int i = 0; i < kMaxRegistered; ++i) {
    if (g_used[i] != 0 && path == g_paths[i]) g_used[i] = 0;
  }
}

std::vector<pid_t> pids_in(const std::string& ns) {
  std::vector<pid_t> pids;
  const CommandResult r = run(ip_program() + " netns pids " + ns);
  std::istringstream in(r.output);
  long pid;
  while (in >> pid) {
    if (pid > 0) pids.push_back(static_cast<pid_t>(pid));
  }
  return pids;
}

// Kills what runs in `ns`, then deletes it (`ip netns del`: unmount and unlink its file).
void delete_namespace(const std::string& ns) noexcept {
  try {
    for (pid_t pid : pids_in(ns)) ::kill(pid, SIGKILL);
    const CommandResult r = run(ip_program() + " netns del " + ns);
    if (r.status != 0 && fs::exists(fs::path(kNetnsDir) / ns)) {
      std::cerr << "[virtual_network] could not delete namespace " << ns << ": " << r.output;
    }
  } catch (const std::exception& e) {
    std::cerr << "[virtual_network] deleting namespace " << ns << ": " << e.what() << "\n";
  }
}

// Whether `pid` runs: a zombie (killed, not yet reaped by its parent) does not.
bool process_runs(long pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return false;
  const std::size_t paren = text.rfind(')');  // "pid (comm) state ...": comm may hold spaces
  return paren != std::string::npos && paren + 2 < text.size() && text[paren + 2] != 'Z' && text[paren + 2] != 'X';
}

bool valid_host_name(const std::string& name) {
  if (name.empty() || name.size() > 20) return false;
  for (char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-')) return false;
  }
  return true;
}

}  // namespace

std::string VirtualNetwork::unavailable_reason() {
  if (::geteuid() != 0) {
    return "network namespaces need root (CAP_SYS_ADMIN and CAP_NET_ADMIN); this test runs as uid " +
           std::to_string(::geteuid());
  }
  if (ip_program().empty()) return "no `ip` program (package iproute2) in /usr/sbin, /sbin, /usr/bin or /bin";
  const std::string probe = std::string(kPrefix) + std::to_string(::getpid()) + "-probe";
  const std::string path = std::string(kNetnsDir) + "/" + probe;
  install_signal_handlers();
  register_path(path);
  std::string reason;
  CommandResult r = run(ip_program() + " netns add " + probe);
  if (r.status != 0) {
    reason = "`ip netns add` is not permitted here: " + r.output;
  } else {
    r = run(ip_program() + " -n " + probe + " link add gbcprobe0 type veth peer name gbcprobe1");
    if (r.status != 0) reason = "no veth links in a network namespace here: " + r.output;
    r = reason.empty() ? run(ip_program() + " -n " + probe + " link add gbcprobebr type bridge") : r;
    if (reason.empty() && r.status != 0) reason = "no bridge links in a network namespace here: " + r.output;
    delete_namespace(probe);
  }
  unregister_path(path);
  while (!reason.empty() && reason.back() == '\n') reason.pop_back();
  return reason;
}

int VirtualNetwork::remove_stale() {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(kNetnsDir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kPrefix, 0) != 0) continue;
    const std::string rest = name.substr(std::strlen(kPrefix));
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789") != dash) continue;
    const long pid = std::stol(rest.substr(0, dash));
    if (pid == ::getpid()) continue;
    // Only a run whose process is gone; a pid compared by size says nothing (pids wrap around).
    if (process_runs(pid)) continue;
    std::cerr << "[virtual_network] deleting namespace " << name << " left by process " << pid << " (no longer running)\n";
    delete_namespace(name);
    ++removed;
  }
  return removed;
}

VirtualNetwork::VirtualNetwork(const std::vector<std::string>& hosts, int subnet)
    : prefix_(std::string(kPrefix) + std::to_string(::getpid())) {
  if (subnet < 0 || subnet > 255) throw std::invalid_argument("VirtualNetwork: subnet must be in [0, 255], got " + std::to_string(subnet));
  if (hosts.empty() || hosts.size() > 60) {
    throw std::invalid_argument("VirtualNetwork: 1 to 60 hosts, got " + std::to_string(hosts.size()));
  }
  for (const std::string& h : hosts) {
    if (!valid_host_name(h) || h == "net") {
      throw std::invalid_argument("VirtualNetwork: host name '" + h + "' (letters, digits, '-', <= 20 characters, not 'net')");
    }
    if (hosts_.count(h) != 0) throw std::invalid_argument("VirtualNetwork: host '" + h + "' given twice");
    hosts_[h] = Host{};
  }
  remove_stale();
  install_signal_handlers();
  try {
    bridge_ns_ = prefix_ + "-net";
    add_namespace(bridge_ns_);
    std::vector<std::string> bridge = {"link set lo up", "link add br0 type bridge", "link set br0 up"};
    for (std::size_t i = 0; i < hosts.size(); ++i) {
      Host& host = hosts_[hosts[i]];
      host.ns = prefix_ + "-" + hosts[i];
      host.address = "10.77." + std::to_string(subnet) + "." + std::to_string(10 + i);
      add_namespace(host.ns);
      const std::string port = "p" + std::to_string(i);
      bridge.push_back("link add " + port + " type veth peer name gbc0 netns " + host.ns);
      bridge.push_back("link set " + port + " master br0 up");
    }
    batch_or_throw(bridge_ns_, bridge);
    for (const std::string& h : hosts) {
      const Host& host = hosts_[h];
      // Loopback up (a Fast DDS participant expects it), the host's address, and a route for
      // multicast so that SIMPLE discovery (SPDP on 239.255.0.1) can leave through gbc0.
      batch_or_throw(host.ns, {"link set lo up", "addr add " + host.address + "/24 dev gbc0", "link set gbc0 up",
                               "route add 224.0.0.0/4 dev gbc0"});
    }
  } catch (...) {
    remove_all();
    throw;
  }
}

VirtualNetwork::~VirtualNetwork() { remove_all(); }

void VirtualNetwork::add_namespace(const std::string& ns) {
  const std::string path = std::string(kNetnsDir) + "/" + ns;
  register_path(path);  // before it exists: a signal in between still removes it
  created_.push_back(ns);
  run_or_throw(ip_program() + " netns add " + ns);
}

void VirtualNetwork::remove_all() noexcept {
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) {
    delete_namespace(*it);
    unregister_path(std::string(kNetnsDir) + "/" + *it);
  }
  created_.clear();
}

const std::string& VirtualNetwork::namespace_of(const std::string& host) const { return hosts_.at(host).ns; }

const std::string& VirtualNetwork::address(const std::string& host) const { return hosts_.at(host).address; }

std::vector<std::string> VirtualNetwork::launcher(const std::string& host) const {
  return {ip_program(), "netns", "exec", namespace_of(host)};
}

void VirtualNetwork::unplug(const std::string& host) {
  run_or_throw(ip_program() + " -n " + namespace_of(host) + " link set gbc0 down");
}

std::vector<pid_t> VirtualNetwork::pids(const std::string& host) const { return pids_in(namespace_of(host)); }

int VirtualNetwork::signal_all(const std::string& host, int signal) {
  int count = 0;
  for (pid_t pid : pids(host)) {
    if (::kill(pid, signal) == 0) ++count;
  }
  return count;
}

bool VirtualNetwork::runs_in(pid_t pid, const std::string& host) const {
  struct stat process {}, ns {};
  if (::stat(("/proc/" + std::to_string(pid) + "/ns/net").c_str(), &process) != 0) return false;
  if (::stat((std::string(kNetnsDir) + "/" + namespace_of(host)).c_str(), &ns) != 0) return false;
  return process.st_ino == ns.st_ino && process.st_dev == ns.st_dev;
}

VirtualNetwork::Entered VirtualNetwork::enter(const std::string& host) const {
  const std::string path = std::string(kNetnsDir) + "/" + namespace_of(host);
  const int previous = ::open("/proc/thread-self/ns/net", O_RDONLY | O_CLOEXEC);
  if (previous < 0) throw std::runtime_error("VirtualNetwork: cannot open /proc/thread-self/ns/net: " + std::string(std::strerror(errno)));
  const int target = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (target < 0 || ::setns(target, CLONE_NEWNET) != 0) {
    const std::string why = std::strerror(errno);
    if (target >= 0) ::close(target);
    ::close(previous);
    throw std::runtime_error("VirtualNetwork: cannot enter namespace " + path + ": " + why);
  }
  ::close(target);
  return Entered(previous);
}

VirtualNetwork::Entered::Entered(Entered&& other) noexcept : previous_fd_(other.previous_fd_) { other.previous_fd_ = -1; }

VirtualNetwork::Entered::~Entered() {
  if (previous_fd_ < 0) return;
  if (::setns(previous_fd_, CLONE_NEWNET) != 0) {
    std::cerr << "[virtual_network] cannot return to the original network namespace: " << std::strerror(errno) << "\n";
  }
  ::close(previous_fd_);
}

}  // namespace gbc_test
