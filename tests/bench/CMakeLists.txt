find_package(benchmark REQUIRED)
add_executable(kinematics_bench kinematics_bench.cpp)
target_link_libraries(kinematics_bench PRIVATE hexaglide::core benchmark::benchmark hexaglide_warnings)
target_include_directories(kinematics_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
