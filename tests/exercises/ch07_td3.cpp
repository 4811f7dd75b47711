// Chapter 07 exercise tests: 7.1 the smoothed target action, 7.2 the clipped double-Q target,
// 7.3 the delayed update schedule, by hand; 7.4 TD3's critic step, against the same step built
// from chapter 06's pieces on copies of the networks, and the whole TD3 step around it.
#include <doctest/doctest.h>

#include <cmath>

#include "07_td3/td3.hpp"
#include "nn/params.hpp"
#include "../random_batch.hpp"

using ch07::Matrix;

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
    Matrix r(1, 4), term(1, 4), trunc(1, 4), q1(1, 4), q2(1, 4), y;
    r << 1, 1, 0, -1;
    term << 0, 0, 1, 0;
    trunc << 0, 0, 0, 1;
    q1 << 5, 2, 100, -3;
    q2 << 3, 4, 50, -7;
    ch07::clipped_double_q_target(r, term, trunc, q1, q2, 0.5, y);
    REQUIRE(y.cols() == 4);
    CHECK_MESSAGE(y(0, 0) == doctest::Approx(1 + 0.5 * 3), "the smaller target critic: 1 + 0.5 * min(5, 3) = 2.5");
    CHECK_MESSAGE(y(0, 1) == doctest::Approx(1 + 0.5 * 2), "the smaller target critic: 1 + 0.5 * min(2, 4) = 2");
    CHECK_MESSAGE(y(0, 2) == doctest::Approx(0.0), "a true termination does not bootstrap: 0 + 0.5 * 0");
    CHECK_MESSAGE(y(0, 3) == doctest::Approx(-1 + 0.5 * -7),
                  "a time-limit end (truncated) bootstraps, on the pessimistic critic: -1 + 0.5 * min(-3, -7) = -4.5");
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

  TEST_CASE("7.4 inside TD3: actor and targets change only on every d-th step; critics on every step") {
    rl::Rng init(1);
    ch07::Td3Config cfg;
    cfg.base.hidden = {8, 8};
    ch07::Td3 agent(3, 2, cfg, init, rl::Rng(2));
    rl::Rng rng(3);
    const rl::Batch b = rl_test::random_batch(3, 2, 16, rng);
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

  TEST_CASE("7.4 inside TD3: both critics regress onto one target") {
    // After one step from identical critics and the same batch, Adam moves both the same way only
    // if they saw the same y: make critic 2 a copy of critic 1 and compare.
    rl::Rng init(5);
    ch07::Td3Config cfg;
    cfg.base.hidden = {8};
    ch07::Td3 agent(3, 1, cfg, init, rl::Rng(6));
    ch06::hard_copy(agent.critic(1), agent.critic(0));
    rl::Rng rng(7);
    agent.train(rl_test::random_batch(3, 1, 8, rng));
    CHECK(agent.critic(1).nets()[0]->parameters() == agent.critic(0).nets()[0]->parameters());
  }

  TEST_CASE("7.4 critic step: y from the target networks, (7.1) then (7.2), both critics onto it") {
    rl::Rng init(9);
    ch07::Td3Config cfg;
    cfg.base.hidden = {8};
    cfg.policy_noise = 0;  // no smoothing noise: a' = clip(pi_theta-(s'), -1, 1), which the test can compute
    ch07::Td3 agent(3, 2, cfg, init, rl::Rng(10));
    rl::Rng rng(11);
    rl::Batch b = rl_test::random_batch(3, 2, 6, rng);
    b.terminated(0, 1) = 1;  // one true end: no bootstrap there
    // The same step from chapter 06's pieces, on copies taken before it.
    rl::nn::Mlp actor_target(agent.actor_target());
    ch06::Critic c1(agent.critic(0)), c2(agent.critic(1)), t1(agent.critic_target(0)), t2(agent.critic_target(1));
    const Matrix next_a = actor_target.forward(b.next_obs).cwiseMax(-1.0f).cwiseMin(1.0f);
    const Matrix q1 = t1.forward(b.next_obs, next_a), q2 = t2.forward(b.next_obs, next_a);
    Matrix y(1, 6);
    for (int j = 0; j < 6; ++j)
      y(0, j) = b.rewards(0, j) +
                static_cast<float>(cfg.base.gamma) * (1.0f - b.terminated(0, j)) * std::min(q1(0, j), q2(0, j));
    const rl::nn::AdamConfig adam = ch06::adam_config(cfg.base.critic_learning_rate, cfg.base.critic_weight_decay);
    ch06::CriticOptimizer o1(c1, adam), o2(c2, adam);
    float q_mean = 0;
    const float loss1 = ch06::critic_update(c1, o1, b.obs, b.actions, y, &q_mean);
    const float loss2 = ch06::critic_update(c2, o2, b.obs, b.actions, y);

    const ch06::TrainStats stats = agent.critic_step(b);
    CHECK_MESSAGE(agent.iterations() == 1, "critic_step counts the gradient step (the delay (7.3) reads the count)");
    CHECK_MESSAGE(
        agent.critic(0).nets()[0]->parameters() == c1.nets()[0]->parameters(),
        "critic 1 takes one critic_update step onto y = r + gamma (1 - terminated) min(Q1-(s', a'), Q2-(s', a')), "
        "a' the target actor's smoothed action at s': the target networks, not the online ones");
    CHECK_MESSAGE(agent.critic(1).nets()[0]->parameters() == c2.nets()[0]->parameters(),
                  "critic 2 regresses onto the same y as critic 1, computed once before either step");
    CHECK_MESSAGE(stats.critic_loss == 0.5f * (loss1 + loss2), "critic_loss is the mean of the two critics' losses");
    CHECK_MESSAGE(stats.q_mean == q_mean, "q_mean is critic 1's mean Q(s, a) before its step (critic_update's q_mean)");
    CHECK_MESSAGE(!stats.actor_updated, "the critic step does not touch the actor");
    CHECK_MESSAGE(agent.actor_target().parameters() == actor_target.parameters(), "the targets are only read");
    CHECK_MESSAGE(agent.critic_target(0).nets()[0]->parameters() == t1.nets()[0]->parameters(),
                  "the targets are only read");
  }
}
