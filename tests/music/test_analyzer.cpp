// The whole analysis on pieces the tests write: a cadential progression as
// MIDI and as synthesised piano-like audio.
#include "swarmpaint/music/analyzer.hpp"
#include "swarmpaint/music/audio.hpp"
#include "swarmpaint/music/midi_file.hpp"
#include "swarmpaint/music/synth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace swarmpaint::music {
namespace {

// Chords of 2 s each (MIDI note numbers), the sequence played `times` times.
MidiFile blockChords(const std::vector<std::vector<int>>& chords, int times) {
    MidiFile m;
    m.tempos.push_back({0.0, 0, 500000.0});
    double t = 0.0;
    for (int rep = 0; rep < times; ++rep) {
        for (const auto& c : chords) {
            for (int p : c) m.notes.push_back({t, t + 1.95, p, 80, 0, 0});
            t += 2.0;
        }
    }
    m.duration = t;
    std::stable_sort(m.notes.begin(), m.notes.end(), [](const MidiNote& a, const MidiNote& b) { return a.start < b.start; });
    return m;
}

// I IV V7 I in C major, 2 s a chord, three times.
MidiFile cadenceMidi() { return blockChords({{48, 60, 64, 67}, {53, 60, 65, 69}, {43, 59, 62, 65, 67}, {48, 60, 64, 67}}, 3); }

// I IV I64 V7 I in C major, 2 s a chord, four times.
MidiFile cadentialSixFourMidi() {
    return blockChords({{48, 60, 64, 67}, {53, 60, 65, 69}, {43, 60, 64, 67}, {43, 59, 62, 65, 67}, {48, 60, 64, 67}}, 4);
}

// A small additive piano-like synth: partials 1/k, slight inharmonicity, decay.
std::vector<float> synth(const MidiFile& m) {
    const double rate = kAnalysisRate;
    std::vector<float> out(static_cast<std::size_t>((m.duration + 0.5) * rate), 0.0f);
    for (const auto& n : m.notes) {
        const double f0 = 440.0 * std::pow(2.0, (n.pitch - 69) / 12.0);
        const auto a = static_cast<std::size_t>(n.start * rate), b = static_cast<std::size_t>(n.end * rate);
        for (int k = 1; k <= 8; ++k) {
            const double f = k * f0 * std::sqrt(1.0 + 1e-4 * k * k);
            if (f > 0.45 * rate) break;
            for (std::size_t i = a; i < b && i < out.size(); ++i) {
                const double t = static_cast<double>(i - a) / rate;
                out[i] += static_cast<float>(0.03 / k * std::exp(-t / 1.2) * std::min(1.0, t / 0.005) *
                                             std::sin(2.0 * std::numbers::pi * f * t));
            }
        }
    }
    return out;
}

// Share of the time where the analysis's chord equals `expected(t)`.
template <typename F>
double agreement(const Analysis& a, F expected) {
    int right = 0, total = 0;
    for (double t = 0.25; t < a.duration - 0.25; t += 0.1) {
        ++total;
        for (const auto& s : a.segments) {
            if (t >= s.start && t < s.end) {
                right += s.chord == expected(t);
                break;
            }
        }
    }
    return static_cast<double>(right) / total;
}

// The tempo of a's beats: 60 / their median interval (0 with fewer than 2).
double beatsBpm(const Analysis& a) {
    std::vector<double> intervals;
    for (std::size_t i = 1; i < a.beats.size(); ++i) intervals.push_back(a.beats[i] - a.beats[i - 1]);
    if (intervals.empty()) return 0.0;
    std::nth_element(intervals.begin(), intervals.begin() + static_cast<std::ptrdiff_t>(intervals.size() / 2), intervals.end());
    return 60.0 / intervals[intervals.size() / 2];
}

// The chord of `a` at time t (N between segments).
Chord chordAt(const Analysis& a, double t) {
    for (const auto& s : a.segments)
        if (t >= s.start && t < s.end) return s.chord;
    return Chord{};
}

Chord expectedChord(double t) {
    switch (static_cast<int>(t / 2.0) % 4) {
        case 0: case 3: return makeChord(0, ChordQuality::Maj);
        case 1: return makeChord(5, ChordQuality::Maj);
        default: return makeChord(7, ChordQuality::Dom7);
    }
}

TEST(Analyzer, MidiCadenceGivesChordsKeyAndFunctions) {
    const Analysis a = analyseMidi(cadenceMidi());
    EXPECT_EQ(toString(a.globalKey), "C major");
    EXPECT_DOUBLE_EQ(a.tempoBpm, 120.0);
    EXPECT_NEAR(beatsBpm(a), 120.0, 0.5);   // the beats are the tempo's
    EXPECT_GE(agreement(a, expectedChord), 0.85);
    bool sawSeventh = false, sawTonic = false;
    for (const auto& s : a.segments) {
        sawSeventh = sawSeventh || s.function == HarmonicFunction::Seventh;
        sawTonic = sawTonic || s.function == HarmonicFunction::MajorTonic;
    }
    EXPECT_TRUE(sawSeventh);
    EXPECT_TRUE(sawTonic);
}

// A MIDI file's tempo is Standard MIDI's 120 BPM until its first tempo
// event, and a tempo event after the last note changes nothing that sounds.
TEST(Analyzer, MidiTempoIsTheDefaultUntilTheFirstTempoEvent) {
    MidiFile late = cadenceMidi();   // 24 s of chords, 2 s each (4 quarters at 120)
    late.tempos = {{22.0, 88 * 480, 300000.0}};   // 200 BPM for the last 2 s
    const Analysis a = analyseMidi(late);
    EXPECT_DOUBLE_EQ(a.tempoBpm, 120.0);
    ASSERT_EQ(a.tempoCurve.size(), 2u);
    EXPECT_EQ(a.tempoCurve[0], std::make_pair(0.0, 120.0));
    EXPECT_EQ(a.tempoCurve[1], std::make_pair(22.0, 200.0));

    MidiFile after = cadenceMidi();
    after.tempos = {{0.0, 0, 500000.0}, {30.0, 120 * 480, 100000.0}};   // 600 BPM, after the music
    const Analysis b = analyseMidi(after);
    EXPECT_DOUBLE_EQ(b.tempoBpm, 120.0);
    ASSERT_EQ(b.tempoCurve.size(), 1u);
    EXPECT_EQ(b.tempoCurve[0], std::make_pair(0.0, 120.0));

    // A file without any tempo event is at 120 BPM throughout, its beats
    // the quarters (it was read as a performance: the chords' whole notes
    // gave 30 BPM, a repeated quarter note 60).
    MidiFile none = cadenceMidi();
    none.tempos.clear();
    const Analysis c = analyseMidi(none);
    EXPECT_DOUBLE_EQ(c.tempoBpm, 120.0);
    ASSERT_EQ(c.tempoCurve.size(), 1u);
    EXPECT_EQ(c.tempoCurve[0], std::make_pair(0.0, 120.0));
    ASSERT_GE(c.beats.size(), 40u);
    EXPECT_DOUBLE_EQ(c.beats[1] - c.beats[0], 0.5);
}

TEST(Analyzer, AudioCadenceGivesChordsAndKey) {
    const MidiFile m = cadenceMidi();
    const auto audio = synth(m);
    const Analysis a = analyseAudio(audio);
    EXPECT_EQ(toString(a.globalKey), "C major");
    EXPECT_GE(agreement(a, expectedChord), 0.75);
}

// A drum beat on General MIDI's channel 10 (bass drum and snare on the
// beats, hi-hat on the eighths, a crash at each bar) under the cadence: the
// MIDI path reads the same chords as without it, and the same notes through
// the product's synthesiser, drums and all, keep the audio path's chords
// and key (tolerance as for the drum-less cadence) and give the drums' tempo.
MidiFile withRockBeat(MidiFile m) {
    for (int eighth = 0; eighth < static_cast<int>(m.duration / 0.25); ++eighth) {
        const double t = 0.25 * eighth;
        m.notes.push_back({t, t + 0.1, 42, 70, kPercussionChannel, 0});
        if (eighth % 2 == 0) m.notes.push_back({t, t + 0.1, (eighth / 2) % 2 == 0 ? 36 : 38, 110, kPercussionChannel, 0});
        if (eighth == 0) m.notes.push_back({t, t + 0.1, 49, 90, kPercussionChannel, 0});
    }
    std::stable_sort(m.notes.begin(), m.notes.end(), [](const MidiNote& a, const MidiNote& b) { return a.start < b.start; });
    return m;
}

// A long silence before the music (a lead-in, a hidden track) holds no beats
// and no tempo, and does not slow the tempo down: the surface rhythm is
// counted per second of music. Tolerance: 4 % (the scorer's Acc1).
TEST(Analyzer, ALongSilenceHasNoBeats) {
    const std::vector<float> music = synth(cadenceMidi());
    const double lead = 30.0;   // s
    std::vector<float> audio(static_cast<std::size_t>(lead * kAnalysisRate), 0.0f);
    audio.insert(audio.end(), music.begin(), music.end());
    const Analysis alone = analyseAudio(music), late = analyseAudio(audio);
    ASSERT_GT(alone.tempoBpm, 0.0);
    EXPECT_NEAR(late.tempoBpm / alone.tempoBpm, 1.0, 0.04) << late.tempoBpm << " against " << alone.tempoBpm;
    ASSERT_FALSE(late.beats.empty());
    EXPECT_GE(late.beats.front(), lead - 0.25);
    EXPECT_LE(late.beats.back(), late.duration);
    for (const auto& [t, bpm] : late.tempoCurve) EXPECT_GE(t, lead - 0.25) << "a tempo at " << t << " s, in the silence";
    EXPECT_NEAR(beatsBpm(late) / late.tempoBpm, 1.0, 0.04);
}

// A drum intro is music: its beats stay, though the chroma leaves drums out
// (8 s of a General MIDI kit, channel 10, then the cadence).
TEST(Analyzer, AMidiDrumIntroKeepsItsBeats) {
    MidiFile m = cadenceMidi();
    const double intro = 8.0;   // s
    for (auto& n : m.notes) {
        n.start += intro;
        n.end += intro;
    }
    for (double t = 0.0; t < intro; t += 0.5) m.notes.push_back({t, t + 0.05, t == std::floor(t) ? 36 : 42, 100, kPercussionChannel, 0});
    m.duration += intro;
    std::stable_sort(m.notes.begin(), m.notes.end(), [](const MidiNote& a, const MidiNote& b) { return a.start < b.start; });
    const Analysis a = analyseMidi(m);
    const auto inIntro = std::count_if(a.beats.begin(), a.beats.end(), [&](double b) { return b < intro - 0.5; });
    EXPECT_GE(inIntro, 10) << "beats in the drum intro";
    EXPECT_NEAR(beatsBpm(a), 120.0, 0.5);
}

// A steady tone starts once and then only ripples: a 220 Hz square wave and
// 50 Hz mains hum have no beat (they were read at 46 BPM), while the same
// square wave struck every half second has one.
TEST(Analyzer, ASteadyToneHasNoBeat) {
    const double rate = kAnalysisRate;
    std::vector<float> square(static_cast<std::size_t>(10.0 * rate)), hum(square.size()), struck(square.size());
    for (std::size_t i = 0; i < square.size(); ++i) {
        const double t = static_cast<double>(i) / rate;
        square[i] = std::sin(2.0 * std::numbers::pi * 220.0 * t) >= 0.0 ? 0.3f : -0.3f;
        hum[i] = static_cast<float>(0.3 * std::sin(2.0 * std::numbers::pi * 50.0 * t));
        struck[i] = static_cast<float>(static_cast<double>(square[i]) * std::exp(-std::fmod(t, 0.5) / 0.15));
    }
    for (const auto* signal : {&square, &hum}) {
        const Analysis a = analyseAudio(*signal);
        EXPECT_EQ(a.tempoBpm, 0.0);
        EXPECT_TRUE(a.beats.empty()) << a.beats.size() << " beats";
    }
    const Analysis notes = analyseAudio(struck);
    EXPECT_GT(notes.tempoBpm, 0.0);
    EXPECT_FALSE(notes.beats.empty());
}

TEST(Analyzer, DrumsAreRhythmNotHarmony) {
    const MidiFile plain = cadenceMidi();
    const MidiFile drummed = withRockBeat(plain);
    const Analysis a = analyseMidi(plain), b = analyseMidi(drummed);
    EXPECT_EQ(toString(b.globalKey), "C major");
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (std::size_t i = 0; i < a.segments.size(); ++i) EXPECT_EQ(a.segments[i].chord, b.segments[i].chord) << "segment " << i;

    const Analysis heard = analyseAudio(synthesize(drummed));
    EXPECT_EQ(toString(heard.globalKey), "C major");
    EXPECT_GE(agreement(heard, expectedChord), 0.75);
    // One chord to the bar of four is slow harmony for the level choice (it
    // expects about two beats to a chord), so half time is a fair reading
    // too; any other level is not (the scorer's Acc2 without 3x and 1/3).
    const double level = heard.tempoBpm / 120.0;
    EXPECT_TRUE(std::abs(level - 1.0) < 0.04 || std::abs(level - 0.5) < 0.02) << heard.tempoBpm << " BPM";
}

// A recording is read the same at any level: a quiet microphone, a soft
// transfer or a loud master give the chords, key and tempo of the same music
// at the usual level. The synthesised cadence peaks at 0.21 of full scale
// (-14 dBFS); 3e-3 puts it 50 dB down, where its frames fall under the
// chord model's quiet-frame level (without the gain the chords differ); 30 x
// takes its peaks past full scale, which float samples carry. Tolerance: the
// same chord at 95 % of the times checked.
TEST(Analyzer, LevelDoesNotChangeTheAnalysis) {
    const auto audio = synth(cadenceMidi());
    const Analysis usual = analyseAudio(audio);
    ASSERT_GE(agreement(usual, expectedChord), 0.75);
    for (const float gain : {3e-3f, 30.0f}) {
        std::vector<float> scaled(audio);
        for (float& v : scaled) v *= gain;
        const Analysis a = analyseAudio(scaled);
        EXPECT_GE(agreement(a, [&usual](double t) { return chordAt(usual, t); }), 0.95) << "gain " << gain;
        EXPECT_EQ(toString(a.globalKey), toString(usual.globalKey)) << "gain " << gain;
        EXPECT_NEAR(a.tempoBpm, usual.tempoBpm, 1e-6 * usual.tempoBpm) << "gain " << gain;
    }
}

// Noise at an RMS of `rms`, seeded.
std::vector<float> noise(double rms, std::size_t n) {
    std::mt19937 rng(11);
    std::normal_distribution<float> g(0.0f, static_cast<float>(rms));
    std::vector<float> out(n);
    for (float& v : out) v = g(rng);
    return out;
}

TEST(Analyzer, AnalysisGainBringsMusicToOneLevelAndLeavesDitherAndSilence) {
    const auto audio = synth(cadenceMidi());
    const double level = loudLevel(audio);
    // Tolerance: the nearest-rank 90th percentile of 49 half-second blocks
    // lies between their median and their largest.
    EXPECT_GT(level, 0.01);
    EXPECT_LT(level, 0.1);
    EXPECT_DOUBLE_EQ(analysisGain(audio), kAnalysisLevelRms / level);
    std::vector<float> quiet(audio);
    for (float& v : quiet) v *= 0.01f;
    // Tolerance: float rounding of the scaled samples.
    EXPECT_NEAR(analysisGain(quiet), 100.0 * analysisGain(audio), 1e-4 * analysisGain(quiet));
    // A DC offset is no loudness, and alone it is no music.
    std::vector<float> offset(audio);
    for (float& v : offset) v += 0.2f;
    EXPECT_NEAR(loudLevel(offset), level, 1e-4 * level);
    EXPECT_DOUBLE_EQ(analysisGain(std::vector<float>(44100, 0.2f)), 1.0);
    // Noise above the floor is brought up like music (5 %: the sample RMS of
    // 44100 draws); dither under it, digital silence and nothing stay.
    EXPECT_NEAR(analysisGain(noise(1e-3, 44100)), kAnalysisLevelRms / 1e-3, 0.05 * kAnalysisLevelRms / 1e-3);
    EXPECT_DOUBLE_EQ(analysisGain(noise(0.5 * kNoiseFloorRms, 44100)), 1.0);
    EXPECT_DOUBLE_EQ(analysisGain(std::vector<float>(44100, 0.0f)), 1.0);
    EXPECT_DOUBLE_EQ(analysisGain({}), 1.0);
    EXPECT_DOUBLE_EQ(loudLevel({}), 0.0);
    // Half a second and a little more is one block: the little more does not
    // count as a block of its own.
    std::vector<float> tail(noise(1e-2, 22050 + 1000));
    std::fill(tail.begin() + 22050, tail.end(), 0.0f);
    EXPECT_GT(loudLevel(tail), 0.009);
}

// A room around the piano: Schroeder's reverberator (four parallel feedback
// combs, 32-37 ms, with a 60 dB decay over `rt60` s, then two allpasses),
// `wet` times the reverberation added to the dry sound.
std::vector<float> inARoom(const std::vector<float>& dry, double rt60, float wet) {
    std::vector<float> tail(dry.size(), 0.0f);
    for (const std::size_t delay : {1422u, 1491u, 1557u, 1617u}) {
        const auto g = static_cast<float>(std::pow(10.0, -3.0 * static_cast<double>(delay) / (rt60 * kAnalysisRate)));
        std::vector<float> line(delay, 0.0f);
        for (std::size_t i = 0; i < dry.size(); ++i) {
            const float y = line[i % delay];
            line[i % delay] = dry[i] + g * y;
            tail[i] += 0.25f * y;
        }
    }
    for (const std::size_t delay : {225u, 556u}) {
        std::vector<float> line(delay, 0.0f);
        for (std::size_t i = 0; i < tail.size(); ++i) {
            const float held = line[i % delay];
            const float y = held - 0.5f * tail[i];
            line[i % delay] = tail[i] + 0.5f * y;
            tail[i] = y;
        }
    }
    std::vector<float> out(dry);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] += wet * tail[i];
    return out;
}
// A small microphone or loudspeaker: `x` through a second-order Butterworth
// high-pass at `hz` twice (24 dB an octave under it: a C3's fundamental
// loses 15 dB at 200 Hz, a G2's 27 dB).
std::vector<float> thin(std::vector<float> x, double hz) {
    const double w = 2.0 * std::numbers::pi * hz / kAnalysisRate, alpha = std::sin(w) / std::numbers::sqrt2;
    const double a0 = 1.0 + alpha, b0 = (1.0 + std::cos(w)) / 2.0 / a0, b1 = -2.0 * b0;
    const double a1 = -2.0 * std::cos(w) / a0, a2 = (1.0 - alpha) / a0;
    for (int pass = 0; pass < 2; ++pass) {
        double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
        for (float& v : x) {
            const double in = v, y = b0 * in + b1 * x1 + b0 * x2 - a1 * y1 - a2 * y2;
            x2 = x1;
            x1 = in;
            y2 = y1;
            y1 = y;
            v = static_cast<float>(y);
        }
    }
    return x;
}

