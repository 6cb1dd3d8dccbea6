// The built-in synth: pitch, timing, decay, determinism and bad options.
#include "swarmpaint/music/synth.hpp"

#include "swarmpaint/core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmpaint::music {
namespace {

MidiFile oneNote(int pitch, double start, double end) {
    MidiFile m;
    m.notes.push_back({start, end, pitch, 100, 0, 0});
    m.duration = end;
    return m;
}

// |DFT| of x at frequency f (Hz), Hann-windowed, over [a, b) samples.
double magnitudeAt(const std::vector<float>& x, double f, std::size_t a, std::size_t b, double rate) {
    double re = 0.0, im = 0.0;
    const double n = static_cast<double>(b - a);
    for (std::size_t i = a; i < b; ++i) {
        const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i - a) / n);
        const double ph = 2.0 * std::numbers::pi * f * static_cast<double>(i) / rate;
        re += w * static_cast<double>(x[i]) * std::cos(ph);
        im += w * static_cast<double>(x[i]) * std::sin(ph);
    }
    return std::hypot(re, im) / n;
}

TEST(Synth, A4SoundsAt440HzWithHarmonicsAndNothingBetween) {
    const auto x = synthesize(oneNote(69, 0.0, 1.0));
    const std::size_t a = 4410, b = a + 8192;
    const double f0 = magnitudeAt(x, 440.0, a, b, 44100.0);
    EXPECT_GT(f0, 10.0 * magnitudeAt(x, 440.0 * std::pow(2.0, 1.0 / 12.0), a, b, 44100.0));   // a semitone up: little
    EXPECT_GT(magnitudeAt(x, 880.0 * std::sqrt(1.0 + 2e-4 * 4.0), a, b, 44100.0), 0.1 * f0);  // 2nd partial, stretched
    EXPECT_LT(magnitudeAt(x, 660.0, a, b, 44100.0), 0.05 * f0);                               // no 1.5 f0
}

TEST(Synth, NotesStartOnTimeDecayAndRelease) {
    const auto x = synthesize(oneNote(60, 0.5, 1.5));
    auto rms = [&](double t0, double t1) {
        double s = 0.0;
        const auto a = static_cast<std::size_t>(t0 * 44100.0), b = static_cast<std::size_t>(t1 * 44100.0);
        for (std::size_t i = a; i < b; ++i) s += static_cast<double>(x[i]) * static_cast<double>(x[i]);
        return std::sqrt(s / static_cast<double>(b - a));
    };
    EXPECT_EQ(rms(0.0, 0.49), 0.0);          // silence before the note
    EXPECT_GT(rms(0.5, 0.6), 0.1);
    EXPECT_LT(rms(1.3, 1.4), rms(0.5, 0.6)); // decays while held
    EXPECT_LT(rms(1.9, 2.0), 0.05 * rms(1.3, 1.4));   // released after 1.5 s (time constant 0.15 s)
    float peak = 0.0f;
    for (float v : x) peak = std::max(peak, std::fabs(v));
    EXPECT_NEAR(peak, 0.8f, 1e-6f);
}

// Channel 10 is General MIDI's drum kit: note 38 there is a snare, a burst
// of noise over in a few tenths of a second, not a D2 that rings for
// seconds; a crash cymbal rings on past its short note, and the piece is
// long enough to let it fade. The same hits sound the same every time.
TEST(Synth, ChannelTenPlaysDrums) {
    const double rate = 44100.0;
    auto rms = [rate](const std::vector<float>& x, double t0, double t1) {
        double s = 0.0;
        const auto a = static_cast<std::size_t>(t0 * rate), b = std::min(x.size(), static_cast<std::size_t>(t1 * rate));
        for (std::size_t i = a; i < b; ++i) s += static_cast<double>(x[i]) * static_cast<double>(x[i]);
        return b > a ? std::sqrt(s / static_cast<double>(b - a)) : 0.0;
    };
    MidiFile snare = oneNote(38, 0.5, 0.6);
    snare.notes[0].channel = kPercussionChannel;
    const auto drum = synthesize(snare);
    const auto piano = synthesize(oneNote(38, 0.5, 0.6));
    EXPECT_EQ(rms(drum, 0.0, 0.49), 0.0);
    EXPECT_GT(rms(drum, 0.5, 0.55), 0.05);
    EXPECT_LT(rms(drum, 1.0, 1.1), 0.01 * rms(drum, 0.5, 0.55));   // over in half a second
    // Noise: the sample-to-sample differences carry much of a snare's
    // energy, next to nothing of a 73 Hz piano note's.
    auto roughness = [rate](const std::vector<float>& x) {
        double d = 0.0, e = 0.0;
        for (std::size_t i = static_cast<std::size_t>(0.5 * rate) + 1; i < static_cast<std::size_t>(0.6 * rate); ++i) {
            d += std::pow(static_cast<double>(x[i] - x[i - 1]), 2.0);
            e += std::pow(static_cast<double>(x[i]), 2.0);
        }
        return d / e;
    };
    EXPECT_GT(roughness(drum), 0.1);
    EXPECT_LT(roughness(piano), 0.01);

    MidiFile crash = oneNote(49, 0.0, 0.1);
    crash.notes[0].channel = kPercussionChannel;
    const auto cymbal = synthesize(crash);
    EXPECT_GT(cymbal.size(), static_cast<std::size_t>(5.0 * rate));
    EXPECT_GT(rms(cymbal, 1.0, 1.1), 0.1 * rms(cymbal, 0.0, 0.1));   // still ringing after a second
    const double tail = static_cast<double>(cymbal.size()) / rate;
    EXPECT_LT(rms(cymbal, tail - 0.1, tail), 1e-3 * rms(cymbal, 0.0, 0.1));   // faded, not cut

    MidiFile kit = snare;
    for (int key : {35, 36, 42, 46, 51, 56, 60, 75}) kit.notes.push_back({0.25, 0.3, key, 90, kPercussionChannel, 0});
    EXPECT_EQ(synthesize(kit), synthesize(kit));
}

TEST(Synth, DeterministicAndRejectsBadOptions) {
    MidiFile m = oneNote(64, 0.0, 0.5);
    m.notes.push_back({0.25, 0.75, 67, 60, 0, 0});
    m.duration = 0.75;
    EXPECT_EQ(synthesize(m), synthesize(m));
    SynthOptions o;
    o.partials = 0;
    EXPECT_THROW(synthesize(m, o), InputError);
    o = {};
    o.sampleRate = 100.0;
    EXPECT_THROW(synthesize(m, o), InputError);
    o = {};
    o.peak = 2.0;
    EXPECT_THROW(synthesize(m, o), InputError);
    // An empty piece is silence, not a crash.
    const auto silence = synthesize(MidiFile{});
    for (float v : silence) EXPECT_EQ(v, 0.0f);
}

}  // namespace
}  // namespace swarmpaint::music
