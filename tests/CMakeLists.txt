find_package(Catch2 2 REQUIRED)
include(Catch)
add_executable(vibropiston_tests
  test_main.cpp
  test_contact.cpp
  test_collide.cpp
  test_engine.cpp
  test_engine_hard.cpp
  test_exact.cpp
  test_run.cpp
  test_scene.cpp
  test_cli.cpp
  test_tally.cpp
  test_statistics.cpp
  test_fit.cpp
  test_plan.cpp
  test_frame.cpp
  test_sweep.cpp
)
target_link_libraries(vibropiston_tests PRIVATE vibropiston_core Catch2::Catch2)
if(VIBROPISTON_HAVE_RENDER)
  target_sources(vibropiston_tests PRIVATE test_render.cpp)
  target_link_libraries(vibropiston_tests PRIVATE vibropiston_render)
endif()
target_compile_definitions(vibropiston_tests PRIVATE VIBROPISTON_BINARY="$<TARGET_FILE:vibropiston>"
  VIBROPISTON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(vibropiston_tests vibropiston)
if(VIBROPISTON_SANITIZE)
  # GCC 12 reports a false -Wmaybe-uninitialized inside libstdc++'s <regex>, which Catch2's
  # runner includes, when the sanitizers are on; our own sources stay warning-clean.
  set_source_files_properties(test_main.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
catch_discover_tests(vibropiston_tests)
