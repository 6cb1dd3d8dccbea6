#pragma once
// The ImGui OpenGL3 renderer (Debian's backend source, compiled by us) for
// the context that is current: a GLFW window or an OffscreenContext. The
// ImGui context must exist first; the GL table must be loaded (loadGl).

namespace swarmpaint::render {

class ImGuiRenderer {
public:
    // Creates the backend's shaders and buffers (GLSL 330 core). Throws
    // std::runtime_error if the backend refuses the context.
    ImGuiRenderer();
    ~ImGuiRenderer();
    ImGuiRenderer(const ImGuiRenderer&) = delete;
    ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;

    // Before ImGui::NewFrame (builds the font texture on the first call).
    void newFrame();
    // Clears the framebuffer (width x height pixels) to the background and
    // draws ImGui::GetDrawData().
    void render(int width, int height);
};

}  // namespace swarmpaint::render
