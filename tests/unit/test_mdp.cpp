// Tabular MDPs: FrozenLake as gym defines it, the gridworld, and the file loaders' errors.
#include <doctest/doctest.h>

#include <string>

#include "core/error.hpp"
#include "tabular/mdp.hpp"

namespace {
std::string load_error(const std::string& name) {
  try {
    rl::load_mdp(std::string(RL_TEST_DATA) + "/" + name);
  } catch (const rl::UsageError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_SUITE("common") {
  TEST_CASE("FrozenLake 4x4: sizes, slippery transitions, absorbing holes and goal") {
    const rl::Mdp m = rl::frozen_lake(rl::frozen_lake_map_4x4(), true);
    CHECK(m.n_states == 16);
    CHECK(m.n_actions == 4);
    m.validate("FrozenLake4x4");
    // From the start (0), action DOWN (1): slips LEFT (stays at 0), DOWN (to 4), RIGHT (to 1), 1/3 each.
    const auto& out = m.at(0, 1);
    REQUIRE(out.size() == 3);
    double p_stay = 0, p_down = 0, p_right = 0;
    for (const auto& o : out) (o.next == 0 ? p_stay : o.next == 4 ? p_down : p_right) += o.prob;
    CHECK(p_stay == doctest::Approx(1.0 / 3));
    CHECK(p_down == doctest::Approx(1.0 / 3));
    CHECK(p_right == doctest::Approx(1.0 / 3));
    // From the start, LEFT: left and up both hit walls and stay, down goes to 4: merged to 2/3 and 1/3.
    CHECK(m.at(0, 0).size() == 2);
    // Holes (5) and the goal (15) are absorbing with reward 0; entering the goal pays 1.
    CHECK(m.terminal[5]);
    CHECK(m.terminal[15]);
    CHECK(m.at(5, 2).size() == 1);
    CHECK(m.at(5, 2)[0].next == 5);
    CHECK(m.at(15, 0)[0].reward == 0.0);
    bool pays = false;
    for (const auto& o : m.at(14, 2)) pays = pays || (o.next == 15 && o.reward == 1.0);
    CHECK(pays);
    CHECK(m.reward_min() == 0.0);
    CHECK(m.reward_max() == 1.0);
  }

  TEST_CASE("FrozenLake deterministic and 8x8") {
    const rl::Mdp d = rl::frozen_lake(rl::frozen_lake_map_4x4(), false);
    CHECK(d.at(0, 2).size() == 1);
    CHECK(d.at(0, 2)[0].next == 1);
    const rl::Mdp big = rl::make_tabular_task("FrozenLake8x8", true);
    CHECK(big.n_states == 64);
    CHECK(big.terminal[63]);
    CHECK(big.terminal[19]);  // row 2, column 3 is a hole
    CHECK_THROWS_AS(rl::make_tabular_task("FrozenLake5x5", true), rl::UsageError);
  }

  TEST_CASE("Gridworld (Sutton and Barto 4.1): reward -1 per move, terminal corners") {
    const rl::Mdp g = rl::gridworld();
    g.validate("Gridworld");
    CHECK(g.terminal[0]);
    CHECK(g.terminal[15]);
    CHECK(g.at(1, 3)[0].next == 1);  // UP from the top row stays
    CHECK(g.at(1, 0)[0].next == 0);
    CHECK(g.reward_min() == -1.0);
  }

  TEST_CASE("MDP files: text and JSON give the same MDP") {
    const rl::Mdp t = rl::load_mdp(std::string(RL_TEST_DATA) + "/two_state.txt");
    const rl::Mdp j = rl::load_mdp(std::string(RL_TEST_DATA) + "/two_state.json");
    CHECK(t.n_states == 2);
    CHECK(j.n_actions == 2);
    CHECK(t.expected_reward() == j.expected_reward());
  }

  TEST_CASE("MDP files: malformed files are refused naming the line or the field") {
    CHECK(load_error("bad_sum.txt").find("sum to 0.9") != std::string::npos);
    CHECK(load_error("bad_columns.txt").find("bad_columns.txt:3") != std::string::npos);
    CHECK(load_error("bad_next.json").find("transitions[0].next") != std::string::npos);
    CHECK(load_error("bad_prob.json").find("transitions[0].prob") != std::string::npos);
    CHECK(load_error("missing.json").find("not a file") != std::string::npos);
    // A number beyond a double's range is a bad file, not a crash (found by tests/fuzz/fuzz_mdp_file).
    CHECK(load_error("bad_number.json").find("bad_number.json: not valid JSON (a number out of range)") !=
          std::string::npos);
  }
}
