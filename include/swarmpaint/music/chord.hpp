#pragma once
// The chord and key vocabulary that the analyser and the mapper share.
//
// Pitch classes are integers 0..11 (C = 0, C# = 1, ... B = 11).
//
// Chords are written and read in Harte syntax (Harte et al. 2005, the syntax
// mir_eval scores): `C:maj`, `A:min/b3`, `G:7/5`, `B:dim7`, `F#:hdim7`, `N`.
//
// toHarte() writes
//   - the root with this spelling, one name per pitch class (the evaluation
//     corpus's): C C# D Eb E F F# G Ab A Bb B;
//   - the quality as its Harte shorthand (see qualityShorthand());
//   - the bass, when it is not the root, as an interval above the root: a chord
//     tone by its degree in the chord (`/3` `/b3` `/5` `/b5` `/#5` `/b7` `/7`
//     `/bb7` for the seventh of dim7, `/6`, `/2` and `/4` of the sus chords),
//     any other bass by the plain interval name 1 b2 2 b3 3 4 b5 5 b6 6 b7 7.
//   Every label it writes is read back by parseHarte() to the same chord.
//
// parseHarte() reads the grammar
//     N | X | root [":" shorthand ["(" degrees ")"] | ":(" degrees ")"] ["/" degree]
//   root = A..G (upper case) followed by any number of '#' and 'b';
//   shorthand = maj min dim aug 7 maj7 min7 hdim7 dim7 maj6 min6 sus2 sus4
//               minmaj7 9 maj9 min9 11 min11 13 maj13 min13 1 5;
//   degree = ['*'] {'b' | '#'} 1..13 ('*' removes the degree from the chord);
//   no shorthand and no degree list (`C`, `C/3`) means maj. Surrounding white
//   space is ignored. `X` (unknown chord) reads as N. Anything else that does
//   not fit (`C:`, `C:foo`, `c:maj`, `C:(3,5`, `C:maj/14`, `C:()`) is
//   malformed: nullopt.
//   Every label is reduced to its set of intervals above the root and mapped
//   to the nearest quality of our vocabulary, first match wins:
//     1. no third (neither 3 nor b3): with b7 -> Dom7 (7sus4 is a suspended
//        dominant seventh); else with 4 -> Sus4; else with 2 -> Sus2; else Maj
//        (power chord `(1,5)`, `C:5`, `C:1`);
//     2. a major third (3; a b3 beside it is read as #9): #5 without 5 -> Aug
//        (also `(3,#5,b7)` and `(3,#5,7)`); else b7 -> Dom7 (9, 11, 13,
//        7(b9), `(3,b7)`, `(3,b5,b7)`); else 7 -> Maj7 (maj9, maj13, `(3,7)`);
//        else 6 -> Maj6; else Maj;
//     3. a minor third: b5 without 5 -> Dim7 with bb7, Hdim7 with b7, else Dim;
//        otherwise b7 -> Min7 (min9, min11, min13); else 6 -> Min6; else Min
//        (minmaj7 and `(b3,5,7)` read as Min: the major seventh over a minor
//        triad is taken as a melodic leading tone).
//   Our own thirteen shorthands map to themselves.
//
// Keys are written like the evaluation scorer (mir_eval) reads them: "C major",
// "Bb major", "C# minor". One spelling per pitch class and mode, the one with
// the fewer accidentals in its key signature (ties: as below):
//   major: C Db D Eb E F F# G Ab A Bb B   (Db not C#, F# not Gb)
//   minor: C C# D Eb E F F# G G# A Bb B   (Eb not D#, G# not Ab)
// parseKey() reads "C major", "c minor", "Bb", "F#m", "A:minor", "Db:maj",
// "a" ...: a tonic (A..G in either case, then '#' / 'b' accidentals), then an
// optional mode, separated by nothing, white space or ':'. Modes: "major",
// "maj", "M" or "minor", "min", "m" (the words in any case). A tonic with no
// mode is major when its letter is upper case and minor when it is lower case
// ("a" = A minor, the DCML / music21 convention).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace swarmpaint::music {

enum class ChordQuality { None /* N */, Maj, Min, Dim, Aug, Dom7, Maj7, Min7, Hdim7, Dim7, Maj6, Min6, Sus2, Sus4 };

// Every quality but None, in declaration order.
inline constexpr std::array<ChordQuality, 13> kChordQualities = {
    ChordQuality::Maj,  ChordQuality::Min,   ChordQuality::Dim,   ChordQuality::Aug,  ChordQuality::Dom7,
    ChordQuality::Maj7, ChordQuality::Min7,  ChordQuality::Hdim7, ChordQuality::Dim7, ChordQuality::Maj6,
    ChordQuality::Min6, ChordQuality::Sus2,  ChordQuality::Sus4};

// A set of pitch classes (or of intervals above a root): bit i is pitch class i.
using PitchClassMask = std::uint16_t;

// Harte shorthand: "maj" "min" "dim" "aug" "7" "maj7" "min7" "hdim7" "dim7"
// "maj6" "min6" "sus2" "sus4"; "N" for None.
std::string_view qualityShorthand(ChordQuality quality);

// The quality's intervals above the root, bit 0 = the root (maj = {0, 4, 7});
// 0 for None.
PitchClassMask qualityIntervals(ChordQuality quality);

// Pitch class of a note name as the root spelling above names it ("C#", "Eb"),
// for 0..11 (other values are read modulo 12).
std::string_view pitchClassName(int pitchClass);

// A chord: root, quality and bass. Aggregate: `Chord{9, ChordQuality::Min, 0}`
// is A:min/b3. A negative root or quality None is N (no chord); a negative
// bass means root position. Other values are read modulo 12.
struct Chord {
    int root = -1;                              // pitch class 0..11, -1 for N
    ChordQuality quality = ChordQuality::None;
    int bass = -1;                              // pitch class of the bass; = root (or -1) in root position

    bool isNoChord() const;
    // The tones that sound: the quality's tones on the root, plus the bass
    // (which is usually one of them). 0 for N.
    PitchClassMask pitchClasses() const;
    // Pitch class of the bass, 0..11: the root in root position; -1 for N.
    int bassPitchClass() const;
    // The bass in semitones above the root, 0..11 (0 in root position and for N).
    int bassInterval() const;

    // Same chord: both N, or the same root, quality and bass pitch class
    // (bass -1 equals bass = root).
    friend bool operator==(const Chord& a, const Chord& b);
};

// The chord with `quality` on `root` whose bass lies `bassInterval` semitones
// above the root (0 = root position): makeChord(9, ChordQuality::Min, 3) is A:min/b3.
Chord makeChord(int root, ChordQuality quality, int bassInterval = 0);

// Harte label, see the top of this file ("N" for no chord).
std::string toHarte(const Chord& chord);

// Reads a Harte label (ours or the evaluation corpus's), see the top of this
// file; nullopt only for malformed text.
std::optional<Chord> parseHarte(std::string_view text);

struct Key {
    int tonic = 0;          // pitch class 0..11
    bool minor = false;

    friend bool operator==(const Key& a, const Key& b) = default;
};

// "C major", "Bb major", "C# minor", "Eb minor" (spellings above).
std::string toString(const Key& key);

// Reads a key, see the top of this file; nullopt for anything else.
std::optional<Key> parseKey(std::string_view text);

}  // namespace swarmpaint::music
