// TabularTaskOptions and the grid pictures.
#include "tabular/task_options.hpp"

#include <filesystem>

#include <fmt/format.h>

namespace rl {

void TabularTaskOptions::add_to(Cli& cli) {
  cli.setting("--task", task, "tabular MDP")->check(one_of(tabular_task_names()));
  cli.flag_setting("--slippery", slippery,
                   "FrozenLake: a move slips to a perpendicular direction w.p. 2/3 (--no-slippery: deterministic)");
  cli.setting("--mdp-file", mdp_file, "read the MDP from this file (.json or text) instead of --task")
      ->check(CLI::Validator(
          [](std::string& path) -> std::string {
            return path.empty() || std::filesystem::is_regular_file(path) ? "" : "'" + path + "' is not a file";
          },
          "FILE"));
}

Mdp TabularTaskOptions::make() const {
  if (!mdp_file.empty()) return load_mdp(mdp_file);
  return make_tabular_task(task, slippery);
}

std::string TabularTaskOptions::label() const {
  if (!mdp_file.empty()) return std::filesystem::path(mdp_file).stem().string();
  if (task.rfind("FrozenLake", 0) == 0 && !slippery) return task + "-deterministic";
  return task;
}

std::string render_policy(const Mdp& mdp, const std::vector<int>& policy) {
  if (mdp.grid.empty() || mdp.n_actions != 4) return "";
  static const char* arrows[] = {"<", "v", ">", "^"};
  std::string text;
  const int cols = static_cast<int>(mdp.grid[0].size());
  for (std::size_t r = 0; r < mdp.grid.size(); ++r) {
    text += "  ";
    for (int c = 0; c < cols; ++c) {
      const int s = static_cast<int>(r) * cols + c;
      const char letter = mdp.grid[r][c];
      text += mdp.terminal[s] ? std::string(1, letter)
                                                        : arrows[policy[s]];
      text += ' ';
    }
    text += '\n';
  }
  return text;
}

std::string render_values(const Mdp& mdp, const Eigen::VectorXd& v) {
  std::string text;
  if (mdp.grid.empty()) {
    for (int s = 0; s < mdp.n_states; ++s) text += fmt::format("  v({}) = {:.6f}\n", s, v(s));
    return text;
  }
  const int cols = static_cast<int>(mdp.grid[0].size());
  for (std::size_t r = 0; r < mdp.grid.size(); ++r) {
    text += " ";
    for (int c = 0; c < cols; ++c) text += fmt::format(" {:8.4f}", v(static_cast<int>(r) * cols + c));
    text += '\n';
  }
  return text;
}

}  // namespace rl
