// check: the learner's exercise checker.
//   check                  list every exercise: passing, failing or not started
//   check 1.2              build and run the tests of exercise 1.2 against your exercises/ code
//   check 01               ... of every exercise of chapter 01
//   check hint 1.2         the next hint of exercise 1.2, one per call (from the idea to near-code)
//   check hint 1.2 --all   every hint of exercise 1.2
// Maintainers: `check --solutions` runs the same tests against solutions/ (all must pass);
// `check --shipped` verifies that, as shipped, every exercise has at least one failing test.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <regex>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "exercises/markers.hpp"
#include "io/cli.hpp"
#include "io/process.hpp"

namespace {
namespace fs = std::filesystem;
using rl::exercises::Exercise;

using Output = rl::CommandOutput;
using rl::run_command;
const auto& quote = rl::shell_quote;

struct Checker {
  fs::path build_dir;
  bool solutions = false;  // test solutions/ instead of the learner's exercises/
  bool build = true;

  std::string test_binary(const Exercise& e) const {
    return "test_ch" + e.chapter_dir.substr(0, 2) + (solutions ? "" : "_mine");
  }

  // The chapter's program: ch01_value_iteration(_mine).
  std::string chapter_binary(const std::string& chapter_dir) const {
    return "ch" + chapter_dir + (solutions ? "" : "_mine");
  }

  // Builds one chapter's test binary and program. Returns the compiler's output if the code does
  // not compile, and "" if it does.
  std::string build_chapter(const std::string& chapter_dir, const Exercise& any) const {
    if (!build) return "";
    const Output out = run_command("cmake --build " + quote(build_dir.string()) + " --target " + test_binary(any) +
                                   " --target " + chapter_binary(chapter_dir));
    return out.status == 0 ? "" : out.text;
  }

  std::string filter(const Exercise& e) const { return quote("--test-case=" + e.id + " *"); }

  int count_tests(const Exercise& e) const {
    const Output out = run_command((build_dir / "bin" / test_binary(e)).string() + " --list-test-cases " + filter(e));
    std::smatch m;
    static const std::regex count_re(R"(passing the current filters: (\d+))");
    if (!std::regex_search(out.text, m, count_re))
      throw std::runtime_error("cannot list the tests of " + e.id + ":\n" + out.text);
    return std::stoi(m[1].str());
  }

  struct Result {
    std::string state;  // passing, failing, not started, no tests
    std::string output;
  };

  Result run(const Exercise& e) const {
    if (count_tests(e) == 0) return {"no tests", ""};
    const Output out = run_command((build_dir / "bin" / test_binary(e)).string() + " --no-version " + filter(e));
    if (out.status == 0) return {"passing", out.text};
    if (out.text.find("exercise " + e.id + " is not implemented yet") != std::string::npos)
      return {"not started", out.text};
    std::smatch m;
    static const std::regex stub_re(R"(exercise (\d+\.\d+) is not implemented yet)");
    if (std::regex_search(out.text, m, stub_re)) return {"failing (needs exercise " + m[1].str() + " first)", out.text};
    return {"failing", out.text};
  }
};

// doctest's report without its banner and summary lines.
std::string failures_only(const std::string& text) {
  std::string kept;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("[doctest]", 0) == 0 || line.find_first_not_of("=") == std::string::npos) continue;
    kept += "  " + line + "\n";
  }
  return kept;
}

}  // namespace