// Recordings are not clean renders. The cadence in a reverberant room (RT60
// 1.2 s, the reverberation as loud as the sound), with noise 20 dB under its
// loud passages, and through a thin microphone that loses the bass
// fundamentals, is read as the clean cadence is. Tolerance: the same chord
// 90 % of the times checked (the room blurs each change by a tenth of a
// second or two), the same key.
TEST(Analyzer, ARoomNoiseAndAThinMicrophoneKeepTheChords) {
    const auto audio = synth(cadenceMidi());
    const Analysis clean = analyseAudio(audio);
    ASSERT_GE(agreement(clean, expectedChord), 0.75);
    std::vector<float> noisy(audio);
    const auto hiss = noise(0.1 * loudLevel(audio), audio.size());
    for (std::size_t i = 0; i < noisy.size(); ++i) noisy[i] += hiss[i];
    const std::pair<const char*, std::vector<float>> versions[] = {
        {"room", inARoom(audio, 1.2, 1.0f)}, {"noise", noisy}, {"thin", thin(audio, 200.0)}};
    for (const auto& [what, recording] : versions) {
        const Analysis a = analyseAudio(recording);
        EXPECT_GE(agreement(a, [&clean](double t) { return chordAt(clean, t); }), 0.9) << what;
        EXPECT_EQ(toString(a.globalKey), toString(clean.globalKey)) << what;
    }
}

