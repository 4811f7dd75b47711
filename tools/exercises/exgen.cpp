// exgen: writes exercises/ from solutions/ (or, with --check, verifies that exercises/ is what it
// would write). Maintainers run it after changing a solution; CI runs --check.
//   exgen [--root DIR] [--check]
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "exercises/markers.hpp"
#include "io/atomic_file.hpp"
#include "io/cli.hpp"

namespace {

// README.md's chapter table: the last cell of each chapter's row is its exercises and their size,
// "3 (8.1-8.3), 31 lines", as the solutions have them. Returns the text with those cells rewritten.
std::string with_exercise_counts(const std::string& readme, const rl::exercises::Generated& generated) {
  std::map<std::string, std::vector<const rl::exercises::Exercise*>> by_chapter;  // "08" -> its exercises
  for (const auto& e : generated.exercises) by_chapter[e.chapter_dir.substr(0, 2)].push_back(&e);
  std::istringstream in(readme);
  std::string out, line;
  while (std::getline(in, line)) {
    const auto last = line.rfind(" | ");
    if (line.size() > 6 && line.rfind("| ", 0) == 0 && line[4] == ' ' && line[5] == '|' && last != std::string::npos &&
        line.back() == '|' && by_chapter.count(line.substr(2, 2))) {
      const auto& list = by_chapter[line.substr(2, 2)];
      int lines = 0;
      for (const auto* e : list) lines += e->solution_lines;
      const std::string range = list.size() == 1 ? list.front()->id : list.front()->id + "-" + list.back()->id;
      line = line.substr(0, last) + fmt::format(" | {} ({}), {} lines |", list.size(), range, lines);
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  return rl::run_main("exgen", [&] {
    rl::Cli cli("exgen", "Generate exercises/ from the exercise regions in solutions/");
    fs::path root = RL_SOURCE_DIR;
    bool check = false;
    cli.app().add_option("--root", root, "project root")->check(CLI::ExistingDirectory)->capture_default_str();
    cli.app().add_flag("--check", check, "change nothing; exit 1 if exercises/ differs from what would be generated");
    cli.parse(argc, argv);

    const auto generated = rl::exercises::generate(root);
    // Files exgen owns: everything in each generated chapter folder.
    std::set<fs::path> expected;
    for (const auto& [rel, content] : generated.files) expected.insert(rel);
    int differences = 0;
    for (const auto& [rel, content] : generated.files) {
      const fs::path path = root / rel;
      std::string current;
      bool exists = fs::exists(path);
      if (exists) current = rl::read_file(path);
      if (exists && current == content) continue;
      ++differences;
      if (check) {
        std::cerr << "exgen: " << rel.string() << (exists ? " differs from" : " is missing from")
                  << " what solutions/ generates\n";
      } else {
        fs::create_directories(path.parent_path());
        rl::write_file_atomic(path, content);
        std::cout << "exgen: wrote " << rel.string() << "\n";
      }
    }
    // README.md's chapter table says how many exercises each chapter has, and their size.
    const fs::path readme = root / "README.md";
    if (fs::exists(readme)) {
      const std::string current = rl::read_file(readme), updated = with_exercise_counts(current, generated);
      if (current != updated) {
        ++differences;
        if (check) {
          std::cerr << "exgen: README.md's chapter table does not give the exercise counts of solutions/\n";
        } else {
          rl::write_file_atomic(readme, updated);
          std::cout << "exgen: wrote the exercise counts into README.md's chapter table\n";
        }
      }
    }
    // Stale files: in a generated chapter folder but not generated.
    std::set<fs::path> folders;
    for (const auto& rel : expected) folders.insert(rel.parent_path());
    for (const auto& folder : folders) {
      if (!fs::is_directory(root / folder)) continue;  // reported above as missing files
      for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
        if (!entry.is_regular_file()) continue;
        const fs::path rel = fs::relative(entry.path(), root);
        if (expected.count(rel) == 0) {
          ++differences;
          std::cerr << "exgen: " << rel.string() << " has no counterpart in solutions/"
                    << (check ? "" : " (left alone; delete it if it is stale)") << "\n";
        }
      }
    }
    if (check) {
      if (differences > 0) {
        std::cerr << "exgen: exercises/ is out of date; run build/release/bin/exgen and commit the result\n";
        return 1;
      }
      std::cout << "exgen: exercises/ is up to date (" << generated.exercises.size() << " exercises)\n";
    } else if (differences == 0) {
      std::cout << "exgen: exercises/ was already up to date\n";
    }
    return 0;
  });
}
