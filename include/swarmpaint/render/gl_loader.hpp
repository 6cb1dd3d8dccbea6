#pragma once
// Loading the OpenGL entry points for the context that is current.
//
// Every GL call in swarmpaint (ours and the ImGui OpenGL3 backend's) goes
// through one table of function pointers. Call loadGl after making a context
// current and before any drawing; call it again after switching to a context
// of another kind (a GLFW window and an OSMesa buffer come from different
// libraries, so their pointers differ).

namespace swarmpaint::render {

// The shape of glfwGetProcAddress and OSMesaGetProcAddress.
using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);

// Fills the table from `loader`. Throws std::runtime_error naming the first
// required GL 3.3 function the loader does not know.
void loadGl(GlProcLoader loader);

// The loader of the OSMesa library (for OffscreenContext users and tests).
GlProcLoader osmesaProcLoader();

}  // namespace swarmpaint::render
