#include "swarmpaint/render/gl_loader.hpp"

#include "gl_table.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace swarmpaint::render {

namespace gl {
Api g_api;
}  // namespace gl

namespace {

GlProc osmesaLoader(const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); }

}  // namespace

void loadGl(GlProcLoader loader) {
    gl::Api api;
    std::string missing;
    // gl_table.hpp only (not gl_api.hpp): its renaming macros would expand
    // the member names inside these macros.
#define SWARMPAINT_GL_REQUIRED(name)                                                   \
    api.name = reinterpret_cast<decltype(api.name)>(loader(#name));                    \
    if (api.name == nullptr && missing.empty()) missing = #name;
#define SWARMPAINT_GL_OPTIONAL(name) api.name = reinterpret_cast<decltype(api.name)>(loader(#name));
    SWARMPAINT_GL_FUNCTIONS(SWARMPAINT_GL_REQUIRED, SWARMPAINT_GL_OPTIONAL)
#undef SWARMPAINT_GL_REQUIRED
#undef SWARMPAINT_GL_OPTIONAL
    if (!missing.empty()) throw std::runtime_error("OpenGL function " + missing + " is not available (need OpenGL 3.3)");
    gl::g_api = api;
}

GlProcLoader osmesaProcLoader() { return &osmesaLoader; }

}  // namespace swarmpaint::render
