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

# Bit-identical results across builds of the same compiler need fused multiply-add kept off:
# contraction would change round-off depending on optimisation choices.
add_compile_options(-Wall -Wextra -pedantic -ffp-contract=off)
if(VIBROPISTON_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(core)
option(VIBROPISTON_BUILD_RENDER "Build the offscreen renderer when its libraries are found" ON)
set(VIBROPISTON_HAVE_RENDER OFF)
if(VIBROPISTON_BUILD_RENDER)
  add_subdirectory(render)
endif()
set(VIBROPISTON_HAVE_VIEWER OFF)
add_subdirectory(app)
add_subdirectory(bench)

if(VIBROPISTON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