int main(int argc, char** argv) {
  return rl::run_main("check", [&] {
    rl::Cli cli("check", "Check your exercises: list them, run one exercise's or one chapter's tests, show hints");
    std::vector<std::string> args;
    Checker checker;
    checker.build_dir = RL_BINARY_DIR;
    fs::path root = RL_SOURCE_DIR;
    bool shipped = false, no_build = false, all_hints = false;
    cli.app().add_option("what", args, "nothing (list), an exercise id (1.2), a chapter (01), or: hint <id>");
    cli.app().add_option("--build-dir", checker.build_dir, "the build folder")->capture_default_str();
    cli.app().add_option("--root", root, "project root")->check(CLI::ExistingDirectory)->capture_default_str();
    cli.app().add_flag("--solutions", checker.solutions, "run the tests against solutions/ (maintainers)");
    cli.app().add_flag("--shipped", shipped,
                       "verify every exercise fails as shipped (maintainers; with --solutions: passes)");
    cli.app().add_flag("--no-build", no_build, "do not rebuild before testing");
    cli.app().add_flag("--all", all_hints, "with hint: show every hint at once");
    cli.parse(argc, argv);
    checker.build = !no_build;

    const auto all = rl::exercises::generate(root).exercises;
    if (args.size() == 2 && args[0] == "hint") {
      for (const auto& e : all) {
        if (e.id != args[1]) continue;
        fmt::print("Exercise {}: {}\n", e.id, e.title);
        if (e.hints.empty()) {
          fmt::print("  (no hints for this one; the chapter README explains the equation)\n");
          return 0;
        }
        // How many hints were shown so far, per exercise: one line "ID COUNT" each, in the build folder.
        const fs::path state = fs::path(checker.build_dir) / "check_hints.txt";
        std::map<std::string, std::size_t> shown;
        if (fs::exists(state)) {
          std::istringstream in(rl::read_file(state));
          std::string id;
          std::size_t n = 0;
          while (in >> id >> n) shown[id] = n;
        }
        const std::size_t n = all_hints ? e.hints.size() : std::min(shown[e.id] + 1, e.hints.size());
        for (std::size_t k = 0; k < n; ++k) fmt::print("  hint {} of {}: {}\n", k + 1, e.hints.size(), e.hints[k]);
        shown[e.id] = std::max(shown[e.id], n);
        std::string text;
        for (const auto& [id, count] : shown) text.append(fmt::format("{} {}\n", id, count));
        fs::create_directories(state.parent_path());
        rl::write_file_atomic(state, text);
        if (n < e.hints.size())
          fmt::print("  (check hint {} again for the next one; --all for all {})\n", e.id, e.hints.size());
        else if (!all_hints)
          fmt::print("  (that was the last hint)\n");
        return 0;
      }
      throw rl::UsageError("hint: no exercise '" + args[1] + "'; run check to list them");
    }
    if (args.size() > 1) throw rl::UsageError("expected one of: nothing, an exercise id, a chapter, or 'hint <id>'");

    std::vector<Exercise> chosen;
    const std::string what = args.empty() ? "" : args[0];
    for (const auto& e : all) {
      if (what.empty() || e.id == what || e.chapter_dir == what || e.chapter_dir.substr(0, 2) == what ||
          (what.size() == 1 && e.chapter_dir.substr(0, 2) == "0" + what)) {
        // Only the chapters this build has (the light build, RL_LIGHT: 01-04).
        if (std::stoi(e.chapter_dir.substr(0, 2)) <= RL_LAST_CHAPTER) chosen.push_back(e);
        else if (!what.empty())
          throw rl::UsageError(
              fmt::format("'{}' is in chapter {}, which this build leaves out (it has chapters 01-{:02}; "
                          "the full set-up of README.md builds them all)",
                          what, e.chapter_dir, RL_LAST_CHAPTER));
      }
    }
    if (chosen.empty())
      throw rl::UsageError("'" + what + "' is not an exercise id or a chapter; run check to list them");
    // Build chapter by chapter, so that a compile error in one chapter hides nothing of the others.
    std::map<std::string, std::string> compile_errors;  // chapter -> the compiler's output
    for (const auto& e : chosen)
      if (!compile_errors.count(e.chapter_dir)) compile_errors[e.chapter_dir] = checker.build_chapter(e.chapter_dir, e);

    const bool verbose = !what.empty() && !shipped;
    int bad = 0;
    std::set<std::string> shown_errors;
    auto print_row = [](const rl::exercises::Exercise& e, const std::string& state) {
      fmt::print("{:<5} {:<28} {:>3} {:<5}  {}\n", e.id, state, e.solution_lines,
                 e.solution_lines == 1 ? "line" : "lines", e.title);
    };
    for (const auto& e : chosen) {
      const std::string& errors = compile_errors[e.chapter_dir];
      if (!errors.empty()) {
        ++bad;
        print_row(e, "does not compile");
        if (verbose && shown_errors.insert(e.chapter_dir).second)
          fmt::print("{}\ncheck: chapter {} does not compile yet; the compiler's messages are above.\n", errors,
                     e.chapter_dir);
        continue;
      }
      const auto result = checker.run(e);
      print_row(e, result.state);
      if (shipped) {
        // As shipped, every exercise has tests and at least one fails; against solutions/, all pass.
        const bool ok = checker.solutions ? result.state == "passing"
                                          : result.state != "passing" && result.state != "no tests";
        if (!ok) {
          ++bad;
          fmt::print("      ^ expected {}\n{}", checker.solutions ? "passing" : "at least one failing test",
                     failures_only(result.output));
        }
      } else if (verbose && result.state != "passing") {
        ++bad;
        fmt::print("{}", failures_only(result.output));
        fmt::print("      edit {}, then run check {} again (check hint {} shows a hint)\n",
                   "exercises" + e.file.substr(e.file.find('/')), e.id, e.id);
      } else if (result.state != "passing") {
        ++bad;
      }
    }
    if (shipped) return bad == 0 ? 0 : 1;
    if (!verbose) {
      int lines = 0;
      for (const auto& e : chosen) lines += e.solution_lines;
      fmt::print("\n{} of {} exercises pass ({} lines of code in the solutions). Run check <id> for details.\n",
                 chosen.size() - static_cast<std::size_t>(bad), chosen.size(), lines);
    }
    return bad == 0 ? 0 : 1;
  });
}
