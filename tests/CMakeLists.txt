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
)
target_link_libraries(vibropiston_tests PRIVATE vibropiston_core Catch2::Catch2)
target_compile_definitions(vibropiston_tests PRIVATE VIBROPISTON_BINARY="$<TARGET_FILE:vibropiston>")
add_dependencies(vibropiston_tests vibropiston)
catch_discover_tests(vibropiston_tests)
