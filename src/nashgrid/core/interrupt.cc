#include "nashgrid/core/interrupt.h"

#include <signal.h>

#include <atomic>
#include <csignal>

namespace nashgrid {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  if (g_signal == sig) {
    // The second Ctrl-C: the user does not want to wait for the clean stop.
    ::signal(sig, SIG_DFL);
    ::raise(sig);
    return;
  }
  g_signal = sig;
}

}  // namespace

void install_interrupt_handlers() {
  static std::atomic<bool> done{false};
  if (done.exchange(true)) return;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

int interrupt_signal() { return static_cast<int>(g_signal); }

void request_interrupt(int signal) { g_signal = signal; }

void clear_interrupt() { g_signal = 0; }

void throw_if_interrupted(const std::string& what) {
  if (const int sig = interrupt_signal())
    throw Interrupted(sig, what + " stopped by " +
                               (sig == SIGINT    ? std::string("SIGINT")
                                : sig == SIGTERM ? std::string("SIGTERM")
                                                 : "signal " + std::to_string(sig)));
}

}  // namespace nashgrid
