// Reading exercise regions out of solutions/ files, and writing their exercises/ twins.
// A region is
//     // EXERCISE 1.2 BEGIN: title
//     ... solution code; lines "// HINT: ..." are hints, shown only when the learner asks ...
//     // EXERCISE 1.2 END
// and becomes, in exercises/:
//     // EXERCISE 1.2: title
//     // TODO: write this part (see exercises/01_value_iteration/README.md); delete the line below.
//     rl::exercise_not_implemented("1.2", "01_value_iteration");
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rl::exercises {

struct Exercise {
  std::string id;           // "1.2"
  std::string title;        // text after "BEGIN:"
  std::string chapter_dir;  // "01_value_iteration"
  std::string file;         // path relative to the project root, "solutions/01_value_iteration/x.cpp"
  int line = 0;             // line of the BEGIN marker (1-based)
  std::vector<std::string> hints;
  int solution_lines = 0;   // lines of code in the solution (not blank, not comments): what the learner writes
};

struct Generated {
  std::map<std::filesystem::path, std::string> files;  // exercises/ path (relative) -> content
  std::vector<Exercise> exercises;                      // in order of chapter, then id
};

// Reads every file under <root>/solutions and generates the exercises/ tree: each region replaced
// by its stub, other files copied verbatim, and a README.md per chapter folder listing its
// exercises. Throws std::runtime_error for malformed markers (unmatched, nested, duplicate ids,
// an id whose chapter number does not match its folder).
Generated generate(const std::filesystem::path& root);

// Numeric order of ids: "1.2" < "1.10".
bool id_less(const std::string& a, const std::string& b);

}  // namespace rl::exercises
