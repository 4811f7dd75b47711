// ReplayBuffer: a ring over preallocated column-major storage.
#include "rl/replay_buffer.hpp"

#include <stdexcept>
#include <algorithm>
#include <array>
#include <string>

#include <fmt/format.h>

#include "io/checkpoint_state.hpp"

namespace rl {

ReplayBuffer::ReplayBuffer(int obs_dim, int act_dim, std::int64_t capacity)
    : obs_dim_(obs_dim), act_dim_(act_dim), capacity_(capacity) {
  if (obs_dim <= 0 || act_dim <= 0 || capacity <= 0)
    throw std::invalid_argument("ReplayBuffer: dimensions and capacity must be positive");
  obs_ = nn::Matrix::Zero(obs_dim, capacity);
  actions_ = nn::Matrix::Zero(act_dim, capacity);
  rewards_ = nn::Matrix::Zero(1, capacity);
  next_obs_ = nn::Matrix::Zero(obs_dim, capacity);
  terminated_ = nn::Matrix::Zero(1, capacity);
  truncated_ = nn::Matrix::Zero(1, capacity);
}

void ReplayBuffer::check_sizes(std::int64_t obs, std::int64_t act, std::int64_t next_obs) const {
  if (obs != obs_dim_ || next_obs != obs_dim_ || act != act_dim_)
    throw std::invalid_argument("ReplayBuffer::add: observation or action has the wrong size (expected " +
                                std::to_string(obs_dim_) + " and " + std::to_string(act_dim_) + ")");
}

void ReplayBuffer::add(const float* obs, const float* action, float reward, const float* next_obs, bool terminated,
                       bool truncated) {
  const std::int64_t i = next_;
  obs_.col(i) = nn::ConstVectorMap(obs, obs_dim_);
  actions_.col(i) = nn::ConstVectorMap(action, act_dim_);
  rewards_(0, i) = reward;
  next_obs_.col(i) = nn::ConstVectorMap(next_obs, obs_dim_);
  terminated_(0, i) = terminated ? 1.0f : 0.0f;
  truncated_(0, i) = truncated ? 1.0f : 0.0f;
  next_ = (next_ + 1) % capacity_;
  if (size_ < capacity_) ++size_;
}

void ReplayBuffer::sample(int batch_size, Rng& rng, Batch& out) const {
  if (size_ == 0) throw std::logic_error("ReplayBuffer::sample: the buffer is empty");
  out.indices.resize(batch_size);
  for (auto& index : out.indices) index = static_cast<std::int64_t>(rng.uniform_int(static_cast<std::uint64_t>(size_)));
  gather(out.indices, out);
}

void ReplayBuffer::gather(const std::vector<std::int64_t>& indices, Batch& out) const {
  const auto b = static_cast<Eigen::Index>(indices.size());
  // resize() keeps the storage when the shape is unchanged: no allocation in a steady state.
  out.obs.resize(obs_dim_, b);
  out.actions.resize(act_dim_, b);
  out.rewards.resize(1, b);
  out.next_obs.resize(obs_dim_, b);
  out.terminated.resize(1, b);
  out.truncated.resize(1, b);
  if (&out.indices != &indices) out.indices = indices;
  for (Eigen::Index j = 0; j < b; ++j) {
    const std::int64_t i = indices[j];
    if (i < 0 || i >= size_) throw std::out_of_range("ReplayBuffer::gather: index outside the stored transitions");
    out.obs.col(j) = obs_.col(i);
    out.actions.col(j) = actions_.col(i);
    out.rewards(0, j) = rewards_(0, i);
    out.next_obs.col(j) = next_obs_.col(i);
    out.terminated(0, j) = terminated_(0, i);
    out.truncated(0, j) = truncated_(0, i);
  }
}

std::vector<nn::NamedTensor> ReplayBuffer::tensors() {
  auto t = [this](const char* name, nn::Matrix& m) {
    return nn::NamedTensor{std::string("replay.") + name, nn::NamedTensor::kFloat32, m.data(), m.rows(), size_};
  };
  return {t("obs", obs_), t("actions", actions_), t("rewards", rewards_), t("next_obs", next_obs_),
          t("terminated", terminated_), t("truncated", truncated_)};
}

void ReplayBuffer::restore_extent(std::int64_t size, std::int64_t next) {
  if (size < 0 || size > capacity_ || next < 0 || next >= std::max<std::int64_t>(capacity_, 1) ||
      (size < capacity_ && next != size))
    throw std::runtime_error(fmt::format("replay buffer: a saved size {} and position {} do not fit capacity {}", size,
                                         next, capacity_));
  size_ = size;
  next_ = next;
}

void ReplayBuffer::checkpoint(CheckpointState& checkpoint) {
  auto& extent = checkpoint.hold(std::array<std::int64_t, 2>{});  // size, next
  checkpoint.i64("replay.size", extent[0]);
  checkpoint.i64("replay.next", extent[1]);
  checkpoint.on_save_and_load([this, &extent] { extent = {size_, next_}; },
                              [this, &extent] { restore_extent(extent[0], extent[1]); });
}

}  // namespace rl
