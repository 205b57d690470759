# The engine: scene parameters, contact solvers, the cell grid, the event calendar and the
# event loop. The C++ standard library only.
add_library(vibropiston_engine STATIC
  format.cpp
  scene.cpp
  target.cpp
  collide.cpp
  domain_calendar.cpp
  event_queue.cpp
  grid.cpp
  cell_order.cpp
  pair_scan.cpp
  engine.cpp
  engine_validate.cpp
  engine_layout.cpp
  engine_predict.cpp
  engine_domains.cpp
  lane_pool.cpp
  domains.cpp
  tally.cpp
)
# The batch contact solvers vectorise only when sqrt need not set errno and selections may
# evaluate both arms; neither changes a result (IEEE operations are the same, no FMA).
set_source_files_properties(pair_scan.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
target_include_directories(vibropiston_engine PUBLIC ${PROJECT_SOURCE_DIR})
add_dependencies(vibropiston_engine vibropiston_check_layers)
