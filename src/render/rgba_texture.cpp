#include "swarmpaint/render/rgba_texture.hpp"

#include "gl_api.hpp"

namespace swarmpaint::render {

RgbaTexture::~RgbaTexture() {
    if (m_texture != 0) glDeleteTextures(1, &m_texture);
}

void RgbaTexture::upload(int width, int height, const std::vector<std::uint8_t>& rgba) {
    gl::bindForUpload(m_texture);
    if (width != m_width || height != m_height) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        m_width = width;
        m_height = height;
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    }
}

}  // namespace swarmpaint::render
