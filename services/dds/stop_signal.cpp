#include "dds/stop_signal.h"

#include <atomic>
#include <csignal>

namespace gbc::dds {

namespace {
std::atomic<bool> g_signalled{false};
void on_signal(int) { g_signalled = true; }
}  // namespace

void install_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stop_signalled() { return g_signalled; }

}  // namespace gbc::dds
