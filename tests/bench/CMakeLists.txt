find_package(benchmark REQUIRED)
add_executable(kinematics_bench kinematics_bench.cpp)
target_link_libraries(kinematics_bench PRIVATE hexaglide::core benchmark::benchmark hexaglide_warnings)
# Whole-process start-up (scripts/bench_startup.sh): the baseline program and the timer.
add_executable(hello_world hello_world.cpp)
add_executable(process_timer process_timer.cpp)
