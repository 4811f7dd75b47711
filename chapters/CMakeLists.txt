# One executable per chapter, twice: chNN_name (solutions) and chNN_name_mine (the learner's code).
rl_chapter(ch01_value_iteration 01_value_iteration SOURCES main.cpp)
rl_chapter(ch02_policy_iteration 02_policy_iteration SOURCES main.cpp LINK solutions_01_value_iteration)
rl_chapter(ch03_neural_networks 03_neural_networks SOURCES main.cpp)
rl_chapter(ch04_dqn 04_dqn SOURCES main.cpp)
rl_chapter(ch05_mujoco_tasks 05_mujoco_tasks SOURCES main.cpp)
rl_chapter(ch06_ddpg 06_ddpg SOURCES main.cpp)
rl_chapter(ch07_td3 07_td3 SOURCES main.cpp)
rl_chapter(ch08_random_walk 08_random_walk SOURCES main.cpp)
rl_chapter(ch09_conservative_td3 09_conservative_td3 SOURCES main.cpp)

# Chapter 10: the experiments engine (no learner's twin: its exercise is in common/stats).
find_package(tomlplusplus 3 REQUIRED CONFIG)
add_executable(ch10_experiments
  10_experiments/main.cpp 10_experiments/experiment.cpp 10_experiments/runner.cpp 10_experiments/slurm.cpp
  10_experiments/estimate.cpp 10_experiments/collect.cpp)
target_link_libraries(ch10_experiments PRIVATE solutions_05_mujoco_tasks tomlplusplus::tomlplusplus)  # rl::task_names()
target_include_directories(ch10_experiments PRIVATE ${CMAKE_SOURCE_DIR}/chapters)
target_compile_definitions(ch10_experiments PRIVATE RL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The executables a sweep runs are built beside it, so `ch10_experiments run` can copy them.
add_dependencies(ch10_experiments ch06_ddpg ch07_td3 ch09_conservative_td3)
