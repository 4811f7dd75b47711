// Chapter 09's gradient step beyond its exercises: the trust-region actor step (9.7) against central
// differences of a double-precision re-implementation of its loss, and ConservativeRule::train
// (Algorithm 5, lines 8-10) against chapter 06's Agent::train: the same bits before the first test,
// a target actor that only swaps after it (9.5).
#include <doctest/doctest.h>

#include <cmath>

#include "07_td3/td3.hpp"
#include "09_conservative_td3/conservative.hpp"
#include "nn/params.hpp"
#include "../random_batch.hpp"

using ch06::Matrix;

namespace {

// An Mlp's forward pass in double from a flat parameter vector laid out as Mlp::parameters() is
// (per layer: W column-major, then b). ReLU between layers; tanh after the last if `tanh_out`.
Eigen::MatrixXd forward_double(const rl::nn::Mlp& net, const Eigen::VectorXd& p, Eigen::MatrixXd h, bool tanh_out) {
  Eigen::Index at = 0;
  for (std::size_t i = 0; i < net.depth(); ++i) {
    const Eigen::Index in = net.sizes()[i], out = net.sizes()[i + 1];
    const Eigen::MatrixXd W = Eigen::Map<const Eigen::MatrixXd>(p.data() + at, out, in);
    const Eigen::VectorXd b = p.segment(at + in * out, out);
    at += in * out + out;
    h = (W * h).colwise() + b;
    if (i + 1 < net.depth()) h = h.cwiseMax(0.0);
    else if (tanh_out) h = h.array().tanh().matrix();
  }
  REQUIRE(at == p.size());
  return h;
}

// (9.7)'s loss in double: -(1/B) sum Q(s, pi(s)) + lambda (1/B) sum ||pi(s) - anchor(s)||^2, with
// the critic's action at the input.
double trust_region_loss(const rl::nn::Mlp& actor, const Eigen::VectorXd& theta, const rl::nn::Mlp& critic_net,
                         const Eigen::MatrixXd& s, const Eigen::MatrixXd& anchor_a, double lambda) {
  const Eigen::MatrixXd a = forward_double(actor, theta, s, true);
  Eigen::MatrixXd in(s.rows() + a.rows(), s.cols());
  in << s, a;
  const Eigen::MatrixXd q = forward_double(critic_net, critic_net.parameters().cast<double>(), in, false);
  const double b = static_cast<double>(s.cols());
  return -q.sum() / b + lambda * (a - anchor_a).squaredNorm() / b;
}


bool same(const rl::nn::Mlp& x, const rl::nn::Mlp& y) { return x.parameters() == y.parameters(); }

}  // namespace

