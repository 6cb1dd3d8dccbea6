#include "swarmpaint/music/harmonic_function.hpp"

#include <cstddef>

namespace swarmpaint::music {
namespace {

using Q = ChordQuality;

int mod12(int value) {
    const int r = value % 12;
    return r < 0 ? r + 12 : r;
}

bool has(PitchClassMask mask, int pitchClass) { return (mask & (1u << mod12(pitchClass))) != 0; }

// Degrees above the tonic: the major scale; natural + harmonic + melodic minor.
constexpr PitchClassMask kMajorDegrees = (1u << 0) | (1u << 2) | (1u << 4) | (1u << 5) | (1u << 7) | (1u << 9) | (1u << 11);
constexpr PitchClassMask kMinorDegrees =
    (1u << 0) | (1u << 2) | (1u << 3) | (1u << 5) | (1u << 7) | (1u << 8) | (1u << 9) | (1u << 10) | (1u << 11);

constexpr std::array<std::string_view, 15> kIds = {
    "none",          "diminished_seventh", "augmented",         "neapolitan_sixth", "secondary_dominant",
    "seventh",       "dominant",           "major_subdominant_seventh", "added_sixth_major", "added_sixth_minor",
    "major_subdominant", "major_tonic",    "minor_tonic",       "minor_sixth",      "natural_minor"};

// The chord as the table reads it: the sixte-ajoutee reading (notes and bass of
// IV / iv with an added sixth -> that maj6 / min6 chord on the subdominant).
Chord tableChord(const Chord& chord, const Key& key) {
    const int subdominant = mod12(key.tonic + 5);
    const Chord addedSixth = makeChord(subdominant, key.minor ? Q::Min6 : Q::Maj6);
    if (chord.pitchClasses() == addedSixth.pitchClasses() && chord.bassPitchClass() == subdominant) return addedSixth;
    return chord;
}

// Row 4: a maj or 7 chord a perfect fifth above a scale degree other than the
// tonic, holding a tone outside the key (d = degree of the root).
bool isSecondaryDominant(int d, Q quality, PitchClassMask degrees) {
    const int target = mod12(d - 7);
    if (target == 0 || !has(degrees, target)) return false;
    const PitchClassMask tones = qualityIntervals(quality);
    for (int i = 0; i < 12; ++i)
        if (has(tones, i) && !has(degrees, d + i)) return true;
    return false;
}

}  // namespace

std::string_view functionId(HarmonicFunction function) {
    const auto i = static_cast<std::size_t>(function);
    return i < kIds.size() ? kIds[i] : "none";
}

std::optional<HarmonicFunction> parseFunctionId(std::string_view id) {
    for (HarmonicFunction f : kHarmonicFunctions)
        if (functionId(f) == id) return f;
    return std::nullopt;
}

PitchClassMask keyScale(const Key& key) {
    const PitchClassMask degrees = key.minor ? kMinorDegrees : kMajorDegrees;
    PitchClassMask out = 0;
    for (int i = 0; i < 12; ++i)
        if (has(degrees, i)) out = static_cast<PitchClassMask>(out | (1u << mod12(key.tonic + i)));
    return out;
}

HarmonicFunction classify(const Chord& input, const Key& key) {
    using F = HarmonicFunction;
    if (input.isNoChord()) return F::None;                                           // row 0
    const Chord chord = tableChord(input, key);
    const Q q = (chord.quality == Q::Sus2 || chord.quality == Q::Sus4) ? Q::Maj : chord.quality;
    const int d = mod12(chord.root - key.tonic);
    const bool minor = key.minor;

    if (q == Q::Dim7) return F::DiminishedSeventh;                                   // row 1
    if (q == Q::Aug) return F::Augmented;                                            // row 2
    if (d == 1 && q == Q::Maj) return F::NeapolitanSixth;                            // row 3
    if ((q == Q::Dom7 || (q == Q::Maj && d != 0)) &&                                 // row 4 (not I: Picardy)
        isSecondaryDominant(d, q, minor ? kMinorDegrees : kMajorDegrees))
        return F::SecondaryDominant;
    if (d == 7 && q == Q::Dom7) return F::Seventh;                                   // row 5
    if (d == 7 && q == Q::Maj) return F::Dominant;                                   // row 6
    if (!minor && d == 5 && q == Q::Maj7) return F::MajorSubdominantSeventh;        // row 7
    if (!minor && d == 5 && q == Q::Maj6) return F::AddedSixthMajor;                 // row 8
    if (minor && d == 5 && q == Q::Min6) return F::AddedSixthMinor;                  // row 9
    if (!minor && d == 5 && q == Q::Maj) return F::MajorSubdominant;                 // row 10
    if (d == 0 && (q == Q::Maj || q == Q::Maj6 || q == Q::Maj7)) return F::MajorTonic;   // row 11
    if (minor && d == 0 && (q == Q::Min || q == Q::Min6 || q == Q::Min7)) return F::MinorTonic;  // row 12
    if (q == Q::Min && chord.bassInterval() == 3) return F::MinorSixth;              // row 13
    if (minor && ((d == 7 && q == Q::Min) || (d == 3 && q == Q::Maj) || (d == 8 && q == Q::Maj) ||
                  (d == 10 && q == Q::Maj) || (d == 5 && q == Q::Min) || (d == 2 && q == Q::Dim)))
        return F::NaturalMinor;                                                      // row 14
    switch (q) {                                                                     // row 15, fallback
    case Q::Dom7: case Q::Maj7: case Q::Min7: case Q::Hdim7: return F::Seventh;
    case Q::Dim: return F::DiminishedSeventh;
    case Q::Min: case Q::Min6: return F::MinorTonic;
    default: return F::MajorTonic;
    }
}

}  // namespace swarmpaint::music
