# The golden test (tests/golden/golden.cmake): short runs of chapters 04, 06, 07 and 09 on both
# backends, compared byte for byte with tests/data/golden/. Label "golden": the ci preset runs it.
# The list of cases is also read by scripts/golden.sh, which makes the committed data: one line a
# case, NAME EXECUTABLE ARGS...
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt cases REGEX "^[^#]")
foreach(line ${cases})
  string(REPLACE " " ";" words "${line}")
  list(POP_FRONT words name exe)
  if(NOT TARGET ${exe})  # the light build has chapter 04 only
    continue()
  endif()
  add_test(NAME golden_${name} COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:${exe}> "-DARGS=${words}" -DNAME=${name}
    -DDATA=${CMAKE_SOURCE_DIR}/tests/data/golden -DWORK=${CMAKE_BINARY_DIR}/golden -P ${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake)
  set_tests_properties(golden_${name} PROPERTIES LABELS "golden" SKIP_REGULAR_EXPRESSION "golden: skipped")
endforeach()
if(RL_LIGHT)
  return()
endif()
# What the environment cannot change: a portable build holds oneDNN to its ISA even when
# ONEDNN_MAX_CPU_ISA asks for less, and one thread whatever OMP_NUM_THREADS says.
add_test(NAME golden_ch09_onednn_environment COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:ch09_conservative_td3>
  "-DARGS=--preset;ctd3;--task;InvertedPendulum;--total-timesteps;4000;--backend;onednn" -DNAME=ch09_onednn
  "-DENV=ONEDNN_MAX_CPU_ISA=AVX2;OMP_NUM_THREADS=2" -DTAG=_environment -DDATA=${CMAKE_SOURCE_DIR}/tests/data/golden
  -DWORK=${CMAKE_BINARY_DIR}/golden -P ${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake)
set_tests_properties(golden_ch09_onednn_environment PROPERTIES LABELS "golden" SKIP_REGULAR_EXPRESSION "golden: skipped")