TEST_SUITE("conservative_update") {
  TEST_CASE("the trust-region actor step (9.7): its loss and gradient match central differences") {
    rl::Rng rng(7);
    const int obs = 3, act = 2, batch = 5;
    rl::nn::Mlp actor = ch06::make_actor(obs, act, {6}, "pytorch", rng);
    rl::nn::Mlp anchor = ch06::make_actor(obs, act, {6}, "pytorch", rng);  // another actor: pi - anchor is not 0
    ch06::Critic critic(obs, act, {6}, 0);
    ch06::init_critic(critic, "pytorch", rng);
    const Matrix s = rl::nn::uniform_matrix(obs, batch, rng, -1, 1);
    const Eigen::MatrixXd sd = s.cast<double>(), anchor_a = anchor.forward(s).cast<double>();
    rl::nn::AdamConfig frozen;
    frozen.learning_rate = 0;  // the step leaves the parameters as they are and the gradient in actor.gradients()
    for (const double lambda : {0.0, 0.5, 4.0}) {
      CAPTURE(lambda);
      ch06::ActorOptimizer opt(actor, frozen);
      ch09::TrustRegionScratch scratch;
      const Eigen::VectorXd theta = actor.parameters().cast<double>();
      const float loss = ch09::trust_region_actor_update(actor, opt, critic, anchor, s, lambda, scratch);
      REQUIRE(actor.parameters().cast<double>() == theta);
      const double expected = trust_region_loss(actor, theta, *critic.nets()[0], sd, anchor_a, lambda);
      CHECK_MESSAGE(static_cast<double>(loss) == doctest::Approx(expected).epsilon(1e-5),
                    "the returned loss is -mean Q(s, pi(s)) + lambda * mean ||pi(s) - anchor(s)||^2");
      const double h = 1e-6;
      double worst = 0;
      for (Eigen::Index k = 0; k < theta.size(); ++k) {
        Eigen::VectorXd up = theta, down = theta;
        up[k] += h;
        down[k] -= h;
        const double numeric = (trust_region_loss(actor, up, *critic.nets()[0], sd, anchor_a, lambda) -
                                trust_region_loss(actor, down, *critic.nets()[0], sd, anchor_a, lambda)) / (2 * h);
        const double analytic = static_cast<double>(actor.gradients()[k]);
        worst = std::max(worst, std::abs(analytic - numeric) / std::max(std::abs(analytic) + std::abs(numeric), 1e-3));
      }
      CHECK_MESSAGE(worst < 1e-4, "dLoss/dtheta of (9.7) is (6.3)'s chain rule with (2 lambda / B)(pi(s) - anchor(s)) "
                                  "added to dLoss/da; the largest relative error over the parameters was " << worst);
    }
  }

  TEST_CASE("the trust-region term changes the step, and lambda = 0 is chapter 06's actor_update") {
    rl::Rng rng(8);
    rl::nn::Mlp actor = ch06::make_actor(3, 2, {6}, "pytorch", rng);
    rl::nn::Mlp anchor = ch06::make_actor(3, 2, {6}, "pytorch", rng);
    ch06::Critic critic(3, 2, {6}, 0);
    ch06::init_critic(critic, "pytorch", rng);
    const Matrix s = rl::nn::uniform_matrix(3, 5, rng, -1, 1);
    ch09::TrustRegionScratch scratch;
    rl::nn::Mlp plain(actor), with_zero(actor), with_term(actor);
    ch06::ActorOptimizer a1(actor, {}), a2(actor, {}), a3(actor, {});
    ch06::actor_update(plain, a1, critic, s);
    ch09::trust_region_actor_update(with_zero, a2, critic, anchor, s, 0.0, scratch);
    ch09::trust_region_actor_update(with_term, a3, critic, anchor, s, 1.0, scratch);
    CHECK_MESSAGE(same(plain, with_zero), "with lambda = 0 the loss and its gradient are (6.3)'s");
    CHECK_MESSAGE(!same(plain, with_term), "with lambda = 1 the distance to the anchor must move the step");
  }

  TEST_CASE("ConservativeRule::train: Agent::train's bits before the first test, a fixed target actor after it") {
    ch07::Td3Config config;
    config.base.hidden = {8, 8};
    rl::Rng init_a(3), init_b(3);
    ch07::Td3 base(3, 2, config, init_a, rl::Rng(4)), conservative(3, 2, config, init_b, rl::Rng(4));
    ch09::ConservativeConfig cons;
    cons.swap_start = 100;
    ch09::ConservativeRule rule(cons, conservative, 1);
    const ch06::LoopHooks hooks = rule.hooks();
    REQUIRE(hooks.train);
    rl::Rng data(5);
    for (int k = 0; k < 6; ++k) {  // the warm-up: TD3's step, bit for bit (Polyak on the target actor)
      const rl::Batch b = rl_test::random_batch(3, 2, 16, data);
      const ch06::TrainStats x = base.train(b), y = hooks.train(b);
      CHECK(x.critic_loss == y.critic_loss);
      CHECK(x.actor_updated == y.actor_updated);
    }
    CHECK(same(base.actor(), conservative.actor()));
    CHECK(same(base.actor_target(), conservative.actor_target()));
    CHECK(same(*base.critic_target(1).nets()[0], *conservative.critic_target(1).nets()[0]));
    // The first test (step >= swap_start) ends the averaging: from then on only a swap moves the target.
    const std::vector<rl::EpisodeResult> low(10, rl::EpisodeResult{1.0, 10}), high(10, rl::EpisodeResult{1.0, 10});
    hooks.after_evaluation(100, low, high);
    const rl::nn::Mlp target_before(conservative.actor_target());
    const rl::nn::Mlp critic_target_before(*conservative.critic_target(0).nets()[0]);
    for (int k = 0; k < 6; ++k) hooks.train(rl_test::random_batch(3, 2, 16, data));
    CHECK_MESSAGE(same(conservative.actor_target(), target_before), "(9.5): after the first test the target actor is "
                                                                    "not averaged; only a swap changes it");
    CHECK_MESSAGE(!same(*conservative.critic_target(0).nets()[0], critic_target_before),
                  "Algorithm 5, line 10: the target critics go on averaging");
  }
}
