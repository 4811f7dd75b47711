# The golden test: a short run whose CSV files must equal, byte for byte, the ones committed in
# tests/data/golden/<NAME>/. It guards the learning results: a change that moves a single bit of
# any chapter's numbers fails here, unless it means to (then regenerate with scripts/golden.sh).
# The committed bytes hold only under the conditions they were made in (README.md, "Same bits on
# another machine"): a build for another instruction set, another compiler or library version,
# or oneDNN kernels of another ISA cannot give them, so the test is skipped, saying which differs.
# -DBIN=... -DARGS=a;b;c -DNAME=case -DDATA=tests/data/golden -DWORK=scratch dir [-DENV=K=V;K=V -DTAG=t]
set(expected ${DATA}/${NAME})
set(out ${WORK}/${NAME}${TAG})
file(REMOVE_RECURSE ${out})
if(NOT EXISTS ${expected}/config.json)
  message(FATAL_ERROR "golden: no committed data in ${expected}; make it with scripts/golden.sh")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${ENV} ${BIN} ${ARGS} --out ${out} --quiet RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "golden: the run failed (${rc}): ${err}")
endif()

# The conditions under which bits are comparable, read from both config.json files.
file(READ ${expected}/config.json was)
file(READ ${out}/config.json now)
set(differ "")
foreach(path "build;isa" "build;compiler" "build;eigen" "build;mujoco" "nn;backend" "nn;onednn_version" "nn;onednn_isa")
  string(JSON a ERROR_VARIABLE e1 GET "${was}" ${path})
  string(JSON b ERROR_VARIABLE e2 GET "${now}" ${path})
  if(NOT "${a}" STREQUAL "${b}")
    string(REPLACE ";" "." key "${path}")
    list(APPEND differ "${key} is '${b}' here, '${a}' in the committed data")
  endif()
endforeach()
if(differ)
  list(JOIN differ "; " why)
  message(STATUS "golden: skipped: ${why}")
  return()
endif()

file(GLOB files RELATIVE ${expected} ${expected}/*.csv)
if(NOT files)
  message(FATAL_ERROR "golden: ${expected} holds no CSV file")
endif()
foreach(f ${files})
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${expected}/${f} ${out}/${f} RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "golden: ${NAME}/${f} differs from the committed bytes; if the change means to move "
                        "learning results, regenerate with scripts/golden.sh and say so")
  endif()
endforeach()
message(STATUS "golden: ${NAME}: ${files} equal the committed bytes")
