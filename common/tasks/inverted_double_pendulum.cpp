// InvertedDoublePendulum-v2: balance two poles in series on a cart (model:
// inverted_double_pendulum.xml). obs (11) = cart x, sin and cos of both hinge angles,
// clip(qvel, -10, 10), clip(qfrc_constraint, -10, 10). Reward 10 minus the tip's distance from
// (0, 2) and a velocity penalty; ends when the tip's height y <= 1. The reward and termination are
// chapter 05's exercise 5.3 (solutions/05_mujoco_tasks/pendulum_rules.cpp).
#include <algorithm>
#include <cmath>

#include <mujoco/mujoco.h>

#include "05_mujoco_tasks/pendulum_rules.hpp"
#include "tasks/task_list.hpp"

namespace rl {
namespace {

class InvertedDoublePendulum final : public MujocoTask {
 public:
  explicit InvertedDoublePendulum(const TaskOptions& options)
      : MujocoTask({"InvertedDoublePendulum", "inverted_double_pendulum.xml", 11, 5, {0.1, VelocityNoise::normal}},
                   options) {
    tip_ = site_id("tip");
  }
  std::unique_ptr<MujocoTask> clone() const override { return std::make_unique<InvertedDoublePendulum>(*this); }

  std::vector<std::string> observation_names() const override {
    return {"cart_x", "sin_hinge", "sin_hinge2", "cos_hinge", "cos_hinge2", "v_cart", "w_hinge", "w_hinge2",
            "constraint_slider", "constraint_hinge", "constraint_hinge2"};
  }

 private:
  void reward_and_done(std::span<const double>, double, StepResult& r) const override {
    // site_xpos after mj_step is the tip at the start of the last substep, as v2 read it.
    const double x = data_->site_xpos[3 * tip_], y = data_->site_xpos[3 * tip_ + 2];
    const ch05::StepRule rule = ch05::double_pendulum_rule(x, y, data_->qvel[1], data_->qvel[2]);
    r.terms = rule.terms;
    r.terminated = rule.terminated;
  }
  int observation_entries() const override { return 1 + 2 * (model_->nq - 1) + 2 * model_->nv; }
  void observe(double* obs) const override {  // the cart, sin and cos of the hinges, qvel and qfrc_constraint clipped
    int k = 0;
    obs[k++] = data_->qpos[0];
    for (int i = 1; i < model_->nq; ++i) obs[k++] = std::sin(data_->qpos[i]);
    for (int i = 1; i < model_->nq; ++i) obs[k++] = std::cos(data_->qpos[i]);
    for (int i = 0; i < model_->nv; ++i) obs[k++] = std::clamp(data_->qvel[i], -10.0, 10.0);
    for (int i = 0; i < model_->nv; ++i) obs[k++] = std::clamp(data_->qfrc_constraint[i], -10.0, 10.0);
  }
  int tip_ = 0;
};

}  // namespace

std::unique_ptr<MujocoTask> make_inverted_double_pendulum(const TaskOptions& options) {
  return std::make_unique<InvertedDoublePendulum>(options);
}

}  // namespace rl
