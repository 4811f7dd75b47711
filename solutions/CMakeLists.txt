# The algorithm code of every chapter, with its exercise regions: the single source of truth.
# Each library is built twice, from solutions/ and from the learner's exercises/ (cmake/exercises.cmake).
rl_exercise_library(01_value_iteration SOURCES value_iteration.cpp)
rl_exercise_library(02_policy_iteration SOURCES policy_iteration.cpp LINK solutions_01_value_iteration)
# The network layer: common/nn plus the three functions a learner writes in chapter 03. Every deep
# RL chapter links solutions_03_neural_networks.
rl_exercise_library(03_neural_networks SOURCES backward.cpp adam_update.cpp
  COMMON common/nn/backend.cpp common/nn/matmul.cpp common/nn/linear.cpp common/nn/activations.cpp common/nn/mlp.cpp common/nn/loss.cpp
         common/nn/adam.cpp common/nn/params.cpp common/nn/serialize.cpp common/nn/gradcheck.cpp
  # oneDNN's kernels (nn/matmul.cpp); gomp for omp_set_num_threads (oneDNN's threads are OpenMP's)
  LINK DNNL::dnnl gomp)
rl_exercise_library(04_dqn SOURCES dqn.cpp sum_tree.cpp LINK solutions_03_neural_networks)
if(RL_LIGHT)  # the light build ends here: chapters 01-04
  return()
endif()
# The MuJoCo task layer (common/tasks, common/rl/evaluation) plus Hopper's and InvertedDoublePendulum's rules,
# which a learner writes in chapter 05. Every chapter from 05 on links solutions_05_mujoco_tasks.
find_package(Threads REQUIRED)
rl_exercise_library(05_mujoco_tasks SOURCES hopper_rules.cpp pendulum_rules.cpp
  COMMON common/tasks/mujoco_task.cpp common/tasks/task_list.cpp common/tasks/hopper.cpp
         common/tasks/walker2d.cpp common/tasks/half_cheetah.cpp common/tasks/ant.cpp
         common/tasks/inverted_pendulum.cpp common/tasks/inverted_double_pendulum.cpp
         common/rl/evaluation.cpp
  LINK mujoco::mujoco Threads::Threads)
foreach(kind solutions exercises)
  # The task models are read from the source tree (or from $RL_TASK_MODELS).
  target_compile_definitions(${kind}_05_mujoco_tasks PRIVATE RL_TASK_MODEL_DIR="${CMAKE_SOURCE_DIR}/common/tasks")
endforeach()
# DDPG: the critic target, the actor update and the composed gradient step (Agent::train) are exercises;
# the critic, the agent's parts and the training loop (shared by chapters 07 and 09) are in chapters/06_ddpg/.
rl_exercise_library(06_ddpg SOURCES ddpg.cpp
  COMMON chapters/06_ddpg/agent.cpp chapters/06_ddpg/critic.cpp chapters/06_ddpg/ddpg_agent.cpp chapters/06_ddpg/train_loop.cpp
  LINK solutions_03_neural_networks solutions_05_mujoco_tasks)
rl_exercise_library(07_td3 SOURCES td3.cpp COMMON chapters/07_td3/td3_agent.cpp LINK solutions_06_ddpg)
# The random walk of Proposition 1: the closed form, the transition matrix and power iteration are the exercises.
rl_exercise_library(08_random_walk SOURCES closed_form.cpp chain.cpp COMMON chapters/08_random_walk/random_walk.cpp)
# Conservative TD3: Welch's test (9.1), the conservative update (9.2) and the paired test (9.3) are exercises; the other
# swap criteria (common/stats), the rule's hooks and its gradient step (chapters/09_conservative_td3) are not.
rl_exercise_library(09_conservative_td3 SOURCES welch.cpp conservative_step.cpp paired.cpp
  COMMON common/stats/swap_test.cpp common/stats/criterion_settings.cpp chapters/09_conservative_td3/conservative.cpp
         chapters/09_conservative_td3/conservative_update.cpp
  LINK solutions_07_td3 Boost::headers)
# Chapter 10's statistics (common/stats/robust.hpp): the interquartile mean (10.1) and the
# stratified bootstrap (10.2) are exercises; the experiments engine is in chapters/10_experiments/.
find_package(tomlplusplus 3 REQUIRED CONFIG)
rl_exercise_library(10_experiments SOURCES robust.cpp LINK solutions_05_mujoco_tasks Boost::headers tomlplusplus::tomlplusplus)
