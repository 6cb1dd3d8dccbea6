# One static library per module; dependencies point one way:
#   core <- music <- mapping (to come)  |  core <- coverage, robots, canvas
#   sim joins coverage, robots and canvas; app <- main
# (coverage knows nothing of music; canvas knows nothing of coverage.)

configure_file(core/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
swarmpaint_add_module(core
    SOURCES core/types.cpp core/error.cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
    PUBLIC_DEPS Eigen3::Eigen)

# Music analysis (issue 3 builds on this): MIDI files for now.
# aubio (audio files, beat tracking) comes through pkg-config; linked privately,
# no public music header includes it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(AUBIO REQUIRED IMPORTED_TARGET aubio)
swarmpaint_add_module(music
    SOURCES music/midi_file.cpp music/chord.cpp music/harmonic_function.cpp music/chroma.cpp music/fft.cpp
            music/audio.cpp music/beat_tracker.cpp music/chord_decoder.cpp music/key_finder.cpp music/analyzer.cpp
            music/onset_beats.cpp
    PUBLIC_DEPS swarmpaint::core
    PRIVATE_DEPS PkgConfig::AUBIO)

swarmpaint_add_module(coverage
    SOURCES coverage/density.cpp coverage/polygon.cpp coverage/integrals.cpp
            coverage/voronoi.cpp coverage/controller.cpp
    PUBLIC_DEPS swarmpaint::core
    PRIVATE_DEPS CGAL::CGAL)

swarmpaint_add_module(robots
    SOURCES robots/unicycle.cpp robots/swarm_world.cpp
    PUBLIC_DEPS swarmpaint::core
    PRIVATE_DEPS box2d::box2d)

swarmpaint_add_module(canvas
    SOURCES canvas/canvas.cpp canvas/image.cpp
    PUBLIC_DEPS swarmpaint::core
    PRIVATE_DEPS PNG::PNG)

swarmpaint_add_module(sim
    SOURCES sim/scenario.cpp sim/json_reader.cpp sim/simulation.cpp sim/trace.cpp sim/assets.cpp
    PUBLIC_DEPS swarmpaint::coverage swarmpaint::robots swarmpaint::canvas
    PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(swarmpaint_sim PRIVATE
    SWARMPAINT_SOURCE_ASSET_DIR="${SWARMPAINT_SOURCE_ASSET_DIR}"
    SWARMPAINT_INSTALL_ASSET_DIR="${SWARMPAINT_INSTALL_ASSET_DIR}")

swarmpaint_add_module(app
    SOURCES app/cli.cpp app/commands.cpp app/analyze_command.cpp app/progress.cpp
    PUBLIC_DEPS swarmpaint::sim swarmpaint::music
    PRIVATE_DEPS nlohmann_json::nlohmann_json)

add_executable(swarmpaint main.cpp)
target_link_libraries(swarmpaint PRIVATE swarmpaint::app swarmpaint::options)
install(TARGETS swarmpaint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
