// The task names and the factory that maps a name to its task.
#include "tasks/task_list.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <stdexcept>

#include "core/error.hpp"

namespace rl {

const std::vector<std::string>& task_names() {
  static const std::vector<std::string> names = {"Hopper", "Walker2d", "HalfCheetah",
                                                 "Ant", "InvertedPendulum", "InvertedDoublePendulum"};
  return names;
}

namespace {
std::unique_ptr<MujocoTask> construct(std::string_view name, const TaskOptions& options) {
  if (name == "Hopper") return make_hopper(options);
  if (name == "Walker2d") return make_walker2d(options);
  if (name == "HalfCheetah") return make_half_cheetah(options);
  if (name == "Ant") return make_ant(options);
  if (name == "InvertedPendulum") return make_inverted_pendulum(options);
  if (name == "InvertedDoublePendulum") return make_inverted_double_pendulum(options);
  throw UsageError(fmt::format("unknown task '{}'; allowed: {}", name, fmt::join(task_names(), ", ")));
}
}  // namespace

std::unique_ptr<MujocoTask> make_task(std::string_view name, const TaskOptions& options) {
  auto task = construct(name, options);
  // Once per task: the code's observation and its model agree (else observe() would write past it).
  if (task->observation_entries() != task->obs_dim())
    throw std::logic_error(fmt::format("{}: its model gives {} observation entries, the task declares {}", name,
                                       task->observation_entries(), task->obs_dim()));
  return task;
}

}  // namespace rl
