# Smoke runs of every executable, and the promised behaviour on bad input: exit code 2, one line
# on stderr naming the flag and what is allowed, nothing written.
set(scratch ${CMAKE_BINARY_DIR}/smoke)
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)

# rl_smoke(name RC code [ONE_LINE] [STDERR_REGEX re] [ABSENT path] [FILES ...] [FOLDER dir] [CLEAN dir] COMMAND ...)
function(rl_smoke name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "ONE_LINE" "RC;STDERR_REGEX;STDOUT_REGEX;ABSENT;FOLDER;CLEAN;SAME_AS;DIFFERENT_FROM"
                        "FILES;COMMAND;DEPENDS")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rl_smoke(${name}): unexpected arguments '${ARG_UNPARSED_ARGUMENTS}'")
  endif()
  set(defs -DRC=${ARG_RC})
  foreach(key STDERR_REGEX STDOUT_REGEX ABSENT FOLDER CLEAN SAME_AS DIFFERENT_FROM)
    if(DEFINED ARG_${key})
      # PARSE_ARGV keeps a ';' of a quoted value (a regex's "...; allowed: ..."); escaped, it stays one argument.
      string(REPLACE ";" "\\;" value "${ARG_${key}}")
      list(APPEND defs "-D${key}=${value}")
    endif()
  endforeach()
  if(ARG_ONE_LINE)
    list(APPEND defs -DONE_LINE=ON)
  endif()
  add_test(NAME smoke_${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${ARG_COMMAND}" "-DFILES=${ARG_FILES}" ${defs} -P ${expect})
  set_tests_properties(smoke_${name} PROPERTIES LABELS "smoke")
  if(ARG_DEPENDS)
    set_tests_properties(smoke_${name} PROPERTIES DEPENDS "${ARG_DEPENDS}")
  endif()
endfunction()

# The CSV files each chapter writes: a run reproduced from its config.toml must give the same bytes.
set(csv_ch01_value_iteration vi.csv values.csv)
set(csv_ch02_policy_iteration pi.csv values.csv gamma_sweep.csv api.csv api_summary.csv)

foreach(exe ch01_value_iteration ch02_policy_iteration)
  set(bin $<TARGET_FILE:${exe}>)
  set(out ${scratch}/${exe})
  rl_smoke(${exe}_help RC 0 COMMAND ${bin} --help)
  rl_smoke(${exe}_mine_help RC 0 COMMAND $<TARGET_FILE:${exe}_mine> --help)
  rl_smoke(${exe}_run RC 0 CLEAN ${out} FOLDER ${out} FILES config.toml config.json summary.json values.csv
           COMMAND ${bin} --out ${out} --quiet)
  rl_smoke(${exe}_refuses_existing RC 2 ONE_LINE STDERR_REGEX "already holds a run" DEPENDS smoke_${exe}_run
           COMMAND ${bin} --out ${out})
  # --resume of a finished run says so and writes nothing (the reproduction below compares the files).
  rl_smoke(${exe}_resume RC 0 STDOUT_REGEX "is a complete run; nothing to resume" DEPENDS smoke_${exe}_refuses_existing
           COMMAND ${bin} --out ${out} --resume --quiet)
  rl_smoke(${exe}_no_slippery RC 0 CLEAN ${out}_det FOLDER ${out}_det FILES config.toml
           COMMAND ${bin} --no-slippery --out ${out}_det --quiet)
  rl_smoke(${exe}_slippery_conflict RC 2 ONE_LINE STDERR_REGEX "slippery" ABSENT ${out}_bad
           COMMAND ${bin} --slippery --no-slippery --out ${out}_bad)
  rl_smoke(${exe}_config_reproduces RC 0 CLEAN ${out}_again FOLDER ${out}_again FILES ${csv_${exe}} config.toml
           SAME_AS ${out} DEPENDS smoke_${exe}_run COMMAND ${bin} --config ${out}/config.toml --out ${out}_again --quiet)
  # Bad input: one line naming the flag, exit code 2, no run folder.
  rl_smoke(${exe}_bad_gamma RC 2 ONE_LINE STDERR_REGEX "--gamma.*allowed" ABSENT ${out}_bad
           COMMAND ${bin} --gamma 2 --out ${out}_bad)
  rl_smoke(${exe}_nan_gamma RC 2 ONE_LINE STDERR_REGEX "--gamma" ABSENT ${out}_bad COMMAND ${bin} --gamma nan --out ${out}_bad)
  rl_smoke(${exe}_bad_task RC 2 ONE_LINE STDERR_REGEX "--task.*allowed: FrozenLake4x4" ABSENT ${out}_bad
           COMMAND ${bin} --task Hopper --out ${out}_bad)
  rl_smoke(${exe}_unknown_flag RC 2 ONE_LINE STDERR_REGEX "--bogus" ABSENT ${out}_bad COMMAND ${bin} --bogus --out ${out}_bad)
  rl_smoke(${exe}_bad_seed RC 2 ONE_LINE STDERR_REGEX "--seed" ABSENT ${out}_bad COMMAND ${bin} --seed abc --out ${out}_bad)
  rl_smoke(${exe}_bad_mdp_file RC 2 ONE_LINE STDERR_REGEX "bad_sum.txt.*sum to" ABSENT ${out}_bad
           COMMAND ${bin} --mdp-file ${CMAKE_SOURCE_DIR}/tests/data/bad_sum.txt --out ${out}_bad)
  rl_smoke(${exe}_mdp_file RC 0 CLEAN ${out}_file FOLDER ${out}_file FILES summary.json
           COMMAND ${bin} --mdp-file ${CMAKE_SOURCE_DIR}/tests/data/two_state.json --out ${out}_file --quiet)
endforeach()

# Same seed, same bits; another seed, other numbers (the random parts: ch01's random v_0, ch02's API errors).
foreach(seed 3 3b 4)
  string(REGEX REPLACE "b$" "" value ${seed})
  set(dir ${scratch}/seeded_${seed})
  rl_smoke(seed_${seed} RC 0 CLEAN ${dir} FOLDER ${dir} FILES vi.csv
           COMMAND $<TARGET_FILE:ch01_value_iteration> --init random --seed ${value} --out ${dir} --quiet)
endforeach()
rl_smoke(same_seed_same_bits RC 0 FOLDER ${scratch}/seeded_3 SAME_AS ${scratch}/seeded_3b FILES vi.csv
         DEPENDS "smoke_seed_3;smoke_seed_3b" COMMAND ${CMAKE_COMMAND} -E true)
rl_smoke(other_seed_other_bits RC 0 FOLDER ${scratch}/seeded_3 DIFFERENT_FROM ${scratch}/seeded_4 FILES vi.csv
         DEPENDS "smoke_seed_3;smoke_seed_4" COMMAND ${CMAKE_COMMAND} -E true)

# The learner's build, as shipped, stops with the exercise's message (exit code 1).
rl_smoke(ch01_mine_not_implemented RC 1 ONE_LINE STDERR_REGEX "exercise 1\\.[0-9] is not implemented yet"
         CLEAN ${scratch}/mine01 ABSENT ${scratch}/mine01 COMMAND $<TARGET_FILE:ch01_value_iteration_mine> --out ${scratch}/mine01 --quiet)

# The tools.
rl_smoke(check_list RC 1 STDERR_REGEX "^$" COMMAND $<TARGET_FILE:check> --no-build)
# One hint per call, remembered in the build folder; --all shows them all.
rl_smoke(check_hint RC 0 STDOUT_REGEX "hint 1 of [0-9]+: .*check hint 1.1 again for the next one" CLEAN ${scratch}/hints
         COMMAND $<TARGET_FILE:check> hint 1.1 --build-dir ${scratch}/hints)
rl_smoke(check_hint_next RC 0 STDOUT_REGEX "hint 1 of [0-9]+: .*hint 2 of [0-9]+: " DEPENDS smoke_check_hint
         COMMAND $<TARGET_FILE:check> hint 1.1 --build-dir ${scratch}/hints)
rl_smoke(check_hint_all RC 0 STDOUT_REGEX "hint 1 of [0-9]+: .*hint 2 of [0-9]+: " CLEAN ${scratch}/hints_all COMMAND $<TARGET_FILE:check> hint 1.1 --all --build-dir ${scratch}/hints_all)
rl_smoke(check_bad_id RC 2 ONE_LINE STDERR_REGEX "9.9" COMMAND $<TARGET_FILE:check> 9.9 --no-build)

# The README's two commands and .ci/run agree.
add_test(NAME readme_commands COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.cmake)
set_tests_properties(readme_commands PROPERTIES LABELS "smoke")

# Chapter 03: a short run, its reproduction from config.toml (same bits), bad input.
set(bin $<TARGET_FILE:ch03_neural_networks>)
set(out ${scratch}/ch03_neural_networks)
set(csv_ch03 gradient_check.csv training.csv fit_1d.csv fit_2d.csv)
rl_smoke(ch03_help RC 0 COMMAND ${bin} --help)
rl_smoke(ch03_run RC 0 CLEAN ${out} FOLDER ${out} FILES ${csv_ch03} config.toml summary.json
         COMMAND ${bin} --steps 300 --out ${out} --quiet)
rl_smoke(ch03_config_reproduces RC 0 CLEAN ${out}_again FOLDER ${out}_again FILES ${csv_ch03} SAME_AS ${out}
         DEPENDS smoke_ch03_run COMMAND ${bin} --config ${out}/config.toml --out ${out}_again --quiet)
rl_smoke(ch03_refuses_existing RC 2 ONE_LINE STDERR_REGEX "already holds a run" DEPENDS smoke_ch03_run
         COMMAND ${bin} --out ${out})
rl_smoke(ch03_bad_learning_rate RC 2 ONE_LINE STDERR_REGEX "--learning-rate.*allowed" ABSENT ${out}_bad
         COMMAND ${bin} --learning-rate -1 --out ${out}_bad)
rl_smoke(ch03_bad_activation RC 2 ONE_LINE STDERR_REGEX "--activation.*allowed: relu, tanh" ABSENT ${out}_bad
         COMMAND ${bin} --activation sigmoid --out ${out}_bad)
rl_smoke(ch03_mine_not_implemented RC 1 ONE_LINE STDERR_REGEX "exercise 3\\.[0-9] is not implemented yet"
         CLEAN ${scratch}/mine03 ABSENT ${scratch}/mine03
         COMMAND $<TARGET_FILE:ch03_neural_networks_mine> --out ${scratch}/mine03 --quiet)

# Chapter 04: a short run, its reproduction from config.toml (same bits), bad input, the learner's stub.
set(bin $<TARGET_FILE:ch04_dqn>)
set(out ${scratch}/ch04_dqn)
set(csv_ch04 episodes.csv evaluations.csv losses.csv)
rl_smoke(ch04_help RC 0 COMMAND ${bin} --help)
rl_smoke(ch04_run RC 0 CLEAN ${out} FOLDER ${out} FILES ${csv_ch04} config.toml summary.json
         COMMAND ${bin} --total-timesteps 3000 --learning-starts 500 --eval-freq 1000 --eval-episodes 5 --prioritized
                 --out ${out} --quiet)
rl_smoke(ch04_config_reproduces RC 0 CLEAN ${out}_again FOLDER ${out}_again FILES ${csv_ch04} SAME_AS ${out}
         DEPENDS smoke_ch04_run COMMAND ${bin} --config ${out}/config.toml --out ${out}_again --quiet)
rl_smoke(ch04_bad_task RC 2 ONE_LINE STDERR_REGEX "--task.*allowed: CartPole" ABSENT ${out}_bad
         COMMAND ${bin} --task Hopper --out ${out}_bad)
rl_smoke(ch04_bad_alpha RC 2 ONE_LINE STDERR_REGEX "--alpha" ABSENT ${out}_bad COMMAND ${bin} --alpha 2 --out ${out}_bad)
rl_smoke(ch04_mine_not_implemented RC 1 ONE_LINE STDERR_REGEX "exercise 4\\.[0-9] is not implemented yet"
         CLEAN ${scratch}/mine04 ABSENT ${scratch}/mine04
         COMMAND $<TARGET_FILE:ch04_dqn_mine> --total-timesteps 2000 --learning-starts 100 --out ${scratch}/mine04 --quiet)

# Slow (not in CI): the default run learns CartPole-v1 (mean >= 475 over 100 greedy episodes).
add_test(NAME slow_ch04_learns COMMAND ${CMAKE_COMMAND} "-DCMD=${bin};--seed;3;--out;${scratch}/ch04_slow;--quiet"
         -DRC=0 "-DSTDOUT_REGEX=solved" -DCLEAN=${scratch}/ch04_slow -P ${expect})
set_tests_properties(slow_ch04_learns PROPERTIES LABELS "slow")

# The light build (RL_LIGHT: chapters 01-04) ends here; the rest needs the MuJoCo tasks.
if(RL_LIGHT)
  return()
endif()

# The benchmark runs (briefly) and prints one JSON object per shape.
rl_smoke(bench_help RC 0 COMMAND $<TARGET_FILE:bench_td3_update> --help)
rl_smoke(bench_short RC 0 COMMAND $<TARGET_FILE:bench_td3_update> --seconds 0.2 --no-torch --json --task Hopper)
rl_smoke(bench_bad_seconds RC 2 ONE_LINE STDERR_REGEX "--seconds" COMMAND $<TARGET_FILE:bench_td3_update> --seconds 0)

# Presets are data: --preset NAME and `preset = "NAME"` in a config file give the same settings.
set(presets_ch06_ddpg our-ddpg ddpg-2018 ddpg-original)
set(expect_ch06_ddpg "our-ddpg=batch_size = 256" "ddpg-2018=hidden = \\[400, 300\\]" "ddpg-original=tau = 0.001")
set(presets_ch07_td3 td3-current td3-2018)
set(expect_ch07_td3 "td3-current=learning_starts = 10000" "td3-2018=learning_starts = 1000")
set(presets_ch09_conservative_td3 ctd3 ctd3-iclr)
set(expect_ch09_conservative_td3 "ctd3=eval_freq = 1000" "ctd3-iclr=target_noise = \"beta\"")
foreach(exe ch06_ddpg ch07_td3 ch09_conservative_td3)
  add_test(NAME smoke_${exe}_presets_from_flag_or_file
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}> "-DPRESETS=${presets_${exe}}" "-DEXPECT=${expect_${exe}}"
                   -DSCRATCH=${scratch}/presets_${exe} -P ${CMAKE_CURRENT_SOURCE_DIR}/presets.cmake)
  set_tests_properties(smoke_${exe}_presets_from_flag_or_file PROPERTIES LABELS "smoke")
endforeach()

# Chapter 05 and the task inspector.
set(bin $<TARGET_FILE:ch05_mujoco_tasks>)
set(out ${scratch}/ch05_mujoco_tasks)
rl_smoke(ch05_help RC 0 COMMAND ${bin} --help)
rl_smoke(ch05_run RC 0 CLEAN ${out} FOLDER ${out} FILES baselines.csv episodes.csv config.toml summary.json
         STDOUT_REGEX "InvertedDoublePendulum" COMMAND ${bin} --episodes 3 --out ${out} --quiet)
rl_smoke(ch05_config_reproduces RC 0 CLEAN ${out}_again FOLDER ${out}_again FILES baselines.csv episodes.csv
         SAME_AS ${out} DEPENDS smoke_ch05_run COMMAND ${bin} --config ${out}/config.toml --out ${out}_again --quiet)
rl_smoke(ch05_refuses_existing RC 2 ONE_LINE STDERR_REGEX "already holds a run" DEPENDS smoke_ch05_config_reproduces
         COMMAND ${bin} --out ${out})
rl_smoke(ch05_bad_task RC 2 ONE_LINE STDERR_REGEX "--task.*allowed: all, Hopper" ABSENT ${out}_bad
         COMMAND ${bin} --task CartPole --out ${out}_bad)
rl_smoke(ch05_bad_episodes RC 2 ONE_LINE STDERR_REGEX "--episodes" ABSENT ${out}_bad COMMAND ${bin} --episodes 0 --out ${out}_bad)
rl_smoke(ch05_mine_not_implemented RC 1 ONE_LINE STDERR_REGEX "exercise 5\\.[12] is not implemented yet" ABSENT ${scratch}/mine05
         COMMAND $<TARGET_FILE:ch05_mujoco_tasks_mine> --task Hopper --episodes 2 --out ${scratch}/mine05 --quiet)

set(tasks $<TARGET_FILE:tasks>)
set(data ${CMAKE_SOURCE_DIR}/tests/data)
rl_smoke(tasks_list RC 0 STDOUT_REGEX "Hopper.*Walker2d.*HalfCheetah.*Ant.*InvertedPendulum.*InvertedDoublePendulum" COMMAND ${tasks} list)
rl_smoke(tasks_info RC 0 STDOUT_REGEX "\"obs_dim\": 11.*\"total_mass\": 15\\.82" COMMAND ${tasks} info Hopper)
rl_smoke(tasks_rollout RC 0 STDOUT_REGEX "^step,reward,terminated,truncated,obs_0,.*,obs_10\n1,.*\n3,[^\n]*\n$"
         COMMAND ${tasks} rollout Hopper --actions ${data}/hopper_actions.csv --no-reset-noise)
rl_smoke(tasks_random RC 0 STDOUT_REGEX "\"return_mean\"" COMMAND ${tasks} random Ant --episodes 2 --seed 3)
rl_smoke(tasks_speed RC 0 STDOUT_REGEX "\"overhead_percent\"" COMMAND ${tasks} speed InvertedPendulum --seconds 0.1)
rl_smoke(tasks_bad_task RC 2 ONE_LINE STDERR_REGEX "unknown task 'Humanoid'; allowed: Hopper" COMMAND ${tasks} info Humanoid)
rl_smoke(tasks_bad_actions RC 2 ONE_LINE STDERR_REGEX "bad_actions.csv:2: 'abc' is not a finite number"
         COMMAND ${tasks} rollout Hopper --actions ${data}/bad_actions.csv)
rl_smoke(tasks_short_actions RC 2 ONE_LINE STDERR_REGEX "short_actions.csv:1: 2 values, expected 3"
         COMMAND ${tasks} rollout Hopper --actions ${data}/short_actions.csv)
rl_smoke(tasks_missing_actions RC 2 ONE_LINE STDERR_REGEX "cannot open" COMMAND ${tasks} rollout Hopper --actions /nonexistent.csv)
rl_smoke(tasks_no_subcommand RC 2 ONE_LINE COMMAND ${tasks})

# --help shows the named preset's values as the defaults, wherever the preset is named, and a flag
# given beside --help does not change them.
rl_smoke(ch07_td3_preset_help RC 0 STDOUT_REGEX "--batch-size INT:[^\n]*=100 "
         COMMAND $<TARGET_FILE:ch07_td3> --help --preset td3-2018 --batch-size 7)
file(WRITE ${scratch}/td3_2018_preset.toml "preset = \"td3-2018\"\n")
rl_smoke(ch07_td3_preset_help_from_config RC 0 STDOUT_REGEX "--hidden INT:[^\n]*=\\[400,300\\]"
         COMMAND $<TARGET_FILE:ch07_td3> --config ${scratch}/td3_2018_preset.toml --help)

# Chapters 06 and 07: short runs on small networks, reproduction, bad input, and resume after a
# crash in the middle of a checkpoint and after SIGKILL at arbitrary moments.
set(short --total-timesteps 1500 --random-steps 300 --learning-starts 300 --eval-freq 500 --eval-episodes 2
          --hidden 32,32 --batch-size 32 --checkpoint-freq 400)
foreach(exe ch06_ddpg ch07_td3)
  set(bin $<TARGET_FILE:${exe}>)
  set(out ${scratch}/${exe})
  rl_smoke(${exe}_help RC 0 STDOUT_REGEX "--preset" COMMAND ${bin} --help)
  rl_smoke(${exe}_run RC 0 CLEAN ${out} FOLDER ${out} FILES episodes.csv evaluations.csv losses.csv summary.json config.toml
           actor.bin actor_target.bin
           COMMAND ${bin} --task Hopper ${short} --out ${out} --quiet)
  rl_smoke(${exe}_config_reproduces RC 0 CLEAN ${out}_again FOLDER ${out}_again FILES episodes.csv evaluations.csv losses.csv
           SAME_AS ${out} DEPENDS smoke_${exe}_run COMMAND ${bin} --config ${out}/config.toml --out ${out}_again --quiet)
  rl_smoke(${exe}_resume_finished RC 0 STDOUT_REGEX "is a complete run" DEPENDS smoke_${exe}_config_reproduces
           COMMAND ${bin} --out ${out} --resume)
  rl_smoke(${exe}_ant RC 0 CLEAN ${out}_ant FOLDER ${out}_ant FILES summary.json
           COMMAND ${bin} --task Ant --total-timesteps 400 --random-steps 100 --learning-starts 100 --eval-freq 400
                   --eval-episodes 1 --hidden 16 --batch-size 16 --out ${out}_ant --quiet)
  rl_smoke(${exe}_bad_task RC 2 ONE_LINE STDERR_REGEX "--task.*allowed: Hopper" ABSENT ${out}_bad
           COMMAND ${bin} --task CartPole --out ${out}_bad)
  rl_smoke(${exe}_bad_preset RC 2 ONE_LINE STDERR_REGEX "--preset" ABSENT ${out}_bad COMMAND ${bin} --preset fast --out ${out}_bad)
  rl_smoke(${exe}_bad_tau RC 2 ONE_LINE STDERR_REGEX "--tau.*allowed" ABSENT ${out}_bad COMMAND ${bin} --tau 1.5 --out ${out}_bad)
  rl_smoke(${exe}_bad_hidden RC 2 ONE_LINE STDERR_REGEX "--hidden" ABSENT ${out}_bad COMMAND ${bin} --hidden 64,x --out ${out}_bad)
  rl_smoke(${exe}_bad_buffer RC 2 ONE_LINE STDERR_REGEX "--buffer-size" ABSENT ${out}_bad
           COMMAND ${bin} --buffer-size 10 --batch-size 64 --out ${out}_bad)
  # diskfull: the 13th write is the second checkpoint's replay.bin (config.toml, config.json, the
  # first checkpoint's 6 files, the folder's 3 CSV copies, the second's state.bin).
  foreach(mode crash kill term damaged damaged_all diskfull term_in_checkpoint term_in_final_write)
    add_test(NAME smoke_${exe}_resume_after_${mode}
             COMMAND ${CMAKE_COMMAND} -DBIN=${bin} "-DARGS=--task;Hopper;--total-timesteps;3000;--random-steps;500;--learning-starts;500;--eval-freq;1000;--eval-episodes;3;--hidden;64,64;--batch-size;64;--checkpoint-freq;300"
                     -DOUT=${scratch}/${exe}_${mode} -DMODE=${mode} -DFAIL_AT=13 -P ${CMAKE_CURRENT_SOURCE_DIR}/resume.cmake)
    set_tests_properties(smoke_${exe}_resume_after_${mode} PROPERTIES LABELS "smoke")
  endforeach()
endforeach()
# Divergence, on purpose: a NaN in the observation after step 1100 (RL_TEST_POISON_OBSERVATION_AT)
# ends the run with exit 4 and one line naming it; summary.json says so; the checkpoints before it
# (400, 800) are kept and none is written after it. --no-check-finite lets the NaN through.
set(poisoned ${scratch}/ch07_poisoned)
rl_smoke(ch07_diverged_observation RC 4 ONE_LINE
         STDERR_REGEX "the observation of Hopper has nan at entry 0 after environment step 1100"
         CLEAN ${poisoned} FOLDER ${poisoned} FILES summary.json episodes.csv checkpoints/step_800/MANIFEST
         COMMAND ${CMAKE_COMMAND} -E env RL_TEST_POISON_OBSERVATION_AT=1100 $<TARGET_FILE:ch07_td3> --task Hopper ${short} --out ${poisoned} --quiet)
rl_smoke(ch07_diverged_summary RC 0 STDOUT_REGEX "\"diverged\": \"the observation of Hopper has nan at entry 0 after environment step 1100\""
         ABSENT ${poisoned}/checkpoints/step_1200 DEPENDS smoke_ch07_diverged_observation
         COMMAND ${CMAKE_COMMAND} -E cat ${poisoned}/summary.json)
rl_smoke(ch07_unchecked_nan_runs_on RC 0 CLEAN ${poisoned}_unchecked FOLDER ${poisoned}_unchecked FILES summary.json
         COMMAND ${CMAKE_COMMAND} -E env RL_TEST_POISON_OBSERVATION_AT=1100 $<TARGET_FILE:ch07_td3> --task Hopper ${short}
                 --no-check-finite --out ${poisoned}_unchecked --quiet)
rl_smoke(ch06_ddpg_original RC 0 CLEAN ${scratch}/ch06_original FOLDER ${scratch}/ch06_original FILES summary.json
         COMMAND $<TARGET_FILE:ch06_ddpg> --preset ddpg-original --task InvertedPendulum ${short} --out ${scratch}/ch06_original --quiet)
# --save-actors-at keeps both actors at the steps it names, in the network file format.
rl_smoke(ch07_save_actors_at RC 0 CLEAN ${scratch}/ch07_keep FOLDER ${scratch}/ch07_keep
         FILES actors/step_700/actor.bin actors/step_700/actor_target.bin actors/step_1500/actor.bin summary.json
         COMMAND $<TARGET_FILE:ch07_td3> --task InvertedPendulum ${short} --save-actors-at 700,1500 --out ${scratch}/ch07_keep --quiet)
# --keep-best keeps the best target actor so far; a run killed at arbitrary moments and resumed keeps
# the same one, byte for byte; without --eval-target there is none to keep.
rl_smoke(ch07_keep_best RC 0 CLEAN ${scratch}/ch07_best FOLDER ${scratch}/ch07_best
         FILES best/actor_target.bin best/evaluation.json summary.json
         COMMAND $<TARGET_FILE:ch07_td3> --task InvertedPendulum ${short} --keep-best --out ${scratch}/ch07_best --quiet)
add_test(NAME smoke_ch07_td3_keep_best_resume_after_kill
         COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:ch07_td3> "-DARGS=--task;InvertedPendulum;--total-timesteps;3000;--random-steps;500;--learning-starts;500;--eval-freq;250;--eval-episodes;3;--hidden;64,64;--batch-size;64;--checkpoint-freq;300;--keep-best"
                 -DOUT=${scratch}/ch07_best_kill -DMODE=kill "-DEXTRA=best/actor_target.bin;best/evaluation.json"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/resume.cmake)
set_tests_properties(smoke_ch07_td3_keep_best_resume_after_kill PROPERTIES LABELS "smoke")
rl_smoke(ch07_keep_best_needs_target RC 2 ONE_LINE STDERR_REGEX "--keep-best.*allowed only with --eval-target"
         ABSENT ${scratch}/ch07_best_bad COMMAND $<TARGET_FILE:ch07_td3> --keep-best --no-eval-target --out ${scratch}/ch07_best_bad)
rl_smoke(ch07_td3_2018_episode_beta RC 0 CLEAN ${scratch}/ch07_2018 FOLDER ${scratch}/ch07_2018 FILES summary.json
         COMMAND $<TARGET_FILE:ch07_td3> --preset td3-2018 --train-schedule episode --target-noise beta --task InvertedPendulum
                 ${short} --out ${scratch}/ch07_2018 --quiet)
# (A long run opens its folder before it trains, so that it can be resumed; hence CLEAN, not ABSENT.)
rl_smoke(ch06_mine_not_implemented RC 1 ONE_LINE STDERR_REGEX "exercise 6\\.[1-3] is not implemented yet" CLEAN ${scratch}/mine06
         COMMAND $<TARGET_FILE:ch06_ddpg_mine> --task Hopper ${short} --out ${scratch}/mine06 --quiet)
rl_smoke(ch07_mine_not_implemented RC 1 ONE_LINE STDERR_REGEX "exercise 7\\.[1-4] is not implemented yet" CLEAN ${scratch}/mine07
         COMMAND $<TARGET_FILE:ch07_td3_mine> --task Hopper ${short} --out ${scratch}/mine07 --quiet)

# Chapter 08.
set(bin $<TARGET_FILE:ch08_random_walk>)
set(out ${scratch}/ch08_random_walk)
rl_smoke(ch08_help RC 0 COMMAND ${bin} --help)
rl_smoke(ch08_run RC 0 CLEAN ${out} FOLDER ${out} FILES stationary.csv summary.json config.toml
         STDOUT_REGEX "0\\.9 " COMMAND ${bin} --steps 20000 --out ${out} --quiet)
rl_smoke(ch08_config_reproduces RC 0 CLEAN ${out}_again FOLDER ${out}_again FILES stationary.csv SAME_AS ${out}
         DEPENDS smoke_ch08_run COMMAND ${bin} --config ${out}/config.toml --out ${out}_again --quiet)
rl_smoke(ch08_bad_q RC 2 ONE_LINE STDERR_REGEX "--improve-probs.*allowed" ABSENT ${out}_bad
         COMMAND ${bin} --improve-probs 0.5,1.5 --out ${out}_bad)
rl_smoke(ch08_bad_bins RC 2 ONE_LINE STDERR_REGEX "--bins" ABSENT ${out}_bad COMMAND ${bin} --bins 1 --out ${out}_bad)
rl_smoke(ch08_mine_not_implemented RC 1 ONE_LINE STDERR_REGEX "exercise 8\\.1 is not implemented yet" ABSENT ${scratch}/mine08
         COMMAND $<TARGET_FILE:ch08_random_walk_mine> --steps 100 --out ${scratch}/mine08 --quiet)

# Chapter 09 and swaptest.
set(bin $<TARGET_FILE:ch09_conservative_td3>)
set(out ${scratch}/ch09)
set(short09 --task InvertedPendulum --total-timesteps 3000 --random-steps 500 --learning-starts 300 --swap-start 1000
            --max-steps-without-swap 1000 --eval-freq 500 --eval-episodes 3 --hidden 32,32 --batch-size 32 --checkpoint-freq 700)
rl_smoke(ch09_help RC 0 STDOUT_REGEX "--criterion" COMMAND ${bin} --help)
rl_smoke(ch09_run RC 0 CLEAN ${out} FOLDER ${out} FILES episodes.csv evaluations.csv swaps.csv losses.csv summary.json
         STDOUT_REGEX "swaps" COMMAND ${bin} ${short09} --out ${out} --quiet)
rl_smoke(ch09_config_reproduces RC 0 CLEAN ${out}_again FOLDER ${out}_again FILES episodes.csv evaluations.csv swaps.csv
         SAME_AS ${out} DEPENDS smoke_ch09_run COMMAND ${bin} --config ${out}/config.toml --out ${out}_again --quiet)
foreach(criterion mean margin bootstrap)
  rl_smoke(ch09_${criterion} RC 0 CLEAN ${out}_${criterion} FOLDER ${out}_${criterion} FILES swaps.csv
           COMMAND ${bin} ${short09} --criterion ${criterion} --out ${out}_${criterion} --quiet)
endforeach()
rl_smoke(ch09_bernstein RC 0 CLEAN ${out}_bernstein FOLDER ${out}_bernstein FILES swaps.csv
         COMMAND ${bin} ${short09} --criterion bernstein --range 0,1000 --out ${out}_bernstein --quiet)
rl_smoke(ch09_paired RC 0 CLEAN ${out}_paired FOLDER ${out}_paired FILES swaps.csv
         COMMAND ${bin} ${short09} --criterion paired --paired-evaluation --out ${out}_paired --quiet)
rl_smoke(ch09_ddpg_base RC 0 CLEAN ${out}_ddpg FOLDER ${out}_ddpg FILES swaps.csv
         COMMAND ${bin} ${short09} --base ddpg --trust-region 0.1 --collect alternate-step --swap-critic --out ${out}_ddpg --quiet)
rl_smoke(ch09_eval_in_budget_store_eval RC 0 CLEAN ${out}_budget FOLDER ${out}_budget FILES summary.json
         STDOUT_REGEX "swaps" COMMAND ${bin} ${short09} --eval-in-budget --store-eval --out ${out}_budget --quiet)
# The remedy of chapter 10: accepted, and recorded in config.toml so that --config reproduces it.
rl_smoke(ch09_no_escape_on_tie RC 0 CLEAN ${out}_tie FOLDER ${out}_tie FILES swaps.csv config.toml
         COMMAND ${bin} ${short09} --no-escape-on-tie --out ${out}_tie --quiet)
rl_smoke(ch09_no_escape_on_tie_in_config RC 0 STDOUT_REGEX "escape_on_tie = false" DEPENDS smoke_ch09_no_escape_on_tie
         COMMAND ${CMAKE_COMMAND} -E cat ${out}_tie/config.toml)
rl_smoke(ch09_iclr RC 0 CLEAN ${out}_iclr FOLDER ${out}_iclr FILES swaps.csv
         COMMAND ${bin} --preset ctd3-iclr ${short09} --out ${out}_iclr --quiet)
rl_smoke(ch09_bernstein_needs_range RC 2 ONE_LINE STDERR_REGEX "bernstein needs --range" ABSENT ${out}_bad
         COMMAND ${bin} --criterion bernstein --out ${out}_bad)
rl_smoke(ch09_paired_needs_pairs RC 2 ONE_LINE STDERR_REGEX "paired-evaluation" ABSENT ${out}_bad
         COMMAND ${bin} --criterion paired --out ${out}_bad)
rl_smoke(ch09_bad_confidence RC 2 ONE_LINE STDERR_REGEX "--confidence.*allowed" ABSENT ${out}_bad
         COMMAND ${bin} --confidence 1.5 --out ${out}_bad)
rl_smoke(ch09_bad_criterion RC 2 ONE_LINE STDERR_REGEX "--criterion.*allowed: welch" ABSENT ${out}_bad
         COMMAND ${bin} --criterion median --out ${out}_bad)
rl_smoke(ch09_needs_target RC 2 ONE_LINE STDERR_REGEX "--no-eval-target: the swap test needs" ABSENT ${out}_bad
         COMMAND ${bin} --no-eval-target --out ${out}_bad)
# A return outside --range stops the run at its first test, with the return and the range in one line.
rl_smoke(ch09_bernstein_return_outside_range RC 1 ONE_LINE STDERR_REGEX "the return [0-9.]+ is outside the range \\[0, 0.5\\]"
         CLEAN ${out}_outside COMMAND ${bin} ${short09} --criterion bernstein --range 0,0.5 --out ${out}_outside --quiet)
rl_smoke(ch09_one_episode RC 2 ONE_LINE STDERR_REGEX "--eval-episodes 1" ABSENT ${out}_bad
         COMMAND ${bin} --eval-episodes 1 --out ${out}_bad)
rl_smoke(ch09_mine_not_implemented RC 1 ONE_LINE STDERR_REGEX "exercise 9\\.[12] is not implemented yet" CLEAN ${scratch}/mine09
         COMMAND $<TARGET_FILE:ch09_conservative_td3_mine> ${short09} --out ${scratch}/mine09 --quiet)
# diskfull: the 15th write is the second checkpoint's replay.bin (swaps.csv is one more file in each).
foreach(mode crash kill term damaged damaged_all diskfull term_in_checkpoint term_in_final_write)
  add_test(NAME smoke_ch09_resume_after_${mode}
           COMMAND ${CMAKE_COMMAND} -DBIN=${bin} "-DARGS=--task;InvertedPendulum;--total-timesteps;4000;--random-steps;500;--learning-starts;300;--swap-start;1000;--max-steps-without-swap;1000;--eval-freq;250;--eval-episodes;5;--hidden;64,64;--batch-size;64;--checkpoint-freq;300"
                   -DOUT=${scratch}/ch09_${mode} -DMODE=${mode} -DFAIL_AT=15 "-DEXTRA=swaps.csv" -P ${CMAKE_CURRENT_SOURCE_DIR}/resume.cmake)
  set_tests_properties(smoke_ch09_resume_after_${mode} PROPERTIES LABELS "smoke")
endforeach()

set(swaptest $<TARGET_FILE:swaptest>)
rl_smoke(swaptest_welch RC 0 STDOUT_REGEX "\"criterion\":\"welch\",\"n_online\":10,\"n_target\":10,.*\"dof\":15\\.865.*\"swap\":true"
         COMMAND ${swaptest} --criterion welch ${data}/returns_online.txt ${data}/returns_target.txt)
rl_smoke(swaptest_zero_variance RC 0 STDOUT_REGEX "\"dof\":null,\"p_value\":1\\.0.*\"swap\":false"
         COMMAND ${swaptest} --criterion welch ${data}/returns_flat.txt ${data}/returns_flat.txt)
rl_smoke(swaptest_bernstein RC 0 STDOUT_REGEX "\"swap\":false" COMMAND ${swaptest} --criterion bernstein --range 0 5000
         ${data}/returns_online.txt ${data}/returns_target.txt)
rl_smoke(swaptest_empty RC 2 ONE_LINE STDERR_REGEX "no returns" COMMAND ${swaptest} ${data}/returns_empty.txt ${data}/returns_flat.txt)
rl_smoke(swaptest_not_a_number RC 2 ONE_LINE STDERR_REGEX "returns_bad.txt:2: 'abc' is not a finite number"
         COMMAND ${swaptest} ${data}/returns_bad.txt ${data}/returns_flat.txt)
rl_smoke(swaptest_nan RC 2 ONE_LINE STDERR_REGEX "returns_nan.txt:2" COMMAND ${swaptest} ${data}/returns_flat.txt ${data}/returns_nan.txt)
rl_smoke(swaptest_missing RC 2 ONE_LINE STDERR_REGEX "cannot open" COMMAND ${swaptest} /nonexistent ${data}/returns_flat.txt)
rl_smoke(swaptest_too_few RC 2 ONE_LINE STDERR_REGEX "needs at least 2" COMMAND ${swaptest} ${data}/returns_one.txt ${data}/returns_flat.txt)

# Chapter 10: the experiments engine. Every experiment runs at smoke scale on this machine; the
# figure3 smoke sweep runs again on a private one-node Slurm cluster (tests/slurm), with a
# requeue in mid-run, and must collect the same results.json byte for byte.
set(ch10 $<TARGET_FILE:ch10_experiments>)
set(ch10_out ${scratch}/ch10)
rl_smoke(ch10_help RC 0 STDOUT_REGEX "plan.*run.*status.*collect" COMMAND ${ch10} --help)
rl_smoke(ch10_list RC 0 STDOUT_REGEX "figure3 +TD3 and Conservative TD3.*Table 1" COMMAND ${ch10} list)
rl_smoke(ch10_bad_experiment RC 2 ONE_LINE STDERR_REGEX "unknown experiment 'figure99'; allowed: ablation, figure1, figure3, figure4, remedies, warmup"
         COMMAND ${ch10} plan figure99 --scale smoke)
rl_smoke(ch10_bad_scale RC 2 ONE_LINE STDERR_REGEX "--scale: huge not in" COMMAND ${ch10} plan figure3 --scale huge)
rl_smoke(ch10_no_subcommand RC 2 ONE_LINE STDERR_REGEX "subcommand" COMMAND ${ch10})
rl_smoke(ch10_bad_index RC 2 ONE_LINE STDERR_REGEX "does not exist: start the sweep" COMMAND ${ch10} exec figure3 --scale smoke --index 0 --out ${ch10_out}/none)
foreach(bad bad_key not_toml bad_executable huge_grid non_ascii)
  set(regex_non_ascii "non_ascii.toml:2:15: a non-ASCII character; allowed: ASCII only")
  set(regex_huge_grid "experiment huge_grid at scale smoke: more than 100000 runs; allowed: at most 100000")
  set(regex_bad_key "bad_key.toml: configuration\\[0\\]\\.setings: unknown key; allowed: ")
  set(regex_not_toml "not_toml.toml:1: not valid TOML")
  set(regex_bad_executable "bad_executable.toml: configuration\\[0\\]\\.executable: 'ch11_sac'; allowed: ")
  rl_smoke(ch10_malformed_${bad} RC 2 ONE_LINE STDERR_REGEX "${regex_${bad}}"
           COMMAND ${CMAKE_COMMAND} -E env RL_EXPERIMENTS=${CMAKE_SOURCE_DIR}/tests/data/ch10 ${ch10} plan ${bad} --scale smoke)
endforeach()
rl_smoke(ch10_typo_in_a_setting RC 2 ONE_LINE STDERR_REGEX "typo_setting/smoke/td3/Hopper/td3-2018/seed1 \\(ch07_td3\\): .*--polcy-noise"
         ABSENT ${ch10_out}/typo_setting
         COMMAND ${CMAKE_COMMAND} -E env RL_EXPERIMENTS=${CMAKE_SOURCE_DIR}/tests/data/ch10 ${ch10} run typo_setting --scale smoke --out ${ch10_out})
rl_smoke(ch10_local_dry_run RC 0 STDOUT_REGEX "dry run: the runs above would run; nothing was written" ABSENT ${ch10_out}/dry/figure1
         COMMAND ${ch10} run figure1 --scale smoke --dry-run --out ${ch10_out}/dry)
rl_smoke(ch10_plan_seed_major RC 0 STDOUT_REGEX "^[^\n]*figure3/smoke/td3/Hopper/td3-2018/seed1\tch07_td3 --task Hopper --seed 1 --total-timesteps 1200 "
         COMMAND ${ch10} plan figure3 --scale smoke --out ${ch10_out})
set(pngs_figure1 figure1.png)
set(pngs_figure3 figure3.png figure12.png performance_profile.png aggregate.md claims.md)
set(pngs_figure4 figure4.png claims.md)
set(pngs_ablation ablation_f1000_n5.png ablation_f1000_n10.png ablation_f1000_n100.png ablation_f10000_n5.png
                  ablation_f10000_n10.png ablation_f10000_n100.png)
rl_smoke(ch10_estimate RC 0 STDOUT_REGEX "24 runs: [0-9.]+ CPU-hours in all" COMMAND ${ch10} plan figure3 --scale smoke --estimate)
set(runs_figure1 4)
set(runs_figure3 24)
set(runs_figure4 2)
set(runs_ablation 48)
set(runs_remedies 6)
set(pngs_remedies remedies.png)
set(runs_warmup 4)
set(pngs_warmup warmup.png)
foreach(experiment figure1 figure3 figure4 ablation remedies warmup)
  rl_smoke(ch10_${experiment}_smoke RC 0 CLEAN ${ch10_out}/${experiment}
           STDOUT_REGEX "collected ${runs_${experiment}} of ${runs_${experiment}} runs of ${experiment} at scale smoke"
           FOLDER ${ch10_out}/${experiment}/smoke/results FILES results.json final.md table1.md ${pngs_${experiment}}
           COMMAND ${ch10} run ${experiment} --scale smoke --jobs 2 --out ${ch10_out})
  rl_smoke(ch10_${experiment}_status RC 0 STDOUT_REGEX "${runs_${experiment}} runs: ${runs_${experiment}} done; [0-9]+ of [0-9]+ environment steps \\(100.0%\\); [0-9]+\\.[0-9][0-9] CPU-hours in the complete runs"
           DEPENDS smoke_ch10_${experiment}_smoke COMMAND ${ch10} status ${experiment} --scale smoke --out ${ch10_out})
endforeach()
set_tests_properties(smoke_ch10_figure4_smoke smoke_ch10_remedies_smoke smoke_ch10_warmup_smoke PROPERTIES DEPENDS smoke_ch10_figure3_smoke)
# export, then collect from the exported files alone: the same tables, curves and results.json.
add_test(NAME smoke_ch10_export_collect_same
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/ch10/collect_same.sh ${ch10} ${ch10_out} smoke figure3 figure4)
set_tests_properties(smoke_ch10_export_collect_same PROPERTIES LABELS "smoke" DEPENDS "smoke_ch10_figure3_smoke;smoke_ch10_figure4_smoke")
# A partial sweep (one run of figure1: no InvertedPendulum run yet) is collected, and its figure drawn.
add_test(NAME smoke_ch10_partial_sweep_figures
         COMMAND bash -c "rm -rf ${ch10_out}/partial && ${ch10} run figure1 --scale smoke --backend slurm --dry-run --out ${ch10_out}/partial > /dev/null && ${ch10} exec figure1 --scale smoke --index 0 --out ${ch10_out}/partial > /dev/null && out=$(${ch10} collect figure1 --scale smoke --out ${ch10_out}/partial) && echo \"$out\" && grep -q 'collected 1 of 4 runs' <<< \"$out\" && ! grep -q 'was not drawn' <<< \"$out\"")
set_tests_properties(smoke_ch10_partial_sweep_figures PROPERTIES LABELS "smoke")
# The task models are frozen with the binaries: a run reads ROOT/bin/tasks even where $RL_TASK_MODELS names no folder.
add_test(NAME smoke_ch10_frozen_task_models
         COMMAND bash -c "rm -rf ${ch10_out}/models && ${ch10} run figure1 --scale smoke --backend slurm --dry-run --out ${ch10_out}/models > /dev/null && test -f ${ch10_out}/models/bin/tasks/hopper.xml && RL_TASK_MODELS=/nonexistent ${ch10} exec figure1 --scale smoke --index 0 --out ${ch10_out}/models && test -f ${ch10_out}/models/figure1/smoke/td3/Hopper/td3-current/seed1/summary.json")
set_tests_properties(smoke_ch10_frozen_task_models PROPERTIES LABELS "smoke")
rl_smoke(ch10_freeze_no_task_models RC 2 ONE_LINE STDERR_REGEX "the task models' folder /nonexistent does not exist; allowed: "
         CLEAN ${ch10_out}/nomodels
         COMMAND ${CMAKE_COMMAND} -E env RL_TASK_MODELS=/nonexistent ${ch10} run figure1 --scale smoke --backend slurm --dry-run --out ${ch10_out}/nomodels)
# An exported run does not change: a second export over a changed file is refused.
rl_smoke(ch10_export_refuses_changed RC 2 ONE_LINE STDERR_REGEX "exists with other bytes than .*an exported run does not change"
         DEPENDS smoke_ch10_figure4_smoke
         COMMAND bash -c "rm -rf ${ch10_out}/exported && ${ch10} export figure4 --scale smoke --out ${ch10_out} --to ${ch10_out}/exported >/dev/null && echo 1 >> ${ch10_out}/exported/figure4/smoke/ctd3/Ant/ctd3-c0.2/seed1/episodes.csv && ${ch10} export figure4 --scale smoke --out ${ch10_out} --to ${ch10_out}/exported")
rl_smoke(ch10_run_some_seeds RC 0 STDOUT_REGEX "4 runs, 0 complete, 2 to run \\(seeds 2\\).*2 runs are left" CLEAN ${ch10_out}/seeds
         COMMAND ${ch10} run figure1 --scale smoke --seeds 2 --jobs 2 --out ${ch10_out}/seeds)
rl_smoke(ch10_run_hours_none_fit RC 0 STDOUT_REGEX "4 runs not started: by their estimates they would not end within --hours 1e-05"
         CLEAN ${ch10_out}/hours COMMAND ${ch10} run figure1 --scale smoke --hours 0.00001 --out ${ch10_out}/hours)
rl_smoke(ch10_power RC 0 STDOUT_REGEX "\\| 0.0 \\| 0.500 \\| .*\\| 4.0 \\| 0.998 \\|" COMMAND ${ch10} power --trials 50)
rl_smoke(ch10_power_bad_seeds RC 2 ONE_LINE STDERR_REGEX "--seeds: Value 1 not in range 2 to 100" COMMAND ${ch10} power --seeds 1)
# Every committed config.toml under figures/data/ is accepted by the build (--config ... --dry-run).
add_test(NAME smoke_committed_configs_accepted
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/smoke/configs_accepted.sh $<TARGET_FILE_DIR:ch07_td3> ${CMAKE_SOURCE_DIR}/figures/data)
set_tests_properties(smoke_committed_configs_accepted PROPERTIES LABELS "smoke")
# Every flag of every chapter executable's --help is in docs/interfaces.md's tables, and no other.
add_test(NAME smoke_flags_documented
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/smoke/flags_documented.sh $<TARGET_FILE_DIR:ch07_td3> ${CMAKE_SOURCE_DIR})
set_tests_properties(smoke_flags_documented PROPERTIES LABELS "smoke")
# The committed here-scale sweeps (issue #11): their results/ are what collect makes of their runs.
add_test(NAME smoke_ch10_committed_results_here
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/ch10/collect_same.sh ${ch10} ${CMAKE_SOURCE_DIR}/figures/data/ch10 here figure3 figure4 warmup remedies)
set_tests_properties(smoke_ch10_committed_results_here PROPERTIES LABELS "smoke" SKIP_RETURN_CODE 77 TIMEOUT 600)
# scripts/pathologies.sh (chapter 10's Results) on a fixture of two tests: a swap, then a flat tie with an escape.
set(pathologies bash ${CMAKE_SOURCE_DIR}/scripts/pathologies.sh)
rl_smoke(pathologies_fixture RC 0
         STDOUT_REGEX "seed1: 2 tests, 1 swaps; 1 at a flat tie \\(the first at 3000\\); 1 escapes \\(1 at a flat tie\\), online 10.0 before and 12.0 after, on average; best online evaluation 30.0 at step 2000 \\(in the random phase\\); second half: online 11.0, target 10.0\n[^\n]*pathologies: 1 runs; 2 tests, 1 swaps; 1 at a flat tie, in 1 runs; 1 escapes, 1 at a flat tie; online 10.0 before an escape and 12.0 after, on average; 1 runs saturated in the random phase; second half: online 11.0, target 10.0 \\(the mean of the runs\\)"
         COMMAND ${pathologies} ${CMAKE_SOURCE_DIR}/tests/data/pathologies)
rl_smoke(pathologies_no_runs RC 2 ONE_LINE STDERR_REGEX "stats: no evaluations.csv there or in its seed folders"
         COMMAND ${pathologies} ${CMAKE_SOURCE_DIR}/tests/data/stats)
add_test(NAME smoke_ch10_slurm_same_results
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/test_ch10_slurm.sh ${ch10} ${scratch}/ch10_slurm
                 ${ch10_out}/figure3/smoke/results/results.json)
# One private cluster at a time (each believes it owns every core).
set_tests_properties(smoke_ch10_slurm_same_results PROPERTIES LABELS "smoke" SKIP_RETURN_CODE 77 TIMEOUT 600
                     DEPENDS smoke_ch10_figure3_smoke RESOURCE_LOCK slurm)
add_test(NAME smoke_slurm_cluster COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/test_cluster.sh ${scratch}/slurm_cluster)
set_tests_properties(smoke_slurm_cluster PROPERTIES LABELS "smoke" SKIP_RETURN_CODE 77 TIMEOUT 300 RESOURCE_LOCK slurm)

# play renders a few frames of saved actors and of a random policy on every task (OSMesa, ffmpeg).
add_test(NAME smoke_play COMMAND bash ${CMAKE_SOURCE_DIR}/tests/smoke/play.sh $<TARGET_FILE_DIR:play> ${scratch}/play)
set_tests_properties(smoke_play PROPERTIES LABELS "smoke")
