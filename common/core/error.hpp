// Errors that decide a program's exit code (docs/interfaces.md, "Exit codes"). rl::run_main turns
// each into its code and one line on stderr.
#pragma once

#include <stdexcept>
#include <string>

namespace rl {

// The exit codes, the same for every executable. A sweep (ch10_experiments) reads them: only
// kExitStopped is worth requeueing, and kExitDiverged is a result, not a fault.
enum ExitCode : int {
  kExitFinished = 0,   // the run is complete (also --help, --dry-run, and --resume of a complete run)
  kExitInternal = 1,   // a bug or an unexpected failure: anything not below
  kExitBadInput = 2,   // a flag, a value or a file is wrong, a corrupt checkpoint included
  kExitIo = 3,         // reading or writing failed: disk full, permissions, a file vanished mid-run
  kExitDiverged = 4,   // the learning diverged (a loss became NaN or infinite): outputs kept, run complete
  kExitStopped = 5,    // SIGTERM or SIGINT: a checkpoint was written; --resume continues the run
};

// What each code means, for messages ("exit 5: stopped by a signal after its checkpoint").
inline const char* exit_code_meaning(int code) {
  switch (code) {
    case kExitFinished: return "finished";
    case kExitInternal: return "internal error";
    case kExitBadInput: return "bad input";
    case kExitIo: return "input/output failure";
    case kExitDiverged: return "diverged";
    case kExitStopped: return "stopped by a signal after writing a checkpoint";
    default: return code > 128 ? "killed by a signal (no checkpoint)" : "unknown exit code";
  }
}

// A read or write that failed for a reason outside the program (exit 3).
class IoError : public std::runtime_error {
 public:
  explicit IoError(const std::string& message) : std::runtime_error(message) {}
};

// The learning diverged (exit 4). Thrown after the run's outputs so far are written.
class Diverged : public std::runtime_error {
 public:
  explicit Diverged(const std::string& message) : std::runtime_error(message) {}
};

// Stopped by a signal after writing a checkpoint (exit 5).
class Stopped : public std::runtime_error {
 public:
  explicit Stopped(const std::string& message) : std::runtime_error(message) {}
};

// Bad input from the user: a flag, a value or a file (a corrupt one included). The message is one
// line that names the offending input and says what is allowed. main() turns it into exit code 2.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

// Thrown by an exercise stub (exercises/) that the learner has not filled in yet.
class ExerciseNotImplemented : public std::logic_error {
 public:
  explicit ExerciseNotImplemented(const std::string& message) : std::logic_error(message) {}
};

// The call that the exercise generator puts where a solution region was. [[noreturn]] lets the
// stub compile in a function that must return a value.
[[noreturn]] inline void exercise_not_implemented(const char* id, const char* chapter_dir) {
  throw ExerciseNotImplemented(std::string("exercise ") + id +
                               " is not implemented yet: see exercises/" + chapter_dir + "/README.md");
}

}  // namespace rl
