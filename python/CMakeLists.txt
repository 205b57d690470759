# The Python module `vibropiston` (pybind11): built into ${CMAKE_BINARY_DIR}/python/vibropiston,
# importable with PYTHONPATH=${CMAKE_BINARY_DIR}/python. Tests: pytest (ctest label python).
# NO_EXTRAS: no link-time optimisation (slow links; the engine is compiled as for the program)
pybind11_add_module(_vibropiston MODULE NO_EXTRAS module.cpp)
target_link_libraries(_vibropiston PRIVATE vibropiston_research)
set(package_dir ${CMAKE_BINARY_DIR}/python/vibropiston)
set_target_properties(_vibropiston PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
set(package_files __init__.py __init__.pyi py.typed)
foreach(f ${package_files})
  add_custom_command(TARGET _vibropiston POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/vibropiston/${f} ${package_dir}/${f})
endforeach()
# Re-copy when a package file changes (POST_BUILD runs only when the module relinks).
add_custom_target(vibropiston_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${package_dir}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${package_files} ${package_dir}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/vibropiston
  DEPENDS _vibropiston)

if(VIBROPISTON_BUILD_TESTS)
  add_test(NAME python
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
            VIBROPISTON_BIN=$<TARGET_FILE:vibropiston> VIBROPISTON_SOURCE=${PROJECT_SOURCE_DIR}
            ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python PROPERTIES LABELS python TIMEOUT 600)
endif()
