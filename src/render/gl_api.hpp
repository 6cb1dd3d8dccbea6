#pragma once
// Calls by GL name go through render::gl::g_api (see gl_table.hpp for why).
// Private to the render module; the ImGui OpenGL3 backend is compiled with
// this header force-included and IMGUI_IMPL_OPENGL_LOADER_CUSTOM defined.

#include "gl_table.hpp"

// A macro does not expand itself again, so the member keeps its name.
#define glActiveTexture ::swarmpaint::render::gl::g_api.glActiveTexture
#define glAttachShader ::swarmpaint::render::gl::g_api.glAttachShader
#define glBindBuffer ::swarmpaint::render::gl::g_api.glBindBuffer
#define glBindTexture ::swarmpaint::render::gl::g_api.glBindTexture
#define glBindVertexArray ::swarmpaint::render::gl::g_api.glBindVertexArray
#define glBlendEquation ::swarmpaint::render::gl::g_api.glBlendEquation
#define glBlendEquationSeparate ::swarmpaint::render::gl::g_api.glBlendEquationSeparate
#define glBlendFuncSeparate ::swarmpaint::render::gl::g_api.glBlendFuncSeparate
#define glBufferData ::swarmpaint::render::gl::g_api.glBufferData
#define glBufferSubData ::swarmpaint::render::gl::g_api.glBufferSubData
#define glCompileShader ::swarmpaint::render::gl::g_api.glCompileShader
#define glCreateProgram ::swarmpaint::render::gl::g_api.glCreateProgram
#define glCreateShader ::swarmpaint::render::gl::g_api.glCreateShader
#define glDeleteBuffers ::swarmpaint::render::gl::g_api.glDeleteBuffers
#define glDeleteProgram ::swarmpaint::render::gl::g_api.glDeleteProgram
#define glDeleteShader ::swarmpaint::render::gl::g_api.glDeleteShader
#define glDeleteTextures ::swarmpaint::render::gl::g_api.glDeleteTextures
#define glDeleteVertexArrays ::swarmpaint::render::gl::g_api.glDeleteVertexArrays
#define glDetachShader ::swarmpaint::render::gl::g_api.glDetachShader
#define glDisable ::swarmpaint::render::gl::g_api.glDisable
#define glDrawElements ::swarmpaint::render::gl::g_api.glDrawElements
#define glEnable ::swarmpaint::render::gl::g_api.glEnable
#define glEnableVertexAttribArray ::swarmpaint::render::gl::g_api.glEnableVertexAttribArray
#define glGenBuffers ::swarmpaint::render::gl::g_api.glGenBuffers
#define glGenTextures ::swarmpaint::render::gl::g_api.glGenTextures
#define glGenVertexArrays ::swarmpaint::render::gl::g_api.glGenVertexArrays
#define glGetAttribLocation ::swarmpaint::render::gl::g_api.glGetAttribLocation
#define glGetIntegerv ::swarmpaint::render::gl::g_api.glGetIntegerv
#define glGetProgramInfoLog ::swarmpaint::render::gl::g_api.glGetProgramInfoLog
#define glGetProgramiv ::swarmpaint::render::gl::g_api.glGetProgramiv
#define glGetShaderInfoLog ::swarmpaint::render::gl::g_api.glGetShaderInfoLog
#define glGetShaderiv ::swarmpaint::render::gl::g_api.glGetShaderiv
#define glGetString ::swarmpaint::render::gl::g_api.glGetString
#define glGetUniformLocation ::swarmpaint::render::gl::g_api.glGetUniformLocation
#define glIsEnabled ::swarmpaint::render::gl::g_api.glIsEnabled
#define glLinkProgram ::swarmpaint::render::gl::g_api.glLinkProgram
#define glPixelStorei ::swarmpaint::render::gl::g_api.glPixelStorei
#define glPolygonMode ::swarmpaint::render::gl::g_api.glPolygonMode
#define glScissor ::swarmpaint::render::gl::g_api.glScissor
#define glShaderSource ::swarmpaint::render::gl::g_api.glShaderSource
#define glTexImage2D ::swarmpaint::render::gl::g_api.glTexImage2D
#define glTexParameteri ::swarmpaint::render::gl::g_api.glTexParameteri
#define glUniform1i ::swarmpaint::render::gl::g_api.glUniform1i
#define glUniformMatrix4fv ::swarmpaint::render::gl::g_api.glUniformMatrix4fv
#define glUseProgram ::swarmpaint::render::gl::g_api.glUseProgram
#define glVertexAttribPointer ::swarmpaint::render::gl::g_api.glVertexAttribPointer
#define glViewport ::swarmpaint::render::gl::g_api.glViewport
#define glTexSubImage2D ::swarmpaint::render::gl::g_api.glTexSubImage2D
#define glClearColor ::swarmpaint::render::gl::g_api.glClearColor
#define glClear ::swarmpaint::render::gl::g_api.glClear
#define glReadPixels ::swarmpaint::render::gl::g_api.glReadPixels
#define glFinish ::swarmpaint::render::gl::g_api.glFinish
#define glGetError ::swarmpaint::render::gl::g_api.glGetError
#define glReadBuffer ::swarmpaint::render::gl::g_api.glReadBuffer
#define glBindSampler ::swarmpaint::render::gl::g_api.glBindSampler
#define glClipControl ::swarmpaint::render::gl::g_api.glClipControl
#define glDrawElementsBaseVertex ::swarmpaint::render::gl::g_api.glDrawElementsBaseVertex
#define glGetStringi ::swarmpaint::render::gl::g_api.glGetStringi

namespace swarmpaint::render::gl {

// Makes `texture` (0: a new one) the bound 2-D texture for a full upload:
// linear filtering (the canvas is usually shown smaller than its pixels),
// clamped edges, tightly packed RGBA rows.
inline void bindForUpload(GLuint& texture) {
    if (texture == 0) glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
}

}  // namespace swarmpaint::render::gl
