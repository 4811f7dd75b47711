// Explicit finite MDPs for chapters 01-02: FrozenLake 4x4 and 8x8 (slippery or not), the 4x4
// gridworld of Sutton and Barto (Example 4.1), and MDPs read from a JSON or text file.
// Notation (errata 8): P(s' | s, a) is the probability of moving to s' after action a in s.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rl {

struct Outcome {
  int next;       // s'
  double prob;    // P(s' | s, a)
  double reward;  // reward of this transition
};

// Largest MDPs the chapters accept: Policy Iteration's exact evaluation builds a dense S x S matrix
// (10^4 states: 800 MB), and outcome tables are indexed with int.
inline constexpr long kMaxStates = 10000;
inline constexpr long kMaxActions = 1000;

struct Mdp {
  std::string name;
  int n_states = 0;
  int n_actions = 0;
  std::vector<std::vector<Outcome>> outcomes;  // index s * n_actions + a
  std::vector<bool> terminal;                  // absorbing states (their outcomes already loop)
  std::vector<std::string> action_names;       // one per action
  std::vector<std::string> grid;               // map rows, if the MDP is a grid ("" otherwise)

  const std::vector<Outcome>& at(int s, int a) const { return outcomes[s * n_actions + a]; }
  Eigen::MatrixXd expected_reward() const;  // r(s, a) = sum_s' P(s'|s,a) reward, (S x A)
  double reward_min() const;                // over all transitions with positive probability
  double reward_max() const;
  // Throws UsageError (prefixed with `where`) unless every (s, a) has outcomes with indices in range,
  // probabilities in [0, 1] summing to 1 (within 1e-9) and finite rewards.
  void validate(const std::string& where) const;
};

// FrozenLake (gym toy_text/frozen_lake.py): S start, F frozen, H hole, G goal. Actions 0 LEFT,
// 1 DOWN, 2 RIGHT, 3 UP. Slippery: the intended direction and the two perpendicular ones, 1/3 each.
// Reward 1 on entering G; H and G are absorbing with reward 0.
Mdp frozen_lake(const std::vector<std::string>& map, bool slippery);
const std::vector<std::string>& frozen_lake_map_4x4();
const std::vector<std::string>& frozen_lake_map_8x8();

// Sutton and Barto's 4x4 gridworld: corners 0 and 15 are terminal, reward -1 on every move,
// moves off the grid leave the state unchanged. Its rewards are negative, so the paper's form of
// the Value Iteration bound (rewards in [0, r_max]) does not apply to it (errata 12).
Mdp gridworld();

// The built-in tasks by name (FrozenLake4x4, FrozenLake8x8, Gridworld); UsageError otherwise.
Mdp make_tabular_task(const std::string& name, bool slippery);
std::vector<std::string> tabular_task_names();

// Reads an MDP file: JSON if the name ends in .json, text otherwise. A malformed file gives a
// UsageError naming the file and the line (text) or the field (JSON). Formats: see common/README.md.
Mdp load_mdp(const std::filesystem::path& path);

}  // namespace rl
