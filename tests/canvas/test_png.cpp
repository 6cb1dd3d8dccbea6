#include "swarmpaint/canvas/image.hpp"

#include "swarmpaint/core/error.hpp"
#include "testing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace swarmpaint::canvas {
namespace {

namespace fs = std::filesystem;

// ------------------------------------------------------------ helpers

// A tiny PNG encoder (stored deflate blocks, no filters) to make files in
// formats writePng never writes: gray, gray+alpha, palette, RGBA, 16 bit.
std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (const char ch : bytes) {
        crc ^= static_cast<unsigned char>(ch);
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

void putBe32(std::string& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xFFu));
}

std::string chunk(const std::string& type, const std::string& data) {
    std::string out;
    putBe32(out, static_cast<std::uint32_t>(data.size()));
    const std::string body = type + data;
    out += body;
    putBe32(out, crc32(body));
    return out;
}

std::string zlibStored(const std::string& raw) {
    std::string out{'\x78', '\x01'};
    std::size_t pos = 0;
    do {
        const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
        const bool last = pos + n == raw.size();
        out.push_back(last ? '\x01' : '\x00');
        out.push_back(static_cast<char>(n & 0xFFu));
        out.push_back(static_cast<char>(n >> 8));
        out.push_back(static_cast<char>(~n & 0xFFu));
        out.push_back(static_cast<char>((~n >> 8) & 0xFFu));
        out += raw.substr(pos, n);
        pos += n;
    } while (pos < raw.size());
    std::uint32_t a = 1, b = 0;
    for (const char ch : raw) {
        a = (a + static_cast<unsigned char>(ch)) % 65521u;
        b = (b + a) % 65521u;
    }
    putBe32(out, (b << 16) | a);
    return out;
}

// rows: the raw samples of each row (without the filter byte).
std::string makePng(int width, int height, int bitDepth, int colourType, const std::vector<std::string>& rows,
                    const std::string& extraChunks = "") {
    std::string ihdr;
    putBe32(ihdr, static_cast<std::uint32_t>(width));
    putBe32(ihdr, static_cast<std::uint32_t>(height));
    ihdr += {static_cast<char>(bitDepth), static_cast<char>(colourType), 0, 0, 0};
    std::string raw;
    for (const std::string& row : rows) raw += '\0' + row;
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + extraChunks + chunk("IDAT", zlibStored(raw)) +
           chunk("IEND", "");
}