TEST(Analyzer, OnlineStaysCloseToOffline) {
    const auto audio = synth(cadenceMidi());
    AnalysisOptions online;
    online.online = true;
    const double off = agreement(analyseAudio(audio), expectedChord);
    const double on = agreement(analyseAudio(audio, online), expectedChord);
    EXPECT_GE(on, off - 0.05);
}

TEST(Analyzer, SilenceIsNoChord) {
    const std::vector<float> silence(static_cast<std::size_t>(3 * kAnalysisRate), 0.0f);
    const Analysis a = analyseAudio(silence);
    for (const auto& s : a.segments) EXPECT_TRUE(s.chord.isNoChord()) << toHarte(s.chord);
    // Nothing pitched, so no key: not the default C major.
    EXPECT_FALSE(hasKey(a));
    EXPECT_EQ(keyName(a), "no key");
    // Drums alone neither.
    MidiFile drums = withRockBeat(cadenceMidi());
    std::erase_if(drums.notes, [](const MidiNote& n) { return !isPercussion(n); });
    EXPECT_EQ(keyName(analyseMidi(drums)), "no key");
    // A piece with chords has its key.
    const Analysis cadence = analyseMidi(cadenceMidi());
    EXPECT_TRUE(hasKey(cadence));
    EXPECT_EQ(keyName(cadence), "C major");
}

