#include "swarmpaint/canvas/image.hpp"

#include "swarmpaint/core/assert.hpp"
#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/file.hpp"

#include <png.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace swarmpaint::canvas {
namespace {

// ---------------------------------------------------------------- sRGB

// IEC 61966-2-1 transfer function, sRGB -> linear, in double precision. Its
// inverse, linear -> sRGB, is 12.92 x up to 0.0031308 and 1.055 x^(1/2.4) - 0.055
// above; linearToSrgb8 needs only where that crosses the byte boundaries,
// which the decoding function gives exactly.
double srgbDecode(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

// linearToSrgb8 by table: byte k+1 starts where the encoded value reaches
// (k + 0.5) / 255, at linear value threshold[k]. A 4096-bucket table gives the
// byte at the start of each bucket; at most a couple of steps finish the job.
struct SrgbTables {
    static constexpr int kBuckets = 4096;
    std::array<double, 255> threshold{};
    std::array<std::uint8_t, kBuckets + 1> bucketStart{};
    std::array<double, 256> decode{};

    SrgbTables() {
        for (int k = 0; k < 255; ++k) threshold[static_cast<std::size_t>(k)] = srgbDecode((k + 0.5) / 255.0);
        for (int i = 0; i <= kBuckets; ++i) bucketStart[static_cast<std::size_t>(i)] = slow(static_cast<double>(i) / kBuckets);
        for (int b = 0; b < 256; ++b) decode[static_cast<std::size_t>(b)] = srgbDecode(b / 255.0);
        decode[0] = 0.0;
        decode[255] = 1.0;
    }
    std::uint8_t slow(double linear) const {
        const auto* it = std::upper_bound(threshold.begin(), threshold.end(), linear);
        return static_cast<std::uint8_t>(it - threshold.begin());
    }
};

const SrgbTables& srgbTables() {
    static const SrgbTables tables;
    return tables;
}

// ---------------------------------------------------------------- text

bool isAscii(const std::string& s) {
    return std::all_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; });
}

// UTF-8 -> Latin-1; false when `in` is not valid UTF-8 or has a code point above U+00FF.
bool utf8ToLatin1(const std::string& in, std::string& out) {
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
        const auto c = static_cast<unsigned char>(in[i]);
        if (c < 0x80) {
            out.push_back(static_cast<char>(c));
        } else if ((c == 0xC2 || c == 0xC3) && i + 1 < in.size() &&
                   (static_cast<unsigned char>(in[i + 1]) & 0xC0) == 0x80) {
            const auto cont = static_cast<unsigned char>(in[i + 1]);
            out.push_back(static_cast<char>(((c & 0x03u) << 6) | (cont & 0x3Fu)));
            ++i;
        } else {
            return false;
        }
    }
    return true;
}

std::string latin1ToUtf8(const char* in, std::size_t length) {
    std::string out;
    out.reserve(length);
    for (std::size_t i = 0; i < length; ++i) {
        const auto c = static_cast<unsigned char>(in[i]);
        if (c < 0x80) {
            out.push_back(static_cast<char>(c));
        } else {
            out.push_back(static_cast<char>(0xC0u | (c >> 6)));
            out.push_back(static_cast<char>(0x80u | (c & 0x3Fu)));
        }
    }
    return out;
}

bool validUtf8(const std::string& s) {
    static constexpr std::uint32_t kMin[4] = {0, 0x80, 0x800, 0x10000};
    std::size_t i = 0;
    while (i < s.size()) {
        const auto c = static_cast<unsigned char>(s[i]);
        std::size_t n = 0;
        std::uint32_t cp = 0;
        if (c < 0x80) {
            ++i;
            continue;
        }
        if ((c & 0xE0u) == 0xC0u) {
            n = 1;
            cp = c & 0x1Fu;
        } else if ((c & 0xF0u) == 0xE0u) {
            n = 2;
            cp = c & 0x0Fu;
        } else if ((c & 0xF8u) == 0xF0u) {
            n = 3;
            cp = c & 0x07u;
        } else {
            return false;
        }
        if (i + n >= s.size()) return false;
        for (std::size_t k = 1; k <= n; ++k) {
            const auto cont = static_cast<unsigned char>(s[i + k]);
            if ((cont & 0xC0u) != 0x80u) return false;
            cp = (cp << 6) | (cont & 0x3Fu);
        }
        if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
        i += n + 1;
    }
    return true;
}

// PNG keyword rules: 1-79 Latin-1 characters, printable, no leading, trailing
// or doubled spaces.
bool validKeyword(const std::string& latin1) {
    if (latin1.empty() || latin1.size() > 79) return false;
    if (latin1.front() == ' ' || latin1.back() == ' ') return false;
    for (std::size_t i = 0; i < latin1.size(); ++i) {
        const auto c = static_cast<unsigned char>(latin1[i]);
        if (c < 32 || (c > 126 && c < 161)) return false;
        if (c == ' ' && i > 0 && latin1[i - 1] == ' ') return false;
    }
    return true;
}

