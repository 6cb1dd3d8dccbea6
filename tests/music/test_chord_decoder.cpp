// The chord HMM on chroma the tests make: clean and noisy chord frames,
// inversions, silence, and the causal decoder against the offline one.
#include "swarmpaint/music/chord_decoder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <random>

namespace swarmpaint::music {
namespace {

constexpr double kHop = 2048.0 / 44100.0;   // s

// Chroma of a chord: its tones at 1 (the bass a little louder in treble),
// the bass note alone in the bass chroma, plus uniform noise.
ChromaFrame chordFrame(const Chord& c, double time, double noise, std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, static_cast<float>(noise));
    ChromaFrame f;
    f.time = time;
    f.energy = 0.1f;
    const PitchClassMask tones = c.pitchClasses();
    for (int i = 0; i < 12; ++i) {
        const auto k = static_cast<std::size_t>(i);
        f.treble[k] = ((tones >> i) & 1u ? 1.0f : 0.0f) + u(rng);
        f.bass[k] = (i == c.bassPitchClass() ? 1.0f : 0.0f) + u(rng);
    }
    return f;
}

struct Piece {
    std::vector<ChromaFrame> frames;
    std::vector<Chord> truth;   // per frame
};

Piece progression(const std::vector<Chord>& chords, double secondsEach, double noise, unsigned seed) {
    std::mt19937 rng(seed);
    Piece p;
    const int per = static_cast<int>(secondsEach / kHop);
    for (const Chord& c : chords) {
        for (int k = 0; k < per; ++k) {
            p.frames.push_back(chordFrame(c, static_cast<double>(p.frames.size()) * kHop, noise, rng));
            p.truth.push_back(c);
        }
    }
    return p;
}

// Share of frames whose decoded chord equals the truth.
double frameAccuracy(const std::vector<ChordSegment>& segs, const Piece& p) {
    std::size_t right = 0;
    for (std::size_t k = 0; k < p.frames.size(); ++k) {
        const double t = p.frames[k].time;
        for (const auto& s : segs) {
            if (t >= s.start && t < s.end) {
                right += s.chord == p.truth[k];
                break;
            }
        }
    }
    return static_cast<double>(right) / static_cast<double>(p.frames.size());
}

std::vector<Chord> allChords() {
    std::vector<Chord> out;
    for (ChordQuality q : {ChordQuality::Maj, ChordQuality::Min, ChordQuality::Dom7, ChordQuality::Maj7,
                           ChordQuality::Min7, ChordQuality::Dim, ChordQuality::Dim7, ChordQuality::Hdim7}) {
        for (int root = 0; root < 12; root += 5) out.push_back(makeChord(root % 12, q));
    }
    return out;
}

// toneSupport against hand counts (kSoundingShare 0.25 of the strongest tone).
TEST(ChordDecoder, ToneSupportCountsTheChordsTonesThatSound) {
    const Chord cMajor = makeChord(0, ChordQuality::Maj);
    ChromaFrame f;
    EXPECT_EQ(toneSupport(f, cMajor), 0.0);                        // silence shows no chord
    EXPECT_EQ(toneSupport(f, Chord{}), 1.0);                       // N has nothing to show
    f.treble[0] = 1.0f;                                            // C alone
    EXPECT_NEAR(toneSupport(f, cMajor), 1.0 / 3.0, 1e-9);
    f.bass[7] = 0.5f;                                              // + G in the bass: an open fifth
    EXPECT_NEAR(toneSupport(f, cMajor), 2.0 / 3.0, 1e-9);
    f.treble[4] = 0.125f;                                          // + a faint E: half of 0.25
    EXPECT_NEAR(toneSupport(f, cMajor), (1.0 + 0.5 + 1.0) / 3.0, 1e-6);
    f.treble[4] = 0.6f;                                            // every tone sounds
    EXPECT_NEAR(toneSupport(f, cMajor), 1.0, 1e-9);
    f.treble[2] = 5.0f;                                            // a loud D outside the chord
    EXPECT_NEAR(toneSupport(f, cMajor), 1.0, 1e-9);                // does not count against it
    EXPECT_NEAR(toneSupport(f, makeChord(0, ChordQuality::Dom7)), 3.0 / 4.0, 1e-9);   // no Bb
}

// A span decoder's confidence: near 1 for a full chord, at most about a half
// when only one of its tones sounds.
TEST(ChordDecoder, ALoneNoteIsNotASureChord) {
    const ChordModel model(ChordModelConfig{});
    std::mt19937 rng(1);
    const Chord cMajor = makeChord(0, ChordQuality::Maj);
    auto segmentsOf = [&](auto frameOf) {
        std::vector<ChromaFrame> frames;
        for (int k = 0; k < 100; ++k) frames.push_back(frameOf(static_cast<double>(k) * kHop));
        const auto spans = poolChroma(frames, spanBoundaries({}, frames.back().time + kHop, 1, 0.5));
        return decodeChordSpansPosterior(model, spans);
    };
    const auto full = segmentsOf([&](double t) { return chordFrame(cMajor, t, 0.02, rng); });
    ASSERT_EQ(full.size(), 1u);
    EXPECT_GT(full[0].confidence, 0.9);
    const auto lone = segmentsOf([&](double t) {
        ChromaFrame f;
        f.time = t;
        f.energy = 0.1f;
        f.treble[9] = 1.0f;
        f.bass[9] = 1.0f;
        return f;
    });
    ASSERT_FALSE(lone.empty());
    for (const auto& s : lone) {
        if (!s.chord.isNoChord()) {
            EXPECT_LE(s.confidence, 0.34) << toHarte(s.chord);
        }
    }
}

TEST(ChordDecoder, CleanChromaGivesEveryChord) {
    const ChordModel model;
    const Piece p = progression(allChords(), 1.5, 0.0, 1);
    EXPECT_GE(frameAccuracy(decodeChords(model, p.frames), p), 0.97);
}

// The decoder's machinery with all three seventh chords equally likely, and
// each a little less likely than a triad, and the dim7 as likely as the dim
// triad (the default priors follow tonal music, where the 7 and dim7 chords
// are common and maj7 and min7 rare; they are measured on the dev corpus,
// not here).
ChordModelConfig evenSevenths() {
    ChordModelConfig c;
    c.seventhPrior = c.dominantSeventhPrior = -0.7;
    c.diminishedSeventhPrior = c.diminishedPrior;
    return c;
}

TEST(ChordDecoder, NoisyChromaStillGivesTheChords) {
    const ChordModel model(evenSevenths());
    const Piece p = progression(allChords(), 1.5, 0.5, 2);
    EXPECT_GE(frameAccuracy(decodeChords(model, p.frames), p), 0.90);
}

TEST(ChordDecoder, InversionsFollowTheBass) {
    const ChordModel model;
    const std::vector<Chord> chords{makeChord(0, ChordQuality::Maj, 4), makeChord(7, ChordQuality::Dom7, 7),
                                    makeChord(9, ChordQuality::Min, 3), makeChord(5, ChordQuality::Maj, 0)};
    const Piece p = progression(chords, 1.5, 0.2, 3);
    const auto segs = decodeChords(model, p.frames);
    EXPECT_GE(frameAccuracy(segs, p), 0.93);
    bool sawSlash = false;
    for (const auto& s : segs) sawSlash = sawSlash || toHarte(s.chord) == "C:maj/3";
    EXPECT_TRUE(sawSlash);
}

TEST(ChordDecoder, TriadIsNotReadAsASeventh) {
    const ChordModel model;
    const Piece p = progression({makeChord(7, ChordQuality::Maj), makeChord(2, ChordQuality::Min)}, 2.0, 0.1, 4);
    EXPECT_GE(frameAccuracy(decodeChords(model, p.frames), p), 0.95);
}

// Index of `c` among the model's states.
std::size_t stateOf(const ChordModel& model, const Chord& c) {
    for (std::size_t s = 0; s < model.stateCount(); ++s)
        if (model.chord(s) == c) return s;
    ADD_FAILURE() << toHarte(c) << " is no state";
    return 0;
}

// The seventh is one voice over a doubled triad: G B D with F at a third of
// their strength, over G. With the tones beyond the triad weighing 0.7 of
// the others, G:7 gains on G:maj against equal weights (its profile asks less
// of the F and more of G B D); the symmetric dim7 is left as it was.
// Tolerance: 0.05 of log-likelihood per frame (the gain here is 0.13).
TEST(ChordDecoder, AToneBeyondTheTriadWeighsLessInItsProfile) {
    ChordModelConfig equal;
    equal.extensionToneWeight = 1.0;
    const ChordModel lighter, flat(equal);
    ASSERT_DOUBLE_EQ(lighter.config().extensionToneWeight, 0.7);
    ChromaFrame f;
    f.treble = {0, 0, 0.9f, 0, 0, 0.3f, 0, 0.9f, 0, 0, 0, 0.9f};   // D F G B
    f.bass[7] = 1.0f;
    f.energy = 0.1f;
    std::vector<double> a(lighter.stateCount()), b(flat.stateCount());
    lighter.emissions(f, a);
    flat.emissions(f, b);
    const Chord g7 = makeChord(7, ChordQuality::Dom7), g = makeChord(7, ChordQuality::Maj);
    const Chord bDim7 = makeChord(11, ChordQuality::Dim7);
    EXPECT_GT(a[stateOf(lighter, g7)] - a[stateOf(lighter, g)], b[stateOf(flat, g7)] - b[stateOf(flat, g)] + 0.05);
    EXPECT_DOUBLE_EQ(a[stateOf(lighter, bDim7)], b[stateOf(flat, bDim7)]);
    // Triads, the diminished one with its flat fifth too, are as they were;
    // the half-diminished seventh and the added sixth are not.
    for (const Chord& c : {g, makeChord(11, ChordQuality::Dim), makeChord(2, ChordQuality::Min)})
        EXPECT_DOUBLE_EQ(a[stateOf(lighter, c)], b[stateOf(flat, c)]) << toHarte(c);
    for (const Chord& c : {makeChord(11, ChordQuality::Hdim7), makeChord(2, ChordQuality::Min6)})
        EXPECT_NE(a[stateOf(lighter, c)], b[stateOf(flat, c)]) << toHarte(c);
}

TEST(ChordDecoder, SilenceIsNoChord) {
    const ChordModel model;
    std::vector<ChromaFrame> frames(40);
    for (std::size_t k = 0; k < frames.size(); ++k) frames[k].time = static_cast<double>(k) * kHop;
    const auto segs = decodeChords(model, frames);
    ASSERT_EQ(segs.size(), 1u);
    EXPECT_TRUE(segs[0].chord.isNoChord());
}

TEST(ChordDecoder, SegmentsTileTheFrames) {
    const ChordModel model;
    const Piece p = progression(allChords(), 1.0, 0.3, 5);
    const auto segs = decodeChords(model, p.frames);
    ASSERT_FALSE(segs.empty());
    EXPECT_NEAR(segs.front().start, 0.0, 1e-12);
    for (std::size_t i = 1; i < segs.size(); ++i) EXPECT_NEAR(segs[i].start, segs[i - 1].end, 1e-9);
    for (const auto& s : segs) {
        EXPECT_GT(s.end, s.start);
        EXPECT_GE(s.confidence, 0.0);
        EXPECT_LE(s.confidence, 1.0);
    }
}

TEST(ChordDecoder, OnlineDecoderIsCloseToOffline) {
    const ChordModel model;
    const Piece p = progression(allChords(), 1.2, 0.5, 6);
    const double offline = frameAccuracy(decodeChords(model, p.frames), p);
    const int lag = static_cast<int>(0.5 / kHop);   // 0.5 s
    const double online = frameAccuracy(decodeChordsOnline(model, p.frames, lag), p);
    EXPECT_GE(online, offline - 0.05);
    // Zero lag still works (a purely causal decision each frame).
    EXPECT_GE(frameAccuracy(decodeChordsOnline(model, p.frames, 0), p), 0.7);
}

TEST(ChordDecoder, OnlineDecidesEveryFrameOnceInOrder) {
    const ChordModel model;
    const Piece p = progression(allChords(), 0.5, 0.3, 7);
    OnlineChordDecoder d(model, 8);
    std::vector<std::pair<std::size_t, std::size_t>> decided;
    for (std::size_t k = 0; k < p.frames.size(); ++k) {
        d.push(p.frames[k], decided);
        EXPECT_EQ(decided.size(), k + 1 > 8 ? k + 1 - 8 : 0u);
    }
    d.finish(decided);
    ASSERT_EQ(decided.size(), p.frames.size());
    for (std::size_t k = 0; k < decided.size(); ++k) EXPECT_EQ(decided[k].first, k);
}

// ---------------------------------------------------------------- spans

// Two beats per chord of `progression(chords, secondsEach, ...)` (whose
// chords last a whole number of frames), just before each chord's first frame.
std::vector<double> beatsOf(const Piece& p, double secondsEach) {
    const double beat = 0.5 * std::floor(secondsEach / kHop) * kHop;
    std::vector<double> b;
    for (double t = -0.5 * kHop; t < p.frames.back().time; t += beat) b.push_back(std::max(0.0, t));
    return b;
}

TEST(ChordSpans, BoundariesCutBeatsAndFillGaps) {
    const std::vector<double> beats{1.0, 1.5, 2.0, 4.0, 4.5};
    const auto b = spanBoundaries(beats, 5.0, 2, 0.6);
    // 0..1 in two spans <= 0.6 s; halves of 1..1.5, 1.5..2; 2..4 cut into
    // max(2, ceil(2 / 0.6)) = 4; halves of 4..4.5; 4.5..5 one span.
    const std::vector<double> expected{0.0, 0.5, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0, 3.5, 4.0, 4.25, 4.5, 5.0};
    ASSERT_EQ(b.size(), expected.size());
    for (std::size_t i = 0; i < b.size(); ++i) EXPECT_NEAR(b[i], expected[i], 1e-12) << i;
    // No beats: even spans of at most maxSpanSeconds.
    const auto none = spanBoundaries({}, 2.0, 2, 0.5);
    EXPECT_EQ(none.size(), 5u);
}

TEST(ChordSpans, PoolingAveragesTheFramesOfEachSpan) {
    std::vector<ChromaFrame> frames(10);
    for (std::size_t k = 0; k < frames.size(); ++k) {
        frames[k].time = 0.1 * static_cast<double>(k);
        frames[k].treble[k % 2] = 1.0f;
        frames[k].energy = 1.0f;
    }
    // [0, 0.35): frames 0..3; [0.35, 0.36): none (joins the next); [0.36, 1.0): 4..9.
    const std::vector<double> bounds{0.0, 0.35, 0.36, 1.0};
    const auto spans = poolChroma(frames, bounds);
    ASSERT_EQ(spans.size(), 2u);
    EXPECT_EQ(spans[0].frames, 4);
    EXPECT_NEAR(spans[0].chroma.treble[0], 0.5f, 1e-6);
    EXPECT_NEAR(spans[1].start, 0.35, 1e-12);
    EXPECT_NEAR(spans[1].end, 1.0, 1e-12);
    EXPECT_EQ(spans[1].frames, 6);
    EXPECT_NEAR(spans[1].chroma.energy, 1.0f, 1e-6);
}

TEST(ChordSpans, BeatSynchronousDecodingGivesTheChords) {
    const ChordModel model(evenSevenths());
    // Noisy frames, chords changing on beats of 0.5 s: pooling over half beats.
    const Piece p = progression(allChords(), 1.0, 0.6, 11);
    const auto spans = poolChroma(p.frames, spanBoundaries(beatsOf(p, 1.0), p.frames.back().time + kHop, 2, 0.5));
    const double beatSync = frameAccuracy(decodeChordSpans(model, spans), p);
    EXPECT_GE(beatSync, 0.93);
    // The frame decoder on the same noise is no better (tolerance 0.02).
    EXPECT_GE(beatSync, frameAccuracy(decodeChords(model, p.frames), p) - 0.02);
}

// Pushes the spans into d: every span ending at least `lag` s before the
// newest one's end must be decided by then, and after finish() every span
// exactly once, in order.
void expectEachSpanDecidedOnceInTime(OnlineSpanDecoder& d, const std::vector<ChromaSpan>& spans, double lag) {
    std::vector<std::pair<std::size_t, std::size_t>> decided;
    for (std::size_t k = 0; k < spans.size(); ++k) {
        d.push(spans[k], decided);
        for (std::size_t j = 0; j < k; ++j) {
            if (spans[j].end + lag <= spans[k].end - 1e-9) {
                EXPECT_GT(decided.size(), j) << j << " at " << k;
            }
        }
    }
    d.finish(decided);
    ASSERT_EQ(decided.size(), spans.size());
    for (std::size_t k = 0; k < decided.size(); ++k) EXPECT_EQ(decided[k].first, k);
}

TEST(ChordSpans, OnlineSpanDecoderIsCloseToOfflineAndDecidesEachSpanOnce) {
    const ChordModel model;
    const Piece p = progression(allChords(), 1.0, 0.6, 12);
    const auto spans = poolChroma(p.frames, spanBoundaries(beatsOf(p, 1.0), p.frames.back().time + kHop, 2, 0.5));
    const double offline = frameAccuracy(decodeChordSpans(model, spans), p);
    EXPECT_GE(frameAccuracy(decodeChordSpansOnline(model, spans, 0.5), p), offline - 0.05);
    OnlineSpanDecoder d(model, 0.5);
    expectEachSpanDecidedOnceInTime(d, spans, 0.5);
}

TEST(ChordSpans, KeyContextPrefersTheDiatonicReading) {
    // D F# A C with a weak F# and some F: on the chroma alone D:7 wins; in C
    // major (F# outside the scale) the diatonic D:min7 must win instead.
    ChordModelConfig cfg;
    cfg.keyPenalty = 2.0;
    const ChordModel model(cfg);
    ChromaSpan span;
    span.start = 0.0;
    span.end = 0.5;
    span.frames = 10;
    span.chroma.energy = 1.0f;
    span.chroma.treble = {0.8f, 0, 1.0f, 0, 0, 0.55f, 0.6f, 0, 0, 1.0f, 0, 0};
    span.chroma.bass[2] = 1.0f;
    const auto without = decodeChordSpans(model, std::vector<ChromaSpan>{span});
    span.key = 0;   // C major: F# is outside, F inside
    const auto with = decodeChordSpans(model, std::vector<ChromaSpan>{span});
    ASSERT_EQ(without.size(), 1u);
    ASSERT_EQ(with.size(), 1u);
    EXPECT_EQ(toHarte(without[0].chord), "D:7");
    EXPECT_EQ(toHarte(with[0].chord), "D:min7");
}

TEST(ChordDecoder, FlatLoudChromaIsNoChordShapedChromaIsAChord) {
    // Loud frames whose chroma is nearly flat (noise: every pitch class
    // 0.75..1) are N; the same loudness with a triad standing out (tones 1,
    // the rest up to 0.3: a dense texture) is that triad.
    const ChordModel model;
    std::mt19937 rng(21);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<ChromaFrame> flat(60), shaped(60);
    for (std::size_t k = 0; k < flat.size(); ++k) {
        flat[k].time = shaped[k].time = static_cast<double>(k) * kHop;
        flat[k].energy = shaped[k].energy = 0.1f;
        for (std::size_t i = 0; i < 12; ++i) {
            flat[k].treble[i] = 0.75f + 0.25f * u(rng);
            flat[k].bass[i] = u(rng);
            const bool tone = i == 2 || i == 5 || i == 9;   // D minor
            shaped[k].treble[i] = tone ? 1.0f : 0.3f * u(rng);
            shaped[k].bass[i] = i == 2 ? 1.0f : 0.2f * u(rng);
        }
    }
    const auto n = decodeChords(model, flat);
    ASSERT_EQ(n.size(), 1u);
    EXPECT_TRUE(n[0].chord.isNoChord()) << toHarte(n[0].chord);
    const auto c = decodeChords(model, shaped);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(toHarte(c[0].chord), "D:min");
}

TEST(ChordSpans, FallingFifthDecidesAnAmbiguousResolution) {
    // Four spans of a clear G7, then four whose chroma lies between C:maj and
    // E:min (E and G strong, B a little stronger than C): after G7 the
    // falling fifth makes it C.
    auto span = [](double start, std::array<float, 12> treble, int bass) {
        ChromaSpan s;
        s.start = start;
        s.end = start + 0.25;
        s.frames = 5;
        s.chroma.treble = treble;
        s.chroma.bass[static_cast<std::size_t>(bass)] = 1.0f;
        s.chroma.energy = 1.0f;
        return s;
    };
    std::vector<ChromaSpan> spans;
    for (int k = 0; k < 4; ++k) spans.push_back(span(0.25 * k, {0, 0, 0.8f, 0, 0, 0.7f, 0, 1.0f, 0, 0, 0, 0.8f}, 7));
    for (int k = 4; k < 8; ++k) spans.push_back(span(0.25 * k, {0.5f, 0, 0, 0, 1.0f, 0, 0, 1.0f, 0, 0, 0, 0.55f}, 4));
    // The weak C would also cost C the missing-root penalty: leave it out, so
    // that only the falling fifth differs.
    ChordModelConfig withFifth;
    withFifth.missingRootPenalty = 0.0;
    ChordModelConfig plain = withFifth;
    plain.fallingFifthBonus = 0.0;
    const auto without = decodeChordSpans(ChordModel(plain), spans);
    const auto with = decodeChordSpans(ChordModel(withFifth), spans);
    ASSERT_FALSE(without.empty());
    ASSERT_FALSE(with.empty());
    EXPECT_EQ(without.back().chord.root, 4) << toHarte(without.back().chord);   // E:min
    EXPECT_EQ(with.back().chord.root, 0) << toHarte(with.back().chord);         // C
    EXPECT_EQ(with.front().chord.root, 7);
}

TEST(ChordSpans, ABassInOneFrameOfASpanIsWeakEvidence) {
    // F A C for a span of five frames with no bass note, except that the
    // last frame catches the onset of a low C (the next chord's bass). The
    // bass is 1/5 of the span, so the span stays F in root position; read as
    // the whole bass it would make an F 6-4.
    std::vector<ChromaFrame> frames;
    for (int k = 0; k < 10; ++k) {
        ChromaFrame f;
        f.time = 0.05 * k + 0.025;
        f.treble[5] = 1.0f;
        f.treble[9] = 0.8f;
        f.treble[0] = 0.6f;
        if (k % 5 == 4) f.bass[0] = 1.0f;
        f.energy = 1.0f;
        frames.push_back(f);
    }
    const std::vector<double> bounds{0.0, 0.25, 0.5};
    const auto spans = poolChroma(frames, bounds);
    ASSERT_EQ(spans.size(), 2u);
    const auto read = decodeChordSpans(ChordModel(), spans);
    ASSERT_FALSE(read.empty());
    EXPECT_EQ(toHarte(read.front().chord), "F:maj");
    ChordModelConfig whole;
    whole.bassByPresence = false;
    const auto wholeRead = decodeChordSpans(ChordModel(whole), spans);
    ASSERT_FALSE(wholeRead.empty());
    EXPECT_EQ(toHarte(wholeRead.front().chord), "F:maj/5");
}

TEST(ChordSpans, BDFWithoutGIsTheLeadingToneTriad) {
    // B D F over B with a faint G in C major (key context on): without the
    // missing-root penalty the dominant bonus and the 7 chord's prior make it
    // a rootless G:7/3; with it, it is what sounds, B:dim. (With no G at all
    // both read B:dim; with G at 0.15 of B both read G:7/3.)
    std::vector<ChromaSpan> spans;
    for (int k = 0; k < 4; ++k) {
        ChromaSpan s;
        s.start = 0.25 * k;
        s.end = s.start + 0.25;
        s.frames = 5;
        s.key = 0;   // C major
        s.chroma.treble[11] = 1.0f;
        s.chroma.treble[2] = 0.9f;
        s.chroma.treble[5] = 0.9f;
        s.chroma.treble[7] = 0.08f;   // a faint G (a partial, a passing note): the case is close
        s.chroma.bass[11] = 1.0f;
        s.chroma.energy = 1.0f;
        spans.push_back(s);
    }
    const auto read = decodeChordSpans(ChordModel(), spans);
    ASSERT_EQ(read.size(), 1u);
    EXPECT_EQ(toHarte(read.front().chord), "B:dim");
    ChordModelConfig rootless;
    rootless.missingRootPenalty = 0.0;
    const auto other = decodeChordSpans(ChordModel(rootless), spans);
    ASSERT_EQ(other.size(), 1u);
    EXPECT_EQ(toHarte(other.front().chord), "G:7/3");
}

// What chordSpanPosteriors must equal: every path's weight written out and
// summed, exp(emissions + entry prior + transitions), with the transition
// from state a to b over a span of d s being
//   [a = b] exp(-d / L) + (1 - exp(-d / L)) prior(b) exp(root motion bonus).
std::vector<double> enumeratedPosteriors(const ChordModel& model, const std::vector<ChromaSpan>& spans) {
    const std::size_t n = model.stateCount(), t = spans.size();
    std::vector<std::vector<double>> emit(t, std::vector<double>(n));
    for (std::size_t k = 0; k < t; ++k) {
        model.emissions(spans[k].chroma, emit[k]);
        const double w = std::pow(static_cast<double>(spans[k].frames), model.config().spanEvidenceExponent);
        for (std::size_t s = 0; s < n; ++s) {
            const double bias = spans[k].key >= 0 ? static_cast<double>(model.keyBias(spans[k].key)[s]) : 0.0;
            emit[k][s] = w * (emit[k][s] + bias);
        }
    }
    auto transition = [&](std::size_t k, std::size_t a, std::size_t b) {
        const double x = (spans[k].end - spans[k].start) / model.config().meanChordSeconds;
        const std::size_t ga = model.rootGroup(a), gb = model.rootGroup(b);
        const double bonus = ga < 12 && gb < 12 ? model.motionBonus(static_cast<int>((gb + 12 - ga) % 12)) : 0.0;
        return (a == b ? std::exp(-x) : 0.0) + -std::expm1(-x) * std::exp(model.logPrior(b) + bonus);
    };
    std::vector<double> post(n * t, 0.0);
    double total = 0.0;
    // The largest log weight, to keep exp() in range.
    double top = -1e300;
    for (std::size_t k = 0; k < t; ++k) top = std::max(top, *std::max_element(emit[k].begin(), emit[k].end()));
    std::vector<std::size_t> path(t, 0);
    while (true) {
        double w = std::exp(model.logPrior(path[0]) + emit[0][path[0]] - top);
        for (std::size_t k = 1; k < t; ++k) w *= transition(k, path[k - 1], path[k]) * std::exp(emit[k][path[k]] - top);
        total += w;
        for (std::size_t k = 0; k < t; ++k) post[k * n + path[k]] += w;
        std::size_t k = 0;
        while (k < t && ++path[k] == n) path[k++] = 0;
        if (k == t) break;
    }
    for (double& v : post) v /= total;
    return post;
}

ChromaSpan spanOf(const Chord& c, double start, double end, int frames, float noise, unsigned seed) {
    std::mt19937 rng(seed);
    const ChromaFrame f = chordFrame(c, 0.5 * (start + end), noise, rng);
    ChromaSpan s;
    s.start = start;
    s.end = end;
    s.chroma = f;
    s.frames = frames;
    return s;
}

// One span of 0.5 s (4 frames) with the given treble chroma and bass notes.
ChromaSpan halfSecondSpan(const std::array<float, 12>& treble, std::initializer_list<std::pair<int, float>> bass) {
    ChromaSpan s;
    s.start = 0.0;
    s.end = 0.5;
    s.frames = 4;
    s.chroma.energy = 1.0f;
    s.chroma.treble = treble;
    for (const auto& [pc, v] : bass) s.chroma.bass[static_cast<std::size_t>(pc)] = v;
    return s;
}

TEST(ChordPosteriors, EqualTheSumOverEveryPath) {
    // A small vocabulary (N and 24 triads), three spans of different lengths,
    // weights and keys: 25^3 paths written out.
    ChordModelConfig small;
    small.qualities = {ChordQuality::Maj, ChordQuality::Min};
    small.inversions = false;
    const ChordModel model(small);
    std::vector<ChromaSpan> spans{spanOf(makeChord(7, ChordQuality::Maj), 0.0, 0.4, 3, 0.9f, 1),
                                  spanOf(makeChord(0, ChordQuality::Maj), 0.4, 0.7, 2, 1.2f, 2),
                                  spanOf(makeChord(9, ChordQuality::Min), 0.7, 1.5, 5, 1.5f, 3)};
    spans[1].key = 0;   // C major context on the middle span
    const auto expected = enumeratedPosteriors(model, spans);
    const auto got = chordSpanPosteriors(model, spans);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 1e-9) << i;
    // The full vocabulary (every quality and inversion), two spans: n^2 paths.
    const ChordModel full;
    const std::vector<ChromaSpan> two{spanOf(makeChord(2, ChordQuality::Min7), 0.0, 0.5, 4, 1.0f, 4),
                                      spanOf(makeChord(7, ChordQuality::Dom7), 0.5, 1.0, 4, 1.0f, 5)};
    const auto expectedFull = enumeratedPosteriors(full, two);
    const auto gotFull = chordSpanPosteriors(full, two);
    double sum0 = 0.0;
    for (std::size_t i = 0; i < gotFull.size(); ++i) {
        EXPECT_NEAR(gotFull[i], expectedFull[i], 1e-9) << i;
        if (i < full.stateCount()) sum0 += gotFull[i];
    }
    EXPECT_NEAR(sum0, 1.0, 1e-12);
}

