// Global and local keys on chroma of cadential progressions in every key.
#include "swarmpaint/music/key_finder.hpp"

#include <gtest/gtest.h>

#include <random>

namespace swarmpaint::music {
namespace {

constexpr double kHop = 2048.0 / 44100.0;   // s

void appendChord(std::vector<ChromaFrame>& frames, const Chord& c, double seconds, std::mt19937& rng) {
    std::uniform_real_distribution<float> noise(0.0f, 0.3f);
    const int n = static_cast<int>(seconds / kHop);
    for (int k = 0; k < n; ++k) {
        ChromaFrame f;
        f.time = static_cast<double>(frames.size()) * kHop;
        f.energy = 0.1f;
        for (int i = 0; i < 12; ++i) {
            f.treble[static_cast<std::size_t>(i)] = ((c.pitchClasses() >> i) & 1u ? 1.0f : 0.0f) + noise(rng);
            f.bass[static_cast<std::size_t>(i)] = (i == c.bassPitchClass() ? 1.0f : 0.0f) + noise(rng);
        }
        frames.push_back(f);
    }
}

// I IV V7 I (major) or i iv V7 i (minor, harmonic), `bars` times.
void cadences(std::vector<ChromaFrame>& frames, const Key& key, int bars, std::mt19937& rng) {
    const int t = key.tonic;
    const ChordQuality tonic = key.minor ? ChordQuality::Min : ChordQuality::Maj;
    for (int b = 0; b < bars; ++b) {
        appendChord(frames, makeChord(t, tonic), 1.0, rng);
        appendChord(frames, makeChord((t + 5) % 12, tonic), 1.0, rng);
        appendChord(frames, makeChord((t + 7) % 12, ChordQuality::Dom7), 1.0, rng);
        appendChord(frames, makeChord(t, tonic), 1.0, rng);
    }
}

TEST(KeyFinder, GlobalKeyOfCadencesInAll24Keys) {
    std::mt19937 rng(1);
    int right = 0;
    for (int i = 0; i < 24; ++i) {
        const Key key = keyFromIndex(i);
        std::vector<ChromaFrame> frames;
        cadences(frames, key, 4, rng);
        const Key found = estimateGlobalKey(frames);
        right += found == key;
        EXPECT_EQ(toString(found), toString(key));
    }
    EXPECT_EQ(right, 24);
}

TEST(KeyFinder, LocalKeysFollowAModulation) {
    std::mt19937 rng(2);
    std::vector<ChromaFrame> frames;
    cadences(frames, Key{0, false}, 8, rng);    // 32 s of C major
    cadences(frames, Key{7, false}, 8, rng);    // 32 s of G major
    cadences(frames, Key{9, true}, 8, rng);     // 32 s of A minor
    const auto keys = estimateLocalKeys(frames);
    ASSERT_GE(keys.size(), 3u);
    EXPECT_EQ(toString(keyAt(keys, 10.0)), "C major");
    EXPECT_EQ(toString(keyAt(keys, 50.0)), "G major");
    EXPECT_EQ(toString(keyAt(keys, 85.0)), "A minor");
    // The changes land within 4 s of where they are.
    int changes = 0;
    for (std::size_t k = 1; k < keys.size(); ++k) {
        ++changes;
        const double t = keys[k].start;
        EXPECT_TRUE(std::abs(t - 32.0) < 4.0 || std::abs(t - 64.0) < 4.0) << "change at " << t;
    }
    EXPECT_EQ(changes, 2);
}

TEST(KeyFinder, SegmentsCoverThePiece) {
    std::mt19937 rng(3);
    std::vector<ChromaFrame> frames;
    cadences(frames, Key{2, true}, 3, rng);
    const auto keys = estimateLocalKeys(frames);
    ASSERT_FALSE(keys.empty());
    EXPECT_LE(keys.front().start, frames.front().time);
    EXPECT_GE(keys.back().end, frames.back().time);
    EXPECT_TRUE(estimateLocalKeys({}).empty());
}

TEST(KeyFinder, KeyIndexRoundTrip) {
    for (int i = 0; i < 24; ++i) EXPECT_EQ(keyIndex(keyFromIndex(i)), i);
}

}  // namespace
}  // namespace swarmpaint::music

namespace swarmpaint::music {
namespace {

// Running (causal) key: C major tones for 20 s, then G major tones for 40 s.
TEST(RunningKeys, FollowsAModulationWithinItsMemory) {
    std::vector<ChromaFrame> frames;
    const std::array<int, 7> cMajor{0, 2, 4, 5, 7, 9, 11}, gMajor{7, 9, 11, 0, 2, 4, 6};
    for (int k = 0; k < 60 * 20; ++k) {
        ChromaFrame f;
        f.time = k * 0.05;
        const auto& scale = f.time < 20.0 ? cMajor : gMajor;
        // Tonic triad louder than the other scale tones.
        for (int i = 0; i < 7; ++i) f.treble[static_cast<std::size_t>(scale[static_cast<std::size_t>(i)])] = (i == 0 || i == 2 || i == 4) ? 1.0f : 0.4f;
        f.energy = 0.1f;
        frames.push_back(f);
    }
    const auto keys = estimateRunningKeys(frames, 20.0);
    ASSERT_EQ(keys.size(), frames.size());
    EXPECT_EQ(toString(keyFromIndex(keys[15 * 20])), "C major");
    // Tolerance: with a 20 s memory, G major by 40 s after the change.
    EXPECT_EQ(toString(keyFromIndex(keys.back())), "G major");
    // Causal: the keys up to 20 s do not depend on what follows.
    const auto head = estimateRunningKeys(std::span<const ChromaFrame>(frames).first(400), 20.0);
    for (std::size_t k = 0; k < head.size(); ++k) EXPECT_EQ(head[k], keys[k]);
}

}  // namespace
}  // namespace swarmpaint::music