void writeFile(const fs::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Chunk types in file order.
std::vector<std::string> chunkTypes(const std::string& png) {
    std::vector<std::string> types;
    std::size_t pos = 8;
    while (pos + 12 <= png.size()) {
        std::uint32_t length = 0;
        for (int i = 0; i < 4; ++i) length = (length << 8) | static_cast<unsigned char>(png[pos + static_cast<std::size_t>(i)]);
        types.push_back(png.substr(pos + 4, 4));
        pos += 12 + length;
    }
    return types;
}

Image8 randomImage(int width, int height, unsigned seed) {
    Image8 img;
    img.width = width;
    img.height = height;
    img.rgb.resize(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    std::mt19937 rng(seed);
    for (auto& b : img.rgb) b = static_cast<std::uint8_t>(rng() & 0xFFu);
    return img;
}

std::vector<std::string> filesIn(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// Sets or clears an environment variable for one scope.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : m_name(name) {
        if (const char* old = std::getenv(name)) m_old = old;
        if (value != nullptr) {
            ::setenv(name, value, 1);
        } else {
            ::unsetenv(name);
        }
    }
    ~ScopedEnv() {
        if (m_old) {
            ::setenv(m_name.c_str(), m_old->c_str(), 1);
        } else {
            ::unsetenv(m_name.c_str());
        }
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    std::string m_name;
    std::optional<std::string> m_old;
};

// ------------------------------------------------------------ sRGB

TEST(Srgb, RoundTripOfAllBytes) {
    for (int b = 0; b < 256; ++b) {
        const auto byte = static_cast<std::uint8_t>(b);
        EXPECT_EQ(linearToSrgb8(srgb8ToLinear(byte)), byte) << b;
    }
    for (int b = 1; b < 256; ++b) {
        EXPECT_LT(srgb8ToLinear(static_cast<std::uint8_t>(b - 1)), srgb8ToLinear(static_cast<std::uint8_t>(b)));
    }
}

TEST(Srgb, KnownValuesAndClamping) {
    EXPECT_EQ(srgb8ToLinear(0), 0.0);
    EXPECT_EQ(srgb8ToLinear(255), 1.0);
    EXPECT_NEAR(srgb8ToLinear(128), 0.2158605, 1e-6);   // ((128/255 + 0.055) / 1.055)^2.4
    EXPECT_NEAR(srgb8ToLinear(10), 10.0 / 255.0 / 12.92, 1e-12);   // linear segment
    EXPECT_EQ(linearToSrgb8(0.5), 188);
    EXPECT_EQ(linearToSrgb8(0.0), 0);
    EXPECT_EQ(linearToSrgb8(1.0), 255);
    EXPECT_EQ(linearToSrgb8(-0.5), 0);
    EXPECT_EQ(linearToSrgb8(7.0), 255);
    EXPECT_EQ(linearToSrgb8(std::nan("")), 0);
    EXPECT_EQ(linearToSrgb8(std::numeric_limits<double>::infinity()), 255);
    EXPECT_EQ(linearToSrgb8(0.001), 3);                 // 12.92 * 0.001 * 255 = 3.29
}

// The table gives exactly round(255 * encode(x)) of the IEC 61966-2-1 formula.
TEST(Srgb, TableMatchesTheFormula) {
    auto encode = [](double x) { return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055; };
    int checked = 0;
    for (int i = 0; i <= 2000000; ++i) {
        const double x = i / 2000000.0;
        const double scaled = 255.0 * encode(x);
        const double frac = scaled - std::floor(scaled);
        if (std::abs(frac - 0.5) < 1e-9) continue;      // a tie within rounding noise
        ASSERT_EQ(int{linearToSrgb8(x)}, static_cast<int>(std::lround(scaled))) << "x = " << x;
        ++checked;
    }
    EXPECT_GT(checked, 1999000);
}

// ------------------------------------------------------------ PNG files

TEST(Png, WriteReadRoundTripWithText) {
    const fs::path dir = testing::scratchDir("png_round_trip");
    const Image8 img = randomImage(37, 23, 1);
    const PngText text{{"Title", "swarmpaint test"},
                       {"Comment", "caf\xC3\xA9 cr\xC3\xA8me"},                  // Latin-1 representable
                       {"Description", "\xE8\x9C\x82\xE7\xBE\xA4 \xF0\x9F\x8E\xA8"},   // not Latin-1
                       {"Empty", ""},
                       {"Multi line", "a\nb\tc"}};
    const std::string path = (dir / "round.png").string();
    writePng(path, img, text);

    PngText back;
    const Image8 read = readPng(path, &back);
    EXPECT_EQ(read.width, 37);
    EXPECT_EQ(read.height, 23);
    EXPECT_EQ(read.rgb, img.rgb);
    EXPECT_EQ(back, text);

    const std::vector<std::string> types = chunkTypes(readFile(path));
    EXPECT_EQ(std::count(types.begin(), types.end(), "tEXt"), 4);
    EXPECT_EQ(std::count(types.begin(), types.end(), "iTXt"), 1);
    EXPECT_EQ(std::count(types.begin(), types.end(), "sRGB"), 1);
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"round.png"});   // no temporary left

    // Overwriting replaces the file; reading without text works.
    const Image8 other = randomImage(5, 7, 2);
    writePng(path, other);
    EXPECT_EQ(readPng(path).rgb, other.rgb);
    PngText none{{"stale", "x"}};
    readPng(path, &none);
    EXPECT_TRUE(none.empty());
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"round.png"});
}

