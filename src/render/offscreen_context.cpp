#include "swarmpaint/render/offscreen_context.hpp"

#include "gl_api.hpp"
#include "swarmpaint/render/gl_loader.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace swarmpaint::render {

struct OffscreenContext::Impl {
    OSMesaContext context = nullptr;
    std::vector<unsigned char> buffer;   // RGBA, 4 bytes per pixel, OSMesa's memory
};

OffscreenContext::OffscreenContext(int width, int height) : m_impl(std::make_unique<Impl>()), m_width(width), m_height(height) {
    if (width < 1 || height < 1 || width > 8192 || height > 8192) {
        throw std::runtime_error("off-screen size must be 1..8192 pixels a side, got " + std::to_string(width) + "x" +
                                 std::to_string(height));
    }
    // A core profile so the window and the screenshot run the same shaders
    // (the ImGui backend picks GLSL 330 for both).
    const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,   0,
                           OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE,      OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    m_impl->context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (m_impl->context == nullptr) throw std::runtime_error("OSMesa could not create an OpenGL 3.3 core context");
    m_impl->buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
    makeCurrent();
}

OffscreenContext::~OffscreenContext() {
    if (m_impl->context != nullptr) OSMesaDestroyContext(m_impl->context);
}

void OffscreenContext::makeCurrent() {
    if (!OSMesaMakeCurrent(m_impl->context, m_impl->buffer.data(), GL_UNSIGNED_BYTE, m_width, m_height)) {
        throw std::runtime_error("OSMesa could not make its context current");
    }
    // Row 0 of our buffer is the top of the picture, as in PNG files.
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    loadGl(osmesaProcLoader());
}

canvas::Image8 OffscreenContext::readPixels() const {
    glFinish();
    canvas::Image8 image;
    image.width = m_width;
    image.height = m_height;
    image.rgb.resize(static_cast<std::size_t>(m_width) * static_cast<std::size_t>(m_height) * 3);
    const std::size_t n = static_cast<std::size_t>(m_width) * static_cast<std::size_t>(m_height);
    for (std::size_t i = 0; i < n; ++i) {
        image.rgb[3 * i + 0] = m_impl->buffer[4 * i + 0];
        image.rgb[3 * i + 1] = m_impl->buffer[4 * i + 1];
        image.rgb[3 * i + 2] = m_impl->buffer[4 * i + 2];
    }
    return image;
}

}  // namespace swarmpaint::render
