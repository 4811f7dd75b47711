# bench_td3_update: the network layer's TD3 step against the GEMM limit and PyTorch (a command, not a test).
# The step itself is a library of its own, so tests/unit/test_nn_alloc.cpp checks the very step the
# benchmark times (and needs no BLAS).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)
add_library(rl_td3_step STATIC td3_step.cpp)
target_include_directories(rl_td3_step PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_td3_step PUBLIC solutions_07_td3)
add_executable(bench_td3_update bench_td3_update.cpp gemm_step.cpp)
target_link_libraries(bench_td3_update PRIVATE rl_td3_step PkgConfig::OPENBLAS)
target_compile_definitions(bench_td3_update PRIVATE RL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
