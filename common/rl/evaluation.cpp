// Batched, lockstep evaluation of a deterministic policy (see evaluation.hpp).
#include "rl/evaluation.hpp"

#include <span>
#include <stdexcept>

namespace rl {

BatchEvaluator::BatchEvaluator(const MujocoTask& prototype, int episodes, int threads) : pool_(threads) {
  if (episodes < 1) throw std::invalid_argument("BatchEvaluator: at least one episode is needed");
  for (int i = 0; i < episodes; ++i) copies_.push_back(prototype.clone());
  obs_.resize(prototype.obs_dim(), episodes);
  actions_.resize(prototype.act_dim(), episodes);
}

std::vector<EpisodeResult> BatchEvaluator::run(const BatchPolicy& policy, Rng& rng, const TransitionSink* sink) {
  const int n = episodes();
  std::vector<Rng> streams;
  for (int i = 0; i < n; ++i) streams.emplace_back(rng.next_u64());
  std::vector<EpisodeResult> results(n);
  std::vector<int> live(n);
  for (int i = 0; i < n; ++i) live[i] = i;
  pool_.parallel_for(n,
                     [&](int i) { copies_[i]->reset(streams[i]); });

  const Eigen::Index obs_dim = obs_.rows(), act_dim = actions_.rows();
  std::vector<std::vector<double>> before(sink ? n : 0);
  std::vector<StepResult> steps(n);
  while (!live.empty()) {
    const auto l = static_cast<Eigen::Index>(live.size());
    for (Eigen::Index j = 0; j < l; ++j) {  // column j holds copy live[j]
      const std::vector<double>& o =
          copies_[live[j]]->observation();
      for (Eigen::Index r = 0; r < obs_dim; ++r) obs_(r, j) = static_cast<float>(o[r]);
    }
    policy(Eigen::Map<const Eigen::MatrixXf>(obs_.data(), obs_dim, l),
           Eigen::Map<Eigen::MatrixXf>(actions_.data(), act_dim, l));
    if (sink)
      for (Eigen::Index j = 0; j < l; ++j)
        before[j] =
            copies_[live[j]]->observation();
    pool_.parallel_for(static_cast<int>(l), [&](int j) {
      const int i = live[j];
      MujocoTask& task = *copies_[i];
      const StepResult s = task.step(std::span<const float>(actions_.col(j).data(), act_dim));
      steps[j] = s;
      EpisodeResult& e = results[i];
      e.ret += s.reward;
      ++e.length;
      e.terminated = s.terminated;
      e.unstable = e.unstable || s.unstable;
    });
    if (sink)
      for (Eigen::Index j = 0; j < l; ++j) {
        const auto& s = steps[j];
        (*sink)(before[j],
                std::span<const float>(actions_.col(j).data(), act_dim), s.reward,
                copies_[live[j]]->observation(), s.terminated,
                s.truncated);
      }
    std::erase_if(live, [&](int i) { return copies_[i]->done(); });
  }
  return results;
}

}  // namespace rl
