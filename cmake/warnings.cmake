# Warnings and sanitizers, applied to every target of the project through one interface library.
add_library(rl_warnings INTERFACE)
target_compile_options(rl_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
# NOTE: GCC 12 reports false "may be used uninitialized" errors inside its own avx512fintrin.h
# for Eigen's vectorised reductions (rowwise().maxCoeff() with -march=native on AVX-512).
target_compile_options(rl_warnings INTERFACE -Wno-maybe-uninitialized)
if(RL_WERROR)
  target_compile_options(rl_warnings INTERFACE -Werror)
endif()
if(RL_PORTABLE)
  # One instruction set for every machine; no contraction of a * b + c into an FMA by the compiler
  # (where it contracts depends on the optimiser, so it is kept out of every build of this kind).
  # RL_PORTABLE also fixes Eigen's cache blocking (rl::run_main) and oneDNN's ISA (nn/backend.cpp).
  target_compile_options(rl_warnings INTERFACE -march=${RL_PORTABLE} -mtune=generic -ffp-contract=off)
  target_compile_definitions(rl_warnings INTERFACE RL_PORTABLE="${RL_PORTABLE}")
elseif(RL_NATIVE)
  target_compile_options(rl_warnings INTERFACE -march=native)
endif()
if(RL_SANITIZE)
  target_compile_options(rl_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  target_link_options(rl_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(RL_FUZZ)
  # The fuzz build (tests/fuzz): clang's libFuzzer, with AddressSanitizer and UndefinedBehaviorSanitizer
  # in every library the harnesses link. FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION lets the tensor
  # reader go on past a wrong checksum, so that mutations reach the parser behind it.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RL_FUZZ needs clang (libFuzzer); this build uses ${CMAKE_CXX_COMPILER_ID}: use the fuzz preset")
  endif()
  target_compile_options(rl_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer -Wno-unknown-warning-option)
  target_compile_definitions(rl_warnings INTERFACE FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
  target_link_options(rl_warnings INTERFACE -fsanitize=address,undefined)
endif()