TEST(Png, WriteToUnwritablePathThrowsAndLeavesNothing) {
    const std::string path = "/nonexistent/dir/x.png";
    try {
        writePng(path, randomImage(4, 4, 3));
        ADD_FAILURE() << "no exception";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path));

    // The target is a directory: the rename fails, the temporary is removed.
    const fs::path dir = testing::scratchDir("png_unwritable");
    fs::create_directory(dir / "taken.png");
    EXPECT_THROW(writePng((dir / "taken.png").string(), randomImage(4, 4, 3)), InputError);
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"taken.png"});
    EXPECT_TRUE(fs::is_directory(dir / "taken.png"));

    // A bad text key fails before anything is written; an existing file stays.
    const std::string good = (dir / "good.png").string();
    const Image8 img = randomImage(4, 4, 4);
    writePng(good, img);
    EXPECT_THROW(writePng(good, randomImage(4, 4, 5), {{"", "empty key"}}), InputError);
    EXPECT_THROW(writePng(good, randomImage(4, 4, 5), {{std::string(80, 'k'), "long key"}}), InputError);
    EXPECT_THROW(writePng(good, randomImage(4, 4, 5), {{"Bad\nkey", "x"}}), InputError);
    EXPECT_THROW(writePng(good, randomImage(4, 4, 5), {{"Key", std::string("nul\0inside", 10)}}), InputError);
    EXPECT_EQ(readPng(good).rgb, img.rgb);
    EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"good.png", "taken.png"}));
}

TEST(Png, ReadingBadFilesThrows) {
    const fs::path dir = testing::scratchDir("png_bad_files");
    auto expectInputError = [](const fs::path& path, const std::string& words) {
        try {
            readPng(path.string());
            ADD_FAILURE() << "no exception for " << path;
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(path.string()), std::string::npos) << what;
            EXPECT_NE(what.find(words), std::string::npos) << what;
        }
    };
    writeFile(dir / "text.png", "this is not a PNG file, just some text\n");
    expectInputError(dir / "text.png", "not a PNG");
    writeFile(dir / "empty.png", "");
    expectInputError(dir / "empty.png", "not a PNG");
    expectInputError(dir / "missing.png", "No such file");

    // A real PNG cut in half, and one with a corrupted CRC.
    writePng((dir / "whole.png").string(), randomImage(64, 64, 6));
    const std::string whole = readFile(dir / "whole.png");
    writeFile(dir / "half.png", whole.substr(0, whole.size() / 2));
    expectInputError(dir / "half.png", "broken PNG");
    std::string corrupt = whole;
    const std::size_t idat = whole.find("IDAT");
    ASSERT_NE(idat, std::string::npos);
    corrupt[idat + 20] = static_cast<char>(corrupt[idat + 20] ^ 0x55);   // inside the image data
    writeFile(dir / "corrupt.png", corrupt);
    expectInputError(dir / "corrupt.png", "broken PNG");
}

