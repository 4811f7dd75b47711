// Errors that decide a program's exit code (docs/interfaces.md): UsageError is bad input (a flag,
// a value, a file) and exits 2 with one line naming what was wrong; anything else exits 1.
#pragma once

#include <stdexcept>
#include <string>

namespace rl {

// Bad input from the user: a flag, a value or a file. The message is one line that names the
// offending input and says what is allowed. main() turns it into exit code 2.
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
