# libFuzzer harnesses, one per parser of outside input (README.md in this folder). Built only with
# -DRL_FUZZ=ON and clang: the fuzz preset. Tests, label "fuzz": each harness replays its committed
# corpus and regression inputs once, then fuzzes for RL_FUZZ_SECONDS from them.
set(RL_FUZZ_SECONDS 10 CACHE STRING "seconds each harness fuzzes in its fuzz_*_run test")

set(harnesses tensor_file checkpoint_manifest mdp_file number_rows config experiment)
foreach(h ${harnesses})
  add_executable(fuzz_${h} fuzz_${h}.cpp)
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_tensor_file PRIVATE solutions_03_neural_networks)
target_link_libraries(fuzz_checkpoint_manifest PRIVATE rl_common)
target_link_libraries(fuzz_mdp_file PRIVATE rl_common)
target_link_libraries(fuzz_number_rows PRIVATE rl_common)
target_link_libraries(fuzz_config PRIVATE solutions_07_td3)
target_sources(fuzz_experiment PRIVATE ${CMAKE_SOURCE_DIR}/chapters/10_experiments/experiment.cpp)
target_link_libraries(fuzz_experiment PRIVATE solutions_05_mujoco_tasks)
target_compile_definitions(fuzz_experiment PRIVATE RL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_custom_target(fuzzers)
foreach(h ${harnesses})
  add_dependencies(fuzzers fuzz_${h})
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
  endif()
  # New inputs go to the build folder (the first folder given), crashes to artifacts/; the
  # committed folders are only read.
  set(found ${CMAKE_CURRENT_BINARY_DIR}/found/${h})
  file(MAKE_DIRECTORY ${found} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  set(options -rss_limit_mb=2048 -timeout=10 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${h}-)
  add_test(NAME fuzz_${h}_replay COMMAND fuzz_${h} ${options} -runs=0 ${inputs})
  add_test(NAME fuzz_${h}_run COMMAND fuzz_${h} ${options} -seed=1 -max_total_time=${RL_FUZZ_SECONDS} ${found} ${inputs})
  set_tests_properties(fuzz_${h}_replay fuzz_${h}_run PROPERTIES LABELS "fuzz")
endforeach()