// What has no harmony has no chord and no key: a DC offset, a lone pitch
// (a lone C fits the fifth of F minor as well as the root of C major, and
// was read as F minor), an octave or an open fifth, and a tone too short to
// have a pitch. Held 8 s (four 2 s notes), through audio and MIDI alike.
TEST(Analyzer, WhatHasNoHarmonyHasNoChordAndNoKey) {
    auto expectNothing = [](const Analysis& a, const std::string& what) {
        ASSERT_EQ(a.segments.size(), 1u) << what;
        EXPECT_TRUE(a.segments[0].chord.isNoChord()) << what << ": " << toHarte(a.segments[0].chord);
        EXPECT_EQ(keyName(a), "no key") << what;
        EXPECT_TRUE(a.localKeys.empty()) << what;
    };
    const std::vector<float> dc(static_cast<std::size_t>(3 * kAnalysisRate), 0.5f);
    expectNothing(analyseAudio(dc), "DC");
    const std::pair<const char*, std::vector<int>> pitches[] = {{"C", {60}}, {"A", {57}}, {"octave", {48, 60}}, {"fifth", {48, 55}}};
    for (const auto& [what, notes] : pitches) {
        const MidiFile m = blockChords({notes}, 4);
        expectNothing(analyseMidi(m), std::string(what) + " (MIDI)");
        expectNothing(analyseAudio(synth(m)), std::string(what) + " (audio)");
    }
    // 10 ms of a triad: its spectrum spreads over several semitones.
    auto click = synth(blockChords({{60, 64, 67}}, 1));
    click.resize(static_cast<std::size_t>(0.01 * kAnalysisRate));
    expectNothing(analyseAudio(click), "10 ms");
    // Three pitch classes are a harmony: a bare triad has its chord and key,
    // and so has one held over a doubled root (its third and fifth well under
    // the root in the audio's treble).
    const Analysis triad = analyseMidi(blockChords({{60, 64, 67}}, 4));
    EXPECT_EQ(toHarte(chordAt(triad, 4.0)), "C:maj");
    EXPECT_EQ(keyName(triad), "C major");
    const Analysis doubled = analyseAudio(synth(blockChords({{36, 48, 60, 64, 67}}, 4)));
    EXPECT_EQ(toHarte(chordAt(doubled, 4.0)).substr(0, 5), "C:maj");
    EXPECT_EQ(keyName(doubled), "C major");
}

