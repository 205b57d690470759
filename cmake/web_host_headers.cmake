# Header-only Debian packages for the browser build. Emscripten's toolchain searches only its
# own sysroot, and putting /usr/include on its include path would let glibc's headers shadow
# emscripten's libc; so the two libraries' folders are linked into a folder of their own.
find_path(VIBROPISTON_HOST_NLOHMANN nlohmann/json.hpp PATHS /usr/include NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
find_path(VIBROPISTON_HOST_TOMLPP toml++/toml.h PATHS /usr/include NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
if(NOT VIBROPISTON_HOST_NLOHMANN OR NOT VIBROPISTON_HOST_TOMLPP)
  message(FATAL_ERROR "the browser build needs Debian's nlohmann-json3-dev and libtomlplusplus-dev")
endif()
set(host_include ${CMAKE_BINARY_DIR}/host-include)
file(MAKE_DIRECTORY ${host_include})
file(CREATE_LINK ${VIBROPISTON_HOST_NLOHMANN}/nlohmann ${host_include}/nlohmann SYMBOLIC)
file(CREATE_LINK ${VIBROPISTON_HOST_TOMLPP}/toml++ ${host_include}/toml++ SYMBOLIC)
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE ${host_include})
add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED)
target_include_directories(tomlplusplus::tomlplusplus SYSTEM INTERFACE ${host_include})
add_library(Threads::Threads INTERFACE IMPORTED)  # (the page is single-threaded)
