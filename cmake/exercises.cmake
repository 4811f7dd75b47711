# The exercise system's build rules (docs/interfaces.md, "Exercises").
#
# rl_exercise_library(01_value_iteration SOURCES value_iteration.cpp [COMMON files...] LINK ...)
#   builds solutions_01_value_iteration from solutions/01_value_iteration/<sources> and
#   exercises_01_value_iteration from the learner's exercises/01_value_iteration/<sources>;
#   COMMON files (paths from the project root) go into both, e.g. the rest of common/nn.
# rl_chapter(ch01_value_iteration 01_value_iteration SOURCES main.cpp LINK ...)
#   builds ch01_value_iteration (with the solutions) and ch01_value_iteration_mine (with the
#   learner's exercises of that chapter only; every other chapter's code comes from solutions/).
# rl_exercise_tests(ch01 01_value_iteration SOURCES ... LINK ...)
#   builds the same doctest file twice: test_ch01 (solutions) and test_ch01_mine (exercises).

function(rl_exercise_library dir)
  cmake_parse_arguments(ARG "" "" "SOURCES;COMMON;LINK" ${ARGN})
  list(TRANSFORM ARG_COMMON PREPEND ${CMAKE_SOURCE_DIR}/ OUTPUT_VARIABLE common_files)
  foreach(kind solutions exercises)
    set(target ${kind}_${dir})
    list(TRANSFORM ARG_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/${kind}/${dir}/ OUTPUT_VARIABLE files)
    add_library(${target} STATIC ${files} ${common_files})
    target_include_directories(${target} PUBLIC ${CMAKE_SOURCE_DIR}/chapters)
    target_link_libraries(${target} PUBLIC rl_common ${ARG_LINK})
  endforeach()
  # A stub leaves the parameters of its function unused; that is expected, not a warning.
  target_compile_options(exercises_${dir} PRIVATE -Wno-unused-parameter -Wno-unused-variable
    -Wno-unused-but-set-variable -Wno-unused-function)
endfunction()

function(rl_chapter exe dir)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/chapters/${dir}/ OUTPUT_VARIABLE files)
  add_executable(${exe} ${files})
  target_link_libraries(${exe} PRIVATE solutions_${dir} ${ARG_LINK})
  add_executable(${exe}_mine ${files})
  target_link_libraries(${exe}_mine PRIVATE exercises_${dir} ${ARG_LINK})
endfunction()

function(rl_exercise_tests name dir)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_executable(test_${name} ${ARG_SOURCES})
  target_link_libraries(test_${name} PRIVATE solutions_${dir} ${ARG_LINK} rl_doctest_main)
  add_executable(test_${name}_mine ${ARG_SOURCES})
  target_link_libraries(test_${name}_mine PRIVATE exercises_${dir} ${ARG_LINK} rl_doctest_main)
  # Against the solutions every test must pass; the _mine twin is checked by `check --shipped`.
  add_test(NAME ${name}_solutions COMMAND test_${name})
  set_tests_properties(${name}_solutions PROPERTIES LABELS "exercise")
endfunction()