// A melody over a drone is music with a key, though the drone outweighs
// each of its notes many times: a C-G drone in two octaves held 28 s under
// the C major scale up and down in 1 s notes, through audio and MIDI; the
// melody alone, over an octave drone (one pitch class) and a melody that
// dwells on one tone. Tolerance: the
// key exactly; chords (of a drone and a melody, no analyst's reading to
// hold them to) over at least half the time.
TEST(Analyzer, AMelodyOverADroneHasAKey) {
    MidiFile m;
    m.tempos.push_back({0.0, 0, 500000.0});
    for (int drone : {48, 55, 60, 67}) m.notes.push_back({0.0, 28.0, drone, 80, 0, 0});
    const int scale[] = {72, 74, 76, 77, 79, 81, 83, 84, 83, 81, 79, 77, 76, 74};
    for (int k = 0; k < 28; ++k) m.notes.push_back({k * 1.0, k * 1.0 + 0.95, scale[k % 14], 80, 0, 0});
    m.duration = 28.0;
    std::stable_sort(m.notes.begin(), m.notes.end(), [](const MidiNote& a, const MidiNote& b) { return a.start < b.start; });
    MidiFile alone = m;   // and the melody alone
    std::erase_if(alone.notes, [](const MidiNote& n) { return n.end - n.start > 1.0; });
    MidiFile octave = alone;   // over a drone of one pitch class, C2 C3 (a bagpipe's)
    for (int drone : {36, 48}) octave.notes.push_back({0.0, 28.0, drone, 80, 0, 0});
    std::stable_sort(octave.notes.begin(), octave.notes.end(), [](const MidiNote& a, const MidiNote& b) { return a.start < b.start; });
    MidiFile reciting;   // a melody that dwells on G, leaving it one note in four
    const int turn[] = {69, 65, 64, 62};
    for (int k = 0; k < 28; ++k) reciting.notes.push_back({k * 1.0, k * 1.0 + 0.95, k % 4 == 3 ? turn[(k / 4) % 4] : 67, 80, 0, 0});
    reciting.duration = 28.0;
    for (const auto* piece : {&m, &alone, &octave, &reciting}) {
        for (const bool audio : {false, true}) {
            const std::string what = std::string(piece == &m ? "fifth drone, " : piece == &alone ? "melody alone, " : piece == &octave ? "octave drone, " : "reciting tone, ") +
                                     (audio ? "audio" : "MIDI");
            const Analysis a = audio ? analyseAudio(synth(*piece)) : analyseMidi(*piece);
            // The reciting tone's few notes leave its key open: it has one.
            if (piece == &reciting) EXPECT_NE(keyName(a), "no key") << what;
            else EXPECT_EQ(keyName(a), "C major") << what;
            double chords = 0.0;
            for (const auto& s : a.segments) chords += s.chord.isNoChord() ? 0.0 : s.end - s.start;
            EXPECT_GE(chords, 14.0) << what;
        }
    }
}

// A DC offset under the music changes nothing: the cadence on a constant
// +0.3 (a third of full scale) reads as the cadence alone, its chords within
// the tolerance of the clean synth (90 % of the time alike) and its key the same.
TEST(Analyzer, ADcOffsetDoesNotChangeTheChords) {
    const auto audio = synth(cadenceMidi());
    const Analysis clean = analyseAudio(audio);
    std::vector<float> offset(audio);
    for (float& v : offset) v += 0.3f;
    const Analysis a = analyseAudio(offset);
    EXPECT_GE(agreement(a, [&clean](double t) { return chordAt(clean, t); }), 0.9);
    EXPECT_EQ(keyName(a), keyName(clean));
}

TEST(Analyzer, LabHasOneLinePerSegment) {
    const Analysis a = analyseMidi(cadenceMidi());
    const std::string lab = toLab(a);
    EXPECT_EQ(static_cast<std::size_t>(std::count(lab.begin(), lab.end(), '\n')), a.segments.size());
    EXPECT_EQ(lab.rfind("0.000000\t", 0), 0u);
}

bool hasLabel(const Analysis& a, std::string_view harte) {
    for (const auto& s : a.segments)
        if (toHarte(s.chord) == harte) return true;
    return false;
}

TEST(Analyzer, CadentialSixFourBeforeTheDominantReadsAsTheDominant) {
    // I IV I64 V7 I in C major, 2 s each, 4 times: the I64 (C E G over G)
    // must come out as G:maj, as analysts label it.
    const MidiFile m = cadentialSixFourMidi();
    const Analysis a = analyseMidi(m);
    ASSERT_EQ(toString(a.globalKey), "C major");
    const auto expected = [](double time) {
        switch (static_cast<int>(time / 2.0) % 5) {
            case 1: return makeChord(5, ChordQuality::Maj);
            case 2: return makeChord(7, ChordQuality::Maj);
            case 3: return makeChord(7, ChordQuality::Dom7, 0);
            default: return makeChord(0, ChordQuality::Maj);
        }
    };
    // Tolerance: 85 % of the time (chord edges); the V7 over G is in root position.
    EXPECT_GE(agreement(a, expected), 0.85);
    EXPECT_FALSE(hasLabel(a, "C:maj/5"));
    AnalysisOptions plain;
    plain.cadentialSixFour = false;
    EXPECT_TRUE(hasLabel(analyseMidi(m, plain), "C:maj/5"));
}

TEST(Analyzer, CausalDecoderKnowsTheSixFourOnlyOnceTheDominantIsHeard) {
    // Online, a span is decided lag seconds after it ends: only the 6-4's
    // last half second (decided after the V has begun) can be read as V.
    const MidiFile m = cadentialSixFourMidi();
    AnalysisOptions online;
    online.online = true;
    online.lagSeconds = 0.5;
    const Analysis a = analyseMidi(m, online);
    int early = 0, late = 0;
    for (int rep = 0; rep < 4; ++rep) {
        const double sixFour = 10.0 * rep + 4.0;   // the I64 sounds over [sixFour, sixFour + 2)
        early += toHarte(chordAt(a, sixFour + 0.8)) == "C:maj/5";
        late += toHarte(chordAt(a, sixFour + 1.8)) == "G:maj";
    }
    EXPECT_GE(early, 3);
    EXPECT_GE(late, 3);
}

TEST(Analyzer, SixFourThatDoesNotGoToTheDominantStaysTheTonic) {
    // I IV I64 I: the 6-4 returns to the tonic (a passing or arpeggiated 6-4,
    // not a cadence), so it is the tonic triad over its fifth.
    const MidiFile m = blockChords({{48, 60, 64, 67}, {53, 60, 65, 69}, {43, 60, 64, 67}, {48, 60, 64, 67}}, 4);
    const Analysis a = analyseMidi(m);
    ASSERT_EQ(toString(a.globalKey), "C major");
    EXPECT_TRUE(hasLabel(a, "C:maj/5"));
    for (const auto& s : a.segments) EXPECT_NE(s.chord.root, 7) << toHarte(s.chord) << " at " << s.start;
}

