# Tests. Labels: unit (common/ and tools), exercise (the exercise tests, built twice, and the
# exercise system's own checks), smoke (every executable, and bad input), slow (learning runs; not in CI).
add_library(rl_doctest_main STATIC doctest_main.cpp)
target_link_libraries(rl_doctest_main PUBLIC doctest::doctest rl_common)

# rl_unit_test(TEST PROGRAM SOURCES... LINK...): a doctest program and its test, labelled unit.
function(rl_unit_test name program)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_executable(${program} ${ARG_SOURCES})
  target_link_libraries(${program} PRIVATE rl_doctest_main ${ARG_LINK})
  add_test(NAME ${name} COMMAND ${program})
  set_tests_properties(${name} PROPERTIES LABELS "unit")
endfunction()

rl_unit_test(unit test_common
  SOURCES unit/test_rng.cpp unit/test_cli.cpp unit/test_io.cpp unit/test_progress.cpp unit/test_mdp.cpp
          unit/test_exercise_markers.cpp unit/test_rl.cpp unit/test_summary.cpp
  LINK rl_exercise_markers)
target_compile_definitions(test_common PRIVATE RL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The network layer beyond its exercises.
rl_unit_test(unit_nn test_nn SOURCES unit/test_nn.cpp LINK solutions_03_neural_networks)
# Its two backends (Eigen, oneDNN) against each other, and the gradient checks on both.
rl_unit_test(unit_nn_backend test_nn_backend SOURCES unit/test_nn_backend.cpp LINK solutions_03_neural_networks)
if(NOT RL_SANITIZE AND NOT RL_LIGHT)  # the sanitizers own malloc; this test replaces it to count allocations
  rl_unit_test(unit_nn_no_allocation test_nn_alloc SOURCES unit/test_nn_alloc.cpp LINK rl_td3_step)
endif()

# The exercise tests: one file per chapter, built against solutions/ and against exercises/.
rl_exercise_tests(ch01 01_value_iteration SOURCES exercises/ch01_value_iteration.cpp)
rl_exercise_tests(ch02 02_policy_iteration SOURCES exercises/ch02_policy_iteration.cpp)
rl_exercise_tests(ch03 03_neural_networks SOURCES exercises/ch03_neural_networks.cpp)
rl_exercise_tests(ch04 04_dqn SOURCES exercises/ch04_dqn.cpp)
set(built_chapters ch01 ch02 ch03 ch04)

if(NOT RL_LIGHT)  # the tests of chapters 05-10 and of the tools that need them
  # The statistics of chapter 10 (common/stats/robust.hpp), against an oracle made once with
  # scipy, numpy and mpmath (tests/data/stats/make_oracle.py); the test itself needs no Python.
  rl_unit_test(unit_stats_robust test_stats_robust SOURCES unit/test_stats_robust.cpp LINK solutions_10_experiments)
  target_include_directories(test_stats_robust PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_stats_robust PRIVATE RL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

  # The MuJoCo tasks and the batched evaluator.
  rl_unit_test(unit_tasks test_tasks SOURCES unit/test_tasks.cpp LINK solutions_05_mujoco_tasks)

  # DDPG and TD3 beyond their exercises, and the checkpoint machinery.
  rl_unit_test(unit_actor_critic test_actor_critic SOURCES unit/test_actor_critic.cpp LINK solutions_07_td3)

  # The swap criteria of chapter 09.
  rl_unit_test(unit_swap_criteria test_swap_criteria SOURCES unit/test_swap_criteria.cpp LINK solutions_09_conservative_td3)
  # Chapter 09's gradient step: the trust region (9.7) and ConservativeRule::train.
  rl_unit_test(unit_conservative_update test_conservative_update SOURCES unit/test_conservative_update.cpp LINK solutions_09_conservative_td3)

  rl_exercise_tests(ch05 05_mujoco_tasks SOURCES exercises/ch05_mujoco_tasks.cpp)
  rl_exercise_tests(ch06 06_ddpg SOURCES exercises/ch06_ddpg.cpp)
  rl_exercise_tests(ch07 07_td3 SOURCES exercises/ch07_td3.cpp)
  rl_exercise_tests(ch08 08_random_walk SOURCES exercises/ch08_random_walk.cpp)
  rl_exercise_tests(ch09 09_conservative_td3 SOURCES exercises/ch09_conservative_td3.cpp)
  rl_exercise_tests(ch10 10_experiments SOURCES exercises/ch10_experiments.cpp)
  foreach(t test_ch10 test_ch10_mine)  # the oracle in tests/data/stats and tests/unit/stats_test.hpp
    target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${t} PRIVATE RL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  endforeach()
  list(APPEND built_chapters ch05 ch06 ch07 ch08 ch09 ch10)
endif()

# The exercise system: exercises/ is what solutions/ generates; every shipped exercise fails;
# every solution passes (the checker itself runs the tests, as a learner would).
add_test(NAME exercises_up_to_date COMMAND exgen --root ${CMAKE_SOURCE_DIR} --check)
add_test(NAME exercises_fail_as_shipped COMMAND check --shipped --no-build)
add_test(NAME exercises_solutions_pass COMMAND check --shipped --solutions --no-build)
set_tests_properties(exercises_up_to_date exercises_fail_as_shipped exercises_solutions_pass
  PROPERTIES LABELS "exercise")

# Every labelled listing in a chapter text is the code it names.
file(GLOB chapter_texts ${CMAKE_SOURCE_DIR}/chapters/*/README.md)
add_test(NAME chapter_listings_match_code COMMAND check_listings ${CMAKE_SOURCE_DIR} ${chapter_texts})
set_tests_properties(chapter_listings_match_code PROPERTIES LABELS "unit")

# Every relative Markdown link, anchor and backticked path of the tracked files resolves, and no
# file points outside the repository (tools/listings/check_references.cpp); and the checker
# does fail: on a throw-away git repository with one problem of each kind.
add_test(NAME repository_references_resolve COMMAND check_references ${CMAKE_SOURCE_DIR})
add_test(NAME check_references_catches_problems COMMAND ${CMAKE_COMMAND} -DCHECKER=$<TARGET_FILE:check_references>
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/check_references_fixture -P ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_references.cmake)
set_tests_properties(repository_references_resolve check_references_catches_problems PROPERTIES LABELS "unit")

# What the unit and exercise tests run, and nothing else: the sanitizer build of CI (the ci-debug
# preset) builds only this target. A unit or exercise test whose program is missing here fails
# there with "not found".
add_custom_target(unit_and_exercise_tests)
add_dependencies(unit_and_exercise_tests test_common test_nn test_nn_backend exgen check check_references check_listings)
foreach(t test_stats_robust test_tasks test_actor_critic test_swap_criteria test_conservative_update test_nn_alloc)
  if(TARGET ${t})
    add_dependencies(unit_and_exercise_tests ${t})
  endif()
endforeach()
foreach(chapter ${built_chapters})
  add_dependencies(unit_and_exercise_tests test_${chapter} test_${chapter}_mine)
endforeach()

add_subdirectory(smoke)
add_subdirectory(golden)