TEST(ChordPosteriors, ReadingsOfOneHarmonyPoolTheirEvidence) {
    // C D E G B and a weak F over a bass split between C and G. C:maj is the
    // single likeliest state, but the readings of G (G, G7, G/B, G/D ...)
    // together hold more of the posterior, so the posterior decoder says G.
    // With equal tone weights: the default's lighter seventh already makes
    // G:7 the likeliest single state here, and no F level keeps both
    // halves of the case with any margin (at 0.2-0.3 of the others C wins
    // the pooled mass too), so the mechanism is shown on the profile the
    // case was made for.
    ChordModelConfig equalTones;
    equalTones.extensionToneWeight = 1.0;
    const ChordModel model(equalTones);
    const std::vector<ChromaSpan> spans{halfSecondSpan({1.0f, 0, 1.0f, 0, 1.0f, 0.4f, 0, 1.0f, 0, 0, 0, 1.0f}, {{0, 1.0f}, {7, 1.0f}})};
    const auto viterbi = decodeChordSpans(model, spans);
    const auto posterior = decodeChordSpansPosterior(model, spans);
    ASSERT_EQ(viterbi.size(), 1u);
    ASSERT_EQ(posterior.size(), 1u);
    EXPECT_EQ(viterbi[0].chord.root, 0);
    EXPECT_EQ(posterior[0].chord.root, 7);
    // The pooled masses, from the posteriors themselves.
    const auto p = chordSpanPosteriors(model, spans);
    double onG = 0.0, onC = 0.0;
    for (std::size_t s = 0; s < model.stateCount(); ++s) {
        const Chord& c = model.chord(s);
        const bool majorTriad = (qualityIntervals(c.quality) & 0b10010000u) == 0b10010000u;   // 3rd and 5th
        if (c.root == 7 && majorTriad) onG += p[s];
        if (c.root == 0 && majorTriad) onC += p[s];
    }
    EXPECT_GT(onG, onC);
    EXPECT_NEAR(posterior[0].confidence, onG, 1e-9);
}

