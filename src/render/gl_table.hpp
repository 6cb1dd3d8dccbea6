#pragma once
// The OpenGL functions swarmpaint and the ImGui OpenGL3 backend call, as a
// table of pointers filled at run time (render::loadGl).
//
// Why not link the GL symbols: one program draws into a GLFW window (GLX,
// through libGL) and into an OSMesa buffer (libOSMesa). Both libraries export
// glClear & co.; whichever the dynamic linker binds first would send the other
// context's calls nowhere. Debian's prebuilt ImGui loader (gl3w over libGL)
// has the same problem under OSMesa. So every call goes through this table,
// filled from glfwGetProcAddress or OSMesaGetProcAddress for the context that
// is current.
//
// gl_api.hpp adds the macros that send calls by name through the table.
// Private to the render module; the ImGui backend source is compiled with
// this header force-included and IMGUI_IMPL_OPENGL_LOADER_CUSTOM defined.
// GL_GLEXT_PROTOTYPES only makes the prototypes visible for decltype: no GL
// symbol is ever referenced, so nothing links against libGL or libOSMesa for
// them.

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

namespace swarmpaint::render::gl {

// X(name): required functions (GL 3.3 core); O(name): optional ones the
// backend only calls when the context's version has them.
#define SWARMPAINT_GL_FUNCTIONS(X, O) \
    X(glActiveTexture) \
    X(glAttachShader) \
    X(glBindBuffer) \
    X(glBindTexture) \
    X(glBindVertexArray) \
    X(glBlendEquation) \
    X(glBlendEquationSeparate) \
    X(glBlendFuncSeparate) \
    X(glBufferData) \
    X(glBufferSubData) \
    X(glCompileShader) \
    X(glCreateProgram) \
    X(glCreateShader) \
    X(glDeleteBuffers) \
    X(glDeleteProgram) \
    X(glDeleteShader) \
    X(glDeleteTextures) \
    X(glDeleteVertexArrays) \
    X(glDetachShader) \
    X(glDisable) \
    X(glDrawElements) \
    X(glEnable) \
    X(glEnableVertexAttribArray) \
    X(glGenBuffers) \
    X(glGenTextures) \
    X(glGenVertexArrays) \
    X(glGetAttribLocation) \
    X(glGetIntegerv) \
    X(glGetProgramInfoLog) \
    X(glGetProgramiv) \
    X(glGetShaderInfoLog) \
    X(glGetShaderiv) \
    X(glGetString) \
    X(glGetUniformLocation) \
    X(glIsEnabled) \
    X(glLinkProgram) \
    X(glPixelStorei) \
    X(glPolygonMode) \
    X(glScissor) \
    X(glShaderSource) \
    X(glTexImage2D) \
    X(glTexParameteri) \
    X(glUniform1i) \
    X(glUniformMatrix4fv) \
    X(glUseProgram) \
    X(glVertexAttribPointer) \
    X(glViewport) \
    X(glTexSubImage2D) \
    X(glClearColor) \
    X(glClear) \
    X(glReadPixels) \
    X(glFinish) \
    X(glGetError) \
    X(glReadBuffer) \
    O(glBindSampler) \
    O(glClipControl) \
    O(glDrawElementsBaseVertex) \
    O(glGetStringi) \
    /* end */

struct Api {
#define SWARMPAINT_GL_MEMBER(name) decltype(&::name) name = nullptr;
    SWARMPAINT_GL_FUNCTIONS(SWARMPAINT_GL_MEMBER, SWARMPAINT_GL_MEMBER)
#undef SWARMPAINT_GL_MEMBER
};

// The table in use; render::loadGl fills it for the current context.
extern Api g_api;

}  // namespace swarmpaint::render::gl

