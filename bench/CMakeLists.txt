add_executable(swarmpaint_bench bench_step.cpp bench_canvas.cpp bench_render.cpp)
target_link_libraries(swarmpaint_bench PRIVATE swarmpaint::sim swarmpaint::app benchmark::benchmark benchmark::benchmark_main swarmpaint::options)

# The music analysis alone (no simulation code): real-time factor of analyseAudio.
add_executable(swarmpaint_music_bench bench_music.cpp)
target_link_libraries(swarmpaint_music_bench PRIVATE swarmpaint::music benchmark::benchmark benchmark::benchmark_main swarmpaint::options)
