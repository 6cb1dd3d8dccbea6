#pragma once
// Emotion colours: Plutchik's wheel as a palette file (assets/palettes/
// plutchik.json), every emotion of emotion.hpp with its sRGB colour and where
// the colour comes from.
//
// Colour spaces: the file holds sRGB (display) values. A colour becomes paint
// through its CMY complement in the same space, C = 1 - R, M = 1 - G,
// Y = 1 - B (harmony.md), which is how the paper's authors mixed robot colours
// too; each CMY component scales that emotion's Gaussian in one pigment's density.

#include "swarmpaint/core/types.hpp"
#include "swarmpaint/mapping/emotion.hpp"

#include <array>
#include <string>

namespace swarmpaint::mapping {

// sRGB components in [0, 1].
struct Srgb {
    double r = 1.0, g = 1.0, b = 1.0;
};

struct PaletteEntry {
    Srgb colour;
    std::string source;   // where the colour comes from
};

class Palette {
public:
    // Every emotion must be present exactly once.
    explicit Palette(std::array<PaletteEntry, kEmotionCount> entries) : m_entries(std::move(entries)) {}

    const PaletteEntry& entry(Emotion e) const { return m_entries[static_cast<std::size_t>(e)]; }
    Srgb srgb(Emotion e) const { return entry(e).colour; }
    // C = 1 - R, M = 1 - G, Y = 1 - B (sRGB components).
    Cmy cmy(Emotion e) const;

private:
    std::array<PaletteEntry, kEmotionCount> m_entries;
};

// Reads a palette file: {"emotions": [{"emotion": "joy", "srgb": "#FFE433",
// "source": "..."}, ...]} (other fields are documentation). Throws
// InputError naming the file and entry for a missing or repeated emotion, an
// unknown name, a malformed colour or a missing source.
Palette loadPalette(const std::string& path);
Palette parsePalette(const std::string& jsonText, const std::string& displayName);

// "#RRGGBB" -> sRGB; nullopt for anything else.
std::optional<Srgb> parseHexColour(std::string_view text);

// Hue in degrees [0, 360), saturation and value in [0, 1] of an sRGB colour
// (HSV, computed on the sRGB components).
struct Hsv {
    double hue = 0.0, saturation = 0.0, value = 0.0;
};
Hsv toHsv(const Srgb& c);

}  // namespace swarmpaint::mapping
