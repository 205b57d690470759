add_executable(vibropiston main.cpp cli_run.cpp cli_sweep.cpp cli_analyze.cpp)
target_link_libraries(vibropiston PRIVATE vibropiston_core CLI11::CLI11)
install(TARGETS vibropiston RUNTIME DESTINATION bin)
