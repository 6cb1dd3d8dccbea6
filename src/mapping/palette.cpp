#include "swarmpaint/mapping/palette.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/json_keys.hpp"
#include "swarmpaint/core/file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace swarmpaint::mapping {

Cmy Palette::cmy(Emotion e) const {
    const Srgb c = srgb(e);
    return {1.0 - c.r, 1.0 - c.g, 1.0 - c.b};
}

std::optional<Srgb> parseHexColour(std::string_view text) {
    if (text.size() != 7 || text[0] != '#') return std::nullopt;
    auto hex = [](char ch) -> int {
        if (ch >= '0' && ch <= '9') return ch - '0';
        if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
        if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
        return -1;
    };
    std::array<double, 3> v{};
    for (int i = 0; i < 3; ++i) {
        const int hi = hex(text[static_cast<std::size_t>(1 + 2 * i)]);
        const int lo = hex(text[static_cast<std::size_t>(2 + 2 * i)]);
        if (hi < 0 || lo < 0) return std::nullopt;
        v[static_cast<std::size_t>(i)] = (hi * 16 + lo) / 255.0;
    }
    return Srgb{v[0], v[1], v[2]};
}

Hsv toHsv(const Srgb& c) {
    const double mx = std::max({c.r, c.g, c.b});
    const double mn = std::min({c.r, c.g, c.b});
    const double d = mx - mn;
    Hsv h;
    h.value = mx;
    h.saturation = mx > 0.0 ? d / mx : 0.0;
    if (d <= 0.0) return h;
    double hue = 0.0;
    if (mx == c.r) {
        hue = std::fmod((c.g - c.b) / d, 6.0);
    } else if (mx == c.g) {
        hue = (c.b - c.r) / d + 2.0;
    } else {
        hue = (c.r - c.g) / d + 4.0;
    }
    hue *= 60.0;
    if (hue < 0.0) hue += 360.0;
    h.hue = hue;
    return h;
}

Palette parsePalette(const std::string& jsonText, const std::string& displayName) {
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(jsonText);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(displayName, "", std::string("not valid JSON: ") + e.what());
    }
    requireUniqueJsonKeys(jsonText, displayName);
    if (!doc.is_object() || !doc.contains("emotions") || !doc["emotions"].is_array()) {
        throw InputError(displayName, "emotions", "expected an array of {emotion, srgb, source}");
    }
    std::array<PaletteEntry, kEmotionCount> entries;
    std::array<bool, kEmotionCount> seen{};
    const auto& list = doc["emotions"];
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string field = "emotions[" + std::to_string(i) + "]";
        const auto& item = list[i];
        if (!item.is_object()) throw InputError(displayName, field, "expected an object");
        auto text = [&](const char* key) {
            if (!item.contains(key) || !item[key].is_string() || item[key].get<std::string>().empty()) {
                throw InputError(displayName, field + "." + key, "expected a non-empty string");
            }
            return item[key].get<std::string>();
        };
        const std::string name = text("emotion");
        const auto emotion = parseEmotion(name);
        if (!emotion) throw InputError(displayName, field + ".emotion", "unknown emotion '" + name + "'");
        const auto index = static_cast<std::size_t>(*emotion);
        if (seen[index]) throw InputError(displayName, field + ".emotion", "'" + name + "' appears twice");
        const std::string hex = text("srgb");
        const auto colour = parseHexColour(hex);
        if (!colour) throw InputError(displayName, field + ".srgb", "expected #RRGGBB, got '" + hex + "'");
        entries[index] = {*colour, text("source")};
        seen[index] = true;
    }
    for (const Emotion e : allEmotions()) {
        if (!seen[static_cast<std::size_t>(e)]) {
            throw InputError(displayName, "emotions", "no colour for '" + std::string(emotionName(e)) + "'");
        }
    }
    return Palette(std::move(entries));
}

Palette loadPalette(const std::string& path) {
    return parsePalette(readTextFile(path), path);
}

}  // namespace swarmpaint::mapping
