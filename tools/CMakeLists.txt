# Tools: the exercise generator (exgen), the learner's checker (check), the task inspector, play.
add_library(rl_exercise_markers STATIC exercises/markers.cpp)
target_include_directories(rl_exercise_markers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rl_exercise_markers PUBLIC rl_common)

foreach(tool exgen check)
  add_executable(${tool} exercises/${tool}.cpp)
  target_link_libraries(${tool} PRIVATE rl_exercise_markers)
  target_compile_definitions(${tool} PRIVATE RL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" RL_BINARY_DIR="${CMAKE_BINARY_DIR}")
endforeach()
# The last chapter this build has (the light build: 4), so that check offers only those.
if(RL_LIGHT)
  target_compile_definitions(check PRIVATE RL_LAST_CHAPTER=4)
else()
  target_compile_definitions(check PRIVATE RL_LAST_CHAPTER=10)
endif()

# `cmake --build build/release --target exercises` regenerates exercises/ from solutions/.
add_custom_target(exercises COMMAND exgen --root ${CMAKE_SOURCE_DIR} COMMENT "Generating exercises/ from solutions/")

# The chapter texts' code listings against the code.
add_executable(check_listings listings/check_listings.cpp)
target_link_libraries(check_listings PRIVATE rl_warnings)

# The repository's references to itself: Markdown links and anchors, backticked paths, no
# paths outside the repository (tests/CMakeLists.txt runs it on the source tree).
add_executable(check_references listings/check_references.cpp)
target_link_libraries(check_references PRIVATE rl_common)

if(RL_LIGHT)  # the tools below need the MuJoCo tasks or the deep RL chapters
  return()
endif()
add_subdirectory(bench)

# The task inspector.
add_executable(tasks tasks/tasks.cpp)
target_link_libraries(tasks PRIVATE solutions_05_mujoco_tasks)

# The swap criteria on two files of returns.
add_executable(swaptest swaptest/swaptest.cpp)
target_link_libraries(swaptest PRIVATE solutions_09_conservative_td3)

# Watching agents: a saved actor rendered offscreen (MuJoCo's renderer on OSMesa) to MP4 and GIF
# with ffmpeg. MuJoCo finds OpenGL at run time; linking OSMesa is what gives it a context.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
add_executable(play play/play.cpp)
target_include_directories(play PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(play PRIVATE solutions_03_neural_networks solutions_05_mujoco_tasks mujoco::mujoco ${OSMESA_LIBRARY})
