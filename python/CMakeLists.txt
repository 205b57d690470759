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

# `cmake --install build` puts the package where Debian's python3 imports it without
# PYTHONPATH: lib/python3.X/dist-packages under the prefix (on sys.path for /usr/local and /usr).
set(VIBROPISTON_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
install(TARGETS _vibropiston LIBRARY DESTINATION ${VIBROPISTON_PYTHON_INSTALL_DIR}/vibropiston COMPONENT python)
list(TRANSFORM package_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/vibropiston/ OUTPUT_VARIABLE package_paths)
install(FILES ${package_paths} DESTINATION ${VIBROPISTON_PYTHON_INSTALL_DIR}/vibropiston COMPONENT python)

if(VIBROPISTON_BUILD_TESTS)
  add_test(NAME python
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
            VIBROPISTON_BIN=$<TARGET_FILE:vibropiston> VIBROPISTON_SOURCE=${PROJECT_SOURCE_DIR}
            ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python PROPERTIES LABELS python TIMEOUT 600)
  add_test(NAME python_install
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_test.sh ${CMAKE_BINARY_DIR} ${Python_EXECUTABLE}
            ${VIBROPISTON_PYTHON_INSTALL_DIR})
  set_tests_properties(python_install PROPERTIES LABELS python TIMEOUT 300)
endif()
