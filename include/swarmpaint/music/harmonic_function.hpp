#pragma once
// Harmonic functions: a chord read against its local key, in the categories of
// shared/docs/harmony.md (the paper's Table II made exact). The mapper turns
// each category into emotions and colours; the evaluation corpus labels expert
// analyses with the same ids.
//
// classify() is harmony.md's table, first match wins, with d = (root - tonic)
// mod 12 and sus2 / sus4 read as maj:
//    0 none                       quality N
//    1 diminished_seventh         dim7
//    2 augmented                  aug
//    3 neapolitan_sixth           d = 1, maj (any inversion)
//    4 secondary_dominant         maj or 7 a fifth above a scale degree other
//                                 than the tonic, holding a tone outside the key
//    5 seventh                    d = 7, 7
//    6 dominant                   d = 7, maj
//    7 major_subdominant_seventh  major key, d = 5, maj7
//    8 added_sixth_major          major key, d = 5, maj6
//    9 added_sixth_minor          minor key, d = 5, min6
//   10 major_subdominant          major key, d = 5, maj
//   11 major_tonic                d = 0, maj / maj6 / maj7
//   12 minor_tonic                minor key, d = 0, min / min6 / min7
//   13 minor_sixth                min with its third in the bass
//   14 natural_minor              minor key: v (d 7 min), III (3 maj), VI (8 maj),
//                                 VII (10 maj), iv (5 min), ii° (2 dim)
//   15 fallback, by quality       maj7 min7 hdim7 and 7 -> seventh; dim ->
//                                 diminished_seventh; min, min6 -> minor_tonic;
//                                 maj, maj6 -> major_tonic
// Row 4: the scale is the major scale in major keys and the union of natural,
// harmonic and melodic minor in minor keys (keyScale()); "a tone outside the
// key" is one of the quality's tones (maj or 7: the tones of the chord as read,
// so D:sus4 in C major counts as D:maj and its F#), not a foreign bass.
// The two readings of harmony.md that keep the rows apart:
//   - a plain major triad on the tonic (d = 0, maj) never matches row 4 and is
//     major_tonic, in minor keys too (Picardy third, not V/iv); with a seventh
//     (A:7 in A minor) it is row 4;
//   - a chord with the notes and the bass of IV + added sixth (major key) or of
//     iv + added sixth (minor key) is read as that maj6 / min6 chord on the
//     subdominant, however it is spelled: D:min7/b3 in C major is F:maj6
//     (added_sixth_major), B:hdim7/b3 in A minor is D:min6 (added_sixth_minor).
// Augmented-sixth chords are `augmented` only when the chord says so (quality
// aug); heard as a chord, a German sixth is a dominant seventh on the lowered
// sixth degree (Ab:7 in C) and takes the row that chord matches (fallback:
// seventh).

#include "swarmpaint/music/chord.hpp"

#include <array>
#include <optional>
#include <string_view>

namespace swarmpaint::music {

enum class HarmonicFunction {
    None,
    DiminishedSeventh,
    Augmented,
    NeapolitanSixth,
    SecondaryDominant,
    Seventh,
    Dominant,
    MajorSubdominantSeventh,
    AddedSixthMajor,
    AddedSixthMinor,
    MajorSubdominant,
    MajorTonic,
    MinorTonic,
    MinorSixth,
    NaturalMinor,
};

// Every function, in harmony.md's row order.
inline constexpr std::array<HarmonicFunction, 15> kHarmonicFunctions = {
    HarmonicFunction::None,           HarmonicFunction::DiminishedSeventh, HarmonicFunction::Augmented,
    HarmonicFunction::NeapolitanSixth, HarmonicFunction::SecondaryDominant, HarmonicFunction::Seventh,
    HarmonicFunction::Dominant,       HarmonicFunction::MajorSubdominantSeventh, HarmonicFunction::AddedSixthMajor,
    HarmonicFunction::AddedSixthMinor, HarmonicFunction::MajorSubdominant, HarmonicFunction::MajorTonic,
    HarmonicFunction::MinorTonic,     HarmonicFunction::MinorSixth,        HarmonicFunction::NaturalMinor};

// harmony.md's id: "none", "diminished_seventh", ... "natural_minor".
std::string_view functionId(HarmonicFunction function);

// The function with this exact id, or nullopt.
std::optional<HarmonicFunction> parseFunctionId(std::string_view id);

// The pitch classes row 4 counts as inside the key: the major scale, or in
// minor the union of natural, harmonic and melodic minor (A minor: A B C D E F
// F# G G#).
PitchClassMask keyScale(const Key& key);

// harmony.md's category of `chord` in `localKey` (see above).
HarmonicFunction classify(const Chord& chord, const Key& localKey);

}  // namespace swarmpaint::music
