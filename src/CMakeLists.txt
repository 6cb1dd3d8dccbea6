# One static library per module; dependencies point one way:
#   core <- music <- mapping -> coverage (density types only)  |  core <- coverage, robots, canvas
#   sim joins coverage, robots and canvas; app <- main
# (coverage knows nothing of music; canvas knows nothing of coverage.)

configure_file(core/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
swarmpaint_add_module(core
    SOURCES core/types.cpp core/error.cpp core/file.cpp core/json_keys.cpp core/quiet_stderr.cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
    PUBLIC_DEPS Eigen3::Eigen
    PRIVATE_DEPS nlohmann_json::nlohmann_json)

# Music analysis (issue 3 builds on this): MIDI files for now.
# aubio (audio files, beat tracking) comes through pkg-config; linked privately,
# no public music header includes it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(AUBIO REQUIRED IMPORTED_TARGET aubio)
swarmpaint_add_module(music
    SOURCES music/midi_file.cpp music/chord.cpp music/harmonic_function.cpp music/chroma.cpp music/fft.cpp
            music/audio.cpp music/synth.cpp music/beat_tracker.cpp music/chord_decoder.cpp music/key_finder.cpp music/analyzer.cpp
            music/onset_beats.cpp music/streaming_analyzer.cpp
    PUBLIC_DEPS swarmpaint::core
    PRIVATE_DEPS PkgConfig::AUBIO)

swarmpaint_add_module(coverage
    SOURCES coverage/density.cpp coverage/polygon.cpp coverage/integrals.cpp
            coverage/voronoi.cpp coverage/controller.cpp
    PUBLIC_DEPS swarmpaint::core
    PRIVATE_DEPS CGAL::CGAL)

# Music -> emotions -> Plutchik colours -> Gaussian densities (issue 4).
swarmpaint_add_module(mapping
    SOURCES mapping/emotion.cpp mapping/palette.cpp mapping/chord_wheel.cpp mapping/settings.cpp
            mapping/music_painter.cpp
    PUBLIC_DEPS swarmpaint::music swarmpaint::coverage
    PRIVATE_DEPS nlohmann_json::nlohmann_json)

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

# render: the GL side of the window. Only render and app include GL, GLFW or
# ImGui. The ImGui GLFW and OpenGL3 backends are compiled from the sources
# Debian ships with libimgui-dev (not copied into the tree); the OpenGL3 one
# calls GL through our own table (render/gl_api.hpp) so that the same program
# draws into a GLFW window and into an OSMesa buffer.
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_get_variable(SWARMPAINT_IMGUI_INCLUDEDIR imgui includedir)
find_path(SWARMPAINT_IMGUI_BACKEND_DIR imgui_impl_opengl3.cpp
    PATHS /usr/share/doc/libimgui-dev/examples/backends /usr/share/doc/imgui/examples/backends
    NO_DEFAULT_PATH)
if(NOT SWARMPAINT_IMGUI_BACKEND_DIR OR NOT EXISTS "${SWARMPAINT_IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp")
    message(FATAL_ERROR "The ImGui backend sources (imgui_impl_opengl3.cpp, imgui_impl_glfw.cpp) were not found; "
        "they come with Debian's libimgui-dev under /usr/share/doc/libimgui-dev/examples/backends "
        "(scripts/install-deps.sh), or set SWARMPAINT_IMGUI_BACKEND_DIR to their folder.")
endif()
add_library(swarmpaint_imgui_backends OBJECT
    ${SWARMPAINT_IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp ${SWARMPAINT_IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp)
target_include_directories(swarmpaint_imgui_backends PRIVATE ${SWARMPAINT_IMGUI_INCLUDEDIR}/backends)
target_compile_definitions(swarmpaint_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
# Third-party code, compiled as it is: its warnings are not ours to fix.
target_compile_options(swarmpaint_imgui_backends PRIVATE -w)
set_source_files_properties(${SWARMPAINT_IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp PROPERTIES
    COMPILE_OPTIONS "-include;${CMAKE_CURRENT_SOURCE_DIR}/render/gl_api.hpp")
target_link_libraries(swarmpaint_imgui_backends PRIVATE PkgConfig::IMGUI glfw)
set_target_properties(swarmpaint_imgui_backends PROPERTIES POSITION_INDEPENDENT_CODE ON)

swarmpaint_add_module(render
    SOURCES render/gl_loader.cpp render/offscreen_context.cpp render/canvas_texture.cpp render/overlays.cpp
            render/rgba_texture.cpp render/imgui_renderer.cpp
    PUBLIC_DEPS swarmpaint::sim PkgConfig::IMGUI
    PRIVATE_DEPS swarmpaint_imgui_backends PkgConfig::OSMESA glfw)
target_include_directories(swarmpaint_render PUBLIC ${SWARMPAINT_IMGUI_INCLUDEDIR}/backends)

# OpenCV (video writer, drawing and labels for videos and contact sheets).
find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio)
# RtAudio (sound output for the window; ALSA / PulseAudio / JACK as Debian builds it).
pkg_check_modules(RTAUDIO REQUIRED IMPORTED_TARGET rtaudio)
find_package(Threads REQUIRED)
swarmpaint_add_module(app
    SOURCES app/cli.cpp app/commands.cpp app/analyze_command.cpp app/progress.cpp
            app/music_run.cpp app/render_command.cpp app/frames.cpp app/audio_player.cpp app/music_loader.cpp app/kiosk.cpp app/live_analysis.cpp
            app/gui_session.cpp app/gui_app.cpp app/headless_ui.cpp app/gui_settings.cpp app/gui_commands.cpp
            app/panel_canvas.cpp app/panel_scenario.cpp app/panel_painting.cpp app/panel_swarm.cpp app/panel_overlays.cpp
            app/panel_music.cpp app/panel_status.cpp
    PUBLIC_DEPS swarmpaint::sim swarmpaint::music swarmpaint::mapping swarmpaint::render
    PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_videoio PkgConfig::RTAUDIO
                 Threads::Threads glfw)

add_executable(swarmpaint main.cpp)
target_link_libraries(swarmpaint PRIVATE swarmpaint::app swarmpaint::options)
install(TARGETS swarmpaint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
