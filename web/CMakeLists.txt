# The browser demo (emscripten only): one folder of static files, ${CMAKE_BINARY_DIR}/site,
# servable as it is: index.html, app.js, style.css, vibropiston.js + .wasm (the engine, the
# measure layer and the scene renderer, compiled with the native build's floating-point
# flags), and the chart library from web/node_modules (installed by .ci/install-deps).
set(site ${CMAKE_BINARY_DIR}/site)
set(uplot ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/uplot/dist)
if(NOT EXISTS ${uplot}/uPlot.esm.js)
  message(FATAL_ERROR "web/node_modules lacks uPlot: run .ci/install-deps (npm ci in web/)")
endif()

# The page's module from product code only; its test build (site-test/: the same page, the
# module with tests/web/demo_test_hooks.cpp beside it) is what the page's test serves.
set(site_test ${CMAKE_BINARY_DIR}/site-test)
add_executable(vibropiston_web demo.cpp)
set_target_properties(vibropiston_web PROPERTIES OUTPUT_NAME vibropiston SUFFIX ".js" RUNTIME_OUTPUT_DIRECTORY ${site})
# The same module with the .wasm inside it (base64), for vibropiston.html, the page in one file.
add_executable(vibropiston_web_single demo.cpp)
set_target_properties(vibropiston_web_single PROPERTIES OUTPUT_NAME vibropiston SUFFIX ".js"
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/single)
add_executable(vibropiston_web_test demo.cpp ${PROJECT_SOURCE_DIR}/tests/web/demo_test_hooks.cpp)
set_target_properties(vibropiston_web_test PROPERTIES OUTPUT_NAME vibropiston SUFFIX ".js"
  RUNTIME_OUTPUT_DIRECTORY ${site_test})
# Exceptions as WebAssembly's own (the engine reports bad input and broken invariants by
# throwing); an ES module the page imports; WebGL2 only; memory that grows with N; function
# names kept in the .wasm (readable stack traces in a bug report, no cost in speed).
set(web_flags -fwasm-exceptions -msimd128)
foreach(module vibropiston_web vibropiston_web_test vibropiston_web_single)
  target_link_libraries(${module} PRIVATE vibropiston_render_scene)
  target_include_directories(${module} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${module} PRIVATE ${web_flags})
  target_link_options(${module} PRIVATE ${web_flags} --bind -sENVIRONMENT=web -sMODULARIZE=1 -sEXPORT_ES6=1
    -sEXPORT_NAME=createVibropiston -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1
    -sFILESYSTEM=0 --profiling-funcs)
endforeach()
target_link_options(vibropiston_web_single PRIVATE -sSINGLE_FILE=1)
foreach(lib vibropiston_engine vibropiston_measure vibropiston_render_scene)
  target_compile_options(${lib} PRIVATE ${web_flags})
endforeach()

set(page_files index.html app.js charts.js url_state.js class_data.js lesson_panel.js describe.js readouts_panel.js worksheet.js i18n.js strings_en.js strings_es.js style.css)
foreach(dir ${site} ${site_test})
  foreach(f ${page_files})
    configure_file(${f} ${dir}/${f} COPYONLY)
  endforeach()
  configure_file(${uplot}/uPlot.esm.js ${dir}/uPlot.esm.js COPYONLY)
  configure_file(${uplot}/uPlot.min.css ${dir}/uPlot.min.css COPYONLY)
endforeach()

# vibropiston.html beside the served folder: the page in one file (web/single_file.mjs).
find_program(NODE_EXECUTABLE NAMES node nodejs REQUIRED)
set(single_html ${CMAKE_BINARY_DIR}/vibropiston.html)
set(single_inputs)
foreach(f ${page_files} uPlot.esm.js uPlot.min.css)
  list(APPEND single_inputs ${site}/${f})
endforeach()
add_custom_command(OUTPUT ${single_html}
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/single_file.mjs ${site}
    $<TARGET_FILE:vibropiston_web_single> ${single_html}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/single_file.mjs vibropiston_web_single ${single_inputs}
  COMMENT "vibropiston.html: the page in one file")
add_custom_target(vibropiston_single_html ALL DEPENDS ${single_html})
