// Chapter 04 exercise tests (4.1 TD target, 4.2 linear schedule, 4.3 sum-tree update, 4.4 sum-tree
// search). Built against solutions/ (test_ch04) and the learner's exercises/ (test_ch04_mine).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "04_dqn/dqn.hpp"
#include "nn/params.hpp"
#include "rl/sum_tree.hpp"

using ch04::Matrix;

TEST_SUITE("ch04") {
  TEST_CASE("4.1 TD target on a hand-made batch: terminal mask, bootstrapping through truncation") {
    // Three transitions, two actions, gamma 0.9. Column 0 ends in a true termination (no
    // bootstrap); column 1 is an ordinary step; column 2 ended by the time limit (terminated = 0,
    // so it bootstraps: the truncated flag must not enter the target).
    Matrix rewards(1, 3), terminated(1, 3), truncated(1, 3), next_q(2, 3), y;
    rewards << 1, 1, 1;
    terminated << 1, 0, 0;
    truncated << 0, 0, 1;
    next_q << 5, 2, 7,  //
        3, 4, 1;
    ch04::td_target(rewards, terminated, truncated, next_q, nullptr, 0.9, y);
    REQUIRE(y.cols() == 3);
    CHECK_MESSAGE(y(0, 0) == doctest::Approx(1.0), "a true termination does not bootstrap: 1 + 0.9 * 0");
    CHECK_MESSAGE(y(0, 1) == doctest::Approx(1 + 0.9 * 4), "an ordinary step: 1 + 0.9 * max(2, 4) = 4.6");
    CHECK_MESSAGE(y(0, 2) == doctest::Approx(1 + 0.9 * 7),
                  "a time-limit end (truncated, not terminated) bootstraps like any step: 1 + 0.9 * max(7, 1) = 7.3; "
                  "only `terminated` may stop the bootstrap");
  }

  TEST_CASE("4.1 Double DQN: the online network picks the action, the target network values it") {
    Matrix rewards(1, 2), terminated(1, 2), truncated = Matrix::Zero(1, 2), next_q_target(2, 2), next_q_online(2, 2), y;
    rewards << 0, 0;
    terminated << 0, 0;
    next_q_target << 5, 2,  //
        3, 4;
    next_q_online << 0, 9,  // column 0 picks action 1 (0 < 1), column 1 picks action 0
        1, 8;
    ch04::td_target(rewards, terminated, truncated, next_q_target, &next_q_online, 0.5, y);
    CHECK(y(0, 0) == doctest::Approx(0.5 * 3));  // Q_target(s', 1) = 3, not the max 5
    CHECK(y(0, 1) == doctest::Approx(0.5 * 2));  // Q_target(s', 0) = 2, not the max 4
  }

  TEST_CASE("4.2 linear schedule: start, middle, end, and after the end") {
    CHECK(ch04::linear_schedule(1.0, 0.05, 1000, 0) == doctest::Approx(1.0));
    CHECK(ch04::linear_schedule(1.0, 0.05, 1000, 500) == doctest::Approx(0.525));
    CHECK(ch04::linear_schedule(1.0, 0.05, 1000, 1000) == doctest::Approx(0.05));
    CHECK(ch04::linear_schedule(1.0, 0.05, 1000, 5000) == doctest::Approx(0.05));
    CHECK(ch04::linear_schedule(0.4, 1.0, 0, 3) == doctest::Approx(1.0));  // no duration: at the end at once
  }

  TEST_CASE("4.3 sum-tree update keeps every inner node equal to the sum of its children") {
    rl::SumTree tree(5);  // 8 leaves inside, 5 used
    const std::vector<double> p = {3, 1, 4, 1, 5};
    for (std::int64_t i = 0; i < 5; ++i) tree.update(i, p[i]);
    CHECK(tree.total() == doctest::Approx(14));
    tree.update(2, 0.5);  // change one leaf
    CHECK(tree.total() == doctest::Approx(10.5));
    const auto& n = tree.nodes();
    for (std::size_t k = 0; 2 * k + 2 < n.size(); ++k) CHECK(n[k] == doctest::Approx(n[2 * k + 1] + n[2 * k + 2]));
    CHECK(tree.priority(2) == 0.5);
    CHECK(tree.priority(4) == 5);
  }

  TEST_CASE("4.4 sum-tree search returns the leaf whose cumulative range holds u") {
    rl::SumTree tree(4);
    const std::vector<double> p = {1, 2, 0, 3};  // cumulative ranges [0,1) [1,3) [3,3) [3,6)
    for (std::int64_t i = 0; i < 4; ++i) tree.update(i, p[i]);
    CHECK(tree.find(0.0) == 0);
    CHECK(tree.find(0.99) == 0);
    CHECK(tree.find(1.0) == 1);
    CHECK(tree.find(2.5) == 1);
    CHECK(tree.find(3.0) == 3);  // leaf 2 has priority 0: never found
    CHECK(tree.find(5.99) == 3);
  }

  TEST_CASE("4.4 sampling through the sum tree is proportional to priority") {
    rl::SumTree tree(6);
    const std::vector<double> p = {1, 0, 2, 3, 0.5, 3.5};  // total 10
    for (std::int64_t i = 0; i < 6; ++i) tree.update(i, p[i]);
    rl::Rng rng(2);
    std::vector<int> counts(6, 0);
    const int draws = 100000;
    for (int t = 0; t < draws; ++t) ++counts[tree.find(rng.uniform() * tree.total())];
    for (std::size_t i = 0; i < 6; ++i) {
      const double expected = draws * p[i] / 10.0;
      CAPTURE(i);
      CHECK(std::abs(counts[i] - expected) <= 5 * std::sqrt(expected + 1));  // 5 standard errors
    }
    CHECK(counts[1] == 0);
  }

  TEST_CASE("4.1 the target network changes exactly every target_network_frequency gradient steps") {
    rl::Rng rng(3);
    ch04::DqnConfig config;
    config.target_network_frequency = 5;
    ch04::Dqn agent(4, 2, config, rng);
    rl::ReplayBuffer buffer(4, 1, 100);
    for (int i = 0; i < 50; ++i) {
      const std::vector<float> o = {0.1f * float(i), 0, 0, 0}, a = {float(i % 2)};
      buffer.add(o, a, 1.0f, o, i % 7 == 0, false);
    }
    rl::Batch batch;
    Matrix td;
    rl::nn::Vector previous = agent.q_target().parameters();
    for (int step = 1; step <= 20; ++step) {
      buffer.sample(16, rng, batch);
      agent.train(batch, nullptr, td);
      const bool changed = agent.q_target().parameters() != previous;
      CAPTURE(step);
      CHECK(changed == (step % 5 == 0));
      if (step % 5 == 0) CHECK(agent.q_target().parameters() == agent.q().parameters());
      previous = agent.q_target().parameters();
    }
  }
}