TEST(Png, ReadsOtherFormatsAsRgb) {
    const fs::path dir = testing::scratchDir("png_formats");
    // 2 x 2 images; expected RGB per pixel.
    struct Case {
        std::string name;
        std::string bytes;
        std::vector<std::uint8_t> rgb;
    };
    std::vector<Case> cases;
    cases.push_back({"gray8", makePng(2, 2, 8, 0, {{'\x00', '\x40'}, {'\x80', '\xff'}}),
                     {0, 0, 0, 64, 64, 64, 128, 128, 128, 255, 255, 255}});
    cases.push_back({"gray_alpha", makePng(2, 2, 8, 4, {{'\x10', '\x00', '\x20', '\xff'}, {'\x30', '\x80', '\x40', '\x01'}}),
                     {16, 16, 16, 32, 32, 32, 48, 48, 48, 64, 64, 64}});
    cases.push_back({"gray1", makePng(2, 2, 1, 0, {{'\x40'}, {'\x80'}}), {0, 0, 0, 255, 255, 255, 255, 255, 255, 0, 0, 0}});
    const std::string palette = chunk("PLTE", std::string("\xff\x00\x00\x00\xff\x00\x00\x00\xff", 9)) +
                                chunk("tRNS", std::string("\x00\xff", 2));
    cases.push_back({"palette", makePng(2, 2, 8, 3, {{'\x00', '\x01'}, {'\x02', '\x00'}}, palette),
                     {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 0, 0}});
    cases.push_back({"rgba", makePng(2, 2, 8, 6, {{1, 2, 3, 0, 4, 5, 6, 127}, {7, 8, 9, '\xff', 10, 11, 12, 1}}),
                     {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}});
    cases.push_back({"rgb16", makePng(2, 2, 16, 2, {{'\x12', '\x34', '\x56', '\x78', '\x9a', '\xbc', 0, 0, 0, 0, 0, 0},
                                                    {'\xff', '\xff', '\xff', '\xff', '\xff', '\xff', 1, 2, 3, 4, 5, 6}}),
                     {0x12, 0x56, 0x9a, 0, 0, 0, 255, 255, 255, 1, 3, 5}});
    const std::string textChunk = chunk("tEXt", std::string("Author\0R\xF6" "bot", 12));
    cases.push_back({"rgb_text", makePng(2, 2, 8, 2, {{1, 2, 3, 4, 5, 6}, {7, 8, 9, 10, 11, 12}}, textChunk),
                     {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}});
    for (const Case& c : cases) {
        const fs::path path = dir / (c.name + ".png");
        writeFile(path, c.bytes);
        PngText text;
        Image8 img;
        ASSERT_NO_THROW(img = readPng(path.string(), &text)) << c.name;
        EXPECT_EQ(img.width, 2) << c.name;
        EXPECT_EQ(img.height, 2) << c.name;
        EXPECT_EQ(img.rgb, c.rgb) << c.name;
        if (c.name == "rgb_text") {
            EXPECT_EQ(text, (PngText{{"Author", "R\xC3\xB6" "bot"}}));   // Latin-1 ö read as UTF-8
        }
    }
}

// ------------------------------------------------------------ compareImages / matchesGolden

TEST(Golden, CompareImagesReportsKnownDifferences) {
    const Image8 a = randomImage(10, 10, 8);
    Image8 b = a;
    testing::ImageDiff d = testing::compareImages(a, b, 0);
    EXPECT_TRUE(d.sameSize);
    EXPECT_EQ(d.maxChannelDiff, 0);
    EXPECT_EQ(d.shareDiffering, 0.0);

    b.pixel(3, 4)[1] = static_cast<std::uint8_t>(a.pixel(3, 4)[1] < 128 ? a.pixel(3, 4)[1] + 10 : a.pixel(3, 4)[1] - 10);
    b.pixel(7, 1)[0] = static_cast<std::uint8_t>(a.pixel(7, 1)[0] < 128 ? a.pixel(7, 1)[0] + 3 : a.pixel(7, 1)[0] - 3);
    b.pixel(7, 1)[2] = static_cast<std::uint8_t>(a.pixel(7, 1)[2] < 128 ? a.pixel(7, 1)[2] + 2 : a.pixel(7, 1)[2] - 2);
    d = testing::compareImages(a, b, 2);
    EXPECT_EQ(d.maxChannelDiff, 10);
    EXPECT_DOUBLE_EQ(d.shareDiffering, 2.0 / 100.0);
    d = testing::compareImages(a, b, 3);
    EXPECT_DOUBLE_EQ(d.shareDiffering, 1.0 / 100.0);
    d = testing::compareImages(b, a, 10);
    EXPECT_EQ(d.maxChannelDiff, 10);
    EXPECT_EQ(d.shareDiffering, 0.0);

    d = testing::compareImages(a, randomImage(10, 11, 8), 255);
    EXPECT_FALSE(d.sameSize);
    EXPECT_EQ(d.shareDiffering, 1.0);
}

