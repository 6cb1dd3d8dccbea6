#include "swarmpaint/music/chord.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarmpaint::music {
namespace {

using Q = ChordQuality;

PitchClassMask mask(std::initializer_list<int> pcs) {
    unsigned m = 0;
    for (int pc : pcs) m |= 1u << pc;
    return static_cast<PitchClassMask>(m);
}

// Parses a label the test expects to be well formed.
Chord parsed(std::string_view label) {
    const std::optional<Chord> c = parseHarte(label);
    EXPECT_TRUE(c.has_value()) << label;
    return c.value_or(Chord{});
}

// ------------------------------------------------------------------ Chord

TEST(Chord, DefaultIsNoChord) {
    const Chord n;
    EXPECT_TRUE(n.isNoChord());
    EXPECT_EQ(n.pitchClasses(), 0);
    EXPECT_EQ(n.bassInterval(), 0);
    EXPECT_EQ(n.bassPitchClass(), -1);
    EXPECT_TRUE((Chord{3, Q::None, 5}.isNoChord()));
    EXPECT_TRUE((Chord{-1, Q::Maj, -1}.isNoChord()));
    EXPECT_EQ(n, (Chord{4, Q::None, 7}));
    EXPECT_NE(n, makeChord(0, Q::Maj));
}

TEST(Chord, PitchClassesAndBass) {
    EXPECT_EQ(makeChord(0, Q::Maj).pitchClasses(), mask({0, 4, 7}));
    EXPECT_EQ(makeChord(9, Q::Min, 3).pitchClasses(), mask({9, 0, 4}));
    EXPECT_EQ(makeChord(7, Q::Dom7, 7).pitchClasses(), mask({7, 11, 2, 5}));
    EXPECT_EQ(makeChord(11, Q::Dim7).pitchClasses(), mask({11, 2, 5, 8}));
    EXPECT_EQ(makeChord(6, Q::Hdim7).pitchClasses(), mask({6, 9, 0, 4}));
    EXPECT_EQ(makeChord(3, Q::Maj6).pitchClasses(), mask({3, 7, 10, 0}));
    EXPECT_EQ(makeChord(0, Q::Sus2).pitchClasses(), mask({0, 2, 7}));
    EXPECT_EQ(makeChord(0, Q::Sus4).pitchClasses(), mask({0, 5, 7}));
    EXPECT_EQ(makeChord(0, Q::Aug).pitchClasses(), mask({0, 4, 8}));
    // A bass outside the chord sounds too.
    EXPECT_EQ(makeChord(0, Q::Maj, 2).pitchClasses(), mask({0, 2, 4, 7}));

    const Chord aMinFirst{9, Q::Min, 0};
    EXPECT_EQ(aMinFirst.bassInterval(), 3);
    EXPECT_EQ(aMinFirst.bassPitchClass(), 0);
    EXPECT_EQ(aMinFirst, makeChord(9, Q::Min, 3));
    EXPECT_EQ((Chord{0, Q::Maj, -1}).bassInterval(), 0);
    EXPECT_EQ((Chord{0, Q::Maj, -1}).bassPitchClass(), 0);
    // Root position: bass -1 and bass = root are the same chord.
    EXPECT_EQ((Chord{2, Q::Min7, -1}), (Chord{2, Q::Min7, 2}));
    EXPECT_NE((Chord{2, Q::Min7, 2}), (Chord{2, Q::Min7, 5}));
    EXPECT_NE((Chord{2, Q::Min7, 2}), (Chord{2, Q::Min, 2}));
    EXPECT_NE((Chord{2, Q::Min7, 2}), (Chord{3, Q::Min7, 3}));
    EXPECT_EQ(makeChord(14, Q::Maj, -8), makeChord(2, Q::Maj, 4));
}

TEST(Chord, QualityTables) {
    for (Q q : kChordQualities) {
        EXPECT_TRUE(qualityIntervals(q) & 1u) << qualityShorthand(q);
        // Each of our shorthands reads back as itself.
        const std::string label = "C:" + std::string(qualityShorthand(q));
        EXPECT_EQ(parsed(label), makeChord(0, q)) << label;
    }
    EXPECT_EQ(qualityShorthand(Q::None), "N");
    EXPECT_EQ(qualityIntervals(Q::None), 0);
}

// ------------------------------------------------------------------ toHarte

TEST(Harte, WritesLabels) {
    EXPECT_EQ(toHarte(makeChord(0, Q::Maj)), "C:maj");
    EXPECT_EQ(toHarte(makeChord(9, Q::Min, 3)), "A:min/b3");
    EXPECT_EQ(toHarte(makeChord(7, Q::Dom7, 7)), "G:7/5");
    EXPECT_EQ(toHarte(makeChord(7, Q::Dom7, 4)), "G:7/3");
    EXPECT_EQ(toHarte(makeChord(7, Q::Dom7, 10)), "G:7/b7");
    EXPECT_EQ(toHarte(makeChord(11, Q::Dim7)), "B:dim7");
    EXPECT_EQ(toHarte(makeChord(11, Q::Dim7, 9)), "B:dim7/bb7");
    EXPECT_EQ(toHarte(makeChord(11, Q::Dim7, 6)), "B:dim7/b5");
    EXPECT_EQ(toHarte(makeChord(6, Q::Hdim7)), "F#:hdim7");
    EXPECT_EQ(toHarte(makeChord(3, Q::Maj6)), "Eb:maj6");
    EXPECT_EQ(toHarte(makeChord(3, Q::Maj6, 9)), "Eb:maj6/6");
    EXPECT_EQ(toHarte(makeChord(1, Q::Min)), "C#:min");
    EXPECT_EQ(toHarte(makeChord(8, Q::Aug, 8)), "Ab:aug/#5");
    EXPECT_EQ(toHarte(makeChord(10, Q::Maj7, 11)), "Bb:maj7/7");
    EXPECT_EQ(toHarte(makeChord(4, Q::Dim, 6)), "E:dim/b5");
    EXPECT_EQ(toHarte(makeChord(2, Q::Min6)), "D:min6");
    EXPECT_EQ(toHarte(makeChord(2, Q::Min7, 3)), "D:min7/b3");
    EXPECT_EQ(toHarte(makeChord(0, Q::Sus2, 2)), "C:sus2/2");
    EXPECT_EQ(toHarte(makeChord(7, Q::Sus4, 5)), "G:sus4/4");
    // Basses outside the chord: plain interval names.
    EXPECT_EQ(toHarte(makeChord(0, Q::Maj, 3)), "C:maj/b3");
    EXPECT_EQ(toHarte(makeChord(2, Q::Min, 2)), "D:min/2");
    EXPECT_EQ(toHarte(makeChord(7, Q::Dom7, 1)), "G:7/b2");
    EXPECT_EQ(toHarte(makeChord(0, Q::Maj, 8)), "C:maj/b6");
    EXPECT_EQ(toHarte(Chord{}), "N");
}

TEST(Harte, RootSpelling) {
    const std::vector<std::string> names = {"C", "C#", "D", "Eb", "E", "F", "F#", "G", "Ab", "A", "Bb", "B"};
    for (int pc = 0; pc < 12; ++pc) {
        EXPECT_EQ(pitchClassName(pc), names[static_cast<std::size_t>(pc)]);
        EXPECT_EQ(toHarte(makeChord(pc, Q::Maj)), names[static_cast<std::size_t>(pc)] + ":maj");
    }
}

TEST(Harte, RoundTripEveryRootQualityAndInversion) {
    int chordToneInversions = 0;
    for (int root = 0; root < 12; ++root) {
        for (Q q : kChordQualities) {
            for (int bass = 0; bass < 12; ++bass) {
                const Chord c = makeChord(root, q, bass);
                const std::string label = toHarte(c);
                const std::optional<Chord> back = parseHarte(label);
                ASSERT_TRUE(back.has_value()) << label;
                EXPECT_EQ(*back, c) << label;
                EXPECT_EQ(back->root, root) << label;
                EXPECT_EQ(back->bassInterval(), bass) << label;
                EXPECT_EQ(toHarte(*back), label);
                if ((qualityIntervals(q) >> bass) & 1u) ++chordToneInversions;
            }
        }
    }
    // 12 roots x (6 triads x 3 + 7 four-note chords x 4) chord tones in the bass.
    EXPECT_EQ(chordToneInversions, 12 * (6 * 3 + 7 * 4));
    EXPECT_EQ(parsed("N"), Chord{});
    EXPECT_EQ(toHarte(parsed("N")), "N");
}

// ------------------------------------------------------------------ parseHarte

TEST(Harte, ParsesCorpusStructuralLabels) {
    // Label forms as they appear in the evaluation corpus's chords.lab.
    EXPECT_EQ(parsed("C:maj"), makeChord(0, Q::Maj));
    EXPECT_EQ(parsed("F:maj/3"), makeChord(5, Q::Maj, 4));
    EXPECT_EQ(parsed("G:maj/5"), makeChord(7, Q::Maj, 7));
    EXPECT_EQ(parsed("C:7/3"), makeChord(0, Q::Dom7, 4));
    EXPECT_EQ(parsed("Bb:7/b7"), makeChord(10, Q::Dom7, 10));
    EXPECT_EQ(parsed("E:dim/b5"), makeChord(4, Q::Dim, 6));
    EXPECT_EQ(parsed("C#:dim/b3"), makeChord(1, Q::Dim, 3));
    EXPECT_EQ(parsed("A:min/b3"), makeChord(9, Q::Min, 3));
    EXPECT_EQ(parsed("D:min/5"), makeChord(2, Q::Min, 7));
    EXPECT_EQ(parsed("B:dim7/bb7"), makeChord(11, Q::Dim7, 9));
    EXPECT_EQ(parsed("G#:dim7/b5"), makeChord(8, Q::Dim7, 6));
    EXPECT_EQ(parsed("F#:hdim7/b3"), makeChord(6, Q::Hdim7, 3));
    EXPECT_EQ(parsed("D:min7/b7"), makeChord(2, Q::Min7, 10));
    EXPECT_EQ(parsed("Eb:maj7/7"), makeChord(3, Q::Maj7, 11));
    EXPECT_EQ(parsed("Ab:aug/3"), makeChord(8, Q::Aug, 4));
    EXPECT_EQ(parsed("E:aug/#5"), makeChord(4, Q::Aug, 8));
    // Basses that are not chord tones (figured-bass readings).
    EXPECT_EQ(parsed("F:maj/b3"), makeChord(5, Q::Maj, 3));
    EXPECT_EQ(parsed("G:maj/2"), makeChord(7, Q::Maj, 2));
    EXPECT_EQ(parsed("A:min/4"), makeChord(9, Q::Min, 5));
    EXPECT_EQ(parsed("D:7/b2"), makeChord(2, Q::Dom7, 1));
    EXPECT_EQ(parsed("G:7/4"), makeChord(7, Q::Dom7, 5));
    EXPECT_EQ(parsed("C:maj/b6"), makeChord(0, Q::Maj, 8));
    // Augmented sixths as the corpus spells them, and augmented sevenths.
    EXPECT_EQ(parsed("Ab:7"), makeChord(8, Q::Dom7));              // German sixth in C
    EXPECT_EQ(parsed("Ab:(3,b7)"), makeChord(8, Q::Dom7));         // Italian sixth in C
    EXPECT_EQ(parsed("Ab:(3,b7)/3"), makeChord(8, Q::Dom7, 4));
    EXPECT_EQ(parsed("Ab:(3,b5,b7)"), makeChord(8, Q::Dom7));      // French sixth in C
    EXPECT_EQ(parsed("C:(3,#5,b7)"), makeChord(0, Q::Aug));
    EXPECT_EQ(parsed("C:(3,#5,b7)/#5"), makeChord(0, Q::Aug, 8));
    EXPECT_EQ(parsed("C:(3,#5,b7)/b7"), makeChord(0, Q::Aug, 10));
    EXPECT_EQ(parsed("C:(3,#5,7)"), makeChord(0, Q::Aug));
    EXPECT_EQ(parsed("F:(3,7)"), makeChord(5, Q::Maj7));
    EXPECT_EQ(parsed("N"), Chord{});
}

TEST(Harte, ParsesSurfaceLabelsToNearestQuality) {
    // chords_surface.lab forms: suspensions and added tones.
    EXPECT_EQ(parsed("G:(4,6)"), makeChord(7, Q::Sus4));            // 6-4 suspension
    EXPECT_EQ(parsed("G:(4,5)"), makeChord(7, Q::Sus4));
    EXPECT_EQ(parsed("G:(4,b6)"), makeChord(7, Q::Sus4));
    EXPECT_EQ(parsed("G:(4,5,b7)"), makeChord(7, Q::Dom7));         // 7sus4
    EXPECT_EQ(parsed("G:(4,5,b7)/5"), makeChord(7, Q::Dom7, 7));
    EXPECT_EQ(parsed("C:(2,4,5)"), makeChord(0, Q::Sus4));
    EXPECT_EQ(parsed("C:(2,5)"), makeChord(0, Q::Sus2));
    EXPECT_EQ(parsed("C:(2,3,5)/3"), makeChord(0, Q::Maj, 4));
    EXPECT_EQ(parsed("D:(2,b3,5)/b3"), makeChord(2, Q::Min, 3));
    EXPECT_EQ(parsed("B:(b2,b3,b5)/b3"), makeChord(11, Q::Dim, 3));
    EXPECT_EQ(parsed("B:(b2,b3,b5,6)/b5"), makeChord(11, Q::Dim7, 6));
    EXPECT_EQ(parsed("G:(b2,3,5,b7)"), makeChord(7, Q::Dom7));
    EXPECT_EQ(parsed("C:(3,6)/3"), makeChord(0, Q::Maj6, 4));
    EXPECT_EQ(parsed("C:(b3,3,5)"), makeChord(0, Q::Maj));          // b3 beside 3 reads as #9
    EXPECT_EQ(parsed("C:(3,b5)"), makeChord(0, Q::Maj));
    EXPECT_EQ(parsed("C:(b3,5,b6)/b3"), makeChord(0, Q::Min, 3));
    EXPECT_EQ(parsed("C:minmaj7/b3"), makeChord(0, Q::Min, 3));      // minmaj7 reads as min
    EXPECT_EQ(parsed("C:minmaj7"), makeChord(0, Q::Min));
    EXPECT_EQ(parsed("C:maj6/5"), makeChord(0, Q::Maj6, 7));
    EXPECT_EQ(parsed("A:min6/6"), makeChord(9, Q::Min6, 9));
}

TEST(Harte, ParsesOtherHarteForms) {
    EXPECT_EQ(parsed("C"), makeChord(0, Q::Maj));                    // no shorthand: maj
    EXPECT_EQ(parsed("C/5"), makeChord(0, Q::Maj, 7));
    EXPECT_EQ(parsed("Db/3"), makeChord(1, Q::Maj, 4));
    EXPECT_EQ(parsed("C:(1,5)"), makeChord(0, Q::Maj));              // power chord
    EXPECT_EQ(parsed("C:5"), makeChord(0, Q::Maj));
    EXPECT_EQ(parsed("C:1"), makeChord(0, Q::Maj));
    EXPECT_EQ(parsed("G:9"), makeChord(7, Q::Dom7));
    EXPECT_EQ(parsed("G:11"), makeChord(7, Q::Dom7));
    EXPECT_EQ(parsed("G:13"), makeChord(7, Q::Dom7));
    EXPECT_EQ(parsed("G:7(b9)"), makeChord(7, Q::Dom7));
    EXPECT_EQ(parsed("G:7(#9)"), makeChord(7, Q::Dom7));
    EXPECT_EQ(parsed("C:maj9"), makeChord(0, Q::Maj7));
    EXPECT_EQ(parsed("C:maj13"), makeChord(0, Q::Maj7));
    EXPECT_EQ(parsed("D:min9"), makeChord(2, Q::Min7));
    EXPECT_EQ(parsed("D:min11"), makeChord(2, Q::Min7));
    EXPECT_EQ(parsed("D:min13"), makeChord(2, Q::Min7));
    EXPECT_EQ(parsed("C:(3,5,b7)"), makeChord(0, Q::Dom7));
    EXPECT_EQ(parsed("C:(3,b7)"), makeChord(0, Q::Dom7));
    EXPECT_EQ(parsed("C:(b3,b5,bb7)"), makeChord(0, Q::Dim7));
    EXPECT_EQ(parsed("C:(b3,b5,b7)"), makeChord(0, Q::Hdim7));
    EXPECT_EQ(parsed("C:maj(b7)"), makeChord(0, Q::Dom7));
    EXPECT_EQ(parsed("C:maj(*5)"), makeChord(0, Q::Maj));
    EXPECT_EQ(parsed("C:min(*b3)"), makeChord(0, Q::Maj));            // just root and fifth
    EXPECT_EQ(parsed("C:7(*3)"), makeChord(0, Q::Dom7));
    EXPECT_EQ(parsed("C:sus4(b7)"), makeChord(0, Q::Dom7));
    EXPECT_EQ(parsed("C:maj(9)"), makeChord(0, Q::Maj));
    EXPECT_EQ(parsed("C:maj/9"), makeChord(0, Q::Maj, 2));
    EXPECT_EQ(parsed("C:maj7/13"), makeChord(0, Q::Maj7, 9));
    EXPECT_EQ(parsed("Cb:maj"), makeChord(11, Q::Maj));
    EXPECT_EQ(parsed("B#:min"), makeChord(0, Q::Min));
    EXPECT_EQ(parsed("Ebb:maj"), makeChord(2, Q::Maj));
    EXPECT_EQ(parsed("F##:7"), makeChord(7, Q::Dom7));
    EXPECT_EQ(parsed("Gb:maj/##4"), makeChord(6, Q::Maj, 7));
    EXPECT_EQ(parsed("X"), Chord{});
    EXPECT_EQ(parsed("  A:min/b3\t"), makeChord(9, Q::Min, 3));
    EXPECT_EQ(parsed("N\n"), Chord{});
}

TEST(Harte, RejectsMalformedLabels) {
    for (std::string_view bad : {"", " ", "H:maj", "c:maj", "C:", "C::maj", "C:foo", "C:Maj", "C:maj/", "C:maj/x",
                                 "C:maj/E", "C:maj/0", "C:maj/14", "C:maj/b", "C:(3,5", "C:()", "C:(3,,5)",
                                 "C:(0)", "C:(3,5))", "C:maj)", "C:maj(3)x", "C:maj7 /3", "C maj", "N:maj",
                                 "NC", "x", "C:(*)", "C:maj/3/5", "#:maj", "C:maj(3"}) {
        EXPECT_FALSE(parseHarte(bad).has_value()) << '"' << bad << '"';
    }
}

// ------------------------------------------------------------------ keys

TEST(Key, WritesScorerFormat) {
    const std::vector<std::string> major = {"C", "Db", "D", "Eb", "E", "F", "F#", "G", "Ab", "A", "Bb", "B"};
    const std::vector<std::string> minor = {"C", "C#", "D", "Eb", "E", "F", "F#", "G", "G#", "A", "Bb", "B"};
    for (int pc = 0; pc < 12; ++pc) {
        EXPECT_EQ(toString(Key{pc, false}), major[static_cast<std::size_t>(pc)] + " major");
        EXPECT_EQ(toString(Key{pc, true}), minor[static_cast<std::size_t>(pc)] + " minor");
    }
    EXPECT_EQ(toString(Key{}), "C major");
    EXPECT_EQ(toString(Key{10, false}), "Bb major");
    EXPECT_EQ(toString(Key{1, true}), "C# minor");
    EXPECT_EQ(toString(Key{6, false}), "F# major");
    EXPECT_EQ(toString(Key{3, true}), "Eb minor");
}

TEST(Key, RoundTrip) {
    for (int pc = 0; pc < 12; ++pc) {
        for (bool minor : {false, true}) {
            const Key k{pc, minor};
            const std::optional<Key> back = parseKey(toString(k));
            ASSERT_TRUE(back.has_value()) << toString(k);
            EXPECT_EQ(*back, k) << toString(k);
        }
    }
}

TEST(Key, ParsesVariants) {
    auto key = [](std::string_view text) {
        const std::optional<Key> k = parseKey(text);
        EXPECT_TRUE(k.has_value()) << text;
        return k.value_or(Key{-1, false});
    };
    EXPECT_EQ(key("C major"), (Key{0, false}));
    EXPECT_EQ(key("c minor"), (Key{0, true}));
    EXPECT_EQ(key("Bb"), (Key{10, false}));
    EXPECT_EQ(key("F#m"), (Key{6, true}));
    EXPECT_EQ(key("A:minor"), (Key{9, true}));
    EXPECT_EQ(key("A:min"), (Key{9, true}));
    EXPECT_EQ(key("Db:maj"), (Key{1, false}));
    EXPECT_EQ(key("C# minor"), (Key{1, true}));
    EXPECT_EQ(key("Gb major"), (Key{6, false}));
    EXPECT_EQ(key("D# minor"), (Key{3, true}));
    EXPECT_EQ(key("Eb MAJOR"), (Key{3, false}));
    EXPECT_EQ(key("e Minor"), (Key{4, true}));
    EXPECT_EQ(key("EM"), (Key{4, false}));
    EXPECT_EQ(key("Ebm"), (Key{3, true}));
    EXPECT_EQ(key("Bbmin"), (Key{10, true}));
    EXPECT_EQ(key("Cb major"), (Key{11, false}));
    EXPECT_EQ(key("  G major "), (Key{7, false}));
    // A bare tonic: upper case is major, lower case minor (DCML convention).
    EXPECT_EQ(key("A"), (Key{9, false}));
    EXPECT_EQ(key("a"), (Key{9, true}));
    EXPECT_EQ(key("f#"), (Key{6, true}));
    EXPECT_EQ(key("bb"), (Key{10, true}));
}

TEST(Key, RejectsMalformed) {
    for (std::string_view bad : {"", "  ", "H major", "C majr", "C# dorian", "major", "C major minor", "C: major",
                                 "C  :minor", "1 major", "Cmm", "C mM"}) {
        EXPECT_FALSE(parseKey(bad).has_value()) << '"' << bad << '"';
    }
}

}  // namespace
}  // namespace swarmpaint::music
