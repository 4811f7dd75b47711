// Atomic files, CSV tables, files of numbers, checkpoint manifests, run folders.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint_folder.hpp"
#include "io/csv.hpp"
#include "io/number_rows.hpp"
#include "io/run_folder.hpp"

namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  auto dir = fs::temp_directory_path() / ("rl_test_io_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}
}  // namespace

TEST_SUITE("common") {
  TEST_CASE("atomic file: replaces the content and leaves no temporary file") {
    const auto dir = fresh_dir("atomic");
    fs::create_directories(dir);
    rl::write_file_atomic(dir / "a.txt", "first");
    rl::write_file_atomic(dir / "a.txt", "second");
    CHECK(rl::read_file(dir / "a.txt") == "second");
    int files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
    CHECK(files == 1);
    CHECK_THROWS_AS(rl::write_file_atomic(dir / "missing" / "a.txt", "x"), std::runtime_error);
    CHECK_THROWS_AS(rl::read_file(dir / "nope.txt"), rl::UsageError);
    fs::remove_all(dir);
  }

  TEST_CASE("csv: header, rows, shortest round-trip doubles, width checked") {
    rl::CsvTable t({"step", "return"});
    t.row(1, 0.1);
    t.row(2, 1.0 / 3.0);
    CHECK(t.str() == "step,return\n1,0.1\n2,0.3333333333333333\n");
    CHECK_THROWS(t.row(1));
  }

  TEST_CASE("run folder: created with config files, refused when it holds a run, reopened with --resume") {
    const auto dir = fresh_dir("run");
    double gamma = 0.9;
    rl::Cli cli("prog", "test");
    cli.setting("--gamma", gamma, "discount");
    rl::RunOptions& run = cli.run_options();
    const char* argv[] = {"prog", "--out", dir.c_str()};
    cli.parse(3, argv);
    {
      const auto folder = rl::RunFolder::open(cli, run, "unused");
      CHECK(folder.path() == dir);
      CHECK(rl::read_file(dir / "config.toml") == "gamma = 0.9\nseed = 1\n");
      const auto json = nlohmann::json::parse(rl::read_file(dir / "config.json"));
      CHECK(json["settings"]["gamma"] == 0.9);
      CHECK(json["build"].contains("git_revision"));
      CHECK(json["build"]["eigen"] == "3.4.0");
      CHECK(json["machine"].contains("cpu_model"));
      CHECK(json["threads"] == 1);
    }
    std::string message;
    try {
      rl::RunFolder::open(cli, run, "unused");
    } catch (const rl::UsageError& e) {
      message = e.what();
    }
    CHECK(message.find("already holds a run") != std::string::npos);
    run.resume = true;
    CHECK(rl::RunFolder::open(cli, run, "unused").resumed());
    fs::remove_all(dir);
  }
  TEST_CASE("number rows: commas, spaces and CR allowed, blank lines skipped, one line per problem") {
    const auto rows = rl::parse_number_rows("1, 2.5\r\n\n  \t\n-3e2,\t4 \n", "a.csv", 2, "actions", "two");
    REQUIRE(rows.size() == 2);
    CHECK(rows[1] == std::vector<double>{-300.0, 4.0});
    auto message = [](const std::string& text, std::size_t per_row) {
      try {
        rl::parse_number_rows(text, "a.csv", per_row, "returns", "one return per line");
      } catch (const rl::UsageError& e) {
        return std::string(e.what());
      }
      return std::string("accepted");
    };
    CHECK(message("1\n2,3\n", 1) == "a.csv:2: 2 values, expected 1 (one return per line)");
    CHECK(message("1\nabc\n", 1) == "a.csv:2: 'abc' is not a finite number");
    CHECK(message("1,\n", 2) == "a.csv:1: '' is not a finite number");
    CHECK(message("nan\n", 1) == "a.csv:1: 'nan' is not a finite number");
    CHECK(message("1e999\n", 1) == "a.csv:1: '1e999' is not a finite number");
    CHECK(message("1 2\n", 1) == "a.csv:1: '1 2' is not a finite number");
    CHECK(message(" \n\r\n", 1) == "a.csv: no returns in the file");
    CHECK_THROWS_WITH_AS(rl::read_number_rows("/nonexistent.txt", 1, "returns", "one"),
                         "cannot open '/nonexistent.txt'", rl::UsageError);
  }

  TEST_CASE("checkpoint manifest: only the files of its own folder, each once") {
    const auto dir = fresh_dir("manifest");
    const rl::CheckpointFolder folder(dir / "checkpoints");
    folder.write(10, [](const fs::path& d) { rl::write_file_atomic(d / "state.bin", "state"); });
    std::int64_t step = 0;
    const fs::path cp = folder.newest(step);
    REQUIRE(step == 10);
    CHECK(rl::CheckpointFolder::verify(cp) == "");
    const std::string good = rl::read_file(cp / "MANIFEST");
    const std::string state_line = good.substr(good.find('\n') + 1);  // "5 <hash> state.bin\n"
    const std::string hash = state_line.substr(2, 16);
    // A file beside the checkpoint with the same bytes: the manifest must not reach it.
    rl::write_file_atomic(dir / "checkpoints" / "outside", "state");
    auto verify_with = [&](const std::string& manifest) {
      rl::write_file_atomic(cp / "MANIFEST", manifest);
      return rl::CheckpointFolder::verify(cp);
    };
    CHECK(
        verify_with("rl-checkpoint 2\n" + state_line + "5 " + hash + " ../outside\n") ==
        "MANIFEST: '../outside' is not the name of a file in the checkpoint; allowed: up to 255 letters, digits, '.', "
        "'_', '-'");
    // A name longer than a file name can be (found by fuzz_checkpoint_manifest: the file system refused it
    // with an exception, not a message).
    CHECK(verify_with("rl-checkpoint 2\n" + state_line + "5 " + hash + " " + std::string(300, 'a') + "\n")
              .find("is not the name of a file in the checkpoint") != std::string::npos);
    CHECK(verify_with("rl-checkpoint 2\n" + state_line + state_line) == "MANIFEST: 'state.bin' is listed twice");
    CHECK(verify_with("rl-checkpoint 2\n" + state_line + "5 " + hash + " MANIFEST\n")
              .find("'MANIFEST' is not the name") != std::string::npos);
    // A line cut short, a size or checksum that is not one, a cut last line: refused by line number.
    CHECK(verify_with("rl-checkpoint 2\n" + state_line + "32 " + hash + "\n") ==
          "MANIFEST: line 3 is malformed; allowed: SIZE FNV1A64-HEX NAME");
    CHECK(verify_with("rl-checkpoint 2\n-5 " + hash + " state.bin\n") ==
          "MANIFEST: line 2 is malformed; allowed: SIZE FNV1A64-HEX NAME");
    CHECK(verify_with("rl-checkpoint 2\n5 " + hash.substr(1) + "x state.bin\n") ==
          "MANIFEST: line 2 is malformed; allowed: SIZE FNV1A64-HEX NAME");
    CHECK(verify_with(good.substr(0, good.size() - 1)) == "MANIFEST: the last line has no newline (a cut file)");
    CHECK(verify_with("rl-checkpoint 0\n" + state_line) ==
          "MANIFEST: format 0 has no manifest; this build reads 1 (none) to 2");
    CHECK(verify_with("rl-checkpoint 3\n" + state_line) ==
          "MANIFEST: format 3 is newer than this build reads (1 to 2); resume it with a newer build");
    CHECK(verify_with(good) == "");
    fs::create_directories(cp / "sub");
    CHECK(verify_with("rl-checkpoint 2\n" + state_line + "5 " + hash + " sub\n") == "sub: not a regular file");
    fs::remove_all(dir);
  }

  TEST_CASE("run folder: default path follows runs/<algo>/<task>/<preset>/seed<k>") {
    CHECK(rl::default_run_path("td3", "Hopper", "td3-current", 3) == fs::path("runs/td3/Hopper/td3-current/seed3"));
  }
}