TEST(Golden, MatchesGoldenPassesAndWritesActualAndDiffOnMismatch) {
    ScopedEnv noUpdate("SWARMPAINT_UPDATE_GOLDEN", nullptr);
    const fs::path dir = testing::scratchDir("golden_selftest");
    const std::string name = (dir / "reference").string();   // absolute: kept out of tests/golden
    const Image8 golden = randomImage(20, 10, 9);
    writePng(name + ".png", golden);

    EXPECT_TRUE(testing::matchesGolden(golden, name, 0, 0.0));

    Image8 actual = golden;
    for (int x = 0; x < 5; ++x) actual.pixel(x, 2)[0] = static_cast<std::uint8_t>(golden.pixel(x, 2)[0] ^ 0x80);
    actual.pixel(9, 9)[2] = static_cast<std::uint8_t>(golden.pixel(9, 9)[2] < 128 ? golden.pixel(9, 9)[2] + 3
                                                                                  : golden.pixel(9, 9)[2] - 3);
    EXPECT_TRUE(testing::matchesGolden(actual, name, 255, 0.0));   // within tolerance
    EXPECT_TRUE(testing::matchesGolden(actual, name, 3, 5.0 / 200.0));
    const ::testing::AssertionResult result = testing::matchesGolden(actual, name, 3, 4.0 / 200.0);
    ASSERT_FALSE(result);
    const fs::path scratch = fs::path(SWARMPAINT_TEST_BINARY_DIR) / "scratch";
    fs::path written;
    for (const auto& entry : fs::directory_iterator(scratch)) {
        if (entry.path().filename().string().find("golden_selftest_reference") != std::string::npos) written = entry.path();
    }
    ASSERT_FALSE(written.empty());
    const std::string message = result.message();
    EXPECT_NE(message.find((written / "actual.png").string()), std::string::npos) << message;
    EXPECT_NE(message.find((written / "diff.png").string()), std::string::npos) << message;
    EXPECT_EQ(readPng((written / "actual.png").string()).rgb, actual.rgb);
    const Image8 diff = readPng((written / "diff.png").string());
    EXPECT_EQ(diff.pixel(0, 2)[0], 255);           // 128 x 16, clamped
    EXPECT_EQ(diff.pixel(0, 2)[1], 0);
    EXPECT_EQ(diff.pixel(9, 9)[2], 48);            // 3 x 16
    EXPECT_EQ(diff.pixel(5, 5)[0], 0);

    // Another size, and a missing golden.
    EXPECT_FALSE(testing::matchesGolden(randomImage(20, 11, 9), name, 255, 1.0));
    const ::testing::AssertionResult missing = testing::matchesGolden(golden, (dir / "absent").string(), 0, 0.0);
    EXPECT_FALSE(missing);
    EXPECT_NE(std::string(missing.message()).find("SWARMPAINT_UPDATE_GOLDEN=1"), std::string::npos);
}

TEST(Golden, UpdateModeRewritesTheGoldenAndFails) {
    const fs::path dir = testing::scratchDir("golden_update");
    const std::string name = (dir / "sub" / "fresh").string();
    const Image8 img = randomImage(6, 6, 10);
    {
        ScopedEnv update("SWARMPAINT_UPDATE_GOLDEN", "1");
        const ::testing::AssertionResult result = testing::matchesGolden(img, name, 0, 0.0);
        EXPECT_FALSE(result);
        EXPECT_NE(std::string(result.message()).find("rewrote golden"), std::string::npos) << result.message();
    }
    EXPECT_EQ(readPng(name + ".png").rgb, img.rgb);
    ScopedEnv noUpdate("SWARMPAINT_UPDATE_GOLDEN", nullptr);
    EXPECT_TRUE(testing::matchesGolden(img, name, 0, 0.0));
}

}  // namespace
}  // namespace swarmpaint::canvas
