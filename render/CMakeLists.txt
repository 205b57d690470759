# render/: the scene drawing (vibropiston_render_scene: disks, piston, floor, profile, colour
# map, from the shaders in shaders/) on OSMesa's GL 3.3 core context and, in the browser
# build, on WebGL2; and natively the offscreen movie around it (vibropiston_render: OSMesa
# context, Dear ImGui overlay, PNG, H.264). Optional: built when every library below is found
# (Debian 12: libosmesa6-dev libimgui-dev libpng-dev libavcodec-dev libavformat-dev
# libswscale-dev); core/ and `run` never need it.
if(EMSCRIPTEN)
  set(render_scene_only ON)
else()
  set(render_scene_only OFF)
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
    pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
    pkg_check_modules(LIBPNG IMPORTED_TARGET libpng)
    pkg_check_modules(FFMPEG IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
  endif()
  if(NOT (OSMESA_FOUND AND IMGUI_FOUND AND LIBPNG_FOUND AND FFMPEG_FOUND))
    message(STATUS "vibropiston: renderer not built (needs osmesa, imgui, libpng, libavcodec/format/util, libswscale)")
    set(VIBROPISTON_HAVE_RENDER OFF PARENT_SCOPE)
    return()
  endif()
  set(VIBROPISTON_HAVE_RENDER ON PARENT_SCOPE)
endif()

set(embedded_inputs
  ${PROJECT_SOURCE_DIR}/shaders/disk.vert
  ${PROJECT_SOURCE_DIR}/shaders/disk.frag
  ${PROJECT_SOURCE_DIR}/shaders/solid.vert
  ${PROJECT_SOURCE_DIR}/shaders/solid.frag
  ${PROJECT_SOURCE_DIR}/shaders/imgui.vert
  ${PROJECT_SOURCE_DIR}/shaders/imgui.frag
  ${PROJECT_SOURCE_DIR}/assets/colormaps/speed.csv)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} "-DINPUTS=${embedded_inputs}" -DOUTPUT=${embedded_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${embedded_inputs} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding shaders and colour map"
  VERBATIM)

add_library(vibropiston_render_scene STATIC
  embedded.cpp
  ${embedded_cpp}
  shader.cpp
  scene_renderer.cpp
  scene_layout.cpp
  column_view.cpp
  panel_layout.cpp
)
target_include_directories(vibropiston_render_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vibropiston_render_scene PUBLIC vibropiston_measure)
if(render_scene_only)
  return()
endif()
target_link_libraries(vibropiston_render_scene PUBLIC PkgConfig::OSMESA)
target_compile_definitions(vibropiston_render_scene PUBLIC GL_GLEXT_PROTOTYPES=1)

add_library(vibropiston_render STATIC
  gl_context.cpp
  imgui_renderer.cpp
  overlay.cpp
  png_writer.cpp
  video_writer.cpp
  movie.cpp
)
target_include_directories(vibropiston_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vibropiston_render
  PUBLIC vibropiston_render_scene PkgConfig::OSMESA PkgConfig::IMGUI PkgConfig::LIBPNG PkgConfig::FFMPEG)
target_compile_definitions(vibropiston_render PUBLIC GL_GLEXT_PROTOTYPES=1)
