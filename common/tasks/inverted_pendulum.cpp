// InvertedPendulum-v2: keep a pole upright on a cart (model: inverted_pendulum.xml).
// obs (4) = qpos (cart x, pole angle), qvel. Reward 1 per step; ends when |angle| > 0.2 rad.
#include <cmath>

#include <mujoco/mujoco.h>

#include "tasks/task_list.hpp"

namespace rl {
namespace {

class InvertedPendulum final : public MujocoTask {
 public:
  explicit InvertedPendulum(const TaskOptions& options)
      : MujocoTask({"InvertedPendulum", "inverted_pendulum.xml", 4, 2, {0.01, VelocityNoise::uniform}}, options) {}
  std::unique_ptr<MujocoTask> clone() const override { return std::make_unique<InvertedPendulum>(*this); }

  std::vector<std::string> observation_names() const override { return {"cart_x", "pole_angle", "v_cart", "w_pole"}; }

 private:
  void reward_and_done(std::span<const double>, double, StepResult& r) const override {
    r.terms.healthy = 1.0;
    bool finite = true;
    for (int i = 0; i < 2; ++i) finite = finite && std::isfinite(data_->qpos[i]) && std::isfinite(data_->qvel[i]);
    r.terminated = !(finite && std::abs(data_->qpos[1]) <= 0.2);
  }
  int observation_entries() const override { return model_->nq + model_->nv; }
  void observe(double* obs) const override { observe_qpos_qvel(obs, 0, 0.0); }  // qpos, then qvel
};

}  // namespace

std::unique_ptr<MujocoTask> make_inverted_pendulum(const TaskOptions& options) {
  return std::make_unique<InvertedPendulum>(options);
}

}  // namespace rl