// Function of the segment sounding at t, or none.
HarmonicFunction functionAt(const Analysis& a, double t) {
    for (const auto& s : a.segments)
        if (t >= s.start && t < s.end) return s.function;
    return HarmonicFunction::None;
}

TEST(Analyzer, GermanSixthBeforeTheDominantIsAugmented) {
    // i  Ger+6  V  i in C minor, 2 s each, 4 times. The German sixth (Ab C Eb
    // F#) sounds as Ab:7; going on to V it is the augmented sixth, so its
    // function is augmented while its label stays Ab:7.
    const MidiFile m = blockChords({{48, 60, 63, 67}, {44, 60, 63, 66, 72}, {43, 59, 62, 67}, {48, 60, 63, 67}}, 4);
    const Analysis a = analyseMidi(m);
    ASSERT_EQ(toString(a.globalKey), "C minor");
    EXPECT_TRUE(hasLabel(a, "Ab:7"));
    int augmented = 0;
    for (int rep = 0; rep < 4; ++rep) augmented += functionAt(a, 8.0 * rep + 3.0) == HarmonicFunction::Augmented;
    EXPECT_GE(augmented, 3);
    AnalysisOptions plain;
    plain.augmentedSixth = false;
    const Analysis b = analyseMidi(m, plain);
    for (int rep = 0; rep < 4; ++rep) EXPECT_NE(functionAt(b, 8.0 * rep + 3.0), HarmonicFunction::Augmented);
}

TEST(Analyzer, SeventhChordOnTheFlatSixthElsewhereStaysASeventh) {
    // i iv V i  Ab7 Db V7 i in C minor: the Ab7 resolves as a dominant (to
    // Db, the Neapolitan), not as an augmented sixth, so it keeps the table's
    // reading.
    const MidiFile m = blockChords({{48, 60, 63, 67}, {53, 60, 65, 68}, {43, 59, 62, 67}, {48, 60, 63, 67},
                                    {44, 60, 63, 66, 72}, {49, 61, 65, 68}, {43, 59, 62, 65, 67}, {48, 60, 63, 67}},
                                   3);
    const Analysis a = analyseMidi(m);
    ASSERT_EQ(toString(a.globalKey), "C minor");
    for (const auto& s : a.segments) EXPECT_NE(s.function, HarmonicFunction::Augmented) << toHarte(s.chord) << " at " << s.start;
}

TEST(Analyzer, StaccatoChordsCarryOnThroughTheirRests) {
    // I IV V7 I struck for 0.5 s with 1.5 s of silence after each: the
    // harmony goes on through the rests, so nothing between the first and
    // the last chord is N, and each chord lasts until the next is struck.
    MidiFile m = cadenceMidi();
    for (auto& n : m.notes) n.end = n.start + 0.5;
    const Analysis a = analyseMidi(m);
    for (const auto& s : a.segments) {
        if (s.start > 0.3 && s.end < m.duration - 2.0) {
            EXPECT_FALSE(s.chord.isNoChord()) << "N at " << s.start << " s";
        }
    }
    const auto expected = [](double time) {
        switch (static_cast<int>(time / 2.0) % 4) {
            case 1: return makeChord(5, ChordQuality::Maj);
            case 2: return makeChord(7, ChordQuality::Dom7, 0);
            default: return makeChord(0, ChordQuality::Maj);
        }
    };
    EXPECT_GE(agreement(a, expected), 0.85);
    AnalysisOptions strict;
    strict.restHoldSeconds = 0.0;
    bool sawRest = false;
    for (const auto& s : analyseMidi(m, strict).segments) sawRest = sawRest || (s.chord.isNoChord() && s.start > 0.3);
    EXPECT_TRUE(sawRest);
}

// A bowed string tone: a 60 ms attack, held level, a 5.5 Hz vibrato of
// +-25 cents on every partial (integrated phase), partials 1/k.
void addBowedNote(std::vector<float>& out, double start, double end, int pitch, double level, double vibratoPhase) {
    const double rate = kAnalysisRate;
    const double f0 = 440.0 * std::pow(2.0, (pitch - 69) / 12.0);
    const auto a = static_cast<std::size_t>(start * rate), b = std::min(out.size(), static_cast<std::size_t>(end * rate));
    double phase = 0.0;
    for (std::size_t i = a; i < b; ++i) {
        const double t = static_cast<double>(i - a) / rate;
        const double cents = 25.0 * std::sin(2.0 * std::numbers::pi * 5.5 * t + vibratoPhase);
        phase += 2.0 * std::numbers::pi * f0 * std::pow(2.0, cents / 1200.0) / rate;
        const double envelope = level * std::min(1.0, t / 0.06) * std::min(1.0, (end - start - t) / 0.03);
        double v = 0.0;
        for (int k = 1; k <= 6 && k * f0 < 0.45 * rate; ++k) v += std::sin(k * phase) / k;
        out[i] += static_cast<float>(envelope * v);
    }
}

// A string quartet's texture: a legato melody in quarter notes
// over chords held a bar each, every voice with vibrato. The vibrato moves
// each partial across a bin several times a second, which plain spectral
// flux hears as a stream of onsets at the vibrato's rate (the beat tracker
// then found no beat level on string renders of the dev scores); the
// tracker's flux compares each bin with its neighbours a little earlier.
// Tolerance: within 4 % of the beat or of twice or half of it (the scorer's
// Acc2 without 3x and 1/3).
class StringVibrato : public ::testing::TestWithParam<double> {};

TEST_P(StringVibrato, IsNotABeat) {
    const double bpm = GetParam();
    const double beat = 60.0 / bpm;   // s
    const std::vector<std::vector<int>> chords = {{48, 55, 64}, {45, 57, 64}, {41, 57, 65}, {43, 55, 62}};
    const int melody[] = {72, 74, 76, 77, 76, 74, 72, 71, 69, 71, 72, 74, 76, 74, 72, 71};
    const int bars = 12;
    std::vector<float> audio(static_cast<std::size_t>((bars * 4 * beat + 0.5) * kAnalysisRate), 0.0f);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
    for (int bar = 0; bar < bars; ++bar) {
        const double t0 = bar * 4 * beat;
        for (int p : chords[static_cast<std::size_t>(bar) % chords.size()]) addBowedNote(audio, t0, t0 + 4 * beat, p, 0.03, phase(rng));
        for (int k = 0; k < 4; ++k) {
            const int note = melody[(4 * bar + k) % 16];
            addBowedNote(audio, t0 + k * beat, t0 + (k + 1) * beat, note, 0.04, phase(rng));
        }
    }
    const Analysis a = analyseAudio(audio);
    const double level = a.tempoBpm / bpm;
    EXPECT_TRUE(std::abs(level - 1.0) < 0.04 || std::abs(level - 2.0) < 0.08 || std::abs(level - 0.5) < 0.02)
        << a.tempoBpm << " BPM for a " << bpm << " BPM beat";
}