TEST(ChordPosteriors, TheQualityIsChosenByItsSummedPosteriorToo) {
    // D F Ab over an unclear bass (D and A). The one D:dim7 state (a dim7
    // has no inversions: its tones are symmetric) is likelier than each
    // D:dim state, but D:dim over its three basses together is likelier:
    // within the root and triad the decoder picks the quality by its sum.
    const ChordModel model;
    const std::vector<ChromaSpan> spans{
        halfSecondSpan({0, 0.09f, 0.67f, 0, 0, 0.60f, 0, 0, 0.67f, 0, 0, 0.02f}, {{2, 0.36f}, {9, 0.44f}})};
    const auto p = chordSpanPosteriors(model, spans);
    std::size_t single = 0;
    double dim = 0.0, dim7 = 0.0;
    for (std::size_t s = 0; s < model.stateCount(); ++s) {
        const Chord& c = model.chord(s);
        if (c.root != 2) continue;
        if (c.quality == ChordQuality::Dim) dim += p[s];
        if (c.quality == ChordQuality::Dim7) dim7 += p[s];
        if ((c.quality == ChordQuality::Dim || c.quality == ChordQuality::Dim7 || c.quality == ChordQuality::Hdim7) &&
            p[s] > p[single])
            single = s;
    }
    EXPECT_EQ(model.chord(single).quality, ChordQuality::Dim7);
    EXPECT_GT(dim, dim7);
    const auto read = decodeChordSpansPosterior(model, spans);
    ASSERT_EQ(read.size(), 1u);
    EXPECT_EQ(read[0].chord.root, 2);
    EXPECT_EQ(read[0].chord.quality, ChordQuality::Dim);
}

