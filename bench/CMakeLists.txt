find_package(benchmark REQUIRED)

add_executable(viewpoint_benchmark viewpoint_benchmark.cpp)
target_link_libraries(viewpoint_benchmark PRIVATE sceam::core benchmark::benchmark)
target_compile_definitions(viewpoint_benchmark PRIVATE SCEAM_SHARED_DIR="${SCEAM_SHARED_DIR}")

add_executable(mapping_benchmark mapping_benchmark.cpp)
target_link_libraries(mapping_benchmark PRIVATE sceam::core benchmark::benchmark)
target_compile_definitions(mapping_benchmark PRIVATE SCEAM_SHARED_DIR="${SCEAM_SHARED_DIR}")

add_executable(decision_benchmark decision_benchmark.cpp)
target_link_libraries(decision_benchmark PRIVATE sceam::core benchmark::benchmark)
target_compile_definitions(decision_benchmark PRIVATE SCEAM_SHARED_DIR="${SCEAM_SHARED_DIR}")

add_executable(sim_benchmark sim_benchmark.cpp)
target_link_libraries(sim_benchmark PRIVATE sceam::core benchmark::benchmark)

add_executable(render_benchmark render_benchmark.cpp)
target_link_libraries(render_benchmark PRIVATE sceam::core benchmark::benchmark)
