# check_references fails when it should: a throw-away git repository with one problem of each kind
# (and references that must pass) must give exactly the expected problem lines and exit code 1; a
# folder that is not a git checkout is skipped with exit code 0. Used by tests/CMakeLists.txt:
#   cmake -DCHECKER=path/to/check_references -DWORK=scratch/folder -P check_references.cmake
file(REMOVE_RECURSE "${WORK}")
set(repo "${WORK}/repo")
file(MAKE_DIRECTORY "${repo}/docs" "${repo}/src")
file(WRITE "${repo}/.gitignore" "out/\nsrc/generated/\n")
file(WRITE "${repo}/README.md" [=[
# Guide

## Guide

## Setup, and more: `cmake` (v2)

<a id="custom"></a>
[ok](docs/notes.md) [ok](docs/notes.md#the-notes) [dup](#guide-1) [custom](#custom) [code](#setup-and-more-cmake-v2)
[web](https://example.com/x) [mail](mailto:a@b.c) [folder](docs/) [line](src/main.cpp#L1) ![img](./docs/../src/run.sh)
Fine: `src/main.cpp`, `docs/`, `bash src/run.sh --out out/x.csv`, `src/NN_name/`, `src/*.cpp`, `cmake --build build`, `src/generated/x.cpp`.
Also fine: `[link](nowhere.md)` in a code span, and `docs/notes.md:1`.

```bash
bash src/in_fence.sh   # [fenced](nowhere.md) `src/in_fence.cpp`
```

Broken link: [gone](docs/missing.md).
Broken anchor: [bad](docs/notes.md#no-such-heading), and in this file [bad](#guide-2).
Missing path: `bash src/missing.sh`.
Outside: [up](../elsewhere.md).
Not added: [new](docs/untracked.md).
Functions: `main()` and `rl::helper()` are in the sources, `std::sort()` is a library's, `gone_function()` is nowhere.

| Eq. | Function | File |
|---|---|---|
| (1.1) | `rl::helper` | `src/main.cpp` |
| (1.2) | `renamed_helper` | `src/main.cpp` |
| (1.3) | `rl::helper` | `src/run.sh` |

<!-- copy of docs/table.md -->
| a | b |
|---|---|
| 1 | 2 |

<!-- copy of docs/table.md -->
| a | b |
|---|---|
| 1 | 3 |

<!-- copy of docs/gone.md -->
]=])
file(WRITE "${repo}/docs/table.md" "| a | b |\n|---|---|\n| 1 | 2 |\n")
file(WRITE "${repo}/docs/notes.md" "# The notes\n\nBack to the [guide](../README.md#guide).\n")
set(outside "shar")
file(WRITE "${repo}/src/main.cpp" "// The paper is in ../${outside}ed/paper.\nint helper() { return 0; }\nint main() { return helper(); }\n")
file(WRITE "${repo}/src/run.sh" "echo run\n")
string(REPEAT "x" 121 wide)
file(WRITE "${repo}/src/wide.hpp" "// ${wide}\n")
string(ASCII 8 backspace)
string(ASCII 9 tab)
file(WRITE "${repo}/docs/typo.md" "# Typo\n\nThe mean $${backspace}ar x$.\n\nThe angle $${tab}heta$.\n")
execute_process(COMMAND git init -q WORKING_DIRECTORY "${repo}" RESULT_VARIABLE rc)
execute_process(COMMAND git add -A WORKING_DIRECTORY "${repo}" RESULT_VARIABLE rc2)
if(NOT rc EQUAL 0 OR NOT rc2 EQUAL 0)
  message(FATAL_ERROR "cannot make a git repository in ${repo}")
endif()
file(WRITE "${repo}/docs/untracked.md" "# Untracked\n")

execute_process(COMMAND "${CHECKER}" "${repo}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "exit code ${rc}, expected 1\nstdout:\n${out}\nstderr:\n${err}")
endif()
set(expected
  "README.md:17: link (docs/missing.md): docs/missing.md does not exist"
  "README.md:18: link (docs/notes.md#no-such-heading): docs/notes.md has no heading or <a id> with anchor #no-such-heading"
  "README.md:18: link (#guide-2): README.md has no heading or <a id> with anchor #guide-2"
  "README.md:19: `bash src/missing.sh`: src/missing.sh does not exist"
  "README.md:20: link (../elsewhere.md) leads outside the repository"
  "README.md:21: link (docs/untracked.md): docs/untracked.md is not tracked by git"
  "README.md:22: `gone_function()`: no function gone_function is called or defined in the project's C++ sources"
  "README.md:27: `renamed_helper`: no function renamed_helper is called or defined in the project's C++ sources"
  "README.md:28: `rl::helper`: none of this equation map row's files (src/run.sh) holds \"helper(\""
  "README.md:38: copy of docs/table.md: its line 3 is not this one (copy the file again)"
  "README.md:40: copy of docs/gone.md: not a tracked file"
  "src/main.cpp:1: names ${outside}ed/, a folder outside the repository"
  "docs/typo.md:3: a control character (0x08) at column 11: remove it or write it as an escape"
  "docs/typo.md:5: a control character (0x09) at column 12: remove it or write it as an escape"
  "src/wide.hpp:1: 124 characters, above the limit of 120")
foreach(line IN LISTS expected)
  string(FIND "${out}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the output does not name: ${line}\nstdout:\n${out}")
  endif()
endforeach()
string(REGEX MATCHALL "[^\n]*:[0-9]+: [^\n]*" problems "${out}")
list(LENGTH problems n)
list(LENGTH expected n_expected)
if(NOT n EQUAL n_expected)
  message(FATAL_ERROR "${n} problems reported, expected ${n_expected}:\n${out}")
endif()

file(MAKE_DIRECTORY "${WORK}/not_a_checkout")
execute_process(COMMAND "${CHECKER}" "${WORK}/not_a_checkout" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "not a git checkout")
  message(FATAL_ERROR "outside a git checkout: exit code ${rc}, expected 0 and a message\n${out}")
endif()