// One text chunk, ready for libpng.
struct TextChunk {
    std::string key;                     // Latin-1
    std::string value;                   // Latin-1 (tEXt) or UTF-8 (iTXt)
    bool international = false;          // iTXt
};

// ---------------------------------------------------------------- libpng glue

// libpng reports errors through a callback that must not return; we keep the
// message and longjmp back to the setjmp in the *Core functions below, which
// hold no C++ objects with destructors between setjmp and any libpng call.
struct PngErrorState {
    char message[256] = "unknown libpng error";
};

[[noreturn]] void onPngError(png_structp png, png_const_charp message) {
    auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
    if (state != nullptr) std::snprintf(state->message, sizeof state->message, "%s", message);
    png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

// Returns false after a libpng error (message in the error state).
bool writeCore(png_structp png, png_infop info, std::FILE* file, const Image8& image,
               png_text* texts, int textCount, png_bytep* rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_init_io(png, file);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    if (textCount > 0) png_set_text(png, info, texts, textCount);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, info);
    return true;
}

struct ReadResult {
    png_uint_32 width = 0;
    png_uint_32 height = 0;
    bool tooLarge = false;
};

// Reads the header and sets up the transformations to 8-bit RGB. False after a libpng error.
bool readHeaderCore(png_structp png, png_infop info, std::FILE* file, ReadResult* result) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_init_io(png, file);
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);
    const png_byte colourType = png_get_color_type(png, info);
    png_set_expand(png);                 // palette -> RGB, gray < 8 bit -> 8 bit, tRNS -> alpha
    png_set_strip_16(png);
    png_set_strip_alpha(png);
    if (colourType == PNG_COLOR_TYPE_GRAY || colourType == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    result->width = png_get_image_width(png, info);
    result->height = png_get_image_height(png, info);
    if (png_get_rowbytes(png, info) != static_cast<std::size_t>(result->width) * 3 ||
        png_get_bit_depth(png, info) != 8) {
        png_error(png, "unsupported pixel format");
    }
    return true;
}

bool readPixelsCore(png_structp png, png_infop info, png_bytep* rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    png_read_end(png, info);
    return true;
}

class FileCloser {
public:
    explicit FileCloser(std::FILE* f) : m_file(f) {}
    ~FileCloser() {
        if (m_file != nullptr) std::fclose(m_file);
    }
    FileCloser(const FileCloser&) = delete;
    FileCloser& operator=(const FileCloser&) = delete;
    // Closes now and reports whether that worked.
    bool close() {
        std::FILE* f = m_file;
        m_file = nullptr;
        return f == nullptr || std::fclose(f) == 0;
    }

private:
    std::FILE* m_file;
};

std::string errnoText(int error) { return std::strerror(error); }

// Closes and removes the temporary file, then reports the failure.
[[noreturn]] void failWrite(FileCloser& closer, const OutputPlace& place, const std::string& path,
                            const std::string& why) {
    closer.close();
    discardOutput(place);
    throw InputError(path, "", "cannot write PNG: " + why);
}

}  // namespace

std::uint8_t linearToSrgb8(double linear) {
    if (!(linear > 0.0)) return 0;       // also NaN
    if (linear >= 1.0) return 255;
    const SrgbTables& t = srgbTables();
    auto b = t.bucketStart[static_cast<std::size_t>(linear * SrgbTables::kBuckets)];
    while (b < 255 && linear >= t.threshold[b]) ++b;
    return b;
}

double srgb8ToLinear(std::uint8_t srgb) { return srgbTables().decode[srgb]; }