TEST(ChordPosteriors, TheOnlineDecoderSmoothsOverItsLag) {
    const ChordModel model;
    const Piece p = progression(allChords(), 1.0, 0.6, 12);
    const auto spans = poolChroma(p.frames, spanBoundaries(beatsOf(p, 1.0), p.frames.back().time + kHop, 2, 0.5));
    const auto offline = decodeChordSpansPosterior(model, spans);
    // A lag longer than the piece (24 s): every span waits for the end, so the
    // fixed-lag posterior is the whole piece's and the decisions are the
    // offline decoder's, segment for segment.
    const auto whole = decodeChordSpansOnline(model, spans, 30.0, true);
    ASSERT_EQ(whole.size(), offline.size());
    for (std::size_t i = 0; i < whole.size(); ++i) {
        EXPECT_EQ(whole[i].chord, offline[i].chord) << i;
        EXPECT_DOUBLE_EQ(whole[i].start, offline[i].start);
        EXPECT_DOUBLE_EQ(whole[i].end, offline[i].end);
    }
    // At 0.5 s: within 0.05 of offline, and no worse than the fixed-lag
    // Viterbi (tolerance 0.02); every span decided once, in order.
    const double posteriorAccuracy = frameAccuracy(decodeChordSpansOnline(model, spans, 0.5, true), p);
    EXPECT_GE(posteriorAccuracy, frameAccuracy(offline, p) - 0.05);
    EXPECT_GE(posteriorAccuracy, frameAccuracy(decodeChordSpansOnline(model, spans, 0.5), p) - 0.02);
    OnlineSpanDecoder d(model, 0.5, true);
    expectEachSpanDecidedOnceInTime(d, spans, 0.5);
}

