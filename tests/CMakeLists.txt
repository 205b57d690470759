find_package(Catch2 2 REQUIRED)
include(Catch)
add_executable(vibropiston_tests
  test_main.cpp
  test_contact.cpp
  test_pair_scan.cpp
  test_collide.cpp
  test_cell_order.cpp
  test_portable_math.cpp
  test_engine.cpp
  test_domain_calendar.cpp
  test_event_queue.cpp
  test_grid.cpp
  test_engine_hard.cpp
  test_engine_domains.cpp
  test_exact_equilibrium.cpp
  test_rng.cpp
  test_analysis.cpp
  test_atomic_file.cpp
  test_scene_file.cpp
  test_trajectory.cpp
  test_observables.cpp
  test_parallel.cpp
  test_derived.cpp
  test_systematic.cpp
  test_derivative.cpp
  test_golden.cpp
  test_run.cpp
  test_scene.cpp
  test_cli.cpp
  test_tally.cpp
  test_statistics.cpp
  test_fit.cpp
  test_plan.cpp
  test_frame.cpp
  test_live.cpp
  test_state_file.cpp
  test_xyz_dump.cpp
  test_checkpoint.cpp
  test_sweep.cpp
  test_live_controls.cpp
  test_live_readouts.cpp
  test_lessons.cpp
  test_output_dir.cpp
  test_gnuplot.cpp
  test_run_output.cpp
  test_sweep_data.cpp
  test_pooling.cpp
  test_format.cpp
  test_verdict.cpp
  test_stationarity.cpp
  test_target.cpp
  test_target_rule.cpp
  test_method_check.cpp
  test_docs.cpp
  test_live_manifest.cpp
  test_readouts.cpp
)
target_link_libraries(vibropiston_tests PRIVATE vibropiston_research Catch2::Catch2)
if(VIBROPISTON_HAVE_RENDER)
  target_sources(vibropiston_tests PRIVATE test_render.cpp test_panel_layout.cpp test_scene_layout.cpp test_column_view.cpp)
  target_link_libraries(vibropiston_tests PRIVATE vibropiston_render)
endif()
target_compile_definitions(vibropiston_tests PRIVATE VIBROPISTON_BINARY="$<TARGET_FILE:vibropiston>"
  VIBROPISTON_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VIBROPISTON_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(vibropiston_tests vibropiston)
if(VIBROPISTON_SANITIZE)
  # GCC 12 reports a false -Wmaybe-uninitialized inside libstdc++'s <regex>, which Catch2's
  # runner includes, when the sanitizers are on; our own sources stay warning-clean.
  set_source_files_properties(test_main.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
# --warn NoTests: a ctest test whose name matches no case fails instead of running nothing
catch_discover_tests(vibropiston_tests EXTRA_ARGS --warn NoTests)
add_test(NAME catch_cases_registered COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/catch_registered.sh $<TARGET_FILE:vibropiston_tests>)

# The viewer under Xvfb with real X input (label gui; skipped without Xvfb or xdotool).
if(VIBROPISTON_HAVE_VIEWER)
  add_executable(vibropiston_image_check gui/image_check.cpp)
  target_link_libraries(vibropiston_image_check PRIVATE vibropiston_render)
  add_test(NAME viewer_gui
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/viewer_test.sh $<TARGET_FILE:vibropiston>
                   $<TARGET_FILE:vibropiston_image_check>)
  set_tests_properties(viewer_gui PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 300)
  add_test(NAME viewer_presets COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/viewer_presets_test.sh $<TARGET_FILE:vibropiston>)
  set_tests_properties(viewer_presets PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 300)
  # every lesson played through, two tests so that they run in parallel
  add_test(NAME viewer_lessons_1_2_5 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/viewer_lessons_test.sh
           $<TARGET_FILE:vibropiston> 1 2 5)
  add_test(NAME viewer_lessons_3_4 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui/viewer_lessons_test.sh
           $<TARGET_FILE:vibropiston> 3 4)
  set_tests_properties(viewer_lessons_1_2_5 viewer_lessons_3_4 PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

# MPI sweeps (label mpi): run when the MPI build is on, reported as skipped otherwise.
add_executable(vibropiston_sweep_compare mpi/sweep_compare.cpp)
target_link_libraries(vibropiston_sweep_compare PRIVATE vibropiston_research)
if(VIBROPISTON_WITH_MPI)
  add_test(NAME mpi_sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_sweep_test.sh $<TARGET_FILE:vibropiston>
                                  $<TARGET_FILE:vibropiston_sweep_compare>)
else()
  add_test(NAME mpi_sweep COMMAND sh -c "echo 'SKIP: MPI build is off (configure with -DVIBROPISTON_WITH_MPI=ON)'; exit 77")
endif()
set_tests_properties(mpi_sweep PROPERTIES LABELS mpi SKIP_RETURN_CODE 77 TIMEOUT 600)

# The layer check refuses an engine file that includes a higher layer (the real tree passes
# it at every build: core/CMakeLists.txt).
add_test(NAME layer_check_refuses_upward_include
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/layers/bad_engine -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layer_check_refuses_upward_include PROPERTIES WILL_FAIL TRUE)

# The browser demo (label web): the page built by web/build.sh into build/web/site (when
# emscripten and web/node_modules are there), loaded in Debian's Chromium, headless, with
# software WebGL, from a server on 127.0.0.1 the test starts and stops; skipped without them.
add_executable(vibropiston_state_tool web/state_tool.cpp)
target_link_libraries(vibropiston_state_tool PRIVATE vibropiston_measure)
set(render_state_tool "")
if(VIBROPISTON_HAVE_RENDER)
  add_executable(vibropiston_render_state web/render_state.cpp)
  target_link_libraries(vibropiston_render_state PRIVATE vibropiston_render)
  set(render_state_tool $<TARGET_FILE:vibropiston_render_state>)
endif()
add_test(NAME web_page COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web/run.sh ${VIBROPISTON_WEB_SITE}
                               $<TARGET_FILE:vibropiston_state_tool> ${render_state_tool})
set_tests_properties(web_page PROPERTIES LABELS web SKIP_RETURN_CODE 77 TIMEOUT 600)
# every lesson played through in the page, two tests so that they run in parallel
add_test(NAME web_lessons_1_2_5 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web/run_lessons.sh ${VIBROPISTON_WEB_SITE} 1 2 5)
add_test(NAME web_lessons_3_4 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web/run_lessons.sh ${VIBROPISTON_WEB_SITE} 3 4)
set_tests_properties(web_lessons_1_2_5 web_lessons_3_4 PROPERTIES LABELS web SKIP_RETURN_CODE 77 TIMEOUT 900)
# the page's two languages: every string translated, the page, a lesson, the worksheet in Spanish
add_test(NAME web_languages COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web/run_languages.sh ${VIBROPISTON_WEB_SITE})
set_tests_properties(web_languages PROPERTIES LABELS web SKIP_RETURN_CODE 77 TIMEOUT 600)
# the single file opened from disk in Firefox (in an Xvfb of its own)
add_test(NAME web_single_firefox COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web/run_firefox.sh ${VIBROPISTON_WEB_SITE}/../vibropiston.html)
set_tests_properties(web_single_firefox PROPERTIES LABELS web SKIP_RETURN_CODE 77 TIMEOUT 300)
