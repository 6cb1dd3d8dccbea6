#include "swarmpaint/render/canvas_texture.hpp"

#include "gl_api.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace swarmpaint::render {
namespace {

// Linear light in [0, 1] -> sRGB byte, sampled at 4096 points: the curve's
// steepest slope (12.92 near black) moves less than one byte per entry.
constexpr int kLutSize = 4096;

const std::array<std::uint8_t, kLutSize>& srgbTable() {
    static const std::array<std::uint8_t, kLutSize> table = [] {
        std::array<std::uint8_t, kLutSize> t{};
        for (int i = 0; i < kLutSize; ++i) t[static_cast<std::size_t>(i)] = canvas::linearToSrgb8(i / double(kLutSize - 1));
        return t;
    }();
    return table;
}

std::uint8_t toByte(float linear, const std::array<std::uint8_t, kLutSize>& table) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    return table[static_cast<std::size_t>(c * float(kLutSize - 1) + 0.5f)];
}

}  // namespace

void CanvasConverter::reset(const canvas::Canvas& canvas) {
    if (canvas.spec().widthPx == m_width && canvas.spec().heightPx == m_height) return;
    m_width = canvas.spec().widthPx;
    m_height = canvas.spec().heightPx;
    m_rgba.assign(static_cast<std::size_t>(m_width) * static_cast<std::size_t>(m_height) * 4, 255);
}

canvas::PixelRect CanvasConverter::clip(canvas::PixelRect r) const {
    r.x0 = std::max(r.x0, 0);
    r.y0 = std::max(r.y0, 0);
    r.x1 = std::min(r.x1, m_width);
    r.y1 = std::min(r.y1, m_height);
    return r;
}

std::size_t CanvasConverter::convert(const canvas::Canvas& canvas, canvas::PixelRect rect) {
    if (canvas.spec().widthPx != m_width || canvas.spec().heightPx != m_height) reset(canvas);
    const canvas::PixelRect r = clip(rect);
    if (r.empty()) return 0;
    const auto& table = srgbTable();
    for (int y = r.y0; y < r.y1; ++y) {
        std::uint8_t* out = m_rgba.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(m_width) + static_cast<std::size_t>(r.x0)) * 4;
        for (int x = r.x0; x < r.x1; ++x, out += 4) {
            const auto rgb = canvas.linearRgb(x, y);
            out[0] = toByte(rgb[0], table);
            out[1] = toByte(rgb[1], table);
            out[2] = toByte(rgb[2], table);
            out[3] = 255;
        }
    }
    return static_cast<std::size_t>(r.x1 - r.x0) * static_cast<std::size_t>(r.y1 - r.y0);
}

void CanvasTexture::uploadAll(const canvas::Canvas& canvas) {
    m_converter.reset(canvas);
    m_converter.convert(canvas, {0, 0, m_converter.width(), m_converter.height()});
    m_texture.upload(m_converter.width(), m_converter.height(), m_converter.rgba());
}

void CanvasTexture::uploadRects(const canvas::Canvas& canvas, std::span<const canvas::PixelRect> rects) {
    if (m_texture.id() == 0 || canvas.spec().widthPx != width() || canvas.spec().heightPx != height()) {
        uploadAll(canvas);
        return;
    }
    glBindTexture(GL_TEXTURE_2D, m_texture.id());
    for (const auto& rect : rects) {
        const canvas::PixelRect r = m_converter.clip(rect);
        if (r.empty()) continue;
        m_converter.convert(canvas, r);
        upload(r);
    }
    // Leave the unpack state as the ImGui backend expects it.
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
}

void CanvasTexture::upload(const canvas::PixelRect& r) {
    // The staging image is full size; the unpack parameters pick the
    // rectangle out of it, so no copy is made.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, m_converter.width());
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, r.x0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, r.y0);
    glTexSubImage2D(GL_TEXTURE_2D, 0, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, GL_RGBA, GL_UNSIGNED_BYTE, m_converter.rgba().data());
}

namespace {

// Runs inside ImGui_ImplOpenGL3_RenderDrawData, with the context current.
void disableBlend(const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }

}  // namespace

void addOpaqueImage(ImDrawList& list, unsigned texture, const ImVec2& min, const ImVec2& max) {
    list.AddCallback(&disableBlend, nullptr);
    list.AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture)), min, max);
    // The backend sets its state (blending on) again before the next command.
    list.AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

}  // namespace swarmpaint::render
