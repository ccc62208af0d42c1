find_package(benchmark CONFIG REQUIRED)
add_executable(pcphong_bench bench_span.cpp bench_frame.cpp)
target_link_libraries(pcphong_bench PRIVATE pcphong_core benchmark::benchmark)
# BM_Frame also draws the Khronos scenes of many small triangles from ../shared/scenes when the
# folder is there (tests/CMakeLists.txt: the same folder), and says so when it is not.
get_filename_component(PCPHONG_BENCH_SCENES "${PROJECT_SOURCE_DIR}/../shared/scenes" ABSOLUTE)
target_compile_definitions(pcphong_bench PRIVATE PCPHONG_SHARED_SCENES="${PCPHONG_BENCH_SCENES}")
