#pragma once
// 8-bit sRGB images and PNG files. Pixels only exist here, at the edge of the
// simulation; row 0 is the top of the picture.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace swarmpaint::canvas {

struct Image8 {
    int width = 0;                       // pixels
    int height = 0;                      // pixels
    std::vector<std::uint8_t> rgb;       // sRGB, 3 bytes per pixel, row-major, top row first

    std::uint8_t* pixel(int x, int y) { return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x); }
    const std::uint8_t* pixel(int x, int y) const {
        return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x);
    }
};

using PngText = std::vector<std::pair<std::string, std::string>>;   // tEXt/iTXt key, value

// Writes a PNG with the given text chunks. Writes to a temporary file beside
// `path` (`path`.tmp-PID-N) and renames it, so a failure never leaves a
// half-written file. Throws swarmpaint::InputError naming the path when the
// file cannot be written or a key is not a PNG keyword (1-79 printable
// Latin-1 characters). Keys and values are UTF-8: values that fit Latin-1 go
// into tEXt chunks, others into iTXt. The file is 8-bit RGB with an sRGB chunk.
// `image` must hold width*height*3 bytes (checked by SP_ASSERT).
void writePng(const std::string& path, const Image8& image, const PngText& text = {});

// Reads a PNG as 8-bit RGB: RGB or RGBA (alpha dropped, not composited), also
// gray, gray+alpha, palette and 16-bit files. Text chunks (tEXt, zTXt, iTXt,
// before or after the image data) come back as UTF-8 in file order.
// Throws InputError naming the path for a missing, non-PNG or broken file.
Image8 readPng(const std::string& path, PngText* text = nullptr);

// Converts one linear-light channel value to an sRGB byte: the IEC 61966-2-1
// curve, rounded to the nearest byte; below 0 (and NaN) gives 0, above 1 gives 255.
std::uint8_t linearToSrgb8(double linear);
// The inverse, from an sRGB byte to linear light in [0, 1] (exact curve).
double srgb8ToLinear(std::uint8_t srgb);

}  // namespace swarmpaint::canvas
