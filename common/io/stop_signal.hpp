// SIGTERM and SIGINT as a request to stop at the next safe point. Slurm sends SIGTERM before it
// kills a task (time limit, preemption, `scontrol requeue`), and Ctrl-C sends SIGINT: a training
// loop that checks stop_requested() once per step can write a checkpoint and exit with
// kExitStopped (5) instead of losing everything since its last checkpoint.
//
//   rl::StopSignals stop;                 // handlers installed; the old ones come back at scope end
//   while (...) { ...; if (stop.requested()) { write_checkpoint(); throw rl::Stopped(...); } }
#pragma once

#include <csignal>
#include <string>

namespace rl {

class StopSignals {
 public:
  StopSignals();   // installs the handlers for SIGTERM and SIGINT
  ~StopSignals();  // puts back the handlers there were before
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  bool requested() const;   // a signal has arrived since construction
  int signal() const;       // which one (0: none)
  std::string name() const; // "SIGTERM", "SIGINT" or ""

 private:
  struct sigaction old_term_{}, old_int_{};
};

}  // namespace rl
