// HalfCheetah-v2: a planar cat rewarded for running forward (model: half_cheetah.xml).
// obs (17) = qpos[1:9] (rootz relative to the start, torso angle, bthigh, bshin, bfoot, fthigh,
// fshin, ffoot), qvel[0:9] unclipped. It never terminates: every episode lasts 1000 steps.
#include <mujoco/mujoco.h>

#include "tasks/task_list.hpp"

namespace rl {
namespace {

class HalfCheetah final : public MujocoTask {
 public:
  explicit HalfCheetah(const TaskOptions& options)
      : MujocoTask({"HalfCheetah", "half_cheetah.xml", 17, 5, {0.1, VelocityNoise::normal}}, options) {}
  std::unique_ptr<MujocoTask> clone() const override { return std::make_unique<HalfCheetah>(*this); }

  std::vector<std::string> observation_names() const override {
    return {"rootz", "rooty", "bthigh", "bshin", "bfoot", "fthigh", "fshin", "ffoot",
            "v_rootx", "v_rootz", "v_rooty", "v_bthigh", "v_bshin", "v_bfoot", "v_fthigh", "v_fshin", "v_ffoot"};
  }

 private:
  void reward_and_done(std::span<const double> action, double x_before, StepResult& r) const override {
    r.terms.forward = (data_->qpos[0] - x_before) / dt();
    r.terms.control = -0.1 * squared_norm(action);
    r.terminated = false;
  }
  int observation_entries() const override { return model_->nq - 1 + model_->nv; }
  void observe(double* obs) const override { observe_qpos_qvel(obs, 1, 0.0); }  // qpos without x, then qvel
};

}  // namespace

std::unique_ptr<MujocoTask> make_half_cheetah(const TaskOptions& options) {
  return std::make_unique<HalfCheetah>(options);
}

}  // namespace rl
