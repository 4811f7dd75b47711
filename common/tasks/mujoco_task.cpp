// The shared part of the six MuJoCo tasks: loading, reset, stepping, the time limit, state.
#include "tasks/mujoco_task.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "core/error.hpp"
#include "io/checkpoint_state.hpp"

namespace rl {
namespace {

// MuJoCo prints warnings and writes MUJOCO_LOG.TXT into the working directory by default. We read
// the warning counters in mjData instead (an instability ends the episode, see the header), so
// the text is not needed; a silent handler keeps batch logs and run folders clean.
void silence_mujoco_warnings() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = [](const char*) {}; });
}

int bad_state_warnings(const mjData* d) {
  return d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number +
         d->warning[mjWARN_BADQACC].number;
}

}  // namespace

std::string task_model_dir() {
  if (const char* dir = std::getenv("RL_TASK_MODELS"); dir && *dir) return dir;
  return RL_TASK_MODEL_DIR;
}

MujocoTask::MujocoTask(const Spec& spec, const TaskOptions& options)
    : name_(spec.name),
      obs_dim_(spec.obs_dim),
      frame_skip_(spec.frame_skip),
      reset_noise_(spec.reset_noise),
      options_(options) {
  silence_mujoco_warnings();
  if (options_.max_episode_steps < 1)
    throw UsageError(fmt::format("{}: max_episode_steps must be >= 1, got {}", name_, options_.max_episode_steps));
  const std::string path =
      options_.model_path.empty() ? task_model_dir() + "/" + spec.model_file : options_.model_path;
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (!m) throw std::runtime_error(fmt::format("{}: cannot load the model {}: {}", name_, path, error));
  model_ = std::shared_ptr<mjModel>(m, [](mjModel* p) { mj_deleteModel(p); });
  data_ = mj_makeData(m);
  if (!data_) throw std::runtime_error(fmt::format("{}: cannot allocate simulator data for {}", name_, path));
  for (int i = 0; i < m->nu; ++i) {
    act_low_.push_back(m->actuator_ctrlrange[2 * i]);
    act_high_.push_back(m->actuator_ctrlrange[2 * i + 1]);
  }
  obs_.assign(obs_dim_, 0.0);
  action_buffer_.assign(m->nu, 0.0);
}

MujocoTask::MujocoTask(const MujocoTask& other)
    : model_(other.model_),
      name_(other.name_),
      obs_dim_(other.obs_dim_),
      frame_skip_(other.frame_skip_),
      reset_noise_(other.reset_noise_),
      options_(other.options_),
      act_low_(other.act_low_),
      act_high_(other.act_high_),
      obs_(other.obs_),
      action_buffer_(other.action_buffer_),
      steps_(other.steps_),
      done_(other.done_),
      x_before_(other.x_before_) {
  data_ = mj_makeData(model_.get());
  if (!data_) throw std::runtime_error(name_ + ": cannot allocate simulator data");
  mj_copyData(data_, model_.get(), other.data_);
}

MujocoTask::~MujocoTask() {
  if (data_) mj_deleteData(data_);
}

int MujocoTask::act_dim() const { return model_->nu; }
double MujocoTask::timestep() const { return model_->opt.timestep; }

double MujocoTask::progress_x() const { return data_->qpos[0]; }

void MujocoTask::observe_qpos_qvel(double* obs, int first, double clip) const {
  int k = 0;
  for (int i = first; i < model_->nq; ++i) obs[k++] = data_->qpos[i];
  for (int i = 0; i < model_->nv; ++i) obs[k++] = clip > 0 ? std::clamp(data_->qvel[i], -clip, clip) : data_->qvel[i];
}

void MujocoTask::reset(Rng& rng) {
  const mjModel* m = model_.get();
  mj_resetData(m, data_);
  if (options_.reset_noise) add_reset_noise(rng);
  mj_forward(m, data_);
  if (needs_contact_forces() && options_.contact_forces) mj_rnePostConstraint(m, data_);
  steps_ = 0;
  done_ = false;
  x_before_ = progress_x();
  observe(obs_.data());
}

