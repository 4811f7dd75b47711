// StopSignals: the handler only records the signal; the loop acts on it at its next step.
#include "io/stop_signal.hpp"

namespace rl {
namespace {

volatile std::sig_atomic_t g_signal = 0;  // the only thing a signal handler may safely touch

extern "C" void record_signal(int sig) { g_signal = sig; }

}  // namespace

StopSignals::StopSignals() {
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write interrupted by the signal goes on; the loop stops after it
  sigaction(SIGTERM, &action, &old_term_);
  sigaction(SIGINT, &action, &old_int_);
}

StopSignals::~StopSignals() {
  sigaction(SIGTERM, &old_term_, nullptr);
  sigaction(SIGINT, &old_int_, nullptr);
}

bool StopSignals::requested() const { return g_signal != 0; }

int StopSignals::signal() const { return g_signal; }

std::string StopSignals::name() const {
  switch (g_signal) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    default: return g_signal ? "signal " + std::to_string(g_signal) : "";
  }
}

}  // namespace rl
