# core/: the engine, observables and analysis. No GL, no video: statistics runs never pay
# for graphics, and this library must build on a machine without them.
add_library(vibropiston_core STATIC
  scene.cpp
  collide.cpp
  event_queue.cpp
  grid.cpp
  pair_scan.cpp
  engine.cpp
  tally.cpp
  statistics.cpp
  trajectory.cpp
  run.cpp
  plan.cpp
  sweep.cpp
  fit.cpp
  analysis.cpp
  frame.cpp
  live.cpp
  checkpoint.cpp
  atomic_file.cpp
)
# The batch contact solvers vectorise only when sqrt need not set errno and selections may
# evaluate both arms; neither changes a result (IEEE operations are the same, no FMA).
set_source_files_properties(pair_scan.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
target_include_directories(vibropiston_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vibropiston_core
  PUBLIC tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads)
