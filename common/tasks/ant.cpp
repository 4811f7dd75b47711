// Ant-v2: a four-legged robot on a free joint, rewarded for moving in +x (model: ant.xml).
// obs (111) = qpos[2:15] (torso height, orientation quaternion w x y z, hip_1, ankle_1, ...,
// hip_4, ankle_4), qvel[0:14] unclipped, clip(cfrc_ext, -1, 1) of all 14 bodies (world included),
// six numbers per body (torque x y z, force x y z). Ends unless 0.2 <= torso height <= 1.0.
// NOTE: cfrc_ext needs mj_rnePostConstraint under MuJoCo 2.x (TaskOptions::contact_forces).
#include <algorithm>
#include <cmath>

#include <mujoco/mujoco.h>

#include "tasks/task_list.hpp"

namespace rl {
namespace {

class Ant final : public MujocoTask {
 public:
  explicit Ant(const TaskOptions& options)
      : MujocoTask({"Ant", "ant.xml", 111, 5, {0.1, VelocityNoise::normal}}, options) {
    torso_ = body_id("torso");
  }
  std::unique_ptr<MujocoTask> clone() const override { return std::make_unique<Ant>(*this); }

  std::vector<std::string> observation_names() const override {
    std::vector<std::string> n = {"torso_z", "quat_w", "quat_x", "quat_y", "quat_z"};
    const char* joints[] = {"hip_1", "ankle_1", "hip_2", "ankle_2", "hip_3", "ankle_3", "hip_4", "ankle_4"};
    for (const char* j : joints) n.emplace_back(j);
    for (const char* v : {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"}) n.emplace_back(v);
    for (const char* j : joints) n.push_back(std::string("v_") + j);
    const char* parts[] = {"torque_x", "torque_y", "torque_z", "force_x", "force_y", "force_z"};
    for (int b = 0; b < model_->nbody; ++b)
      for (const char* p : parts) n.push_back(std::string("cfrc_") + mj_id2name(model_.get(), mjOBJ_BODY, b) + "_" + p);
    return n;
  }

 private:
  // v2 reads the torso's position through get_body_com, which is data.xpos (the body frame).
  double progress_x() const override { return data_->xpos[3 * torso_]; }
  bool needs_contact_forces() const override { return true; }
  void reward_and_done(std::span<const double> action, double x_before, StepResult& r) const override {
    r.terms.forward = (progress_x() - x_before) / dt();
    r.terms.control = -0.5 * squared_norm(action);
    double contact = 0;
    for (int i = 0; i < 6 * model_->nbody; ++i) {
      const double f = std::clamp(data_->cfrc_ext[i], -1.0, 1.0);
      contact += f * f;
    }
    r.terms.contact = -0.5 * 1e-3 * contact;
    r.terms.healthy = 1.0;
    bool finite = true;
    for (int i = 0; i < model_->nq; ++i) finite = finite && std::isfinite(data_->qpos[i]);
    for (int i = 0; i < model_->nv; ++i) finite = finite && std::isfinite(data_->qvel[i]);
    const double z = data_->qpos[2];
    r.terminated = !(finite && z >= 0.2 && z <= 1.0);
  }
  int observation_entries() const override { return model_->nq - 2 + model_->nv + 6 * model_->nbody; }
  void observe(double* obs) const override {  // qpos without x and y, qvel, cfrc_ext clipped to [-1, 1]
    int k = 0;
    for (int i = 2; i < model_->nq; ++i) obs[k++] = data_->qpos[i];
    for (int i = 0; i < model_->nv; ++i) obs[k++] = data_->qvel[i];
    for (int i = 0; i < 6 * model_->nbody; ++i) obs[k++] = std::clamp(data_->cfrc_ext[i], -1.0, 1.0);
  }
  int torso_ = 1;
};

}  // namespace

std::unique_ptr<MujocoTask> make_ant(const TaskOptions& options) { return std::make_unique<Ant>(options); }

}  // namespace rl
