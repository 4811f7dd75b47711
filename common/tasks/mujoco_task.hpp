// The MuJoCo task layer: one interface for the paper's six Gym "-v2" tasks (Hopper, Walker2d,
// HalfCheetah, Ant, InvertedPendulum, InvertedDoublePendulum). Each task is a subclass in its own
// file, with its MJCF model beside it (common/tasks/<name>.xml); chapter 05 explains every task.
//
//   auto task = rl::make_task("Hopper");            // loads common/tasks/hopper.xml
//   rl::Rng rng = rl::Rng::stream(seed, "train/reset");
//   task->reset(rng);                                // v2's reset noise
//   const rl::StepResult r = task->step(action);     // action: act_dim() numbers
//   task->observation();                             // obs_dim() numbers, v2's order
//
// What v2 means here, exactly (docs/reference/tasks.md section 0):
// - reset = mj_resetData, then qpos = qpos0 + noise, qvel = noise, then mj_forward.
// - step: ctrl = action (not clipped; MuJoCo clamps it to ctrlrange), then frame_skip mj_step calls.
//   Positions read after mj_step (xpos, site_xpos) are those of the last substep's start, as in
//   mujoco-py. The costs use the action as given, unclipped.
// - The 1000-step time limit is truncation; `terminated` is the task's own end. A step can be both
//   the 1000th and a termination: then terminated is true and truncated is false (gym's TimeLimit).
// - A simulator that blows up (MuJoCo finds NaN or huge values in qpos, qvel or qacc and resets
//   its data) ends the episode: terminated and unstable are true, and the step's reward is 0 (its
//   terms would compare unrelated states). mujoco-py raised an exception here.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "random/rng.hpp"

struct mjModel_;
struct mjData_;

namespace rl {

class CheckpointState;

// The terms of one step's reward, for logging. reward = forward + healthy + distance + velocity
// + control + contact, where the costs (control, contact, distance, velocity) are <= 0.
struct RewardTerms {
  double forward = 0;   // progress: (x_after - x_before) / dt
  double healthy = 0;   // alive bonus (paid on every step, the terminating one included, as in v2)
  double control = 0;   // -c * sum(action^2)
  double contact = 0;   // Ant: -5e-4 * sum(clip(cfrc_ext, -1, 1)^2)
  double distance = 0;  // InvertedDoublePendulum: -(0.01 x^2 + (y - 2)^2) of the tip
  double velocity = 0;  // InvertedDoublePendulum: -(1e-3 w1^2 + 5e-3 w2^2)
  double sum() const { return forward + healthy + control + contact + distance + velocity; }
};

struct StepResult {
  double reward = 0;
  bool terminated = false;  // the task ended the episode: do not bootstrap
  bool truncated = false;   // the time limit ended it: bootstrap from the observation
  bool unstable = false;    // the simulation blew up (also terminated); see the header comment
  RewardTerms terms;
};

struct TaskOptions {
  std::string model_path;       // empty: the task's own MJCF file in common/tasks/
  bool reset_noise = true;      // false: every reset starts exactly at the reference pose, at rest
  bool contact_forces = true;   // Ant: fill cfrc_ext with mj_rnePostConstraint, as v2 on MuJoCo 1.50
  int max_episode_steps = 1000; // Gym's TimeLimit for all six tasks
};

// Everything that decides the future of an episode: enough to continue it bit for bit.
struct TaskState {
  int steps = 0;                       // steps taken in this episode
  bool done = true;                    // the episode has ended (reset before stepping again)
  double time = 0;
  std::vector<double> qpos, qvel, act, ctrl, qacc_warmstart;
  double x_before = 0;                 // the position the next step's forward reward starts from
  std::vector<double> obs;             // the current observation
};

class MujocoTask {
 public:
  virtual ~MujocoTask();
  MujocoTask& operator=(const MujocoTask&) = delete;
  // An independent copy in the same state, sharing the (read-only) compiled model.
  virtual std::unique_ptr<MujocoTask> clone() const = 0;

  const std::string& name() const { return name_; }
  int obs_dim() const { return obs_dim_; }
  // The entries observe() writes, from the model's sizes; make_task checks them once against
  // obs_dim, so that a model and its task's code that disagree fail there, naming the task.
  virtual int observation_entries() const = 0;
  int act_dim() const;
  const std::vector<double>& act_low() const { return act_low_; }
  const std::vector<double>& act_high() const { return act_high_; }
  double timestep() const;
  int frame_skip() const { return frame_skip_; }
  double dt() const { return timestep() * frame_skip_; }  // the reward's time step
  int max_episode_steps() const { return options_.max_episode_steps; }
  const TaskOptions& options() const { return options_; }

