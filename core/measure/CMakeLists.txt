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
  density_profile.cpp
  live.cpp
  readouts.cpp
  live_readouts.cpp
  live_controls.cpp
  live_manifest.cpp
  lessons.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/lessons_data.cpp
  output_dir.cpp
  checkpoint.cpp
  atomic_file.cpp
  state_file.cpp
  xyz_dump.cpp
)
target_link_libraries(vibropiston_measure
  PUBLIC vibropiston_engine nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE tomlplusplus::tomlplusplus)

# The lessons (assets/lessons/*.json) compiled in as text: every front end, the page in one
# file included, has them without reading files. CMake re-runs when one changes.
file(GLOB lesson_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/lessons/*.json)
list(SORT lesson_files)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${lesson_files})
set(lesson_entries "")
foreach(f ${lesson_files})
  file(READ ${f} text)
  get_filename_component(name ${f} NAME_WE)
  string(APPEND lesson_entries "      {\"${name}\", R\"vp_lesson(${text})vp_lesson\"},\n")
endforeach()
configure_file(lessons_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/lessons_data.cpp @ONLY)
