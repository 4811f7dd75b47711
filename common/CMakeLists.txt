# rl_common: what two or more chapters share. One library; a folder per concern.
add_library(rl_common STATIC
  io/atomic_file.cpp
  io/build_info.cpp
  io/checkpoint_folder.cpp
  io/cli.cpp
  io/csv.cpp
  io/number_rows.cpp
  io/process.cpp
  io/progress.cpp
  io/run_folder.cpp
  io/stop_signal.cpp
  random/rng.cpp
  rl/replay_buffer.cpp
  stats/summary.cpp
  tabular/mdp.cpp
  tabular/mdp_file.cpp
  tabular/task_options.cpp
  tasks/cartpole.cpp
)
add_dependencies(rl_common build_info_header)
target_include_directories(rl_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(rl_common PRIVATE RL_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
# Eigen puts a product's packing buffers on the stack when they are smaller than this, instead of
# malloc'ing and freeing them on every product: 2 MiB covers every product of the deep RL chapters
# (a 256x256 block is 256 KiB), so a training step makes no heap allocation (common/nn/README.md).
# It must be the same in every translation unit, hence PUBLIC.
target_compile_definitions(rl_common PUBLIC EIGEN_STACK_ALLOCATION_LIMIT=2097152)
target_link_libraries(rl_common
  PUBLIC Eigen3::Eigen fmt::fmt CLI11::CLI11 nlohmann_json::nlohmann_json rl_warnings
  PRIVATE Boost::headers)
if(RL_LIGHT)  # build_info records MuJoCo's version when there is one
  target_compile_definitions(rl_common PRIVATE RL_NO_MUJOCO)
else()
  target_link_libraries(rl_common PRIVATE mujoco::mujoco)
endif()
