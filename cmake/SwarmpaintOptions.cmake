# Interface targets that carry the project's warning and sanitizer flags.
# Every swarmpaint target links swarmpaint::options; third-party headers are
# included as SYSTEM so their warnings stay out of ours.
add_library(swarmpaint_options INTERFACE)
add_library(swarmpaint::options ALIAS swarmpaint_options)

target_compile_options(swarmpaint_options INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
    -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
    # GCC 12 reports false -Wrestrict hits inside std::string at -O2 (GCC bug 105329).
    -Wno-restrict
    # Keep floating point reproducible: no fused multiply-add contraction, so a
    # scenario paints the same pixels whatever the compiler decides to fuse.
    -ffp-contract=off)
if(SWARMPAINT_WERROR)
    target_compile_options(swarmpaint_options INTERFACE -Werror)
endif()
if(SWARMPAINT_SANITIZE)
    target_compile_options(swarmpaint_options INTERFACE
        -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(swarmpaint_options INTERFACE -fsanitize=address,undefined)
endif()

# swarmpaint_add_module(NAME SOURCES... DEPS...) — one static library per module,
# public headers under include/swarmpaint/<NAME>, alias swarmpaint::<NAME>.
function(swarmpaint_add_module name)
    cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
    add_library(swarmpaint_${name} STATIC ${ARG_SOURCES})
    add_library(swarmpaint::${name} ALIAS swarmpaint_${name})
    target_include_directories(swarmpaint_${name}
        PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(swarmpaint_${name}
        PUBLIC ${ARG_PUBLIC_DEPS}
        PRIVATE swarmpaint::options ${ARG_PRIVATE_DEPS})
endfunction()
