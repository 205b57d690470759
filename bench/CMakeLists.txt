# Benchmarks: one program per measurement, results as CSV in bench/results/.
add_executable(vibropiston_bench_throughput throughput.cpp)
target_link_libraries(vibropiston_bench_throughput PRIVATE vibropiston_measure)
add_executable(vibropiston_bench_energy_drift energy_drift.cpp)
target_link_libraries(vibropiston_bench_energy_drift PRIVATE vibropiston_engine Threads::Threads)
