# One executable per chapter, twice: chNN_name (solutions) and chNN_name_mine (the learner's code).
rl_chapter(ch01_value_iteration 01_value_iteration SOURCES main.cpp)
rl_chapter(ch02_policy_iteration 02_policy_iteration SOURCES main.cpp LINK solutions_01_value_iteration)
rl_chapter(ch03_neural_networks 03_neural_networks SOURCES main.cpp)
rl_chapter(ch04_dqn 04_dqn SOURCES main.cpp)
if(RL_LIGHT)  # the light build ends here: chapters 01-04
  return()
endif()
rl_chapter(ch05_mujoco_tasks 05_mujoco_tasks SOURCES main.cpp)
rl_chapter(ch06_ddpg 06_ddpg SOURCES main.cpp)
rl_chapter(ch07_td3 07_td3 SOURCES main.cpp)
rl_chapter(ch08_random_walk 08_random_walk SOURCES main.cpp)
rl_chapter(ch09_conservative_td3 09_conservative_td3 SOURCES main.cpp)

# Chapter 10: the experiments engine.
rl_chapter(ch10_experiments 10_experiments SOURCES main.cpp experiment.cpp runner.cpp slurm.cpp estimate.cpp collect.cpp claims.cpp)
foreach(exe ch10_experiments ch10_experiments_mine)
  target_compile_definitions(${exe} PRIVATE RL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # A sweep runs the executables built beside it: `ch10_experiments run` copies them.
  add_dependencies(${exe} ch06_ddpg ch07_td3 ch09_conservative_td3)
endforeach()
