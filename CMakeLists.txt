cmake_minimum_required(VERSION 3.25)
project(swarmpaint
    VERSION 0.1.0
    DESCRIPTION "Music-driven robot swarm painting"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWARMPAINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWARMPAINT_WERROR "Treat warnings as errors" OFF)
option(SWARMPAINT_BUILD_TESTS "Build the test suite" ON)
option(SWARMPAINT_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)

include(cmake/SwarmpaintOptions.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(box2d REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PNG REQUIRED)

# Where the program looks for its bundled data when run from the build tree.
set(SWARMPAINT_SOURCE_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")
include(GNUInstallDirs)
set(SWARMPAINT_INSTALL_ASSET_DIR "${CMAKE_INSTALL_FULL_DATADIR}/swarmpaint/assets")

add_subdirectory(src)

if(SWARMPAINT_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(SWARMPAINT_BUILD_BENCH)
    find_package(benchmark QUIET)
    if(benchmark_FOUND)
        add_subdirectory(bench)
    else()
        message(STATUS "Google Benchmark not found: benchmarks are not built")
    endif()
endif()

install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/swarmpaint/assets)
