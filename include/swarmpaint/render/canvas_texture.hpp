#pragma once
// The painting as a GL texture, updated from the CPU canvas: only the pixel
// rectangles that changed are converted to sRGB and uploaded (the robots'
// strokes since the last frame), so a frame costs a few thousand pixels, not
// the whole canvas.

#include "swarmpaint/canvas/canvas.hpp"
#include "swarmpaint/render/rgba_texture.hpp"

#include <imgui.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace swarmpaint::render {

// The display conversion of the canvas into an RGBA8 staging image (no GL):
// linear RGB -> sRGB through a 4096-entry table (within one byte of
// canvas::linearToSrgb8; PNG files use the exact curve). Exposed for tests.
class CanvasConverter {
public:
    // Sizes the staging image for `canvas`: opaque white when its size
    // changes, otherwise left as it is (convert overwrites what it converts).
    void reset(const canvas::Canvas& canvas);
    // Converts the part of `rect` inside the canvas; returns the pixels converted.
    std::size_t convert(const canvas::Canvas& canvas, canvas::PixelRect rect);
    int width() const { return m_width; }
    int height() const { return m_height; }
    // RGBA8, row 0 at the top, width() * height() * 4 bytes.
    const std::vector<std::uint8_t>& rgba() const { return m_rgba; }
    // The rectangle clipped to the canvas.
    canvas::PixelRect clip(canvas::PixelRect rect) const;

private:
    int m_width = 0;
    int m_height = 0;
    std::vector<std::uint8_t> m_rgba;
};

class CanvasTexture {
public:
    // Converts and uploads all of the canvas (the texture's storage is
    // allocated again only when the canvas's size changes).
    void uploadAll(const canvas::Canvas& canvas);
    // Converts and uploads the given rectangles (clipped to the canvas) with
    // one glTexSubImage2D each; falls back to uploadAll before the first upload.
    void uploadRects(const canvas::Canvas& canvas, std::span<const canvas::PixelRect> rects);

    // The GL texture name (0 before the first upload), for ImGui::Image.
    unsigned id() const { return m_texture.id(); }
    int width() const { return m_converter.width(); }
    int height() const { return m_converter.height(); }

private:
    void upload(const canvas::PixelRect& rect);

    CanvasConverter m_converter;
    RgbaTexture m_texture;
};

// Adds texture `texture` as an opaque image to `list`: blending is switched
// off for it (the painting covers its rectangle; under llvmpipe, blending
// the largest quad on screen is a good part of a frame).
void addOpaqueImage(ImDrawList& list, unsigned texture, const ImVec2& min, const ImVec2& max);

}  // namespace swarmpaint::render