TEST(ChordPosteriors, NonFiniteChromaGivesChordsNotACrash) {
    // NaN and inf in the chroma (a caller's bug: audio input is cleaned
    // before it gets here) must still give valid segments over every span.
    const ChordModel model;
    std::vector<ChromaSpan> spans{spanOf(makeChord(0, ChordQuality::Maj), 0.0, 0.5, 4, 0.2f, 6),
                                  spanOf(makeChord(7, ChordQuality::Maj), 0.5, 1.0, 4, 0.2f, 7),
                                  spanOf(makeChord(0, ChordQuality::Maj), 1.0, 1.5, 4, 0.2f, 8)};
    spans[1].chroma.energy = std::numeric_limits<float>::quiet_NaN();
    spans[1].chroma.treble[4] = std::numeric_limits<float>::infinity();
    const auto segs = decodeChordSpansPosterior(model, spans);
    ASSERT_FALSE(segs.empty());
    EXPECT_DOUBLE_EQ(segs.front().start, 0.0);
    EXPECT_DOUBLE_EQ(segs.back().end, 1.5);
    for (const auto& s : segs) {
        EXPECT_TRUE(std::isfinite(s.confidence));
        EXPECT_TRUE(s.chord.isNoChord() || (s.chord.root >= 0 && s.chord.root < 12));
    }
    EXPECT_EQ(segs.front().chord, makeChord(0, ChordQuality::Maj));   // the clean spans are still read
}

