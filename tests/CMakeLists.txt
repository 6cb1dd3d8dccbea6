find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers: image comparison for golden tests, temp dirs.
add_library(swarmpaint_testing STATIC shared/testing.cpp)
target_include_directories(swarmpaint_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/shared)
target_link_libraries(swarmpaint_testing PUBLIC swarmpaint::canvas GTest::gtest PRIVATE swarmpaint::options)
target_compile_definitions(swarmpaint_testing PUBLIC
    SWARMPAINT_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SWARMPAINT_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# Under the sanitizers, Mesa's own leaks are not ours (tests/lsan.supp).
set(SWARMPAINT_TEST_ENV "")
if(SWARMPAINT_SANITIZE)
    set(SWARMPAINT_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()

# swarmpaint_add_test(NAME LABEL SOURCES... DEPS...) — one GoogleTest executable per module.
function(swarmpaint_add_test name label)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} swarmpaint_testing GTest::gtest_main swarmpaint::options)
    gtest_discover_tests(${name}
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
        PROPERTIES LABELS ${label} ENVIRONMENT "${SWARMPAINT_TEST_ENV}"
        DISCOVERY_TIMEOUT 60)
endfunction()

swarmpaint_add_test(test_core unit SOURCES core/test_types.cpp core/test_quiet_stderr.cpp core/test_spsc_ring.cpp core/test_file.cpp
    DEPS swarmpaint::core)
swarmpaint_add_test(test_coverage unit
    SOURCES coverage/test_integrals.cpp coverage/test_voronoi.cpp coverage/test_controller.cpp
    DEPS swarmpaint::coverage)
swarmpaint_add_test(test_robots unit SOURCES robots/test_robots.cpp DEPS swarmpaint::robots)
swarmpaint_add_test(test_canvas unit SOURCES canvas/test_canvas.cpp canvas/test_png.cpp DEPS swarmpaint::canvas)
swarmpaint_add_test(test_sim unit SOURCES sim/test_scenario.cpp sim/test_simulation.cpp DEPS swarmpaint::sim)
swarmpaint_add_test(test_golden golden SOURCES sim/test_golden.cpp DEPS swarmpaint::sim)
swarmpaint_add_test(test_cli unit SOURCES app/test_cli.cpp app/test_analyze_inputs.cpp DEPS swarmpaint::app)
swarmpaint_add_test(test_app unit SOURCES app/test_music_painting.cpp app/test_live.cpp app/test_progress.cpp DEPS swarmpaint::app)
target_compile_definitions(test_cli PRIVATE SWARMPAINT_EXE="$<TARGET_FILE:swarmpaint>")
add_dependencies(test_cli swarmpaint)
swarmpaint_add_test(test_music unit SOURCES music/test_midi_file.cpp music/test_chord.cpp music/test_harmonic_function.cpp music/test_chroma.cpp music/test_audio.cpp
    music/test_chord_decoder.cpp music/test_key_finder.cpp music/test_analyzer.cpp music/test_synth.cpp music/test_onset_beats.cpp music/test_streaming_analyzer.cpp DEPS swarmpaint::music)
swarmpaint_add_test(test_mapping unit SOURCES mapping/test_mapping.cpp DEPS swarmpaint::mapping)
# The window: panel logic and scripted input with no GPU (unit), and
# off-screen OSMesa screenshots (gl).
swarmpaint_add_test(test_gui unit SOURCES app/test_gui.cpp DEPS swarmpaint::app)
swarmpaint_add_test(test_gl gl SOURCES render/test_gl.cpp DEPS swarmpaint::app)
swarmpaint_add_test(test_gui_cli unit SOURCES app/test_gui_cli.cpp DEPS swarmpaint::canvas)
target_compile_definitions(test_gui_cli PRIVATE SWARMPAINT_EXE="$<TARGET_FILE:swarmpaint>")
add_dependencies(test_gui_cli swarmpaint)
# test_gl also runs `swarmpaint screenshot` (OSMesa) as a user would.
target_compile_definitions(test_gl PRIVATE SWARMPAINT_EXE="$<TARGET_FILE:swarmpaint>")
add_dependencies(test_gl swarmpaint)
# test_gui also checks the settings file of src/app (a private header).
target_include_directories(test_gui PRIVATE ${PROJECT_SOURCE_DIR}/src/app)
