cmake_minimum_required(VERSION 3.18)
project(vibropiston VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VIBROPISTON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VIBROPISTON_BUILD_TESTS "Build the Catch2 test suite" ON)
option(VIBROPISTON_WITH_MPI "Build MPI sweeps (mpirun -np K vibropiston sweep ...)" OFF)
option(VIBROPISTON_FUZZ "Build the libFuzzer targets (clang only; see tests/fuzz/run.sh)" OFF)
option(VIBROPISTON_WERROR "Treat warnings as errors (CI builds with it)" OFF)

# Bit-identical results across builds of the same compiler need fused multiply-add kept off:
# contraction would change round-off depending on optimisation choices. -fno-math-errno only
# drops the errno check after each square root (the engine never reads errno): the same
# results without a compare and a branch per root in the innermost loops.
add_compile_options(-Wall -Wextra -pedantic -ffp-contract=off -fno-math-errno)
if(VIBROPISTON_WERROR)
  add_compile_options(-Werror)
endif()
if(VIBROPISTON_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(VIBROPISTON_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VIBROPISTON_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(EMSCRIPTEN)
  # The browser build (web/build.sh: emcmake cmake): the engine and measure layers, the scene
  # renderer on WebGL2 and the page; no command line, research layer, tests or benchmarks.
  include(cmake/web_host_headers.cmake)
  add_subdirectory(core)
  add_subdirectory(render)
  add_subdirectory(web)
  return()
endif()

find_package(Threads REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The Python module (python/, pybind11): on by default where Debian's pybind11-dev, python3-dev
# and python3-numpy are installed. Debian's interpreter unless told otherwise: the packages
# (numpy, pytest, ASE, matplotlib) belong to it, not to a python3 earlier on PATH.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
set(python_default OFF)
if(Python_FOUND AND pybind11_FOUND)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
  if(numpy_missing EQUAL 0)
    set(python_default ON)
  endif()
endif()
option(VIBROPISTON_PYTHON "Build the Python module (pybind11, numpy)" ${python_default})
if(VIBROPISTON_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "VIBROPISTON_PYTHON needs pybind11-dev and python3-dev (Debian)")
  endif()
  # The core libraries go into the module too; -fno-semantic-interposition keeps the
  # inlining that position-independent code would otherwise give up.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

add_subdirectory(core)
option(VIBROPISTON_BUILD_RENDER "Build the offscreen renderer when its libraries are found" ON)
set(VIBROPISTON_HAVE_RENDER OFF)
if(VIBROPISTON_BUILD_RENDER)
  add_subdirectory(render)
endif()
set(VIBROPISTON_HAVE_VIEWER OFF)
add_subdirectory(app)
add_subdirectory(bench)

# The browser demo, built beside the native program when Debian's emscripten and the page's
# npm packages are installed (web/build.sh; its own build folder, build/web).
find_program(VIBROPISTON_EMCMAKE emcmake)
set(web_default OFF)
if(VIBROPISTON_EMCMAKE AND EXISTS ${PROJECT_SOURCE_DIR}/web/node_modules/uplot)
  set(web_default ON)
endif()
option(VIBROPISTON_BUILD_WEB "Build the browser demo (web/build.sh) with the native build" ${web_default})
set(VIBROPISTON_WEB_SITE "")
if(VIBROPISTON_BUILD_WEB)
  set(VIBROPISTON_WEB_SITE ${CMAKE_BINARY_DIR}/web/site)
  set(web_werror "")
  if(VIBROPISTON_WERROR)
    set(web_werror VIBROPISTON_WERROR=1)
  endif()
  add_custom_target(vibropiston_web_site ALL
    COMMAND ${CMAKE_COMMAND} -E env ${web_werror} ${PROJECT_SOURCE_DIR}/web/build.sh ${CMAKE_BINARY_DIR}/web
    COMMENT "Building the browser demo (emscripten)"
    USES_TERMINAL VERBATIM)
endif()

if(VIBROPISTON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VIBROPISTON_PYTHON)
  add_subdirectory(python)
endif()
if(VIBROPISTON_FUZZ)
  foreach(target scene plan checkpoint)
    add_executable(fuzz_${target} tests/fuzz/fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE vibropiston_research)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