void MujocoTask::set_qpos_qvel(std::span<const double> qpos, std::span<const double> qvel) {
  const mjModel* m = model_.get();
  if (qpos.size() != static_cast<std::size_t>(m->nq) || qvel.size() != static_cast<std::size_t>(m->nv))
    throw std::invalid_argument(fmt::format("{}: set_qpos_qvel needs {} and {} values, got {} and {}", name_,
                                            m->nq, m->nv, qpos.size(), qvel.size()));
  std::memcpy(data_->qpos, qpos.data(), qpos.size() * sizeof(double));
  std::memcpy(data_->qvel, qvel.data(), qvel.size() * sizeof(double));
  mj_forward(m, data_);
  if (needs_contact_forces() && options_.contact_forces) mj_rnePostConstraint(m, data_);
  x_before_ = progress_x();
  observe(obs_.data());
}

void MujocoTask::simulate(std::span<const double> action) {
  const mjModel* m = model_.get();
  std::memcpy(data_->ctrl, action.data(), action.size() * sizeof(double));
  for (int k = 0; k < frame_skip_; ++k) mj_step(m, data_);
  // NOTE: MuJoCo >= 2.0 computes cfrc_ext only on request; v2 ran on MuJoCo 1.50, which always
  // did. One call after the frame-skip steps, as gym's later MuJoCo bindings do (chapter 05).
  if (needs_contact_forces() && options_.contact_forces) mj_rnePostConstraint(m, data_);
}

void MujocoTask::raw_step(std::span<const double> action) { simulate(action); }

template <class T>
StepResult MujocoTask::step_impl(std::span<const T> action) {
  if (done_) throw std::logic_error(name_ + ": step after the episode ended; call reset first");
  if (action.size() != action_buffer_.size())
    throw std::invalid_argument(
        fmt::format("{}: the action has {} entries, expected {}", name_, action.size(), action_buffer_.size()));
  for (std::size_t i = 0; i < action.size(); ++i) {
    const double a = static_cast<double>(action[i]);
    if (!std::isfinite(a))
      throw std::invalid_argument(fmt::format("{}: action entry {} is {}; actions must be finite", name_, i, a));
    action_buffer_[i] = a;
  }
  const int warnings_before = bad_state_warnings(data_);
  simulate(action_buffer_);
  ++steps_;
  StepResult result;
  reward_and_done(action_buffer_, x_before_, result);
  result.reward = result.terms.sum();
  if (bad_state_warnings(data_) != warnings_before) {
    // MuJoCo has reset its data to qpos0, so the terms just computed compare unrelated states:
    // the step earns nothing and ends the episode.
    result.unstable = true;
    result.terminated = true;
    result.terms = RewardTerms{};
    result.reward = 0;
  }
  result.truncated = !result.terminated && steps_ >= options_.max_episode_steps;
  done_ = result.terminated || result.truncated;
  x_before_ = progress_x();
  observe(obs_.data());
  return result;
}

StepResult MujocoTask::step(std::span<const double> action) { return step_impl(action); }
StepResult MujocoTask::step(std::span<const float> action) { return step_impl(action); }

TaskState MujocoTask::state() const {
  const mjModel* m = model_.get();
  auto copy = [](const double* p, int n) { return std::vector<double>(p, p + n); };
  TaskState s;
  s.steps = steps_;
  s.done = done_;
  s.time = data_->time;
  s.qpos = copy(data_->qpos, m->nq);
  s.qvel = copy(data_->qvel, m->nv);
  s.act = copy(data_->act, m->na);
  s.ctrl = copy(data_->ctrl, m->nu);
  s.qacc_warmstart = copy(data_->qacc_warmstart, m->nv);
  s.x_before = x_before_;
  s.obs = obs_;
  return s;
}

