add_executable(swarmpaint_bench bench_step.cpp bench_canvas.cpp)
target_link_libraries(swarmpaint_bench PRIVATE swarmpaint::sim benchmark::benchmark benchmark::benchmark_main swarmpaint::options)
