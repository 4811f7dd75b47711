// Chapter 06 exercise tests: 6.1 the critic target, 6.2 the actor update through the critic's
// action gradient (checked against finite differences of an independent double-precision forward
// pass of actor and critic together), 6.3 one gradient step composed from its parts (against a
// recording agent). Built against solutions/ and exercises/.
#include <doctest/doctest.h>

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "06_ddpg/ddpg.hpp"
#include "06_ddpg/train_loop.hpp"
#include "nn/params.hpp"

using ch06::Matrix;

namespace {

// y = W x + b through every layer of `net`, in double, with ReLU between and `out` at the end.
Eigen::MatrixXd forward_double(const rl::nn::Mlp& net, const Eigen::MatrixXd& x, bool tanh_out) {
  Eigen::MatrixXd h = x;
  for (std::size_t i = 0; i < net.depth(); ++i) {
    const auto& l = net.layer(i);
    h = (l.W().cast<double>() * h).colwise() + l.b().cast<double>();
    if (i + 1 < net.depth()) h = h.cwiseMax(0.0);
    else if (tanh_out) h = h.array().tanh().matrix();
  }
  return h;
}

// L(theta) = -(1/B) sum_j Q(s_j, pi_theta(s_j)), in double.
double actor_loss_double(const rl::nn::Mlp& actor, const rl::nn::Mlp& critic, const Matrix& s) {
  const Eigen::MatrixXd sd = s.cast<double>();
  const Eigen::MatrixXd a = forward_double(actor, sd, true);
  Eigen::MatrixXd sa(sd.rows() + a.rows(), sd.cols());
  sa << sd, a;
  return -forward_double(critic, sa, false).mean();
}

// An agent whose parts record their calls. Its critic step moves the critic by a fixed amount, so
// an actor step taken before it climbs a different critic than one taken after it.
class Recorder final : public ch06::Agent {
 public:
  explicit Recorder(rl::Rng& rng)
      : actor_(ch06::make_actor(3, 2, {6}, "pytorch", rng)), actor_target_(ch06::make_actor(3, 2, {6}, "pytorch", rng)),
        critic_(3, 2, {6}, 0), critic_target_(critic_), opt_(actor_, ch06::adam_config(1e-2)) {
    ch06::init_critic(critic_, "pytorch", rng);
    ch06::init_critic(critic_target_, "pytorch", rng);
  }
  rl::nn::Mlp& actor() override { return actor_; }
  rl::nn::Mlp& actor_target() override { return actor_target_; }
  ch06::TrainStats critic_step(const rl::Batch&) override {
    calls.push_back("critic_step");
    critic_.nets()[0]->parameters().array() += 0.05f;  // the critic learned something
    ch06::TrainStats stats;
    stats.critic_loss = 1.5f;
    stats.q_mean = 2.5f;
    return stats;
  }
  bool actor_step_due() const override { return due; }
  ch06::Critic& actor_critic() override { return critic_; }
  ch06::ActorOptimizer& actor_optimizer() override { return opt_; }
  std::span<const ch06::CriticPair> critics() override {
    calls.push_back("critics");
    return {&pair_, 1};
  }
  float tau() const override { return 0.25f; }
  std::int64_t iterations() const override { return 0; }
  void checkpoint(rl::CheckpointState&) override {}

  std::vector<std::string> calls;
  bool due = true;
  rl::nn::Mlp actor_, actor_target_;
  ch06::Critic critic_, critic_target_;
  ch06::CriticPair pair_{&critic_, &critic_target_};
  ch06::ActorOptimizer opt_;
};

}  // namespace

