// Walker2d-v2: a planar biped rewarded for walking forward (model: walker2d.xml).
// obs (17) = qpos[1:9] (height, torso angle, right thigh/leg/foot, left thigh/leg/foot),
// clip(qvel[0:9], -10, 10). Ends when the height leaves (0.8, 2.0) or the angle leaves (-1, 1).
#include <algorithm>

#include <mujoco/mujoco.h>

#include "tasks/task_list.hpp"

namespace rl {
namespace {

class Walker2d final : public MujocoTask {
 public:
  explicit Walker2d(const TaskOptions& options)
      : MujocoTask({"Walker2d", "walker2d.xml", 17, 4, {0.005, VelocityNoise::uniform}}, options) {}
  std::unique_ptr<MujocoTask> clone() const override { return std::make_unique<Walker2d>(*this); }

  std::vector<std::string> observation_names() const override {
    return {"rootz", "rooty", "thigh", "leg", "foot", "thigh_left", "leg_left", "foot_left",
            "v_rootx", "v_rootz", "v_rooty", "v_thigh", "v_leg", "v_foot", "v_thigh_left", "v_leg_left", "v_foot_left"};
  }

 private:
  void reward_and_done(std::span<const double> action, double x_before, StepResult& r) const override {
    r.terms.forward = (data_->qpos[0] - x_before) / dt();
    r.terms.healthy = 1.0;
    r.terms.control = -1e-3 * squared_norm(action);
    const double height = data_->qpos[1], angle = data_->qpos[2];
    // NOTE: v2 has no finiteness check here; a NaN height fails the comparisons and ends the episode.
    r.terminated = !(height > 0.8 && height < 2.0 && angle > -1.0 && angle < 1.0);
  }
  int observation_entries() const override { return model_->nq - 1 + model_->nv; }
  void observe(double* obs) const override {
    observe_qpos_qvel(obs, 1, 10.0);
  }  // qpos without x, then qvel clipped to [-10, 10]
};

}  // namespace

std::unique_ptr<MujocoTask> make_walker2d(const TaskOptions& options) { return std::make_unique<Walker2d>(options); }

}  // namespace rl
