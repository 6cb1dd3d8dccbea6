// The streaming analyser: blocks in, decided chord segments out, the same
// however the stream is cut, never more than lag + update behind, and the
// chords of a synthesised progression.
#include "swarmpaint/music/streaming_analyzer.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/music/synth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace swarmpaint::music {
namespace {

// C F G C, two seconds each, three times (24 s), block chords over a bass.
std::vector<float> progression() {
    MidiFile m;
    const std::vector<std::vector<int>> chords = {{48, 60, 64, 67}, {41, 60, 65, 69}, {43, 59, 62, 67}, {48, 60, 64, 67}};
    for (int k = 0; k < 12; ++k) {
        for (int p : chords[static_cast<std::size_t>(k) % 4]) m.notes.push_back({2.0 * k, 2.0 * k + 1.9, p, 90, 0, 0});
    }
    m.duration = 24.0;
    return synthesize(m);
}

std::vector<AnalysedSegment> stream(const std::vector<float>& audio, std::size_t blockSize, StreamingAnalyzer& a,
                                    double updateSeconds = 1.0) {
    for (std::size_t i = 0; i < audio.size(); i += blockSize) {
        const std::size_t n = std::min(blockSize, audio.size() - i);
        a.process({std::span<const float>(audio.data() + i, n), static_cast<double>(i) / kAnalysisRate});
        // Never further behind than lag + one update.
        const double now = static_cast<double>(i + n) / kAnalysisRate;
        const double decided = a.decided().empty() ? 0.0 : a.decided().back().end;
        EXPECT_GE(decided, now - 0.5 - updateSeconds - 1e-6) << now;
    }
    a.finish();
    return a.decided();
}

// Beats are decided as the stream goes, increasing, and none in a silence
// longer than a rest: a 60 BPM chord pulse with a 6.5 s pause in the middle,
// silent for 5 s after the last release (the gap-filling for windows read at
// half the held level must not fill it).
TEST(StreamingAnalyzer, DecidedBeatsLeaveASilenceEmpty) {
    MidiFile m;
    const std::vector<std::vector<int>> chords = {{48, 60, 64, 67}, {41, 60, 65, 69}, {43, 59, 62, 67}, {48, 60, 64, 67}};
    double t = 0.0;
    for (int k = 0; k < 40; ++k) {
        if (k == 20) t += 6.5;   // the pause, from 20 s to 26.5 s
        for (int p : chords[static_cast<std::size_t>(k / 2) % 4]) m.notes.push_back({t, t + 0.9, p, 90, 0, 0});
        t += 1.0;
    }
    m.duration = t;
    StreamingAnalyzer a;
    stream(synthesize(m), 4096, a);
    const auto& beats = a.decidedBeats();
    ASSERT_GT(beats.size(), 10u);
    for (std::size_t i = 1; i < beats.size(); ++i) EXPECT_GT(beats[i], beats[i - 1]);
    for (double b : beats) EXPECT_FALSE(b > 22.5 && b < 26.0) << "a beat at " << b << " s, in the pause";
    EXPECT_FALSE(a.tempoHistory().empty());
}

TEST(StreamingAnalyzer, SameSegmentsWhateverTheBlocksAndTheRightChords) {
    const auto audio = progression();
    StreamingAnalyzer small, large;
    const auto a = stream(audio, 512, small);
    const auto b = stream(audio, 44100, large);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].start, b[i].start);
        EXPECT_EQ(a[i].end, b[i].end);
        EXPECT_EQ(a[i].chord, b[i].chord);
    }
    // Back to back from 0 to the end, in order.
    ASSERT_FALSE(a.empty());
    EXPECT_DOUBLE_EQ(a.front().start, 0.0);
    for (std::size_t i = 1; i < a.size(); ++i) EXPECT_DOUBLE_EQ(a[i].start, a[i - 1].end);
    EXPECT_NEAR(a.back().end, static_cast<double>(audio.size()) / kAnalysisRate, 1e-6);
    // The chord at the middle of each two-second chord (after the first
    // window has some context): root right for most of them.
    const int roots[] = {0, 5, 7, 0};
    int right = 0, asked = 0;
    for (int k = 1; k < 12; ++k) {
        const double t = 2.0 * k + 1.0;
        for (const auto& s : a) {
            if (s.start <= t && t < s.end) {
                ++asked;
                right += s.chord.root == roots[k % 4];
            }
        }
    }
    EXPECT_EQ(asked, 11);
    EXPECT_GE(right, 9) << right << " of " << asked;
    EXPECT_EQ(small.state().key.tonic, 0);   // C major
    EXPECT_FALSE(small.state().key.minor);
    EXPECT_GT(small.state().updates, 20);
    // takeNew hands each segment out once.
    EXPECT_EQ(small.takeNew().size(), a.size());
    EXPECT_TRUE(small.takeNew().empty());
}

