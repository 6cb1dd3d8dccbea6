#include "swarmpaint/music/harmonic_function.hpp"

#include "swarmpaint/music/chord.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarmpaint::music {
namespace {

using F = HarmonicFunction;
using Q = ChordQuality;

Chord chordOf(std::string_view label) {
    const std::optional<Chord> c = parseHarte(label);
    EXPECT_TRUE(c.has_value()) << label;
    return c.value_or(Chord{});
}

Key keyOf(std::string_view text) {
    const std::optional<Key> k = parseKey(text);
    EXPECT_TRUE(k.has_value()) << text;
    return k.value_or(Key{});
}

Chord transposed(const Chord& c, int semitones) {
    if (c.isNoChord()) return c;
    return makeChord(c.root + semitones, c.quality, c.bassInterval());
}

std::string describe(const Chord& c, const Key& k) { return toHarte(c) + " in " + toString(k); }

// ------------------------------------------------------------------ ids

TEST(HarmonicFunction, IdsAreHarmonyMdsAndRoundTrip) {
    const std::vector<std::string_view> ids = {
        "none",          "diminished_seventh", "augmented",         "neapolitan_sixth", "secondary_dominant",
        "seventh",       "dominant",           "major_subdominant_seventh", "added_sixth_major", "added_sixth_minor",
        "major_subdominant", "major_tonic",    "minor_tonic",       "minor_sixth",      "natural_minor"};
    ASSERT_EQ(kHarmonicFunctions.size(), ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        EXPECT_EQ(functionId(kHarmonicFunctions[i]), ids[i]);
        EXPECT_EQ(parseFunctionId(ids[i]), kHarmonicFunctions[i]);
    }
    EXPECT_EQ(functionId(F::None), "none");
    EXPECT_EQ(functionId(F::NaturalMinor), "natural_minor");
    for (std::string_view bad : {"", "fallback", "Major_tonic", "major tonic", "major_tonic ", "dominant7"})
        EXPECT_FALSE(parseFunctionId(bad).has_value()) << bad;
}

TEST(HarmonicFunction, KeyScale) {
    // C major: C D E F G A B; A minor: A B C D E F F# G G#.
    EXPECT_EQ(keyScale(Key{0, false}), 0b101010110101);
    EXPECT_EQ(keyScale(Key{9, true}), 0b101111110101);
    EXPECT_EQ(keyScale(Key{7, false}), 0b101011010101);  // G major: F#, no F
}

// ------------------------------------------------------------------ the table's rows and examples

struct Example {
    std::string_view chord;
    std::string_view key;
    F expected;
};

// Every row of harmony.md with the examples the table gives, in C major / A minor.
const std::vector<Example>& tableExamples() {
    static const std::vector<Example> examples = {
        {"N", "C major", F::None},                                    // row 0 (silence)
        {"N", "A minor", F::None},
        {"B:dim7", "C major", F::DiminishedSeventh},                  // row 1
        {"G#:dim7", "C major", F::DiminishedSeventh},
        {"G#:dim7", "A minor", F::DiminishedSeventh},
        {"C:aug", "C major", F::Augmented},                           // row 2
        {"Db:maj", "C major", F::NeapolitanSixth},                    // row 3
        {"Db:maj/3", "C major", F::NeapolitanSixth},
        {"Bb:maj", "A minor", F::NeapolitanSixth},
        {"Bb:maj/3", "A minor", F::NeapolitanSixth},
        {"D:7", "C major", F::SecondaryDominant},                     // row 4: V/V
        {"E:maj", "C major", F::SecondaryDominant},                   // V/vi
        {"C:7", "C major", F::SecondaryDominant},                     // V/IV
        {"B:maj", "A minor", F::SecondaryDominant},
        {"A:7", "A minor", F::SecondaryDominant},
        {"A:maj", "A minor", F::MajorTonic},                          // but: Picardy third (row 11)
        {"G:7", "C major", F::Seventh},                               // row 5
        {"E:7", "A minor", F::Seventh},
        {"G:maj", "C major", F::Dominant},                            // row 6
        {"E:maj", "A minor", F::Dominant},
        {"F:maj7", "C major", F::MajorSubdominantSeventh},            // row 7
        {"F:maj6", "C major", F::AddedSixthMajor},                    // row 8
        {"D:min6", "A minor", F::AddedSixthMinor},                    // row 9
        {"F:maj", "C major", F::MajorSubdominant},                    // row 10
        {"C:maj", "C major", F::MajorTonic},                          // row 11
        {"C:maj6", "C major", F::MajorTonic},
        {"C:maj7", "C major", F::MajorTonic},
        {"A:min", "A minor", F::MinorTonic},                          // row 12
        {"A:min6", "A minor", F::MinorTonic},
        {"A:min7", "A minor", F::MinorTonic},
        {"D:min/b3", "C major", F::MinorSixth},                       // row 13: ii6
        {"A:min/b3", "C major", F::MinorSixth},
        {"E:min", "A minor", F::NaturalMinor},                        // row 14: v
        {"C:maj", "A minor", F::NaturalMinor},                        // III
        {"F:maj", "A minor", F::NaturalMinor},                        // VI
        {"G:maj", "A minor", F::NaturalMinor},                        // VII
        {"D:min", "A minor", F::NaturalMinor},                        // iv
        {"B:dim", "A minor", F::NaturalMinor},                        // ii°
        {"D:min", "C major", F::MinorTonic},                          // row 15 (fallback)
        {"E:min7", "C major", F::Seventh},
    };
    return examples;
}

TEST(HarmonicFunction, TableExamplesInCMajorAndAMinor) {
    for (const Example& e : tableExamples()) {
        const Chord c = chordOf(e.chord);
        const Key k = keyOf(e.key);
        EXPECT_EQ(functionId(classify(c, k)), functionId(e.expected)) << describe(c, k);
    }
}

TEST(HarmonicFunction, TableExamplesInAllTwelveKeys) {
    for (const Example& e : tableExamples()) {
        const Chord c = chordOf(e.chord);
        const Key k = keyOf(e.key);
        for (int t = 0; t < 12; ++t) {
            const Chord ct = transposed(c, t);
            const Key kt{(k.tonic + t) % 12, k.minor};
            EXPECT_EQ(functionId(classify(ct, kt)), functionId(e.expected)) << describe(ct, kt);
        }
    }
}

// ------------------------------------------------------------------ the two readings, sus, fallback

TEST(HarmonicFunction, MajorTonicTriadIsNeverSecondaryDominant) {
    for (int t = 0; t < 12; ++t) {
        for (bool minor : {false, true}) {
            const Key k{t, minor};
            for (int inversion : {0, 4, 7}) {
                const Chord tonic = makeChord(t, Q::Maj, inversion);
                EXPECT_EQ(classify(tonic, k), F::MajorTonic) << describe(tonic, k);
            }
            // With a seventh it is V7/IV (iv in minor): row 4.
            EXPECT_EQ(classify(makeChord(t, Q::Dom7), k), F::SecondaryDominant) << toString(k);
            EXPECT_EQ(classify(makeChord(t, Q::Dom7, 10), k), F::SecondaryDominant) << toString(k);
        }
    }
}

TEST(HarmonicFunction, SixteAjouteeHowEverSpelled) {
    // D-F-A-C over F in C major is F:maj6.
    EXPECT_EQ(classify(chordOf("D:min7/b3"), keyOf("C major")), F::AddedSixthMajor);
    EXPECT_EQ(classify(chordOf("F:maj6"), keyOf("C major")), F::AddedSixthMajor);
    // D-F-A-B over D in A minor is D:min6 (ii%6/5).
    EXPECT_EQ(classify(chordOf("B:hdim7/b3"), keyOf("A minor")), F::AddedSixthMinor);
    EXPECT_EQ(classify(chordOf("D:min6"), keyOf("A minor")), F::AddedSixthMinor);
    // Only with the subdominant in the bass.
    EXPECT_EQ(classify(chordOf("D:min7"), keyOf("C major")), F::Seventh);
    EXPECT_EQ(classify(chordOf("D:min7/5"), keyOf("C major")), F::Seventh);
    EXPECT_EQ(classify(chordOf("D:min7/b7"), keyOf("C major")), F::Seventh);
    EXPECT_EQ(classify(chordOf("B:hdim7"), keyOf("A minor")), F::Seventh);
    EXPECT_EQ(classify(chordOf("B:hdim7/b5"), keyOf("A minor")), F::Seventh);
    // Only in the key whose IV / iv it spells: D:min7/b3 in A minor is F-A-C-D over F,
    // the notes of VI add6, not of iv add6.
    EXPECT_EQ(classify(chordOf("D:min7/b3"), keyOf("A minor")), F::Seventh);
    EXPECT_EQ(classify(chordOf("B:hdim7/b3"), keyOf("A major")), F::Seventh);
    // The sixth chord itself inverted keeps its row (d = 5, maj6 / min6).
    EXPECT_EQ(classify(chordOf("F:maj6/3"), keyOf("C major")), F::AddedSixthMajor);
    EXPECT_EQ(classify(chordOf("D:min6/6"), keyOf("A minor")), F::AddedSixthMinor);
    // Transposed to every key.
    for (int t = 0; t < 12; ++t) {
        const Chord major = makeChord(t + 2, Q::Min7, 3);
        const Chord minor = makeChord(t + 2, Q::Hdim7, 3);
        EXPECT_EQ(classify(major, Key{t, false}), F::AddedSixthMajor) << describe(major, Key{t, false});
        EXPECT_EQ(classify(minor, Key{t, true}), F::AddedSixthMinor) << describe(minor, Key{t, true});
    }
}

TEST(HarmonicFunction, SusChordsReadAsMajor) {
    EXPECT_EQ(classify(chordOf("G:sus4"), keyOf("C major")), F::Dominant);
    EXPECT_EQ(classify(chordOf("G:sus2"), keyOf("C major")), F::Dominant);
    EXPECT_EQ(classify(chordOf("C:sus2"), keyOf("C major")), F::MajorTonic);
    EXPECT_EQ(classify(chordOf("F:sus4"), keyOf("C major")), F::MajorSubdominant);
    EXPECT_EQ(classify(chordOf("Db:sus4"), keyOf("C major")), F::NeapolitanSixth);
    EXPECT_EQ(classify(chordOf("E:sus4"), keyOf("A minor")), F::Dominant);
    EXPECT_EQ(classify(chordOf("C:sus4"), keyOf("A minor")), F::NaturalMinor);
    // Read as D:maj, D:sus4 holds F# and is V/V.
    EXPECT_EQ(classify(chordOf("D:sus4"), keyOf("C major")), F::SecondaryDominant);
}

TEST(HarmonicFunction, FallbackByQuality) {
    const Key c = keyOf("C major");
    const Key a = keyOf("A minor");
    // other seventh chords -> seventh
    EXPECT_EQ(classify(chordOf("E:min7"), c), F::Seventh);
    EXPECT_EQ(classify(chordOf("A:min7"), c), F::Seventh);
    EXPECT_EQ(classify(chordOf("B:hdim7"), c), F::Seventh);
    EXPECT_EQ(classify(chordOf("G:maj7"), c), F::Seventh);
    EXPECT_EQ(classify(chordOf("Bb:7"), c), F::Seventh);        // V7/bIII: target outside the scale
    EXPECT_EQ(classify(chordOf("Ab:7"), c), F::Seventh);        // a German sixth heard as a chord
    EXPECT_EQ(classify(chordOf("D:7"), a), F::Seventh);         // IV7 in melodic minor: no foreign tone
    EXPECT_EQ(classify(chordOf("C:maj7"), a), F::Seventh);
    // dim -> diminished_seventh
    EXPECT_EQ(classify(chordOf("B:dim"), c), F::DiminishedSeventh);
    EXPECT_EQ(classify(chordOf("B:dim/b3"), c), F::DiminishedSeventh);
    EXPECT_EQ(classify(chordOf("G#:dim"), a), F::DiminishedSeventh);
    // other min / min6 -> minor_tonic
    EXPECT_EQ(classify(chordOf("D:min"), c), F::MinorTonic);
    EXPECT_EQ(classify(chordOf("E:min/5"), c), F::MinorTonic);
    EXPECT_EQ(classify(chordOf("F:min6"), c), F::MinorTonic);
    EXPECT_EQ(classify(chordOf("C:min"), a), F::MinorTonic);
    // other maj / maj6 -> major_tonic
    EXPECT_EQ(classify(chordOf("Bb:maj"), c), F::MajorTonic);
    EXPECT_EQ(classify(chordOf("Eb:maj"), c), F::MajorTonic);
    EXPECT_EQ(classify(chordOf("D:maj"), a), F::MajorTonic);
    EXPECT_EQ(classify(chordOf("G:maj6"), c), F::MajorTonic);
}

// ------------------------------------------------------------------ hand-derived sample

// Expected values worked out by hand from harmony.md's table, row by row.
TEST(HarmonicFunction, HandDerivedSample) {
    const std::vector<Example> cases = {
        // C major (scale C D E F G A B)
        {"C:maj", "C major", F::MajorTonic},
        {"C:maj/3", "C major", F::MajorTonic},
        {"C:maj/5", "C major", F::MajorTonic},
        {"C:7/b7", "C major", F::SecondaryDominant},        // V7/IV: Bb outside
        {"C:min", "C major", F::MinorTonic},                // no row for a minor tonic in major: fallback
        {"C:min/b3", "C major", F::MinorSixth},
        {"C:dim7", "C major", F::DiminishedSeventh},
        {"C:aug/3", "C major", F::Augmented},
        {"Db:7", "C major", F::Seventh},                    // not maj: no row 3; bII not a scale degree
        {"D:maj", "C major", F::SecondaryDominant},
        {"D:7/3", "C major", F::SecondaryDominant},
        {"D:min/5", "C major", F::MinorTonic},
        {"D:dim", "C major", F::DiminishedSeventh},
        {"E:7/3", "C major", F::SecondaryDominant},         // V7/vi
        {"E:min", "C major", F::MinorTonic},
        {"E:min/b3", "C major", F::MinorSixth},
        {"F:maj/3", "C major", F::MajorSubdominant},
        {"F:maj7/3", "C major", F::MajorSubdominantSeventh},
        {"F:7", "C major", F::Seventh},                     // a fifth above Bb, not a scale degree
        {"F:min", "C major", F::MinorTonic},
        {"F#:dim7", "C major", F::DiminishedSeventh},
        {"F#:hdim7", "C major", F::Seventh},
        {"G:maj/3", "C major", F::Dominant},
        {"G:7/5", "C major", F::Seventh},
        {"G:min", "C major", F::MinorTonic},
        {"Ab:maj", "C major", F::MajorTonic},               // bVI: fallback
        {"A:maj", "C major", F::SecondaryDominant},         // V/ii
        {"A:7/3", "C major", F::SecondaryDominant},
        {"A:min", "C major", F::MinorTonic},
        {"Bb:maj", "C major", F::MajorTonic},               // bVII: a fifth above Eb, not in the scale
        {"B:maj", "C major", F::SecondaryDominant},         // V/iii
        {"B:7", "C major", F::SecondaryDominant},
        {"B:dim/b5", "C major", F::DiminishedSeventh},
        {"B:hdim7/b3", "C major", F::Seventh},
        {"E:aug", "C major", F::Augmented},
        // A minor (A B C D E F F# G G#)
        {"A:min/5", "A minor", F::MinorTonic},
        {"A:min/b3", "A minor", F::MinorTonic},             // row 12 comes before row 13
        {"A:maj/3", "A minor", F::MajorTonic},
        {"A:maj7", "A minor", F::MajorTonic},
        {"A:maj6", "A minor", F::MajorTonic},
        {"B:7", "A minor", F::SecondaryDominant},           // V7/v
        {"B:dim/b3", "A minor", F::NaturalMinor},           // ii°6
        {"B:hdim7", "A minor", F::Seventh},
        {"C:7", "A minor", F::SecondaryDominant},           // V7/VI: Bb outside
        {"C:maj/3", "A minor", F::NaturalMinor},
        {"C:min", "A minor", F::MinorTonic},
        {"C#:maj", "A minor", F::SecondaryDominant},        // a fifth above F#, E# outside
        {"C#:dim7", "A minor", F::DiminishedSeventh},
        {"D:min/b3", "A minor", F::MinorSixth},             // row 13 comes before row 14
        {"D:min/5", "A minor", F::NaturalMinor},
        {"D:maj", "A minor", F::MajorTonic},                // IV of melodic minor: no foreign tone
        {"D:maj6", "A minor", F::MajorTonic},
        {"Eb:maj", "A minor", F::SecondaryDominant},        // a fifth above G#, Eb outside
        {"E:maj/3", "A minor", F::Dominant},
        {"E:7/b7", "A minor", F::Seventh},
        {"E:min/b3", "A minor", F::MinorSixth},
        {"F:maj/3", "A minor", F::NaturalMinor},
        {"F:maj6", "A minor", F::MajorTonic},
        {"F:maj7", "A minor", F::Seventh},
        {"F#:maj", "A minor", F::SecondaryDominant},        // V/ii: A# outside
        {"F#:dim", "A minor", F::DiminishedSeventh},
        {"G:maj/5", "A minor", F::NaturalMinor},
        {"G:7", "A minor", F::Seventh},                     // VII7 = V7/III: every tone in the minor union
        {"G#:dim", "A minor", F::DiminishedSeventh},
        {"G#:hdim7", "A minor", F::Seventh},
        {"Bb:7", "A minor", F::Seventh},                    // bII7: not maj, not a fifth above a degree
        // other keys
        {"Bb:7", "Eb major", F::Seventh},
        {"F:7", "Eb major", F::SecondaryDominant},
        {"E:maj", "Eb major", F::NeapolitanSixth},
        {"Ab:maj7", "Eb major", F::MajorSubdominantSeventh},
        {"Ab:maj6", "Eb major", F::AddedSixthMajor},
        {"F:min7/b3", "Eb major", F::AddedSixthMajor},
        {"G#:7", "C# minor", F::Seventh},
        {"D:maj/3", "C# minor", F::NeapolitanSixth},
        {"A:maj", "C# minor", F::NaturalMinor},
        {"E:maj", "C# minor", F::NaturalMinor},
        {"F#:min", "C# minor", F::NaturalMinor},
        {"F#:min6", "C# minor", F::AddedSixthMinor},
        {"D#:hdim7/b3", "C# minor", F::AddedSixthMinor},
        {"D#:dim", "C# minor", F::NaturalMinor},
        {"C#:maj", "C# minor", F::MajorTonic},
        {"C#:7", "C# minor", F::SecondaryDominant},
        {"D:maj", "G major", F::Dominant},
        {"C:maj", "G major", F::MajorSubdominant},
        {"A:7", "G major", F::SecondaryDominant},
        {"B:min/b3", "G major", F::MinorSixth},
        {"N", "F# major", F::None},
        {"Bb:maj", "F minor", F::MajorTonic},               // IV of melodic minor (D in the union): fallback
    };
    ASSERT_GE(cases.size(), 60u);
    for (const Example& e : cases) {
        const Chord c = chordOf(e.chord);
        const Key k = keyOf(e.key);
        EXPECT_EQ(functionId(classify(c, k)), functionId(e.expected)) << describe(c, k);
    }
}

// ------------------------------------------------------------------ independent reading over everything

// A second reading of harmony.md, written as a list of (row, predicate) in the
// page's order, used to check classify() over every chord and key.
struct Reading {
    int d = 0;                  // root above the tonic
    Q q = Q::None;              // quality, sus read as maj
    bool minor = false;
    int bassAbove = 0;          // bass above the root
    PitchClassMask tonesAboveTonic = 0;   // the quality's tones, relative to the tonic
    PitchClassMask scale = 0;   // relative to the tonic
};

bool in(PitchClassMask m, int i) { return ((m >> (((i % 12) + 12) % 12)) & 1u) != 0; }

struct Row {
    F function;
    std::function<bool(const Reading&)> applies;
};

const std::vector<Row>& referenceRows() {
    auto is = [](const Reading& r, std::initializer_list<Q> qs) {
        for (Q q : qs)
            if (r.q == q) return true;
        return false;
    };
    static const std::vector<Row> rows = {
        {F::DiminishedSeventh, [=](const Reading& r) { return r.q == Q::Dim7; }},
        {F::Augmented, [=](const Reading& r) { return r.q == Q::Aug; }},
        {F::NeapolitanSixth, [=](const Reading& r) { return r.d == 1 && r.q == Q::Maj; }},
        {F::SecondaryDominant,
         [=](const Reading& r) {
             if (!is(r, {Q::Maj, Q::Dom7}) || (r.d == 0 && r.q == Q::Maj)) return false;
             bool aboveDegree = false;
             for (int s = 1; s < 12; ++s)
                 if (in(r.scale, s) && (s + 7) % 12 == r.d) aboveDegree = true;
             const bool foreign = (r.tonesAboveTonic & ~r.scale & 0xFFF) != 0;
             return aboveDegree && foreign;
         }},
        {F::Seventh, [=](const Reading& r) { return r.d == 7 && r.q == Q::Dom7; }},
        {F::Dominant, [=](const Reading& r) { return r.d == 7 && r.q == Q::Maj; }},
        {F::MajorSubdominantSeventh, [=](const Reading& r) { return !r.minor && r.d == 5 && r.q == Q::Maj7; }},
        {F::AddedSixthMajor, [=](const Reading& r) { return !r.minor && r.d == 5 && r.q == Q::Maj6; }},
        {F::AddedSixthMinor, [=](const Reading& r) { return r.minor && r.d == 5 && r.q == Q::Min6; }},
        {F::MajorSubdominant, [=](const Reading& r) { return !r.minor && r.d == 5 && r.q == Q::Maj; }},
        {F::MajorTonic, [=](const Reading& r) { return r.d == 0 && is(r, {Q::Maj, Q::Maj6, Q::Maj7}); }},
        {F::MinorTonic, [=](const Reading& r) { return r.minor && r.d == 0 && is(r, {Q::Min, Q::Min6, Q::Min7}); }},
        {F::MinorSixth, [=](const Reading& r) { return r.q == Q::Min && r.bassAbove == 3; }},
        {F::NaturalMinor,
         [=](const Reading& r) {
             if (!r.minor) return false;
             return (r.d == 7 && r.q == Q::Min) || (r.d == 3 && r.q == Q::Maj) || (r.d == 8 && r.q == Q::Maj) ||
                    (r.d == 10 && r.q == Q::Maj) || (r.d == 5 && r.q == Q::Min) || (r.d == 2 && r.q == Q::Dim);
         }},
        {F::Seventh, [=](const Reading& r) { return is(r, {Q::Maj7, Q::Min7, Q::Hdim7, Q::Dom7}); }},
        {F::DiminishedSeventh, [=](const Reading& r) { return r.q == Q::Dim; }},
        {F::MinorTonic, [=](const Reading& r) { return is(r, {Q::Min, Q::Min6}); }},
        {F::MajorTonic, [=](const Reading& r) { return is(r, {Q::Maj, Q::Maj6}); }},
    };
    return rows;
}

F referenceClassify(const Chord& chord, const Key& key) {
    if (chord.isNoChord()) return F::None;
    const int t = key.tonic;
    int root = chord.root;
    Q q = chord.quality;
    int bassAbove = chord.bassInterval();
    // Sixte ajoutee: spelled as ii7 over the subdominant (major) or ii%7 over it (minor).
    const int sub = (t + 5) % 12;
    const int ii = (t + 2) % 12;
    if (root == ii && chord.bassPitchClass() == sub && q == (key.minor ? Q::Hdim7 : Q::Min7)) {
        root = sub;
        q = key.minor ? Q::Min6 : Q::Maj6;
        bassAbove = 0;
    }
    if (q == Q::Sus2 || q == Q::Sus4) q = Q::Maj;
    Reading r;
    r.d = ((root - t) % 12 + 12) % 12;
    r.q = q;
    r.minor = key.minor;
    r.bassAbove = bassAbove;
    const std::vector<int> major = {0, 2, 4, 5, 7, 9, 11};
    const std::vector<int> minorUnion = {0, 2, 3, 5, 7, 8, 9, 10, 11};
    for (int s : key.minor ? minorUnion : major) r.scale = static_cast<PitchClassMask>(r.scale | (1u << s));
    for (int i = 0; i < 12; ++i)
        if (in(qualityIntervals(q), i)) r.tonesAboveTonic = static_cast<PitchClassMask>(r.tonesAboveTonic | (1u << ((r.d + i) % 12)));
    for (const Row& row : referenceRows())
        if (row.applies(r)) return row.function;
    ADD_FAILURE() << "no row for " << describe(chord, key);
    return F::None;
}

TEST(HarmonicFunction, AgreesWithAnIndependentReadingOverEveryChordAndKey) {
    int checked = 0;
    for (int t = 0; t < 12; ++t) {
        for (bool minor : {false, true}) {
            const Key k{t, minor};
            EXPECT_EQ(classify(Chord{}, k), F::None);
            for (int root = 0; root < 12; ++root) {
                for (Q q : kChordQualities) {
                    for (int bass = 0; bass < 12; ++bass) {
                        const Chord c = makeChord(root, q, bass);
                        const F got = classify(c, k);
                        ASSERT_EQ(functionId(got), functionId(referenceClassify(c, k))) << describe(c, k);
                        EXPECT_NE(got, F::None);
                        // Transposing chord and key together keeps the function.
                        ASSERT_EQ(got, classify(transposed(c, 5), Key{(t + 5) % 12, minor})) << describe(c, k);
                        ++checked;
                    }
                }
            }
        }
    }
    EXPECT_EQ(checked, 24 * 12 * 13 * 12);
}

}  // namespace
}  // namespace swarmpaint::music
