#pragma once
// A GL texture owned by one object: created on the first upload, deleted
// with its owner, never copied. The heat map is one; the painting's
// (CanvasTexture) is another.

#include <cstdint>
#include <vector>

namespace swarmpaint::render {

// A plain RGBA8 texture. An upload at the size it already has replaces the
// pixels in the storage it has (glTexSubImage2D); a new size allocates anew.
class RgbaTexture {
public:
    RgbaTexture() = default;
    ~RgbaTexture();
    RgbaTexture(const RgbaTexture&) = delete;
    RgbaTexture& operator=(const RgbaTexture&) = delete;

    // All of the texture: width * height * 4 bytes, tightly packed, row 0 at the top.
    void upload(int width, int height, const std::vector<std::uint8_t>& rgba);
    // The GL texture name (0 before the first upload).
    unsigned id() const { return m_texture; }

private:
    unsigned m_texture = 0;
    int m_width = 0;
    int m_height = 0;
};

}  // namespace swarmpaint::render
