// collect: an experiment's tables and results.json from its runs' own files (evaluations.csv,
// episodes.csv, summary.json), into ROOT/<experiment>/<scale>/results/. Works on a partial sweep
// and says which runs are missing. No wall times, host names or absolute paths go into the
// outputs, so two collections of the same runs are byte-identical.
//
//   per configuration, task and seed           per configuration and task (over seeds)
//   final: the last evaluation's mean          mean final, 95% bootstrap interval
//     (online and target actor)                Table 1: max per-seed std (ddof 0) beside the paper's
//   best online evaluation                     drops: evaluations below the task's threshold
//   std of the last 100 training episodes        after first reaching it (online, target)
//   drops (online, target)                     P(C-TD3's target > TD3's online), per task and overall
#pragma once

#include <filesystem>
#include <string>

#include "10_experiments/experiment.hpp"

namespace ch10 {

// Returns 0 (a partial collection is still 0; the missing runs are listed).
int collect(const Experiment& e, const std::string& scale, const std::filesystem::path& root);

}  // namespace ch10
