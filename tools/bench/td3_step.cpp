// Td3Step: the networks, the step, and the list of its matrix products.
#include "td3_step.hpp"

#include "nn/params.hpp"

namespace rl::bench {
namespace {

// The products of an Mlp's forward pass and of its backward variants, in Linear's layout
// (W is out x in, activations are features x batch).
void forward_gemms(std::vector<Gemm>& g, const std::vector<int>& sizes, long batch, double per_step) {
  for (std::size_t i = 0; i + 1 < sizes.size(); ++i)
    g.push_back({sizes[i + 1], batch, sizes[i], false, false, per_step});
}
void backward_gemms(std::vector<Gemm>& g, const std::vector<int>& sizes, long batch, double per_step, bool weights,
                    bool input) {
  for (std::size_t i = sizes.size() - 1; i-- > 0;) {
    const long in = sizes[i], out = sizes[i + 1];
    if (weights) g.push_back({out, in, batch, false, true, per_step});            // dW += dy x^T
    if (i > 0 || input) g.push_back({in, batch, out, true, false, per_step});    // dx = W^T dy
  }
}

}  // namespace

namespace {
ch07::Td3Config config(std::vector<int> hidden) {
  ch07::Td3Config c;  // sfujim/TD3's defaults: lr 3e-4, gamma 0.99, tau 0.005, noise 0.2 / 0.5, d = 2
  c.base.hidden = std::move(hidden);
  c.policy_frequency = kPolicyFrequency;
  return c;
}
}  // namespace

Td3Step::Td3Step(int obs, int act, std::vector<int> hidden, int batch, std::uint64_t seed)
    : rng_(Rng::stream(seed, "bench")),
      agent_(obs, act, config(std::move(hidden)), rng_, Rng::stream(seed, "bench/noise")) {
  batch_.obs = nn::uniform_matrix(obs, batch, rng_, -1, 1);
  batch_.actions = nn::uniform_matrix(act, batch, rng_, -1, 1);
  batch_.rewards = nn::uniform_matrix(1, batch, rng_, -1, 1);
  batch_.next_obs = nn::uniform_matrix(obs, batch, rng_, -1, 1);
  batch_.terminated = nn::Matrix::Zero(1, batch);
  batch_.truncated = nn::Matrix::Zero(1, batch);
  const std::vector<int> a_sizes = agent_.actor().sizes(), c_sizes = agent_.critic(0).nets()[0]->sizes();
  const double actor_share = 1.0 / kPolicyFrequency;
  forward_gemms(gemms_, a_sizes, batch, 1);                                  // target actor
  forward_gemms(gemms_, c_sizes, batch, 2);                                  // two target critics
  forward_gemms(gemms_, c_sizes, batch, 2);                                  // two critics
  backward_gemms(gemms_, c_sizes, batch, 2, true, false);                    // their updates
  forward_gemms(gemms_, a_sizes, batch, actor_share);                        // actor
  forward_gemms(gemms_, c_sizes, batch, actor_share);                        // critic 1 on (s, pi(s))
  backward_gemms(gemms_, c_sizes, batch, actor_share, false, true);          // its input gradient
  backward_gemms(gemms_, a_sizes, batch, actor_share, true, false);          // the actor's gradients
}

double Td3Step::flops_per_step() const {
  double total = 0;
  for (const Gemm& g : gemms_) total += g.per_step * g.flops();
  return total;
}

void Td3Step::run() { agent_.train(batch_); }

}  // namespace rl::bench

