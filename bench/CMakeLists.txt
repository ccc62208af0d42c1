find_package(benchmark CONFIG REQUIRED)
add_executable(pcphong_bench bench_span.cpp bench_frame.cpp)
target_link_libraries(pcphong_bench PRIVATE pcphong_core benchmark::benchmark)