INSTANTIATE_TEST_SUITE_P(BeatLevel, StringVibrato, ::testing::Values(56.0, 72.0, 96.0, 120.0),
                         [](const ::testing::TestParamInfo<double>& p) { return std::to_string(static_cast<int>(p.param)) + "bpm"; });

TEST(BeatLevel, SlowMusicIsNotReadAtFourTimesItsBeat) {
    // A 33 BPM adagio tracked at 132 (4x) with chords lasting about two beats:
    // the choice must land on 33 or 66 (x1 or x2 of the beat), never 132.
    const double chosen = chooseBeatLevel(132.0, 3.6);
    EXPECT_TRUE(std::abs(chosen - 33.0) < 1.0 || std::abs(chosen - 66.0) < 1.0) << chosen;
    // An allegro tracked at its beat with chords changing every beat or two stays.
    EXPECT_NEAR(chooseBeatLevel(140.0, 0.8), 140.0, 1e-9);
    EXPECT_EQ(chooseBeatLevel(0.0, 1.0), 0.0);
}

TEST(BeatLevel, TheSurfaceRhythmTellsATatumFromABeat) {
    // Tracked at 128 with chords every 1.9 s, harmony alone keeps 128. With
    // two onsets a second (about one per tracked beat: the tracker is on the
    // tatum of a slow movement) the choice goes to 64 or below; with eight a
    // second (four sixteenths to a 128 beat) it stays.
    EXPECT_NEAR(chooseBeatLevel(128.0, 1.9), 128.0, 1e-9);
    EXPECT_LE(chooseBeatLevel(128.0, 1.9, 2.0), 64.0 + 1e-9);
    EXPECT_NEAR(chooseBeatLevel(128.0, 1.9, 8.0), 128.0, 1e-9);
    // A prelude in running sixteenths at 66 (4.4 onsets a second, a chord a
    // bar): four notes to its beat is not too many, so it is not doubled.
    EXPECT_NEAR(chooseBeatLevel(66.0, 3.6, 4.4), 66.0, 1e-9);
    BeatLevelConfig off;
    off.onsetOctaves = 0.0;
    EXPECT_NEAR(chooseBeatLevel(128.0, 1.9, 2.0, off), 128.0, 1e-9);
}

TEST(BeatLevel, HarmonyInThreesTellsA68FromA24) {
    // Chord changes at the given times (s) as analysed segments.
    auto segments = [](const std::vector<double>& starts) {
        std::vector<AnalysedSegment> out;
        for (std::size_t i = 0; i < starts.size(); ++i) {
            AnalysedSegment s;
            s.start = starts[i];
            s.end = i + 1 < starts.size() ? starts[i + 1] : starts[i] + 1.0;
            s.chord = makeChord(static_cast<int>(i * 7 % 12), ChordQuality::Maj);   // a new root each time
            out.push_back(s);
        }
        return out;
    };
    // Tracked at 150 (quarters of 0.4 s; half-beats, the eighths, 0.2 s).
    // A 6/8 at 100 dotted quarters: harmony changes after 3 or 9 eighths,
    // now and then after a whole bar of 6, with the detector's jitter.
    const double eighth = 30.0 / 150.0;
    std::vector<double> beats;   // the tracked quarters, over 60 s
    for (int k = 0; k <= 150; ++k) beats.push_back(0.4 * k);
    std::vector<double> sixEight{0.0};
    const int pattern68[] = {3, 3, 6, 9, 3, 3, 3, 9, 6, 3};
    for (int r = 0; r < 4; ++r) {
        for (int n : pattern68) sixEight.push_back(sixEight.back() + n * eighth + (r % 2 ? 0.02 : -0.02));
    }
    int counted = 0;
    const double ternary = ternaryGrouping(segments(sixEight), beats, &counted);
    EXPECT_GT(ternary, 5.0);
    EXPECT_EQ(counted, 31);   // 40 intervals, 8 of them bars; the first segment's start begins the piece, no change
    // A 2/4 at 150 changing after 2, 4 or 8 eighths: duple.
    std::vector<double> twoFour{0.0};
    const int pattern24[] = {4, 2, 2, 8, 4, 4, 2, 2};
    for (int r = 0; r < 4; ++r) {
        for (int n : pattern24) twoFour.push_back(twoFour.back() + n * eighth);
    }
    EXPECT_LT(ternaryGrouping(segments(twoFour), beats), 0.1);
    // A 3/4 tracked on its quarter, harmony changing every bar (6 eighths) with
    // a few changes after a dotted quarter: the tracker is on the beat.
    std::vector<double> threeFour{0.0};
    const int pattern34[] = {6, 6, 3, 3, 6, 6, 12, 6};
    for (int r = 0; r < 4; ++r) {
        for (int n : pattern34) threeFour.push_back(threeFour.back() + n * eighth);
    }
    EXPECT_EQ(ternaryGrouping(segments(threeFour), beats), 0.0);
    // Levels from a beat of three tatums (100 = 2/3 of 150): never twice it
    // (200, a beat of one and a half eighths); the dotted quarter stays.
    const double fromThree = chooseBeatLevel(100.0, 0.8, 0.0, {}, true);
    EXPECT_NEAR(fromThree, 100.0, 1e-9);
    BeatLevelConfig fast;
    fast.priorBpm = 200.0;   // a prior that would pick 200 among plain levels
    EXPECT_NEAR(chooseBeatLevel(100.0, 0.8, 0.0, fast), 200.0, 1e-9);
    EXPECT_NE(chooseBeatLevel(100.0, 0.8, 0.0, fast, true), 200.0);
}

