#include "swarmpaint/render/imgui_renderer.hpp"

#include "gl_api.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <stdexcept>

namespace swarmpaint::render {

ImGuiRenderer::ImGuiRenderer() {
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) throw std::runtime_error("the ImGui OpenGL3 renderer did not start");
}

ImGuiRenderer::~ImGuiRenderer() { ImGui_ImplOpenGL3_Shutdown(); }

void ImGuiRenderer::newFrame() { ImGui_ImplOpenGL3_NewFrame(); }

void ImGuiRenderer::render(int width, int height) {
    glViewport(0, 0, width, height);
    // The window background behind the panels, sRGB (0.10, 0.10, 0.11).
    glClearColor(0.10f, 0.10f, 0.11f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace swarmpaint::render
