// Hopper-v2: a one-legged planar robot rewarded for hopping forward (model: hopper.xml).
// obs (11) = qpos[1:6] (height, torso angle, thigh, leg, foot), clip(qvel[0:6], -10, 10).
// The reward and termination are chapter 05's exercises (solutions/05_mujoco_tasks/hopper_rules.cpp).
#include <algorithm>

#include <mujoco/mujoco.h>

#include "05_mujoco_tasks/hopper_rules.hpp"
#include "tasks/task_list.hpp"

namespace rl {
namespace {

class Hopper final : public MujocoTask {
 public:
  explicit Hopper(const TaskOptions& options)
      : MujocoTask({"Hopper", "hopper.xml", 11, 4, {0.005, VelocityNoise::uniform}}, options) {}
  std::unique_ptr<MujocoTask> clone() const override { return std::make_unique<Hopper>(*this); }

  std::vector<std::string> observation_names() const override {
    return {"rootz", "rooty", "thigh", "leg", "foot", "v_rootx", "v_rootz", "v_rooty", "v_thigh", "v_leg", "v_foot"};
  }

 private:
  void reward_and_done(std::span<const double> action, double x_before, StepResult& r) const override {
    r.terms = ch05::hopper_reward(x_before, data_->qpos[0], dt(), action);
    r.terminated = ch05::hopper_terminated({data_->qpos, 6}, {data_->qvel, 6});
  }
  int observation_entries() const override { return model_->nq - 1 + model_->nv; }
  void observe(double* obs) const override {
    observe_qpos_qvel(obs, 1, 10.0);
  }  // qpos without x, then qvel clipped to [-10, 10]
};

}  // namespace

std::unique_ptr<MujocoTask> make_hopper(const TaskOptions& options) { return std::make_unique<Hopper>(options); }

}  // namespace rl
