// The flags that choose a tabular MDP (--task, --slippery, --mdp-file), shared by chapters 01-02,
// and text pictures of a grid MDP's values and policy for their terminal output.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "io/cli.hpp"
#include "tabular/mdp.hpp"

namespace rl {

// The task's settings. Each one's doc is its --help text, in add_to (task_options.cpp).
struct TabularTaskOptions {
  std::string task = "FrozenLake4x4";
  bool slippery = true;
  std::string mdp_file;

  void add_to(Cli& cli);
  Mdp make() const;           // UsageError for a malformed --mdp-file
  std::string label() const;  // the task part of the run folder name
};

// Arrows on the grid for a policy (terminal cells show their letter); "" if the MDP has no grid.
std::string render_policy(const Mdp& mdp, const std::vector<int>& policy);
// Values on the grid, or one line per state if the MDP has no grid.
std::string render_values(const Mdp& mdp, const Eigen::VectorXd& v);

}  // namespace rl