void MujocoTask::set_state(const TaskState& s) {
  const mjModel* m = model_.get();
  auto check = [&](const std::vector<double>& v, int n, const char* what) {
    if (v.size() != static_cast<std::size_t>(n))
      throw std::invalid_argument(fmt::format("{}: the saved state's {} has {} values, expected {}", name_, what,
                                              v.size(), n));
  };
  check(s.qpos, m->nq, "qpos");
  check(s.qvel, m->nv, "qvel");
  check(s.act, m->na, "act");
  check(s.ctrl, m->nu, "ctrl");
  check(s.qacc_warmstart, m->nv, "qacc_warmstart");
  check(s.obs, obs_dim_, "observation");
  mj_resetData(m, data_);
  data_->time = s.time;
  auto put = [](double* dst, const std::vector<double>& v) {
    if (!v.empty()) std::memcpy(dst, v.data(), v.size() * sizeof(double));  // (act is empty: no actuator state)
  };
  put(data_->qpos, s.qpos);
  put(data_->qvel, s.qvel);
  put(data_->act, s.act);
  put(data_->ctrl, s.ctrl);
  // mj_forward recomputes everything derived from the state; it overwrites qacc_warmstart, which
  // the next step's constraint solver starts from, so the saved one goes back in afterwards.
  mj_forward(m, data_);
  put(data_->qacc_warmstart, s.qacc_warmstart);
  steps_ = s.steps;
  done_ = s.done;
  x_before_ = s.x_before;
  obs_ = s.obs;
}

void MujocoTask::checkpoint(CheckpointState& checkpoint) {
  struct Staged {
    TaskState s;
    std::int64_t steps = 0;
  };
  Staged& st = checkpoint.hold(Staged{state(), 0});  // sized now: the checkpoint points at the vectors
  st.s.obs.assign(obs_dim_, 0.0);
  checkpoint.i64("task.steps", st.steps);
  checkpoint.boolean("task.done", st.s.done);
  checkpoint.f64("task.time", st.s.time);
  checkpoint.f64s("task.qpos", st.s.qpos);
  checkpoint.f64s("task.qvel", st.s.qvel);
  checkpoint.f64s("task.act", st.s.act);
  checkpoint.f64s("task.ctrl", st.s.ctrl);
  checkpoint.f64s("task.qacc_warmstart", st.s.qacc_warmstart);
  checkpoint.f64("task.x_before", st.s.x_before);
  checkpoint.f64s("task.obs", st.s.obs);
  checkpoint.on_save_and_load(
      [this, &st] {  // copy in place: the checkpoint holds pointers into the vectors
        const TaskState now = state();
        for (auto [from, to] : {std::pair{&now.qpos, &st.s.qpos},
                                {&now.qvel, &st.s.qvel},
                                {&now.act, &st.s.act},
                                {&now.ctrl, &st.s.ctrl},
                                {&now.qacc_warmstart, &st.s.qacc_warmstart},
                                {&now.obs, &st.s.obs}})
          std::copy(from->begin(), from->end(), to->begin());
        st.s.time = now.time;
        st.s.x_before = now.x_before;
        st.s.done = now.done;
        st.steps = now.steps;
      },
      [this, &st] {
        st.s.steps = static_cast<int>(st.steps);
        set_state(st.s);
      });
}

void MujocoTask::add_reset_noise(Rng& rng) {
  const double s = reset_noise_.scale;
  for (int i = 0; i < model_->nq; ++i) data_->qpos[i] = model_->qpos0[i] + rng.uniform(-s, s);
  for (int i = 0; i < model_->nv; ++i)
    data_->qvel[i] = reset_noise_.velocity == VelocityNoise::normal ? s * rng.normal() : rng.uniform(-s, s);
}

double MujocoTask::squared_norm(std::span<const double> a) {
  double s = 0;
  for (double v : a) s += v * v;
  return s;
}

int MujocoTask::body_id(const char* name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_BODY, name);
  if (id < 0) throw std::runtime_error(fmt::format("{}: the model has no body named '{}'", name_, name));
  return id;
}

int MujocoTask::site_id(const char* name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_SITE, name);
  if (id < 0) throw std::runtime_error(fmt::format("{}: the model has no site named '{}'", name_, name));
  return id;
}

}  // namespace rl