void writePng(const std::string& path, const Image8& image, const PngText& text) {
    SP_ASSERT(image.width > 0 && image.height > 0 &&
                  image.rgb.size() == 3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height),
              "writePng: image size and pixel buffer disagree");

    // Text chunks first: a bad key fails before any file is touched.
    std::vector<TextChunk> chunks;
    for (const auto& [key, value] : text) {
        TextChunk chunk;
        if (!utf8ToLatin1(key, chunk.key) || !validKeyword(chunk.key)) {
            throw InputError(path, "", "invalid PNG text key \"" + key + "\" (1-79 printable Latin-1 characters)");
        }
        if (value.find('\0') != std::string::npos) {
            throw InputError(path, "", "PNG text \"" + key + "\" contains a NUL character");
        }
        if (isAscii(value)) {
            chunk.value = value;
        } else if (utf8ToLatin1(value, chunk.value)) {
            // representable in Latin-1: tEXt
        } else if (validUtf8(value)) {
            chunk.value = value;
            chunk.international = true;
        } else {
            chunk.value = value;         // not UTF-8: keep the bytes, read back as Latin-1
        }
        chunks.push_back(std::move(chunk));
    }
    std::vector<png_text> texts(chunks.size());
    static char emptyString[] = "";
    for (std::size_t i = 0; i < chunks.size(); ++i) {
        png_text& t = texts[i];
        std::memset(&t, 0, sizeof t);
        t.compression = chunks[i].international ? PNG_ITXT_COMPRESSION_NONE : PNG_TEXT_COMPRESSION_NONE;
        t.key = chunks[i].key.data();
        t.text = chunks[i].value.data();
        t.text_length = chunks[i].value.size();
        t.lang = emptyString;
        t.lang_key = emptyString;
    }
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y) {
        rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.pixel(0, y));
    }

    const OutputPlace place = outputPlace(path);
    const int fd = openOutput(place);
    if (fd < 0) throw InputError(path, "", "cannot write PNG: " + errnoText(errno));
    std::FILE* file = ::fdopen(fd, "wb");
    if (file == nullptr) {
        const int error = errno;
        ::close(fd);
        discardOutput(place);
        throw InputError(path, "", "cannot write PNG: " + errnoText(error));
    }
    FileCloser closer(file);

    PngErrorState errorState;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errorState, onPngError, onPngWarning);
    if (png == nullptr) failWrite(closer, place, path, "out of memory");
    png_infop info = png_create_info_struct(png);
    if (info == nullptr) {
        png_destroy_write_struct(&png, nullptr);
        failWrite(closer, place, path, "out of memory");
    }
    const bool ok = writeCore(png, info, file, image, texts.data(), static_cast<int>(texts.size()), rows.data());
    png_destroy_write_struct(&png, &info);
    if (!ok) failWrite(closer, place, path, errorState.message);
    if (std::fflush(file) != 0) failWrite(closer, place, path, errnoText(errno));
    if (::fsync(::fileno(file)) != 0 && errno != EINVAL && errno != EROFS) failWrite(closer, place, path, errnoText(errno));
    if (!closer.close()) failWrite(closer, place, path, errnoText(errno));
    if (const int error = commitOutput(place)) throw InputError(path, "", "cannot write PNG: " + errnoText(error));
}

Image8 readPng(const std::string& path, PngText* text) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) throw InputError(path, "", "cannot read PNG: " + errnoText(errno));
    FileCloser closer(file);

    png_byte signature[8] = {};
    const std::size_t got = std::fread(signature, 1, sizeof signature, file);
    if (got != sizeof signature && std::ferror(file)) {
        throw InputError(path, "", "cannot read PNG: " + errnoText(errno));
    }
    if (got != sizeof signature || png_sig_cmp(signature, 0, sizeof signature) != 0) {
        throw InputError(path, "", "not a PNG file");
    }

    PngErrorState errorState;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errorState, onPngError, onPngWarning);
    if (png == nullptr) throw InputError(path, "", "cannot read PNG: out of memory");
    png_infop info = png_create_info_struct(png);
    if (info == nullptr) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        throw InputError(path, "", "cannot read PNG: out of memory");
    }
    struct Guard {
        png_structp* png;
        png_infop* info;
        ~Guard() { png_destroy_read_struct(png, info, nullptr); }
    } guard{&png, &info};

    ReadResult header;
    if (!readHeaderCore(png, info, file, &header)) {
        throw InputError(path, "", std::string("broken PNG: ") + errorState.message);
    }
    constexpr double kMaxBytes = 1024.0 * 1024.0 * 1024.0;
    if (3.0 * header.width * static_cast<double>(header.height) > kMaxBytes) {
        throw InputError(path, "", "PNG too large (" + std::to_string(header.width) + " x " +
                                       std::to_string(header.height) + " pixels)");
    }
    Image8 image;
    image.width = static_cast<int>(header.width);
    image.height = static_cast<int>(header.height);
    image.rgb.resize(3 * static_cast<std::size_t>(header.width) * header.height);
    std::vector<png_bytep> rows(header.height);
    for (png_uint_32 y = 0; y < header.height; ++y) rows[y] = image.pixel(0, static_cast<int>(y));
    if (!readPixelsCore(png, info, rows.data())) {
        throw InputError(path, "", std::string("broken PNG: ") + errorState.message);
    }

    if (text != nullptr) {
        text->clear();
        png_textp chunks = nullptr;
        int count = 0;
        png_get_text(png, info, &chunks, &count);
        for (int i = 0; i < count; ++i) {
            const png_text& t = chunks[i];
            std::string key = latin1ToUtf8(t.key, std::strlen(t.key));
            std::string value;
            if (t.text != nullptr) {
                if (t.compression == PNG_ITXT_COMPRESSION_NONE || t.compression == PNG_ITXT_COMPRESSION_zTXt) {
                    value.assign(t.text, t.itxt_length);
                } else {
                    value = latin1ToUtf8(t.text, t.text_length);
                }
            }
            text->emplace_back(std::move(key), std::move(value));
        }
    }
    return image;
}

}  // namespace swarmpaint::canvas
