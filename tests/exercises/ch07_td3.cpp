// Chapter 07 exercise tests: 7.1 the smoothed target action, 7.2 the clipped double-Q target,
// 7.3 the delayed update schedule, by hand and inside the TD3 agent.
#include <doctest/doctest.h>

#include <cmath>

#include "07_td3/td3.hpp"
#include "nn/params.hpp"

using ch07::Matrix;

namespace {
rl::Batch random_batch(int obs, int act, int n, rl::Rng& rng) {
  rl::Batch b;
  b.obs = rl::nn::uniform_matrix(obs, n, rng, -1, 1);
  b.actions = rl::nn::uniform_matrix(act, n, rng, -1, 1);
  b.rewards = rl::nn::uniform_matrix(1, n, rng, -1, 1);
  b.next_obs = rl::nn::uniform_matrix(obs, n, rng, -1, 1);
  b.terminated = Matrix::Zero(1, n);
  b.truncated = Matrix::Zero(1, n);
  return b;
}
}  // namespace

TEST_SUITE("ch07") {
  TEST_CASE("7.1 smoothed target action: clip the noise, add, clip to the action bounds") {
    Matrix target(2, 3), noise(2, 3), out;
    target << 0.2f, 0.9f, -0.8f,  //
        0.0f, -0.5f, 0.95f;
    noise << 0.1f, 0.7f, -0.1f,  //
        -0.9f, 0.3f, 0.2f;
    ch07::smoothed_target_action(target, noise, 0.5, out);
    REQUIRE(out.rows() == 2);
    REQUIRE(out.cols() == 3);
    CHECK(out(0, 0) == doctest::Approx(0.3));   // 0.2 + 0.1
    CHECK(out(0, 1) == doctest::Approx(1.0));   // 0.9 + min(0.7, 0.5) = 1.4, clipped to 1
    CHECK(out(0, 2) == doctest::Approx(-0.9));  // -0.8 - 0.1
    CHECK(out(1, 0) == doctest::Approx(-0.5));  // 0 + max(-0.9, -0.5): the noise is clipped first
    CHECK(out(1, 1) == doctest::Approx(-0.2));  // -0.5 + 0.3
    CHECK(out(1, 2) == doctest::Approx(1.0));   // 0.95 + 0.2 = 1.15, clipped
  }

  TEST_CASE("7.2 clipped double-Q target: the smaller critic, the terminal mask") {
    Matrix r(1, 4), term(1, 4), q1(1, 4), q2(1, 4), y;
    r << 1, 1, 0, -1;
    term << 0, 0, 1, 0;
    q1 << 5, 2, 100, -3;
    q2 << 3, 4, 50, -7;
    ch07::clipped_double_q_target(r, term, q1, q2, 0.5, y);
    REQUIRE(y.cols() == 4);
    CHECK(y(0, 0) == doctest::Approx(1 + 0.5 * 3));    // min(5, 3)
    CHECK(y(0, 1) == doctest::Approx(1 + 0.5 * 2));    // min(2, 4)
    CHECK(y(0, 2) == doctest::Approx(0.0));            // terminated: no bootstrap
    CHECK(y(0, 3) == doctest::Approx(-1 + 0.5 * -7));  // min(-3, -7): the pessimistic one
  }

  TEST_CASE("7.3 delayed updates: every d-th critic step") {
    CHECK_FALSE(ch07::policy_update_due(1, 2));
    CHECK(ch07::policy_update_due(2, 2));
    CHECK_FALSE(ch07::policy_update_due(3, 2));
    CHECK(ch07::policy_update_due(4, 2));
    for (int t = 1; t <= 5; ++t) CHECK(ch07::policy_update_due(t, 1));
    CHECK_FALSE(ch07::policy_update_due(2, 3));
    CHECK(ch07::policy_update_due(3, 3));
    CHECK(ch07::policy_update_due(6, 3));
  }

  TEST_CASE("7.3 inside TD3: actor and targets change only on every d-th step; critics on every step") {
    rl::Rng init(1);
    ch07::Td3Config cfg;
    cfg.base.hidden = {8, 8};
    ch07::Td3 agent(3, 2, cfg, init, rl::Rng(2));
    rl::Rng rng(3);
    const rl::Batch b = random_batch(3, 2, 16, rng);
    for (int step = 1; step <= 6; ++step) {
      CAPTURE(step);
      const Eigen::VectorXf actor = agent.actor().parameters(), target = agent.actor_target().parameters();
      const Eigen::VectorXf critic = agent.critic(0).nets()[0]->parameters();
      const Eigen::VectorXf critic_t = agent.critic_target(1).nets()[0]->parameters();
      const ch06::TrainStats stats = agent.train(b);
      CHECK(agent.critic(0).nets()[0]->parameters() != critic);
      const bool due = step % 2 == 0;
      CHECK(stats.actor_updated == due);
      CHECK((agent.actor().parameters() != actor) == due);
      CHECK((agent.actor_target().parameters() != target) == due);
      CHECK((agent.critic_target(1).nets()[0]->parameters() != critic_t) == due);
    }
    CHECK(agent.iterations() == 6);
  }

  TEST_CASE("7.2 inside TD3: both critics regress onto one target") {
    // After one step from identical critics and the same batch, Adam moves both the same way only
    // if they saw the same y: make critic 2 a copy of critic 1 and compare.
    rl::Rng init(5);
    ch07::Td3Config cfg;
    cfg.base.hidden = {8};
    ch07::Td3 agent(3, 1, cfg, init, rl::Rng(6));
    ch06::hard_copy(agent.critic(1), agent.critic(0));
    rl::Rng rng(7);
    agent.train(random_batch(3, 1, 8, rng));
    CHECK(agent.critic(1).nets()[0]->parameters() == agent.critic(0).nets()[0]->parameters());
  }
}