TEST(BeatLevel, A68TrackedInQuartersReportsItsDottedQuarter) {
    // Features as a 6/8 at 100 dotted quarters would give them when the
    // tracker counts quarters (150 BPM): beats every 0.4 s, and exact chroma
    // of chords lasting three eighths (0.6 s), now and then a bar (1.2 s),
    // I IV V I ... in C. The analysis must report the dotted quarter (100, or
    // its half or double); without the rule it keeps a level of the quarter.
    MusicFeatures f;
    f.duration = 60.0;
    f.symbolic = true;
    for (double t = 0.0; t < f.duration - 1e-9; t += 0.4) f.beats.push_back(t);
    const int roots[] = {0, 5, 7, 0, 9, 2, 7, 0};
    std::vector<std::pair<double, int>> changes;   // (start s, root)
    double t = 0.0;
    for (int i = 0; t < f.duration; ++i) {
        changes.emplace_back(t, roots[i % 8]);
        t += (i % 5 == 4 ? 6 : 3) * 0.2;
    }
    const double hop = kChromaHop / kAnalysisRate;
    std::size_t c = 0;
    for (double ft = 0.5 * hop; ft < f.duration; ft += hop) {
        while (c + 1 < changes.size() && changes[c + 1].first <= ft) ++c;
        const Chord chord = makeChord(changes[c].second, ChordQuality::Maj);
        ChromaFrame fr;
        fr.time = ft;
        fr.energy = 0.5f;
        for (int pc = 0; pc < 12; ++pc) fr.treble[static_cast<std::size_t>(pc)] = (chord.pitchClasses() >> pc) & 1u ? 1.0f : 0.0f;
        fr.bass[static_cast<std::size_t>(chord.root)] = 1.0f;
        f.frames.push_back(fr);
    }
    f.onsetsPerSecond = 5.0;   // eighths
    AnalysisOptions o;
    o.onsetBeatsForTempo = false;   // the beats as given
    const Analysis a = analyseFeatures(f, o);
    const double q = a.tempoBpm / 100.0;
    EXPECT_TRUE(std::abs(q - 1.0) < 0.02 || std::abs(q - 0.5) < 0.01 || std::abs(q - 2.0) < 0.04) << a.tempoBpm;
    // The beats reported are those of that level (one in one and a half of
    // the tracked quarters for the dotted quarter), within the piece.
    EXPECT_NEAR(beatsBpm(a) / a.tempoBpm, 1.0, 0.01) << beatsBpm(a) << " against " << a.tempoBpm;
    ASSERT_FALSE(a.beats.empty());
    EXPECT_GE(a.beats.front(), 0.0);
    EXPECT_LE(a.beats.back(), f.duration);
    o.beatLevel.ternaryChangeRatio = 0.0;
    const double plain = analyseFeatures(f, o).tempoBpm;
    EXPECT_NEAR(std::remainder(std::log2(plain / 150.0), 1.0), 0.0, 1e-6) << plain;   // 150 x 2^k
}

// Clarity: the share of an envelope's local maxima that stand out as
// onsets. Struck notes over a quiet floor: most maxima are notes. The same
// notes barely above a busy floor (a bowed legato whose bow and vibrato keep
// the flux up): few are, and the count is not used for the metrical level.
TEST(BeatLevel, OnsetClarityTellsStruckNotesFromABowedLegato) {
    const double rate = 86.0;
    std::uint32_t seed = 11;
    auto noise = [&seed] {
        seed = seed * 1664525u + 1013904223u;
        return static_cast<float>(seed >> 8) / 16777216.0f;
    };
    // The floor: noise smoothed over 8 values (93 ms), as a flux computed
    // over overlapping windows is.
    std::vector<float> floor(static_cast<std::size_t>(60 * rate) + 8);
    for (float& v : floor) v = noise();
    std::vector<float> struck(floor.size() - 8), bowed(struck.size());
    for (std::size_t i = 0; i < struck.size(); ++i) {
        float smooth = 0.0f;
        for (std::size_t j = 0; j < 8; ++j) smooth += floor[i + j] / 8.0f;
        struck[i] = 0.02f * smooth;
        bowed[i] = 0.5f + 0.5f * smooth;
    }
    for (double t = 0.1; t < 59.9; t += 0.5) {   // 2 notes a second
        const auto k = static_cast<std::size_t>(t * rate);
        for (std::size_t j = 0; j < 4; ++j) {
            struck[k + j] += static_cast<float>(1.0 / (1.0 + static_cast<double>(j)));
            bowed[k + j] += static_cast<float>(0.3 / (1.0 + static_cast<double>(j)));
        }
    }
    const OnsetCount a = countOnsets(struck, rate), b = countOnsets(bowed, rate);
    EXPECT_NEAR(a.perSecond, 2.0, 0.1);
    EXPECT_GT(a.clarity, 2.0 * BeatLevelConfig{}.minOnsetClarity) << a.clarity;
    EXPECT_LT(b.clarity, BeatLevelConfig{}.minOnsetClarity) << b.clarity;
    std::cout << "  [clarity] struck " << a.clarity << ", bowed " << b.clarity << "\n";
    EXPECT_EQ(countOnsets({}, rate).clarity, 0.0);
}

TEST(BeatLevel, OnsetDensityCountsThePeaksOfAnEnvelope) {
    // An envelope at 86 values/s: 5 onsets/s (decaying bumps) over a noisy
    // floor, 60 s. Tolerance 3 %: the peak test must neither miss bumps nor
    // count the floor's wiggles.
    const double rate = 86.0;
    std::vector<float> env(static_cast<std::size_t>(60 * rate));
    std::uint32_t seed = 7;
    for (std::size_t i = 0; i < env.size(); ++i) {
        seed = seed * 1664525u + 1013904223u;
        env[i] = 0.05f * static_cast<float>(seed >> 8) / 16777216.0f;
    }
    for (double t = 0.1; t < 59.9; t += 0.2) {
        const auto k = static_cast<std::size_t>(t * rate);
        for (std::size_t j = 0; j < 4; ++j) env[k + j] += static_cast<float>(1.0 / (1.0 + static_cast<double>(j)));
    }
    EXPECT_NEAR(onsetDensity(env, rate), 5.0, 0.15);
    EXPECT_EQ(onsetDensity({}, rate), 0.0);
    // Silence has no onsets.
    EXPECT_EQ(onsetDensity(std::vector<float>(1000, 0.0f), rate), 0.0);
}

}  // namespace
}  // namespace swarmpaint::music