TEST(ChordPosteriors, DecoderGetsCleanChordsRightAndKnowsWhenItIsUnsure) {
    const ChordModel model(evenSevenths());
    const Piece p = progression(allChords(), 1.0, 0.6, 11);
    const auto spans = poolChroma(p.frames, spanBoundaries(beatsOf(p, 1.0), p.frames.back().time + kHop, 2, 0.5));
    const auto segs = decodeChordSpansPosterior(model, spans);
    // As good as the Viterbi path on the same noise (tolerance 0.02).
    EXPECT_GE(frameAccuracy(segs, p), frameAccuracy(decodeChordSpans(model, spans), p) - 0.02);
    EXPECT_GE(frameAccuracy(segs, p), 0.93);
    double sure = 0.0, time = 0.0;
    for (const auto& s : segs) {
        EXPECT_GE(s.confidence, 0.0);
        EXPECT_LE(s.confidence, 1.0);
        sure += (s.end - s.start) * s.confidence;
        time += s.end - s.start;
    }
    EXPECT_GT(sure / time, 0.9);   // clean chords a second each: sure of nearly all
    // The span above that two harmonies share: far from sure.
    const ChromaSpan mixed = halfSecondSpan({1.0f, 0, 1.0f, 0, 1.0f, 0.4f, 0, 1.0f, 0, 0, 0, 1.0f}, {{0, 1.0f}, {7, 1.0f}});
    const auto unsure = decodeChordSpansPosterior(model, std::vector<ChromaSpan>{mixed});
    ASSERT_EQ(unsure.size(), 1u);
    EXPECT_LT(unsure[0].confidence, 0.6);
}

