#pragma once
// An OpenGL 3.3 core context that draws into memory (Mesa's OSMesa, llvmpipe
// on the CPU): screenshots and GL tests with no display and no GPU.

#include "swarmpaint/canvas/image.hpp"

#include <memory>

namespace swarmpaint::render {

class OffscreenContext {
public:
    // A width x height pixel buffer (1..8192 each) with a current GL 3.3 core
    // context, and the GL table loaded for it. Throws std::runtime_error when
    // OSMesa cannot make one (the message says why).
    OffscreenContext(int width, int height);
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    int width() const { return m_width; }
    int height() const { return m_height; }

    // Makes this context current again and reloads the GL table for it.
    void makeCurrent();

    // Waits for the drawing to finish and returns the buffer as sRGB bytes,
    // top row first. (ImGui's colours are sRGB values already, blended as such.)
    canvas::Image8 readPixels() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    int m_width = 0;
    int m_height = 0;
};

}  // namespace swarmpaint::render