TEST_SUITE("ch06") {
  TEST_CASE("6.1 DDPG target: terminal mask, bootstrapping through truncation") {
    // Three transitions, gamma 0.9: column 0 terminated (no bootstrap), 1 ordinary, 2 ended by the
    // time limit (terminated = 0: it bootstraps).
    Matrix r(1, 3), term(1, 3), trunc(1, 3), next_q(1, 3), y;
    r << 1, -2, 0.5f;
    term << 1, 0, 0;
    trunc << 0, 0, 1;
    next_q << 10, 4, -3;
    ch06::ddpg_target(r, term, trunc, next_q, 0.9, y);
    REQUIRE(y.cols() == 3);
    CHECK_MESSAGE(y(0, 0) == doctest::Approx(1.0), "a true termination does not bootstrap: 1 + 0.9 * 0");
    CHECK_MESSAGE(y(0, 1) == doctest::Approx(-2 + 0.9 * 4), "an ordinary step: -2 + 0.9 * 4 = 1.6");
    CHECK_MESSAGE(y(0, 2) == doctest::Approx(0.5 - 0.9 * 3),
                  "a time-limit end (truncated, not terminated) bootstraps: 0.5 + 0.9 * (-3) = -2.2; only `terminated` "
                  "may stop the bootstrap");
    ch06::ddpg_target(r, term, trunc, next_q, 0.0, y);
    CHECK(y(0, 1) == doctest::Approx(-2.0));            // gamma 0: the reward alone
  }

  TEST_CASE("6.2 actor update: the chain rule through the critic's action gradient") {
    rl::Rng rng(7);
    const int obs = 3, act = 2, batch = 5;
    ch06::Critic critic(obs, act, {6, 4}, 0);
    for (auto* net : critic.nets()) net->init_pytorch(rng);
    rl::nn::Mlp actor = ch06::make_actor(obs, act, {6}, "pytorch", rng);
    const Matrix s = rl::nn::uniform_matrix(obs, batch, rng, -1, 1);
    const rl::nn::Mlp before(actor);
    const Eigen::VectorXf critic_params = critic.nets()[0]->parameters();
    rl::nn::AdamConfig cfg;
    cfg.learning_rate = 1e-3;
    ch06::ActorOptimizer opt(actor, cfg);

    const float loss = ch06::actor_update(actor, opt, critic, s);
    CHECK(loss == doctest::Approx(actor_loss_double(before, *critic.nets()[0], s)).epsilon(1e-5));
    // The critic is only read: its parameters are bit for bit the same.
    CHECK(critic.nets()[0]->parameters() == critic_params);
    // The actor moved: Adam's first step moves every parameter with a nonzero gradient by about lr.
    CHECK((actor.parameters() - before.parameters()).cwiseAbs().maxCoeff() == doctest::Approx(1e-3).epsilon(1e-2));

    // The gradient it used, against central differences of the double-precision loss.
    const Eigen::VectorXf g = actor.gradients();
    rl::nn::Mlp probe(before);
    int checked = 0;
    for (Eigen::Index i = 0; i < probe.parameters().size(); ++i) {
      const float p = before.parameters()(i);
      const double h = 1e-3;
      probe.parameters()(i) = p + static_cast<float>(h);
      const double up = actor_loss_double(probe, *critic.nets()[0], s);
      probe.parameters()(i) = p - static_cast<float>(h);
      const double down = actor_loss_double(probe, *critic.nets()[0], s);
      probe.parameters()(i) = p;
      const double numeric = (up - down) / (static_cast<double>(static_cast<float>(p + static_cast<float>(h))) -
                                            static_cast<double>(static_cast<float>(p - static_cast<float>(h))));
      CAPTURE(i);
      CHECK(static_cast<double>(g(i)) == doctest::Approx(numeric).epsilon(2e-3).scale(1e-3));
      ++checked;
    }
    CHECK(checked == actor.parameters().size());
  }

  TEST_CASE("6.2 actor update: the gradient points uphill on Q") {
    // Repeated steps on a fixed critic raise mean Q(s, pi(s)), that is lower the loss.
    rl::Rng rng(3);
    ch06::Critic critic(4, 2, {16, 16}, 0);
    for (auto* net : critic.nets()) net->init_pytorch(rng);
    rl::nn::Mlp actor = ch06::make_actor(4, 2, {16, 16}, "pytorch", rng);
    const Matrix s = rl::nn::uniform_matrix(4, 32, rng, -1, 1);
    rl::nn::AdamConfig cfg;
    cfg.learning_rate = 1e-2;
    ch06::ActorOptimizer opt(actor, cfg);
    const float first = ch06::actor_update(actor, opt, critic, s);
    float last = first;
    for (int k = 0; k < 50; ++k) last = ch06::actor_update(actor, opt, critic, s);
    CHECK(last < first);
  }
  // Not an exercise: the loop's replay capacity (issue: --store-eval evicted training data early).
  TEST_CASE("the replay capacity covers evaluation transitions with --store-eval") {
    ch06::LoopConfig cfg;
    cfg.total_timesteps = 3000;
    cfg.buffer_size = 1000000;
    cfg.eval_freq = 1000;
    cfg.eval_episodes = 2;
    CHECK_MESSAGE(ch06::replay_capacity(cfg, 1000) == 3000,
                  "training alone stores at most total_timesteps transitions");
    cfg.store_eval = true;
    // 3000 / 1000 + 2 = 5 evaluations (step 0, three, a final one) x 2 actors x 2 episodes x 1000 steps.
    CHECK_MESSAGE(ch06::replay_capacity(cfg, 1000) == 3000 + 5 * 2 * 2 * 1000,
                  "with --store-eval every evaluation episode may enter the buffer: none may evict training data");
    cfg.eval_in_budget = true;
    CHECK_MESSAGE(ch06::replay_capacity(cfg, 1000) == 3000,
                  "with --eval-in-budget the evaluation steps are in total_timesteps");
    cfg.eval_in_budget = false;
    cfg.buffer_size = 5000;
    CHECK_MESSAGE(ch06::replay_capacity(cfg, 1000) == 5000, "never more than --buffer-size");
  }

  TEST_CASE("6.3 one gradient step: the critic step, then (when due) the actor step and the targets") {
    rl::Rng rng(21);
    rl::Batch b;
    b.obs = rl::nn::uniform_matrix(3, 8, rng, -1, 1);
    Recorder agent(rng);
    const Eigen::VectorXf actor0 = agent.actor_.parameters(), target0 = agent.actor_target_.parameters();
    const Eigen::VectorXf critic_target0 = agent.critic_target_.nets()[0]->parameters();

    agent.due = false;  // a TD3 critic-only step
    const ch06::TrainStats only = agent.train(b);
    CHECK_MESSAGE(agent.calls == std::vector<std::string>{"critic_step"},
                  "a step that is not an actor step runs critic_step alone: no actor step, no target update");
    CHECK_MESSAGE(!only.actor_updated, "stats.actor_updated stays false on a critic-only step");
    CHECK_MESSAGE((only.critic_loss == 1.5f && only.q_mean == 2.5f),
                  "train returns critic_step's critic_loss and q_mean");
    CHECK_MESSAGE(agent.actor_.parameters() == actor0, "the actor must not move on a critic-only step");
    CHECK_MESSAGE(agent.actor_target_.parameters() == target0, "the targets must not move on a critic-only step");

    // What an actor step after the critic step gives: chapter 06's actor_update on the moved critic.
    ch06::Critic moved(agent.critic_);
    moved.nets()[0]->parameters().array() += 0.05f;
    rl::nn::Mlp expected_actor(agent.actor_);
    ch06::ActorOptimizer expected_opt(expected_actor, ch06::adam_config(1e-2));
    const float expected_loss = ch06::actor_update(expected_actor, expected_opt, moved, b.obs);

    agent.calls.clear();
    agent.due = true;
    const ch06::TrainStats full = agent.train(b);
    REQUIRE_MESSAGE(!agent.calls.empty(), "train must call critic_step");
    CHECK_MESSAGE(agent.calls.front() == "critic_step", "the critic learns first (Algorithm 4, line 8)");
    CHECK_MESSAGE(full.actor_updated, "stats.actor_updated is true after an actor step");
    CHECK_MESSAGE(full.actor_loss == expected_loss,
                  "stats.actor_loss is actor_step's loss, on the critic after its step");
    CHECK_MESSAGE(agent.actor_.parameters() == expected_actor.parameters(),
                  "the actor climbs the critic as it is after critic_step: actor_step comes after it (line 9)");
    const Eigen::VectorXf polyak = 0.25f * expected_actor.parameters() + 0.75f * target0;
    CHECK_MESSAGE((agent.actor_target_.parameters() - polyak).cwiseAbs().maxCoeff() < 1e-6f,
                  "(6.4): target = tau * actor + (1 - tau) * target, with the actor after its step, tau = 0.25 here");
    const Eigen::VectorXf critic_polyak = 0.25f * agent.critic_.nets()[0]->parameters() + 0.75f * critic_target0;
    CHECK_MESSAGE((agent.critic_target_.nets()[0]->parameters() - critic_polyak).cwiseAbs().maxCoeff() < 1e-6f,
                  "(6.4): every target critic follows its critic (update_critic_targets)");
  }
}