TEST(ChordSegments, ChordsHoldThroughRests) {
    auto seg = [](double start, double end, Chord chord) {
        ChordSegment s;
        s.start = start;
        s.end = end;
        s.chord = chord;
        return s;
    };
    const Chord c = makeChord(0, ChordQuality::Maj), g = makeChord(7, ChordQuality::Dom7);
    // N at the start stays (nothing sounded before it); a 1 s rest inside C
    // joins the two Cs; the 6 s silence after G holds G for 4 s, then is N.
    std::vector<ChordSegment> s{seg(0, 1, Chord{}), seg(1, 3, c), seg(3, 4, Chord{}), seg(4, 5, c), seg(5, 6, g), seg(6, 12, Chord{})};
    holdChordsThroughRests(s, 4.0);
    ASSERT_EQ(s.size(), 4u);
    EXPECT_TRUE(s[0].chord.isNoChord());
    EXPECT_EQ(s[1].chord, c);
    EXPECT_DOUBLE_EQ(s[1].start, 1.0);
    EXPECT_DOUBLE_EQ(s[1].end, 5.0);
    EXPECT_EQ(s[2].chord, g);
    EXPECT_DOUBLE_EQ(s[2].end, 10.0);
    EXPECT_TRUE(s[3].chord.isNoChord());
    EXPECT_DOUBLE_EQ(s[3].start, 10.0);
    EXPECT_DOUBLE_EQ(s[3].end, 12.0);
    // 0 s: every silence is N, nothing changes.
    std::vector<ChordSegment> t{seg(0, 1, c), seg(1, 2, Chord{}), seg(2, 3, c)};
    holdChordsThroughRests(t, 0.0);
    EXPECT_EQ(t.size(), 3u);
}

}  // namespace
}  // namespace swarmpaint::music
