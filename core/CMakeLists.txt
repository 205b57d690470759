# core/: three layers, each its own library, linked one way only:
#   engine   (core/engine/)   the event-driven simulation; the C++ standard library only
#   measure  (core/measure/)  statistics runs, estimators, checkpoints, snapshots, scene files
#   research (core/research/) plans, sweeps, fits and the analysis of the research's figures
# No GL, no video: statistics runs never pay for graphics, and core/ builds on a machine
# without them. cmake/check_layers.cmake fails the build on an include against the layering.
add_custom_target(vibropiston_check_layers ALL
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking the layers' includes"
  VERBATIM)

add_subdirectory(engine)
add_subdirectory(measure)
if(NOT EMSCRIPTEN)  # (the browser build needs only the two layers below)
  add_subdirectory(research)
endif()
