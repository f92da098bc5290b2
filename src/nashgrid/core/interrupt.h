// Clean stops on Ctrl-C and `kill`: the handlers only note the signal; long loops poll
// interrupt_signal() between steps, finish what they are doing (a training run writes its
// checkpoint), then throw Interrupted, which the command turns into exit code 128 + signal
// (130 for SIGINT, 143 for SIGTERM). A second signal of the same kind ends the process at once.
#pragma once

#include <string>

#include "nashgrid/core/error.h"

namespace nashgrid {

// Installs the SIGINT and SIGTERM handlers (idempotent).
void install_interrupt_handlers();

// The signal received since the handlers were installed, or 0.
int interrupt_signal();

// For hosts that catch signals themselves (the Python module: Python's own SIGINT handler):
// request_interrupt(sig) makes interrupt_signal() return sig, as if the handler had run, so
// the long loops that poll it stop cleanly; clear_interrupt() makes it 0 again.
void request_interrupt(int signal);
void clear_interrupt();

// Throws Interrupted(sig, "<what> interrupted (SIGINT|SIGTERM)") if a signal was received.
void throw_if_interrupted(const std::string& what);

// Thrown after a clean stop on a signal.
class Interrupted : public Error {
 public:
  Interrupted(int signal, const std::string& message) : Error(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace nashgrid
