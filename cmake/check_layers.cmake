# Fails when a source file includes across the layering (cmake -DROOT=<tree> -P check_layers.cmake).
#   core/engine/    project headers of core/engine/ only, and standard headers only (<name>,
#                   no extension, no folder: no toml++, JSON, Eigen, POSIX or GL header)
#   core/measure/   no core/research/, render/ or app/
#   core/research/  no render/ or app/
#   render/         no core/research/ or app/ (the renderer draws what measure gives it)
# Every violation is listed as FILE:LINE: include, then the check fails.
if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_layers.cmake: set -DROOT=<source tree>")
endif()

set(violations "")
function(check_folder folder forbidden_regex)
  file(GLOB_RECURSE sources "${ROOT}/${folder}/*.cpp" "${ROOT}/${folder}/*.hpp" "${ROOT}/${folder}/*.h")
  foreach(source IN LISTS sources)
    file(STRINGS "${source}" lines REGEX "^[ \t]*#[ \t]*include")
    file(RELATIVE_PATH rel "${ROOT}" "${source}")
    foreach(line IN LISTS lines)
      if(line MATCHES "${forbidden_regex}")
        list(APPEND violations "${rel}: ${line}")
      endif()
    endforeach()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

# engine: a quoted include outside core/engine/, or an angle include that is not a standard header
check_folder(core/engine "(\"core/(measure|research)/|\"(render|app)/|<[^>]*[./][^>]*>)")
check_folder(core/measure "\"(core/research|render|app)/")
check_folder(core/research "\"(render|app)/")
check_folder(render "\"(core/research|app)/")

if(violations)
  list(LENGTH violations count)
  string(REPLACE ";" "\n  " listing "${violations}")
  message(FATAL_ERROR "layering: ${count} include(s) against the layers (engine <- measure <- research; render <- measure; app on top):\n  ${listing}")
endif()
