// Built-in tabular MDPs and the validation every MDP goes through.
#include "tabular/mdp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.hpp"

namespace rl {

Eigen::MatrixXd Mdp::expected_reward() const {
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(n_states, n_actions);
  for (int s = 0; s < n_states; ++s)
    for (int a = 0; a < n_actions; ++a)
      for (const Outcome& o : at(s, a)) r(s, a) += o.prob * o.reward;
  return r;
}

double Mdp::reward_min() const {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& list : outcomes)
    for (const Outcome& o : list)
      if (o.prob > 0) m = std::min(m, o.reward);
  return m;
}

double Mdp::reward_max() const {
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& list : outcomes)
    for (const Outcome& o : list)
      if (o.prob > 0) m = std::max(m, o.reward);
  return m;
}

void Mdp::validate(const std::string& where) const {
  if (n_states <= 0) throw UsageError(where + ": the number of states must be positive");
  if (n_actions <= 0) throw UsageError(where + ": the number of actions must be positive");
  if (outcomes.size() != static_cast<std::size_t>(n_states * n_actions))
    throw UsageError(where + ": internal error: outcome table has the wrong size");
  for (int s = 0; s < n_states; ++s) {
    for (int a = 0; a < n_actions; ++a) {
      const auto& list = at(s, a);
      if (list.empty()) throw UsageError(fmt::format("{}: state {} action {} has no transitions", where, s, a));
      double total = 0;
      for (const Outcome& o : list) {
        if (o.next < 0 || o.next >= n_states)
          throw UsageError(fmt::format("{}: state {} action {}: next state {} is not in 0..{}", where, s, a, o.next,
                                       n_states - 1));
        if (!(o.prob >= 0 && o.prob <= 1))
          throw UsageError(fmt::format("{}: state {} action {}: probability {} is not in [0, 1]", where, s, a, o.prob));
        if (!std::isfinite(o.reward))
          throw UsageError(fmt::format("{}: state {} action {}: reward is not finite", where, s, a));
        total += o.prob;
      }
      if (std::abs(total - 1.0) > 1e-9)
        throw UsageError(fmt::format("{}: state {} action {}: probabilities sum to {}, not 1", where, s, a, total));
    }
  }
}

const std::vector<std::string>& frozen_lake_map_4x4() {
  static const std::vector<std::string> map = {"SFFF", "FHFH", "FFFH", "HFFG"};
  return map;
}

const std::vector<std::string>& frozen_lake_map_8x8() {
  static const std::vector<std::string> map = {"SFFFFFFF", "FFFFFFFF", "FFFHFFFF", "FFFFFHFF",
                                               "FFFHFFFF", "FHHFFFHF", "FHFFHFHF", "FFFHFFFG"};
  return map;
}

namespace {

// Moves on a grid; off-grid moves stay in place. Actions 0 LEFT, 1 DOWN, 2 RIGHT, 3 UP (gym's order).
int grid_move(int row, int col, int action, int rows, int cols) {
  switch (action) {
    case 0: col = std::max(col - 1, 0); break;
    case 1: row = std::min(row + 1, rows - 1); break;
    case 2: col = std::min(col + 1, cols - 1); break;
    default: row = std::max(row - 1, 0); break;
  }
  return row * cols + col;
}

Mdp empty_grid_mdp(std::string name, const std::vector<std::string>& map) {
  Mdp m;
  m.name = std::move(name);
  m.grid = map;
  m.n_states = static_cast<int>(map.size() * map[0].size());
  m.n_actions = 4;
  m.action_names = {"left", "down", "right", "up"};
  m.outcomes.resize(m.n_states * m.n_actions);
  m.terminal.assign(m.n_states, false);
  return m;
}

}  // namespace

Mdp frozen_lake(const std::vector<std::string>& map, bool slippery) {
  const int rows = static_cast<int>(map.size());
  const int cols = static_cast<int>(map.at(0).size());
  Mdp m = empty_grid_mdp(fmt::format("FrozenLake{}x{}{}", rows, cols, slippery ? "" : "-deterministic"), map);
  for (int s = 0; s < m.n_states; ++s) {
    const int row = s / cols, col = s % cols;
    const char letter = map[row][col];
    const bool absorbing = letter == 'H' || letter == 'G';
    m.terminal[s] = absorbing;
    for (int a = 0; a < 4; ++a) {
      auto& list = m.outcomes[s * 4 + a];
      if (absorbing) {
        list.push_back({s, 1.0, 0.0});
        continue;
      }
      // gym: directions (a-1)%4, a, (a+1)%4 with probability 1/3 each; outcomes that land in the
      // same cell are merged, so P(s'|s,a) has one entry per distinct s'.
      const int first = slippery ? -1 : 0, last = slippery ? 1 : 0;
      const double p = slippery ? 1.0 / 3.0 : 1.0;
      for (int d = first; d <= last; ++d) {
        const int next = grid_move(row, col, (a + d + 4) % 4, rows, cols);
        const char next_letter = map[next / cols][next % cols];
        const double reward = next_letter == 'G' ? 1.0 : 0.0;
        auto same = std::find_if(list.begin(), list.end(), [&](const Outcome& o) { return o.next == next; });
        if (same != list.end()) same->prob += p;
        else list.push_back({next, p, reward});
      }
    }
  }
  return m;
}

Mdp gridworld() {
  Mdp m = empty_grid_mdp("Gridworld", {"TFFF", "FFFF", "FFFF", "FFFT"});
  for (int s = 0; s < m.n_states; ++s) {
    const bool absorbing = s == 0 || s == 15;
    m.terminal[s] = absorbing;
    for (int a = 0; a < 4; ++a) {
      auto& list = m.outcomes[s * 4 + a];
      if (absorbing) list.push_back({s, 1.0, 0.0});
      else list.push_back({grid_move(s / 4, s % 4, a, 4, 4), 1.0, -1.0});
    }
  }
  return m;
}

std::vector<std::string> tabular_task_names() { return {"FrozenLake4x4", "FrozenLake8x8", "Gridworld"}; }

Mdp make_tabular_task(const std::string& name, bool slippery) {
  if (name == "FrozenLake4x4") return frozen_lake(frozen_lake_map_4x4(), slippery);
  if (name == "FrozenLake8x8") return frozen_lake(frozen_lake_map_8x8(), slippery);
  if (name == "Gridworld") return gridworld();
  throw UsageError(fmt::format("--task: '{}' is not a tabular task; allowed: {}", name,
                               fmt::join(tabular_task_names(), ", ")));
}

}  // namespace rl