  // Starts an episode (v2's reset noise from `rng`, unless options().reset_noise is false).
  void reset(Rng& rng);
  // One environment step: frame_skip simulator steps with ctrl = action. Throws
  // std::invalid_argument if the action has the wrong size or a NaN or infinite entry, and
  // std::logic_error if the episode has ended.
  StepResult step(std::span<const double> action);
  StepResult step(std::span<const float> action);

  const std::vector<double>& observation() const { return obs_; }
  // What each observation entry is, in order (for chapter 05 and `tasks info`).
  virtual std::vector<std::string> observation_names() const = 0;
  int steps() const { return steps_; }
  bool done() const { return done_; }

  TaskState state() const;
  void set_state(const TaskState& state);  // throws std::invalid_argument on wrong sizes
  // Registers the episode in progress (state()) under "task.*" for the loop's checkpoints: taken at
  // each save, put back with set_state at the end of each load. The task must outlive `checkpoint`.
  void checkpoint(CheckpointState& checkpoint);
  // For tests and chapter 05: put the simulator at (qpos, qvel) now, as reset does after its noise.
  void set_qpos_qvel(std::span<const double> qpos, std::span<const double> qvel);

  // The compiled model and the simulator data, for inspection (tests, `tasks info`, `tasks speed`).
  const mjModel_* model() const { return model_.get(); }
  const mjData_* data() const { return data_; }
  // The raw loop `tasks speed` compares against: frame_skip mj_step calls (and, where the task
  // needs it, mj_rnePostConstraint), with ctrl = action, nothing else.
  void raw_step(std::span<const double> action);

 protected:
  // v2's reset_model, as data: qpos = qpos0 + U(-scale, scale) on every coordinate (Ant's raw
  // quaternion included, not renormalised), then qvel = U(-scale, scale) or scale * N(0, 1).
  enum class VelocityNoise { uniform, normal };
  struct ResetNoise {
    double scale = 0;
    VelocityNoise velocity = VelocityNoise::uniform;
  };
  struct Spec {
    std::string name;          // the task's name (Hopper, ...)
    std::string model_file;    // its MJCF file's name in common/tasks/
    int obs_dim = 0;
    int frame_skip = 1;
    ResetNoise reset_noise;
  };
  MujocoTask(const Spec& spec, const TaskOptions& options);
  MujocoTask(const MujocoTask& other);

  // The coordinate whose change over a step is the forward reward (qpos[0], or Ant's torso xpos).
  virtual double progress_x() const;
  // Reward terms and termination, called after the simulator steps.
  virtual void reward_and_done(std::span<const double> action, double x_before, StepResult& result) const = 0;
  // Writes the observation_entries() entries of the observation.
  virtual void observe(double* obs) const = 0;
  virtual bool needs_contact_forces() const { return false; }

  // Helpers for subclasses.
  static double squared_norm(std::span<const double> a);
  // The observation of four of the tasks: qpos from index `first` on, then qvel, clipped to
  // [-clip, clip] when clip > 0; nq - first + nv entries.
  void observe_qpos_qvel(double* obs, int first, double clip) const;
  int body_id(const char* name) const;
  int site_id(const char* name) const;

  std::shared_ptr<mjModel_> model_;
  mjData_* data_ = nullptr;

 private:
  template <class T>
  StepResult step_impl(std::span<const T> action);
  void simulate(std::span<const double> action);
  void add_reset_noise(Rng& rng);

  std::string name_;
  int obs_dim_ = 0;
  int frame_skip_ = 1;
  ResetNoise reset_noise_;
  TaskOptions options_;
  std::vector<double> act_low_, act_high_;
  std::vector<double> obs_, action_buffer_;
  int steps_ = 0;
  bool done_ = true;
  double x_before_ = 0;
};

// The six task names, in the paper's order, and a factory. make_task throws rl::UsageError for an
// unknown name (listing the known ones) and std::runtime_error with MuJoCo's message and the path
// for a model that is missing or does not compile.
const std::vector<std::string>& task_names();
std::unique_ptr<MujocoTask> make_task(std::string_view name, const TaskOptions& options = {});
// The folder the task models are loaded from: $RL_TASK_MODELS if set, else the source tree's.
std::string task_model_dir();

}  // namespace rl
