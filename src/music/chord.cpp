#include "swarmpaint/music/chord.hpp"

#include <array>
#include <cctype>
#include <cstddef>
#include <initializer_list>

namespace swarmpaint::music {
namespace {

int mod12(int value) {
    const int r = value % 12;
    return r < 0 ? r + 12 : r;
}

constexpr PitchClassMask bit(int interval) { return static_cast<PitchClassMask>(1u << interval); }

constexpr PitchClassMask maskOf(std::initializer_list<int> intervals) {
    PitchClassMask m = 0;
    for (int i : intervals) m = static_cast<PitchClassMask>(m | bit(i));
    return m;
}

bool has(PitchClassMask mask, int interval) { return (mask & bit(interval)) != 0; }

PitchClassMask rotate(PitchClassMask intervals, int root) {
    PitchClassMask out = 0;
    for (int i = 0; i < 12; ++i)
        if (has(intervals, i)) out = static_cast<PitchClassMask>(out | bit(mod12(i + root)));
    return out;
}

constexpr std::array<std::string_view, 12> kRootNames = {"C", "C#", "D", "Eb", "E", "F", "F#", "G", "Ab", "A", "Bb", "B"};
constexpr std::array<std::string_view, 12> kMajorKeyNames = {"C", "Db", "D", "Eb", "E", "F", "F#", "G", "Ab", "A", "Bb", "B"};
constexpr std::array<std::string_view, 12> kMinorKeyNames = {"C", "C#", "D", "Eb", "E", "F", "F#", "G", "G#", "A", "Bb", "B"};
// Plain interval names, for a bass that is not a chord tone.
constexpr std::array<std::string_view, 12> kIntervalNames = {"1", "b2", "2", "b3", "3", "4", "b5", "5", "b6", "6", "b7", "7"};

// Degree name of an interval that is a tone of `quality`, or empty.
std::string_view chordToneName(ChordQuality quality, int interval) {
    switch (interval) {
    case 2: return quality == ChordQuality::Sus2 ? "2" : "";
    case 3:
        switch (quality) {
        case ChordQuality::Min: case ChordQuality::Dim: case ChordQuality::Min7: case ChordQuality::Hdim7:
        case ChordQuality::Dim7: case ChordQuality::Min6: return "b3";
        default: return "";
        }
    case 4:
        switch (quality) {
        case ChordQuality::Maj: case ChordQuality::Aug: case ChordQuality::Dom7: case ChordQuality::Maj7:
        case ChordQuality::Maj6: return "3";
        default: return "";
        }
    case 5: return quality == ChordQuality::Sus4 ? "4" : "";
    case 6:
        switch (quality) {
        case ChordQuality::Dim: case ChordQuality::Hdim7: case ChordQuality::Dim7: return "b5";
        default: return "";
        }
    case 7: return has(qualityIntervals(quality), 7) ? "5" : "";
    case 8: return quality == ChordQuality::Aug ? "#5" : "";
    case 9:
        switch (quality) {
        case ChordQuality::Dim7: return "bb7";
        case ChordQuality::Maj6: case ChordQuality::Min6: return "6";
        default: return "";
        }
    case 10:
        switch (quality) {
        case ChordQuality::Dom7: case ChordQuality::Min7: case ChordQuality::Hdim7: return "b7";
        default: return "";
        }
    case 11: return quality == ChordQuality::Maj7 ? "7" : "";
    default: return "";
    }
}

// ------------------------------------------------------------------ parsing

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

int letterPitchClass(char upper) {
    switch (upper) {
    case 'C': return 0;
    case 'D': return 2;
    case 'E': return 4;
    case 'F': return 5;
    case 'G': return 7;
    case 'A': return 9;
    case 'B': return 11;
    default: return -1;
    }
}

// Reads '#' / 'b' accidentals from the front of `s`; returns the semitone offset.
int readAccidentals(std::string_view& s) {
    int offset = 0;
    while (!s.empty() && (s.front() == '#' || s.front() == 'b')) {
        offset += s.front() == '#' ? 1 : -1;
        s.remove_prefix(1);
    }
    return offset;
}

// Harte degree (modifiers then 1..13) at the front of `s`, consumed; semitones
// above the root modulo 12, or nullopt.
std::optional<int> readDegree(std::string_view& s) {
    const int offset = readAccidentals(s);
    int number = 0;
    std::size_t digits = 0;
    while (digits < s.size() && std::isdigit(static_cast<unsigned char>(s[digits])) && digits < 3) {
        number = number * 10 + (s[digits] - '0');
        ++digits;
    }
    if (digits == 0 || number < 1 || number > 13) return std::nullopt;
    s.remove_prefix(digits);
    // Semitones of the natural degrees 1..7 of the major scale; 8..13 an octave up.
    constexpr std::array<int, 7> kNatural = {0, 2, 4, 5, 7, 9, 11};
    return mod12(kNatural[static_cast<std::size_t>((number - 1) % 7)] + offset);
}

struct Shorthand {
    std::string_view name;
    PitchClassMask intervals;   // above the root, mod 12
};

// The shorthands read.
constexpr std::array<Shorthand, 24> kShorthands = {{
    {"maj", maskOf({0, 4, 7})},          {"min", maskOf({0, 3, 7})},           {"dim", maskOf({0, 3, 6})},
    {"aug", maskOf({0, 4, 8})},          {"7", maskOf({0, 4, 7, 10})},         {"maj7", maskOf({0, 4, 7, 11})},
    {"min7", maskOf({0, 3, 7, 10})},     {"hdim7", maskOf({0, 3, 6, 10})},     {"dim7", maskOf({0, 3, 6, 9})},
    {"maj6", maskOf({0, 4, 7, 9})},      {"min6", maskOf({0, 3, 7, 9})},       {"sus2", maskOf({0, 2, 7})},
    {"sus4", maskOf({0, 5, 7})},         {"minmaj7", maskOf({0, 3, 7, 11})},   {"9", maskOf({0, 4, 7, 10, 2})},
    {"maj9", maskOf({0, 4, 7, 11, 2})},  {"min9", maskOf({0, 3, 7, 10, 2})},   {"11", maskOf({0, 4, 7, 10, 2, 5})},
    {"min11", maskOf({0, 3, 7, 10, 2, 5})}, {"13", maskOf({0, 4, 7, 10, 2, 5, 9})},
    {"maj13", maskOf({0, 4, 7, 11, 2, 5, 9})}, {"min13", maskOf({0, 3, 7, 10, 2, 5, 9})},
    {"1", maskOf({0})},                  {"5", maskOf({0, 7})},
}};

std::optional<PitchClassMask> shorthandIntervals(std::string_view name) {
    for (const Shorthand& s : kShorthands)
        if (s.name == name) return s.intervals;
    return std::nullopt;
}

// The nearest quality of our vocabulary to a set of intervals above the root
// (the rules at the top of chord.hpp).
ChordQuality nearestQuality(PitchClassMask s) {
    const bool minorThird = has(s, 3);
    const bool majorThird = has(s, 4);
    if (!minorThird && !majorThird) {
        if (has(s, 10)) return ChordQuality::Dom7;
        if (has(s, 5)) return ChordQuality::Sus4;
        if (has(s, 2)) return ChordQuality::Sus2;
        return ChordQuality::Maj;
    }
    if (majorThird) {
        if (has(s, 8) && !has(s, 7)) return ChordQuality::Aug;
        if (has(s, 10)) return ChordQuality::Dom7;
        if (has(s, 11)) return ChordQuality::Maj7;
        if (has(s, 9)) return ChordQuality::Maj6;
        return ChordQuality::Maj;
    }
    if (has(s, 6) && !has(s, 7)) {
        if (has(s, 9)) return ChordQuality::Dim7;
        if (has(s, 10)) return ChordQuality::Hdim7;
        return ChordQuality::Dim;
    }
    if (has(s, 10)) return ChordQuality::Min7;
    if (has(s, 9)) return ChordQuality::Min6;
    return ChordQuality::Min;
}

// Reads "(d1,d2,...)" at the front of `s` into `intervals` (adding degrees,
// removing the '*'-marked ones).
bool readDegreeList(std::string_view& s, PitchClassMask& intervals) {
    if (s.empty() || s.front() != '(') return false;
    s.remove_prefix(1);
    for (;;) {
        bool omit = false;
        if (!s.empty() && s.front() == '*') {
            omit = true;
            s.remove_prefix(1);
        }
        const std::optional<int> degree = readDegree(s);
        if (!degree) return false;
        if (omit)
            intervals = static_cast<PitchClassMask>(intervals & ~bit(*degree));
        else
            intervals = static_cast<PitchClassMask>(intervals | bit(*degree));
        if (s.empty()) return false;
        const char c = s.front();
        s.remove_prefix(1);
        if (c == ')') return true;
        if (c != ',') return false;
    }
}

std::optional<int> readTonic(std::string_view& s, bool& lowerCase) {
    if (s.empty()) return std::nullopt;
    const char letter = s.front();
    lowerCase = std::islower(static_cast<unsigned char>(letter)) != 0;
    const int natural = letterPitchClass(static_cast<char>(std::toupper(static_cast<unsigned char>(letter))));
    if (natural < 0) return std::nullopt;
    s.remove_prefix(1);
    return mod12(natural + readAccidentals(s));
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
    return true;
}

}  // namespace

std::string_view qualityShorthand(ChordQuality quality) {
    switch (quality) {
    case ChordQuality::None: return "N";
    case ChordQuality::Maj: return "maj";
    case ChordQuality::Min: return "min";
    case ChordQuality::Dim: return "dim";
    case ChordQuality::Aug: return "aug";
    case ChordQuality::Dom7: return "7";
    case ChordQuality::Maj7: return "maj7";
    case ChordQuality::Min7: return "min7";
    case ChordQuality::Hdim7: return "hdim7";
    case ChordQuality::Dim7: return "dim7";
    case ChordQuality::Maj6: return "maj6";
    case ChordQuality::Min6: return "min6";
    case ChordQuality::Sus2: return "sus2";
    case ChordQuality::Sus4: return "sus4";
    }
    return "N";
}

PitchClassMask qualityIntervals(ChordQuality quality) {
    switch (quality) {
    case ChordQuality::None: return 0;
    case ChordQuality::Maj: return maskOf({0, 4, 7});
    case ChordQuality::Min: return maskOf({0, 3, 7});
    case ChordQuality::Dim: return maskOf({0, 3, 6});
    case ChordQuality::Aug: return maskOf({0, 4, 8});
    case ChordQuality::Dom7: return maskOf({0, 4, 7, 10});
    case ChordQuality::Maj7: return maskOf({0, 4, 7, 11});
    case ChordQuality::Min7: return maskOf({0, 3, 7, 10});
    case ChordQuality::Hdim7: return maskOf({0, 3, 6, 10});
    case ChordQuality::Dim7: return maskOf({0, 3, 6, 9});
    case ChordQuality::Maj6: return maskOf({0, 4, 7, 9});
    case ChordQuality::Min6: return maskOf({0, 3, 7, 9});
    case ChordQuality::Sus2: return maskOf({0, 2, 7});
    case ChordQuality::Sus4: return maskOf({0, 5, 7});
    }
    return 0;
}

std::string_view pitchClassName(int pitchClass) { return kRootNames[static_cast<std::size_t>(mod12(pitchClass))]; }

bool Chord::isNoChord() const { return root < 0 || quality == ChordQuality::None; }

int Chord::bassPitchClass() const {
    if (isNoChord()) return -1;
    return bass < 0 ? mod12(root) : mod12(bass);
}

int Chord::bassInterval() const {
    if (isNoChord()) return 0;
    return mod12(bassPitchClass() - root);
}

PitchClassMask Chord::pitchClasses() const {
    if (isNoChord()) return 0;
    return static_cast<PitchClassMask>(rotate(qualityIntervals(quality), mod12(root)) | bit(bassPitchClass()));
}

bool operator==(const Chord& a, const Chord& b) {
    if (a.isNoChord() || b.isNoChord()) return a.isNoChord() == b.isNoChord();
    return mod12(a.root) == mod12(b.root) && a.quality == b.quality && a.bassPitchClass() == b.bassPitchClass();
}

Chord makeChord(int root, ChordQuality quality, int bassInterval) {
    const int r = mod12(root);
    return Chord{r, quality, mod12(r + bassInterval)};
}

std::string toHarte(const Chord& chord) {
    if (chord.isNoChord()) return "N";
    std::string out(pitchClassName(chord.root));
    out += ':';
    out += qualityShorthand(chord.quality);
    const int interval = chord.bassInterval();
    if (interval != 0) {
        out += '/';
        const std::string_view tone = chordToneName(chord.quality, interval);
        out += tone.empty() ? kIntervalNames[static_cast<std::size_t>(interval)] : tone;
    }
    return out;
}

std::optional<Chord> parseHarte(std::string_view text) {
    std::string_view s = trim(text);
    if (s == "N" || s == "X") return Chord{};
    if (s.empty() || letterPitchClass(s.front()) < 0) return std::nullopt;  // upper-case letters only
    bool lowerCase = false;
    const std::optional<int> root = readTonic(s, lowerCase);
    if (!root) return std::nullopt;

    PitchClassMask intervals = qualityIntervals(ChordQuality::Maj);
    if (!s.empty() && s.front() == ':') {
        s.remove_prefix(1);
        std::size_t n = 0;
        while (n < s.size() && std::isalnum(static_cast<unsigned char>(s[n]))) ++n;
        if (n > 0) {
            const std::optional<PitchClassMask> shorthand = shorthandIntervals(s.substr(0, n));
            if (!shorthand) return std::nullopt;
            intervals = *shorthand;
            s.remove_prefix(n);
            if (!s.empty() && s.front() == '(' && !readDegreeList(s, intervals)) return std::nullopt;
        } else {
            intervals = bit(0);  // `C:(3,5)`: the root and the listed degrees
            if (!readDegreeList(s, intervals)) return std::nullopt;
        }
    }
    int bassInterval = 0;
    if (!s.empty() && s.front() == '/') {
        s.remove_prefix(1);
        const std::optional<int> degree = readDegree(s);
        if (!degree) return std::nullopt;
        bassInterval = *degree;
    }
    if (!s.empty()) return std::nullopt;
    return makeChord(*root, nearestQuality(intervals), bassInterval);
}

std::string toString(const Key& key) {
    const auto pc = static_cast<std::size_t>(mod12(key.tonic));
    std::string out(key.minor ? kMinorKeyNames[pc] : kMajorKeyNames[pc]);
    out += key.minor ? " minor" : " major";
    return out;
}

std::optional<Key> parseKey(std::string_view text) {
    std::string_view s = trim(text);
    bool lowerCase = false;
    const std::optional<int> tonic = readTonic(s, lowerCase);
    if (!tonic) return std::nullopt;
    if (!s.empty() && s.front() == ':') {
        s.remove_prefix(1);
    } else {
        while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    }
    if (s.empty()) return Key{*tonic, lowerCase};
    if (s == "M" || equalsIgnoreCase(s, "major") || equalsIgnoreCase(s, "maj")) return Key{*tonic, false};
    if (s == "m" || equalsIgnoreCase(s, "minor") || equalsIgnoreCase(s, "min")) return Key{*tonic, true};
    return std::nullopt;
}

}  // namespace swarmpaint::music
