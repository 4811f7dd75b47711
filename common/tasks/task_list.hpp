// The factories of the six MuJoCo tasks, one per file (hopper.cpp, ...). Code outside
// common/tasks/ uses make_task(name) from mujoco_task.hpp instead.
#pragma once

#include <memory>

#include "tasks/mujoco_task.hpp"

namespace rl {

std::unique_ptr<MujocoTask> make_hopper(const TaskOptions& options);
std::unique_ptr<MujocoTask> make_walker2d(const TaskOptions& options);
std::unique_ptr<MujocoTask> make_half_cheetah(const TaskOptions& options);
std::unique_ptr<MujocoTask> make_ant(const TaskOptions& options);
std::unique_ptr<MujocoTask> make_inverted_pendulum(const TaskOptions& options);
std::unique_ptr<MujocoTask> make_inverted_double_pendulum(const TaskOptions& options);

}  // namespace rl