// A live stream pauses: the room's hum (100 Hz and its harmonics, which
// read as G major when loud) at an RMS of 6e-5 (-84 dBFS) for 40 s after
// the progression. Each window alone would be scaled up to the analysis
// level (gainForLevel), and the hum painted as a chord; the held level of
// the music keeps it as quiet as it is. Tolerance: after the chord held
// through the first seconds of the rest, 90 % of the hum's time is N.
TEST(StreamingAnalyzer, APauseDoesNotRaiseTheRoomToTheMusicsLevel) {
    auto audio = progression();
    const std::size_t music = audio.size();
    const auto hum = static_cast<std::size_t>(40.0 * kAnalysisRate);
    for (std::size_t i = 0; i < hum; ++i) {
        const double t = static_cast<double>(i) / kAnalysisRate;
        double v = 0.0;
        for (int k = 1; k <= 5; ++k) v += std::sin(2.0 * std::numbers::pi * 100.0 * k * t) / k;
        audio.push_back(static_cast<float>(6e-5 * v / std::sqrt(0.5 * (1.0 + 0.25 + 1.0 / 9 + 1.0 / 16 + 1.0 / 25))));
    }
    StreamingConfig config;
    config.updateSeconds = 2.0;
    StreamingAnalyzer a(config);
    const auto segments = stream(audio, 44100, a, config.updateSeconds);
    const double from = static_cast<double>(music) / kAnalysisRate + 10.0;
    double n = 0.0, total = 0.0;
    for (const auto& s : segments) {
        const double d = std::max(0.0, s.end - std::max(s.start, from));
        total += d;
        if (s.chord.isNoChord()) n += d;
    }
    ASSERT_NEAR(total, 30.0, 0.1);
    EXPECT_GE(n / total, 0.9);
}

// A passage in one line after chords (8 s of C F G C, then a unison C held
// and restruck for 20 s, longer than a window) is read in the harmony heard
// before it, as offline: the no-harmony rule judges a stream only until it
// has had a harmony, and the key stays the one heard. A lone pitch from the
// start has no chord.
TEST(StreamingAnalyzer, AUnisonAfterChordsKeepsTheHarmony) {
    MidiFile m;
    const std::vector<std::vector<int>> chords = {{48, 60, 64, 67}, {41, 60, 65, 69}, {43, 59, 62, 67}, {48, 60, 64, 67}};
    for (int k = 0; k < 4; ++k) {
        for (int p : chords[static_cast<std::size_t>(k)]) m.notes.push_back({2.0 * k, 2.0 * k + 1.9, p, 90, 0, 0});
    }
    for (int k = 0; k < 10; ++k) {
        for (int p : {48, 60}) m.notes.push_back({8.0 + 2.0 * k, 8.0 + 2.0 * k + 1.9, p, 90, 0, 0});
    }
    m.duration = 28.0;
    StreamingAnalyzer a;
    stream(synthesize(m), 4096, a);
    double chordTime = 0.0;
    for (const auto& s : a.decided()) {
        if (s.start >= 10.0 && !s.chord.isNoChord()) chordTime += std::min(s.end, 28.0) - s.start;
    }
    // Tolerance: the unison's last 18 s read as chords at least 80 % of the time.
    EXPECT_GE(chordTime, 0.8 * 18.0);
    EXPECT_EQ(toString(a.state().key), "C major");

    MidiFile lone;
    for (int k = 0; k < 10; ++k) lone.notes.push_back({2.0 * k, 2.0 * k + 1.9, 60, 90, 0, 0});
    lone.duration = 20.0;
    StreamingAnalyzer b;
    stream(synthesize(lone), 4096, b);
    for (const auto& s : b.decided()) EXPECT_TRUE(s.chord.isNoChord()) << toHarte(s.chord) << " at " << s.start;
}

TEST(StreamingAnalyzer, TheStreamsTempoIsTheMedianOverBeatsNotSeconds) {
    // Ten updates (seconds) at 60 BPM hold 10 beats, eight at 120 hold 16:
    // most beats are at 120, though most seconds are at 60.
    std::vector<std::pair<double, double>> history;
    for (int k = 0; k < 10; ++k) history.emplace_back(k + 1.0, 60.0);
    for (int k = 0; k < 8; ++k) history.emplace_back(k + 11.0, 120.0);
    EXPECT_DOUBLE_EQ(medianTempoOverBeats(history), 120.0);
    // One beat more at 60 than at 120: 60.
    history.assign({{1.0, 60.0}, {2.0, 60.0}, {3.0, 60.0}, {4.0, 120.0}});
    EXPECT_DOUBLE_EQ(medianTempoOverBeats(history), 60.0);
    EXPECT_DOUBLE_EQ(medianTempoOverBeats({}), 0.0);
    EXPECT_DOUBLE_EQ(medianTempoOverBeats({{1.0, 96.0}}), 96.0);
}

TEST(StreamingAnalyzer, SilenceIsNoChordAndBadConfigsAreRefused) {
    StreamingAnalyzer a;
    const std::vector<float> silence(static_cast<std::size_t>(3 * kAnalysisRate), 0.0f);
    a.process({silence, 0.0});
    a.finish();
    for (const auto& s : a.decided()) EXPECT_TRUE(s.chord.isNoChord());
    StreamingConfig c;
    c.updateSeconds = 0.0;
    EXPECT_THROW(StreamingAnalyzer{c}, InputError);
    c = {};
    c.updateSeconds = 20.0;   // longer than the window
    EXPECT_THROW(StreamingAnalyzer{c}, InputError);
}

}  // namespace
}  // namespace swarmpaint::music
