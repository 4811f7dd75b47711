# A run that is interrupted and resumed must write the same CSV files, byte for byte, as one that
# was not. MODE crash: the process dies in the middle of writing its second checkpoint
# (RL_TEST_CRASH_IN_CHECKPOINT); MODE kill: SIGKILL at arbitrary moments, resumed until it finishes;
# MODE term: SIGTERM (as Slurm sends before a time limit or a requeue) must give a checkpoint and
# exit code 5, and the resumed run must finish.
# MODE damaged: the newest of the two kept checkpoints has a changed byte in a CSV copy; --resume
# names it, falls back to the one before, and finishes with the same bytes. MODE damaged_all: the
# only checkpoint has a cut replay.bin; --resume exits 2 naming the file and changes nothing.
# MODE diskfull: a write fails as on a full disk (RL_TEST_FAIL_WRITE) during the second checkpoint;
# the run exits 3 naming the file and the reason, the first checkpoint is intact, and --resume
# finishes with the same bytes.
# MODE term_in_checkpoint, term_in_final_write: SIGTERM inside a checkpoint (twice), and while the
# finished run writes its files.
# -DBIN=... -DARGS=a;b;c -DOUT=dir -DMODE=crash|kill|term|damaged|damaged_all|diskfull|term_in_checkpoint|term_in_final_write
# Resumes the run in OUT, which must then finish (exit 0); WHAT says after what, in the message.
function(resume_must_finish what)
  execute_process(COMMAND ${BIN} --out ${OUT} --resume --quiet RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the run resumed after ${what} failed: ${rc}: ${err}")
  endif()
endfunction()
foreach(dir ${OUT}_reference ${OUT})
  file(REMOVE_RECURSE ${dir})
endforeach()
execute_process(COMMAND ${BIN} ${ARGS} --out ${OUT}_reference --quiet RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the uninterrupted run failed: ${rc}")
endif()
if(MODE STREQUAL "crash")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env RL_TEST_CRASH_IN_CHECKPOINT=2 ${BIN} ${ARGS} --out ${OUT} --quiet
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  if(rc EQUAL 0)  # the hook SIGKILLs the process: CMake reports "Child killed"
    message(FATAL_ERROR "expected the injected crash (SIGKILL), but the run finished")
  endif()
  file(GLOB partial ${OUT}/checkpoints/.tmp_*)
  if(NOT partial)
    message(FATAL_ERROR "the crash left no half-written checkpoint; the test tests nothing")
  endif()
  resume_must_finish("a crash inside a checkpoint")
elseif(MODE STREQUAL "damaged" OR MODE STREQUAL "damaged_all")
  if(MODE STREQUAL "damaged")
    set(crash_at 3)  # two complete checkpoints before it
  else()
    set(crash_at 2)  # one
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env RL_TEST_CRASH_IN_CHECKPOINT=${crash_at} ${BIN} ${ARGS} --out ${OUT} --quiet
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  file(GLOB saved LIST_DIRECTORIES true ${OUT}/checkpoints/step_*)
  list(SORT saved COMPARE NATURAL)
  list(LENGTH saved n)
  math(EXPR want "${crash_at} - 1")
  if(NOT n EQUAL want)
    message(FATAL_ERROR "expected ${want} complete checkpoints before the crash, found ${n}: ${saved}")
  endif()
  list(GET saved -1 newest)
  if(MODE STREQUAL "damaged")
    file(READ ${newest}/episodes.csv text)
    string(LENGTH "${text}" len)
    math(EXPR mid "${len} / 2")
    string(SUBSTRING "${text}" 0 ${mid} head)
    math(EXPR after "${mid} + 1")
    string(SUBSTRING "${text}" ${after} -1 tail)
    string(SUBSTRING "${text}" ${mid} 1 old_char)
    if(old_char STREQUAL "7")
      set(new_char "8")
    else()
      set(new_char "7")
    endif()
    file(WRITE ${newest}/episodes.csv "${head}${new_char}${tail}")
    execute_process(COMMAND ${BIN} --out ${OUT} --resume --quiet RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
    if(NOT rc EQUAL 0 OR NOT err MATCHES "checkpoint [^\n]*step_[0-9]+ is damaged \\(episodes.csv: checksum mismatch")
      message(FATAL_ERROR "a damaged newest checkpoint: expected a fall-back with 'is damaged (episodes.csv: checksum mismatch', got ${rc}: ${err}")
    endif()
  else()
    file(READ ${OUT}/episodes.csv before)
    execute_process(COMMAND truncate -s -100 ${newest}/replay.bin)
    execute_process(COMMAND ${BIN} --out ${OUT} --resume --quiet RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
    string(STRIP "${err}" err)
    if(NOT rc EQUAL 2 OR NOT err MATCHES "no intact checkpoint to resume from: .*replay.bin: [0-9]+ bytes, the manifest says [0-9]+ \\(a cut file\\)" OR err MATCHES "\n")
      message(FATAL_ERROR "the only checkpoint cut short: expected exit code 2 and one line naming replay.bin, got ${rc}: ${err}")
    endif()
    file(READ ${OUT}/episodes.csv after)
    if(NOT before STREQUAL after OR NOT EXISTS ${newest}/replay.bin)
      message(FATAL_ERROR "the refused resume changed the run folder")
    endif()
    return()  # nothing to compare: the run cannot continue
  endif()
elseif(MODE STREQUAL "diskfull")
  # Writes: config.toml, config.json, then per checkpoint its files and MANIFEST, then the run
  # folder's CSV copies. FAIL_AT lands in the second checkpoint.
  execute_process(COMMAND ${CMAKE_COMMAND} -E env RL_TEST_FAIL_WRITE=${FAIL_AT} ${BIN} ${ARGS} --out ${OUT} --quiet
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  string(STRIP "${err}" err)
  if(NOT rc EQUAL 3 OR NOT err MATCHES "cannot write [^ ]*checkpoints/.tmp_step_[0-9]+/[a-z.]+: No space left on device" OR err MATCHES "\n")
    message(FATAL_ERROR "a full disk in a checkpoint: expected exit code 3 and one line naming the file, got ${rc}: ${err}")
  endif()
  file(GLOB saved LIST_DIRECTORIES true ${OUT}/checkpoints/step_*)
  list(LENGTH saved n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "expected the first checkpoint, intact, beside the failed second one; found: ${saved}")
  endif()
  resume_must_finish("the full disk")
elseif(MODE STREQUAL "term_in_checkpoint")
  # SIGTERM in the middle of the second checkpoint, and again in the checkpoint the stop asks for:
  # exit 5, a complete checkpoint, and a resume to the same bytes.
  execute_process(COMMAND ${CMAKE_COMMAND} -E env RL_TEST_TERM_IN_CHECKPOINT=2 ${BIN} ${ARGS} --out ${OUT} --quiet
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 5 OR NOT err MATCHES "stopped: SIGTERM at step [0-9]+; checkpoint written")
    message(FATAL_ERROR "SIGTERM inside a checkpoint: expected exit code 5 and a checkpoint, got ${rc}: ${err}")
  endif()
  resume_must_finish("SIGTERM inside a checkpoint")
elseif(MODE STREQUAL "term_in_final_write")
  # SIGTERM while the finished run writes its files: it finishes them (exit 0), nothing is lost.
  execute_process(COMMAND ${CMAKE_COMMAND} -E env RL_TEST_TERM_IN_FINAL_WRITE=1 ${BIN} ${ARGS} --out ${OUT} --quiet
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/summary.json)
    message(FATAL_ERROR "SIGTERM during the final write: expected exit code 0 and summary.json, got ${rc}: ${err}")
  endif()
elseif(MODE STREQUAL "term")
  # SIGTERM must land before the run ends: the limit halves until it is cut short.
  foreach(first_ms 1200 600 300 150)
    file(REMOVE_RECURSE ${OUT})
    execute_process(COMMAND timeout --preserve-status -s TERM ${first_ms}e-3 ${BIN} ${ARGS} --out ${OUT} --quiet
                    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
    if(NOT EXISTS ${OUT}/summary.json)
      break()
    endif()
  endforeach()
  if(NOT rc EQUAL 5 OR NOT err MATCHES "stopped: SIGTERM at step [0-9]+; checkpoint written")
    message(FATAL_ERROR "SIGTERM: expected exit code 5 and 'stopped: SIGTERM at step N; checkpoint written', got ${rc}: ${err}")
  endif()
  file(GLOB saved ${OUT}/checkpoints/step_*)
  if(NOT saved)
    message(FATAL_ERROR "SIGTERM: exit code 5 but no checkpoint")
  endif()
  # As if the run had been started by an older build, without the setting report_episodes: a newer
  # build continues it while the setting keeps its default, and refuses to change it.
  file(READ ${OUT}/config.toml saved)
  string(REPLACE "report_episodes = 0\n" "" older "${saved}")
  if(older STREQUAL saved)
    message(FATAL_ERROR "config.toml has no line 'report_episodes = 0'; the test tests nothing")
  endif()
  file(WRITE ${OUT}/config.toml "${older}")
  execute_process(COMMAND ${BIN} --out ${OUT} --resume --report-episodes 20 --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "without the setting report_episodes")
    message(FATAL_ERROR "--resume with a setting the saved run lacks: expected exit code 2, got ${rc}: ${err}")
  endif()
  resume_must_finish("SIGTERM")
else()
  set(kills 0)
  # The first kill must land before the run ends: on an idle, fast machine a run can finish in
  # 0.6 s, so the first try's limit halves until it is cut short (down to 75 ms).
  foreach(first_ms 600 300 150 75)
    file(REMOVE_RECURSE ${OUT})
    execute_process(COMMAND timeout -s KILL ${first_ms}e-3 ${BIN} ${ARGS} --out ${OUT} --quiet RESULT_VARIABLE rc
                    OUTPUT_QUIET)
    if(NOT EXISTS ${OUT}/summary.json)
      break()
    endif()
  endforeach()
  while(NOT EXISTS ${OUT}/summary.json)
    math(EXPR kills "${kills} + 1")
    if(kills GREATER 30)
      message(FATAL_ERROR "the run did not finish after 30 resumes")
    endif()
    # Each try gets a little longer, so a run always gets past its next checkpoint.
    math(EXPR ms "600 + ${kills} * 150")
    set(limit "${ms}e-3")
    execute_process(COMMAND timeout -s KILL ${limit} ${BIN} --out ${OUT} --resume --quiet RESULT_VARIABLE rc OUTPUT_QUIET)
  endwhile()
  if(kills EQUAL 0)
    message(FATAL_ERROR "the run finished before the first kill; the test tests nothing")
  endif()
  message(STATUS "finished after ${kills} kills and resumes")
endif()
foreach(f episodes.csv evaluations.csv losses.csv actor.bin actor_target.bin ${EXTRA})
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}_reference/${f} ${OUT}/${f} RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${f} differs between the uninterrupted and the resumed run")
  endif()
endforeach()
if(EXISTS ${OUT}/checkpoints)
  message(FATAL_ERROR "a finished run keeps no checkpoints")
endif()
