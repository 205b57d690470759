# The bundled scenes and plans (app/bundled.hpp), and --version's text (cmake/version.cmake,
# made at every build: the commit changes without a reconfigure).
file(GLOB bundled_inputs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/scenes/*.toml ${PROJECT_SOURCE_DIR}/assets/plans/*.toml)
set(bundled_cpp ${CMAKE_CURRENT_BINARY_DIR}/bundled_files.cpp)
add_custom_command(
  OUTPUT ${bundled_cpp}
  COMMAND ${CMAKE_COMMAND} "-DINPUTS=${bundled_inputs}" -DOUTPUT=${bundled_cpp} -DNAMESPACE=vp::cli
          -DHEADER=app/bundled.hpp -DWITH_FOLDER=ON -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${bundled_inputs} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Bundling the scenes and plans"
  VERBATIM)
set(version_cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(vibropiston_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${version_cpp}
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${version_cpp}
  COMMENT "The version's text"
  VERBATIM)
add_executable(vibropiston main.cpp failure.cpp cli_args.cpp cli_run.cpp cli_sweep.cpp cli_analyze.cpp cli_render.cpp cli_view.cpp cli_lesson.cpp
  viewer_script.cpp signals.cpp bundled.cpp ${bundled_cpp} ${version_cpp})
add_dependencies(vibropiston vibropiston_version)
target_link_libraries(vibropiston PRIVATE vibropiston_research CLI11::CLI11)
if(VIBROPISTON_HAVE_RENDER)
  target_link_libraries(vibropiston PRIVATE vibropiston_render)
  target_compile_definitions(vibropiston PRIVATE VIBROPISTON_HAVE_RENDER=1)
  # the viewer's window: SDL2 (Debian: libsdl2-dev)
  find_package(PkgConfig)
  pkg_check_modules(SDL2 IMPORTED_TARGET sdl2)
  if(SDL2_FOUND)
    target_link_libraries(vibropiston PRIVATE PkgConfig::SDL2)
    target_sources(vibropiston PRIVATE viewer.cpp)
    target_compile_definitions(vibropiston PRIVATE VIBROPISTON_HAVE_VIEWER=1)
    set(VIBROPISTON_HAVE_VIEWER ON PARENT_SCOPE)
  else()
    message(STATUS "vibropiston: viewer not built (needs SDL2)")
  endif()
endif()
install(TARGETS vibropiston RUNTIME DESTINATION bin)

# One MPI job over many nodes for `sweep` (optional: -DVIBROPISTON_WITH_MPI=ON, Debian's
# libopenmpi-dev); without it the program runs sweeps on threads and --shard.
if(VIBROPISTON_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(vibropiston PRIVATE sweep_mpi.cpp)
  target_link_libraries(vibropiston PRIVATE MPI::MPI_CXX)
  target_compile_definitions(vibropiston PRIVATE VIBROPISTON_HAVE_MPI=1)
endif()
