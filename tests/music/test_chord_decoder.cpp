// The chord HMM on chroma the tests make: clean and noisy chord frames,
// inversions, silence, and the causal decoder against the offline one.
#include "swarmpaint/music/chord_decoder.hpp"

#include <gtest/gtest.h>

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

TEST(ChordDecoder, CleanChromaGivesEveryChord) {
    const ChordModel model;
    const Piece p = progression(allChords(), 1.5, 0.0, 1);
    EXPECT_GE(frameAccuracy(decodeChords(model, p.frames), p), 0.97);
}

TEST(ChordDecoder, NoisyChromaStillGivesTheChords) {
    const ChordModel model;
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

}  // namespace
}  // namespace swarmpaint::music
