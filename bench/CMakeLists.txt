add_executable(swarmpaint_bench bench_step.cpp bench_canvas.cpp bench_render.cpp)
target_link_libraries(swarmpaint_bench PRIVATE swarmpaint::sim swarmpaint::app benchmark::benchmark benchmark::benchmark_main swarmpaint::options)
