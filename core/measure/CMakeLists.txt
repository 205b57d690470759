# Measurement: trajectories (transient, pilot, measurement), the estimators and their errors,
# whole runs and their output files, checkpoints, snapshots for the renderer, the live
# simulation of the viewer, scene files.
add_library(vibropiston_measure STATIC
  scene_file.cpp
  statistics.cpp
  trajectory.cpp
  parallel.cpp
  run.cpp
  pooling.cpp
  stationarity.cpp
  target_rule.cpp
  run_output.cpp
  frame.cpp
  live.cpp
  live_readouts.cpp
  live_controls.cpp
  output_dir.cpp
  checkpoint.cpp
  atomic_file.cpp
  state_file.cpp
  xyz_dump.cpp
)
target_link_libraries(vibropiston_measure
  PUBLIC vibropiston_engine nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE tomlplusplus::tomlplusplus)
