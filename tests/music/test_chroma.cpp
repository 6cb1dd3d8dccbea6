#include "swarmpaint/music/chroma.hpp"

#include "swarmpaint/music/chord.hpp"
#include "swarmpaint/music/midi_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <span>
#include <stdexcept>
#include <vector>

namespace swarmpaint::music {
namespace {

constexpr double kSampleRate = 44100.0;
constexpr double kPi = std::numbers::pi;

int mod12(int v) { return ((v % 12) + 12) % 12; }

// Intervals above a root -> pitch classes.
PitchClassMask rotateMask(PitchClassMask intervals, int root) {
    PitchClassMask out = 0;
    for (int i = 0; i < 12; ++i)
        if ((intervals >> i) & 1u) out = static_cast<PitchClassMask>(out | (1u << mod12(i + root)));
    return out;
}

// Uniform in [lo, hi) from the raw 32-bit output of mt19937 (whose sequence the
// standard fixes), so the test signals are the same with any standard library.
double uniform(std::mt19937& rng, double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng()) / 4294967296.0;
}

// ------------------------------------------------------------ piano-like synth

// Additive piano-like tones: partial k = 1..12 at f_k = k f0 sqrt(1 + B k^2)
// (string inharmonicity, B = 1e-4: the 12th partial ~12 cents sharp), amplitude
// 1/k^rolloff, exponential decay with time constant decay / (1 + 0.3 (k - 1))
// (higher partials die first), a 5 ms linear attack and a 50 ms linear release.
struct PianoSynth {
    double inharmonicity = 1e-4;  // B
    double rolloff = 1.0;         // p in 1/k^p
    int partials = 12;
    double decay = 1.5;           // s, time constant of the fundamental
    double attack = 0.005;        // s
    double release = 0.05;        // s

    // Adds a tone of MIDI `pitch`, detuned by `cents`, from `start` for
    // `duration` s (then the release), peak amplitude `amp` on partial 1.
    void addNote(std::vector<float>& out, double pitch, double cents, double start, double duration, double amp) const {
        const double f0 = 440.0 * std::exp2((pitch - 69.0) / 12.0 + cents / 1200.0);
        const auto first = static_cast<std::size_t>(start * kSampleRate);
        const auto length = static_cast<std::size_t>((duration + release) * kSampleRate);
        if (out.size() < first + length) out.resize(first + length, 0.0f);
        for (int k = 1; k <= partials; ++k) {
            const double fk = k * f0 * std::sqrt(1.0 + inharmonicity * k * k);
            if (fk > 0.45 * kSampleRate) break;
            const double ak = amp / std::pow(k, rolloff);
            const double tau = decay / (1.0 + 0.3 * (k - 1));
            // Damped oscillator y[t] = r^t sin(w t + phase) by its two-term
            // recurrence y[t] = 2 r cos(w) y[t-1] - r^2 y[t-2], in double.
            const double w = 2.0 * kPi * fk / kSampleRate;
            const double r = std::exp(-1.0 / (tau * kSampleRate));
            const double phase = 0.7 * k;  // fixed, different phases
            const double c1 = 2.0 * r * std::cos(w);
            const double c2 = r * r;
            double y1 = std::sin(phase - w) / r;  // y[-1]
            double y0 = std::sin(phase);          // y[0]
            const auto attackEnd = static_cast<std::size_t>(attack * kSampleRate);
            const auto releaseStart = static_cast<std::size_t>(duration * kSampleRate);
            float* dst = out.data() + first;
            for (std::size_t t = 0; t < length; ++t) {
                double gain = ak;
                if (t < attackEnd) gain *= static_cast<double>(t) / static_cast<double>(attackEnd);
                if (t > releaseStart)
                    gain *= std::max(0.0, 1.0 - static_cast<double>(t - releaseStart) / (release * kSampleRate));
                dst[t] += static_cast<float>(gain * y0);
                const double next = c1 * y0 - c2 * y1;
                y1 = y0;
                y0 = next;
            }
        }
    }
};

// ------------------------------------------------------------ naive FFT chroma

// The baseline: Hann-windowed FFT magnitude, each bin between A0 and C8 added
// to the pitch class nearest its frequency. Same frame (8192) as the extractor.
void fftInPlace(std::vector<std::complex<double>>& a) {
    const std::size_t n = a.size();
    for (std::size_t i = 1, j = 0; i < n; ++i) {
        std::size_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) std::swap(a[i], a[j]);
    }
    for (std::size_t len = 2; len <= n; len <<= 1) {
        const std::size_t half = len / 2;
        std::vector<double> wr(half), wi(half);
        for (std::size_t j = 0; j < half; ++j) {
            const double angle = -2.0 * kPi * static_cast<double>(j) / static_cast<double>(len);
            wr[j] = std::cos(angle);
            wi[j] = std::sin(angle);
        }
        for (std::size_t i = 0; i < n; i += len) {
            for (std::size_t j = 0; j < half; ++j) {
                // Real arithmetic: std::complex's operator* checks for infinities (slow).
                const std::complex<double> u = a[i + j];
                const std::complex<double> b = a[i + j + half];
                const std::complex<double> v(b.real() * wr[j] - b.imag() * wi[j], b.real() * wi[j] + b.imag() * wr[j]);
                a[i + j] = u + v;
                a[i + j + half] = u - v;
            }
        }
    }
}

std::array<double, 12> naiveChroma(const std::vector<float>& x, std::size_t centre) {
    constexpr std::size_t n = 8192;
    static const std::vector<double> window = [] {
        std::vector<double> w(n);
        for (std::size_t t = 0; t < n; ++t) w[t] = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(t) / n);
        return w;
    }();
    // Pitch class of each bin between A0 and C8, -1 outside.
    static const std::vector<int> binClass = [] {
        std::vector<int> c(n / 2, -1);
        for (std::size_t k = 1; k < n / 2; ++k) {
            const double f = static_cast<double>(k) * kSampleRate / n;
            if (f >= 27.5 && f <= 4186.0) c[k] = mod12(static_cast<int>(std::lround(69.0 + 12.0 * std::log2(f / 440.0))));
        }
        return c;
    }();
    std::vector<std::complex<double>> a(n);
    for (std::size_t t = 0; t < n; ++t) {
        const long i = static_cast<long>(centre) - static_cast<long>(n / 2) + static_cast<long>(t);
        a[t] = (i >= 0 && i < static_cast<long>(x.size())) ? window[t] * static_cast<double>(x[static_cast<std::size_t>(i)]) : 0.0;
    }
    fftInPlace(a);
    std::array<double, 12> chroma{};
    for (std::size_t k = 1; k < n / 2; ++k)
        if (binClass[k] >= 0) chroma[static_cast<std::size_t>(binClass[k])] += std::sqrt(std::norm(a[k]));
    return chroma;
}

// ------------------------------------------------------------ helpers

using Chroma = std::array<double, 12>;

// Mean chroma over frames with time in [from, to].
std::pair<Chroma, Chroma> meanChroma(const std::vector<ChromaFrame>& frames, double from, double to) {
    Chroma treble{}, bass{};
    for (const ChromaFrame& f : frames) {
        if (f.time < from || f.time > to) continue;
        for (std::size_t c = 0; c < 12; ++c) {
            treble[c] += static_cast<double>(f.treble[c]);
            bass[c] += static_cast<double>(f.bass[c]);
        }
    }
    return {treble, bass};
}

// Are the `count` largest bins exactly the pitch classes of `mask`?
bool topBinsAre(const Chroma& chroma, PitchClassMask mask, int count) {
    std::array<int, 12> order{};
    for (int c = 0; c < 12; ++c) order[static_cast<std::size_t>(c)] = c;
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return chroma[static_cast<std::size_t>(a)] > chroma[static_cast<std::size_t>(b)]; });
    for (int i = 0; i < count; ++i)
        if (((mask >> order[static_cast<std::size_t>(i)]) & 1u) == 0) return false;
    return true;
}

int argmax(const Chroma& c) { return static_cast<int>(std::max_element(c.begin(), c.end()) - c.begin()); }

double share(const Chroma& c, int pitchClass) {
    double total = 0.0;
    for (double v : c) total += v;
    return total > 0.0 ? c[static_cast<std::size_t>(pitchClass)] / total : 0.0;
}

std::vector<float> chordSignal(const PianoSynth& synth, const std::vector<int>& pitches, double cents,
                               const std::vector<double>& amps, double seconds) {
    std::vector<float> x;
    for (std::size_t i = 0; i < pitches.size(); ++i) synth.addNote(x, pitches[i], cents, 0.05, 1.0, amps[i]);
    x.resize(static_cast<std::size_t>(seconds * kSampleRate), 0.0f);
    return x;
}

// ------------------------------------------------------------ tests

// 12 roots x (4 triads x 3 inversions + 5 seventh chords x 4 inversions) = 384
// chords. Voicing: the bass note (the inversion's chord tone) in C2..B2, the
// chord's tones in close position above a random note in E3..D4, random
// levels, the whole chord detuned by a random -40..+40 cents. Measured: the
// mean chroma over 0.25..1.0 s (the tones sound 0.05..1.05 s).
TEST(ChromaTest, SyntheticChordsTrebleAndBass) {
    const PianoSynth synth;
    const std::array<ChordQuality, 9> qualities = {ChordQuality::Maj,  ChordQuality::Min,  ChordQuality::Dim,
                                                   ChordQuality::Aug,  ChordQuality::Dom7, ChordQuality::Maj7,
                                                   ChordQuality::Min7, ChordQuality::Hdim7, ChordQuality::Dim7};
    std::mt19937 rng(20240611);
    int total = 0, trebleHits = 0, bassHits = 0, naiveTrebleHits = 0;
    double worstTuning = 0.0;
    for (ChordQuality quality : qualities) {
        std::vector<int> intervals;
        for (int i = 0; i < 12; ++i)
            if ((qualityIntervals(quality) >> i) & 1u) intervals.push_back(i);
        for (int root = 0; root < 12; ++root) {
            for (std::size_t inversion = 0; inversion < intervals.size(); ++inversion) {
                const PitchClassMask mask = rotateMask(qualityIntervals(quality), root);
                const int bassPc = mod12(root + intervals[inversion]);
                const double cents = uniform(rng, -40.0, 40.0);
                const int base = 52 + static_cast<int>(rng() % 11);  // E3..D4
                std::vector<int> pitches = {36 + mod12(bassPc - 36)};
                std::vector<double> amps = {0.3};
                for (int iv : intervals) {
                    pitches.push_back(base + mod12(root + iv - base));
                    amps.push_back(uniform(rng, 0.15, 0.3));
                }
                const std::vector<float> x = chordSignal(synth, pitches, cents, amps, 1.3);
                ChromaExtractor extractor;
                extractor.process(x);
                extractor.finish();
                std::vector<ChromaFrame> frames;
                extractor.takeFrames(frames);
                const auto [treble, bass] = meanChroma(frames, 0.25, 1.0);
                const int k = static_cast<int>(intervals.size());
                const bool trebleOk = topBinsAre(treble, mask, k);
                const bool bassOk = argmax(bass) == bassPc;
                Chroma naive{};
                for (std::size_t centre = 11025; centre <= 44100; centre += 4096) {  // every other frame of 0.25..1 s
                    const Chroma c = naiveChroma(x, centre);
                    for (std::size_t i = 0; i < 12; ++i) naive[i] += c[i];
                }
                naiveTrebleHits += topBinsAre(naive, mask, k) ? 1 : 0;
                ++total;
                trebleHits += trebleOk ? 1 : 0;
                bassHits += bassOk ? 1 : 0;
                worstTuning = std::max(worstTuning, std::abs(extractor.tuningCents() - cents));
                if (!trebleOk || !bassOk)
                    std::printf("  miss: %s inversion %zu, %+.1f cents:%s%s\n",
                                toHarte(makeChord(root, quality, intervals[inversion])).c_str(), inversion, cents,
                                trebleOk ? "" : " treble", bassOk ? "" : " bass");
            }
        }
    }
    const double trebleRate = static_cast<double>(trebleHits) / total;
    const double bassRate = static_cast<double>(bassHits) / total;
    const double naiveRate = static_cast<double>(naiveTrebleHits) / total;
    std::printf("[chroma] %d synthetic chords: treble top-k exact %.1f %% (naive FFT chroma %.1f %%), "
                "bass argmax %.1f %%, worst tuning error %.2f cents\n",
                total, 100 * trebleRate, 100 * naiveRate, 100 * bassRate, worstTuning);
    EXPECT_GE(trebleRate, 0.95);
    EXPECT_GE(bassRate, 0.95);
    EXPECT_LE(worstTuning, 5.0);
}

// How often the bass chroma's strongest pitch class (mean over 0.25..1 s)
// is the expected one, with a rule on (`with`) and off (`without`); the
// rule must get all but one right, and more than without it.
struct BassTally {
    ChromaConfig with, without;
    int hits = 0, hitsWithout = 0, total = 0;

    void add(const std::vector<float>& x, int expected) {
        hits += argmax(meanChroma(computeChroma(x, with), 0.25, 1.0).second) == expected ? 1 : 0;
        hitsWithout += argmax(meanChroma(computeChroma(x, without), 0.25, 1.0).second) == expected ? 1 : 0;
        ++total;
    }
    void check(const char* signals, const char* rule) const {
        std::printf("[chroma] %s: bass right %d / %d (%d without %s)\n", signals, hits, total, hitsWithout, rule);
        EXPECT_GE(hits, total - 1);
        EXPECT_GT(hits, hitsWithout);
    }
};

// A first-inversion triad with its bass in the tenor (the third in C3..B3)
// under the root, fifth and root an octave up (C4 G4 C5 over E3): those
// upper notes are partials 4, 6 and 8 of the root two octaves down (C2), so
// the transcription finds a ghost C2 that the lowest-note weighting would
// make the bass. Its fundamental and octave are not in the spectrum, and the
// bass chroma discounts it for that: the bass is the third.
TEST(ChromaTest, GhostRootUnderATenorBassIsNotTheBass) {
    const PianoSynth synth;
    // The lowest-peak rule (bassPeakShare) off in both, so that this tests
    // the fundamental check alone: the rule finds the tenor bass too.
    BassTally tally;
    tally.with.bassPeakShare = 0.0;
    tally.without = tally.with;
    tally.without.bassFundamentalShare = 0.0;
    for (int root = 0; root < 12; ++root) {
        for (bool minor : {false, true}) {
            const int third = 48 + mod12(root + (minor ? 3 : 4));
            const int top = 60 + root;
            tally.add(chordSignal(synth, {third, top, top + 7, top + 12}, 0.0, {0.4, 0.5, 0.5, 0.5}, 1.3), mod12(third));
        }
    }
    tally.check("tenor-bass first inversions", "the fundamental check");
}

// A soft bass note (half the chord's amplitude) under a chord in the tenor:
// the fifth in C2..B2 under a root-position triad from C3 with the root an
// octave up, a 6-4 over its bass. The transcription gives the chord's low
// notes more of the bass register than the soft bass (measured: the bass
// right in 9 of 12 without the lowest-peak rule), but the bass is the
// lowest note that stands out in the spectrum, and the bass chroma follows
// it. (At a third of the chord's amplitude the lowest basses, D2..F#2, fall
// under bassPeakShare.)
TEST(ChromaTest, SoftBassUnderALoudTenorChordIsTheBass) {
    const PianoSynth synth;
    BassTally tally;
    tally.without.bassPeakShare = 0.0;
    for (int root = 0; root < 12; ++root) {
        const int bass = 36 + mod12(root + 7);
        const int low = 48 + root;
        tally.add(chordSignal(synth, {bass, low, low + 4, low + 7, low + 12}, 0.0, {0.25, 0.5, 0.5, 0.5, 0.5}, 1.3),
                  mod12(bass));
    }
    tally.check("soft bass under a tenor chord", "the lowest peak");
}

// A single tone in the treble register (C3..C6, full treble weight): at least
// 0.6 of the chroma mass on its pitch class. Plain FFT chroma spreads a tone
// over its partials' pitch classes (3rd harmonic: the fifth, 5th: the major
// third), which the NNLS step folds back onto the note.
TEST(ChromaTest, SingleNoteMassOnItsPitchClass) {
    const PianoSynth synth;
    double worst = 1.0, worstNaive = 1.0, sum = 0.0, sumNaive = 0.0, fifth = 0.0, fifthNaive = 0.0;
    int count = 0;
    for (int pitch = 48; pitch <= 84; ++pitch) {
        const std::vector<float> x = chordSignal(synth, {pitch}, 0.0, {0.5}, 1.3);
        const auto [treble, bass] = meanChroma(computeChroma(x), 0.25, 1.0);
        Chroma naive{};
        for (std::size_t centre = 11025; centre <= 44100; centre += 4096) {  // every other frame of 0.25..1 s
            const Chroma c = naiveChroma(x, centre);
            for (std::size_t i = 0; i < 12; ++i) naive[i] += c[i];
        }
        const double mass = share(treble, mod12(pitch));
        const double naiveMass = share(naive, mod12(pitch));
        EXPECT_GE(mass, 0.6) << "pitch " << pitch;
        worst = std::min(worst, mass);
        worstNaive = std::min(worstNaive, naiveMass);
        sum += mass;
        sumNaive += naiveMass;
        fifth += share(treble, mod12(pitch + 7));
        fifthNaive += share(naive, mod12(pitch + 7));
        ++count;
    }
    std::printf("[chroma] single tones MIDI 48..84: mass on own pitch class NNLS mean %.3f (worst %.3f), "
                "naive FFT mean %.3f (worst %.3f); on the fifth NNLS %.3f, naive %.3f\n",
                sum / count, worst, sumNaive / count, worstNaive, fifth / count, fifthNaive / count);
    // The improvement (measured: mean 0.86 vs 0.70, worst 0.70 vs 0.44, fifth
    // 0.08 vs 0.16), with margins.
    EXPECT_GT(sum / count, sumNaive / count + 0.1);
    EXPECT_GT(worst, worstNaive + 0.15);
    EXPECT_LT(fifth / count, 0.6 * fifthNaive / count);
}

// The running tuning estimate after a few chords, for the whole piece detuned
// by -40..+40 cents: within 5 cents (inharmonicity sharpens the upper partials
// by a few cents, which a real piano's stretched tuning also does).
TEST(ChromaTest, TuningEstimate) {
    const PianoSynth synth;
    double worst = 0.0;
    for (int cents = -40; cents <= 40; cents += 5) {
        std::vector<float> x;
        synth.addNote(x, 48, cents, 0.0, 0.9, 0.3);
        synth.addNote(x, 64, cents, 0.0, 0.9, 0.2);
        synth.addNote(x, 67, cents, 0.0, 0.9, 0.2);
        synth.addNote(x, 72, cents, 0.0, 0.9, 0.2);
        synth.addNote(x, 41, cents, 1.0, 0.9, 0.3);
        synth.addNote(x, 65, cents, 1.0, 0.9, 0.2);
        synth.addNote(x, 69, cents, 1.0, 0.9, 0.2);
        synth.addNote(x, 77, cents, 1.0, 0.9, 0.2);
        ChromaExtractor extractor;
        extractor.process(x);
        extractor.finish();
        EXPECT_NEAR(extractor.tuningCents(), cents, 5.0) << "detuned by " << cents << " cents";
        worst = std::max(worst, std::abs(extractor.tuningCents() - cents));
    }
    std::printf("[chroma] tuning estimate, detuned -40..+40 cents in steps of 5: worst error %.2f cents\n", worst);
    // Fixed tuning when asked.
    ChromaConfig fixed;
    fixed.estimateTuning = false;
    fixed.tuningCents = 12.5;
    ChromaExtractor extractor(fixed);
    std::vector<float> x;
    synth.addNote(x, 60, 0.0, 0.0, 0.5, 0.3);
    extractor.process(x);
    EXPECT_DOUBLE_EQ(extractor.tuningCents(), 12.5);
}

TEST(ChromaTest, SilenceGivesZeroEnergyAndNoNaN) {
    const std::vector<float> silence(static_cast<std::size_t>(2.0 * kSampleRate), 0.0f);
    const std::vector<ChromaFrame> frames = computeChroma(silence);
    ASSERT_EQ(frames.size(), (silence.size() + 2047) / 2048);
    for (const ChromaFrame& f : frames) {
        EXPECT_EQ(f.energy, 0.0f);
        for (std::size_t c = 0; c < 12; ++c) {
            EXPECT_EQ(f.treble[c], 0.0f);
            EXPECT_EQ(f.bass[c], 0.0f);
        }
    }
    // Silence, a tone, very quiet noise (-110 dBFS), silence again: all finite,
    // the silent frames at 0, the tuning estimate untouched by silence.
    const PianoSynth synth;
    std::vector<float> x(static_cast<std::size_t>(1.0 * kSampleRate), 0.0f);
    synth.addNote(x, 60, 20.0, 1.0, 0.5, 0.3);
    x.resize(static_cast<std::size_t>(2.5 * kSampleRate), 0.0f);
    std::mt19937 rng(7);
    for (std::size_t i = x.size() - 20000; i < x.size(); ++i) x[i] += static_cast<float>(uniform(rng, -5e-6, 5e-6));
    x.resize(static_cast<std::size_t>(4.0 * kSampleRate), 0.0f);
    ChromaExtractor extractor;
    std::vector<ChromaFrame> out;
    extractor.process(x);
    extractor.finish();
    extractor.takeFrames(out);
    for (const ChromaFrame& f : out) {
        ASSERT_TRUE(std::isfinite(f.energy));
        for (std::size_t c = 0; c < 12; ++c) {
            ASSERT_TRUE(std::isfinite(f.treble[c]) && std::isfinite(f.bass[c])) << "t = " << f.time;
            EXPECT_GE(f.treble[c], 0.0f);
            EXPECT_LE(f.treble[c], 1.0f);
        }
        if (f.time < 0.8 || f.time > 3.7) {
            EXPECT_EQ(f.energy, 0.0f) << "t = " << f.time;
        }
        if (f.time > 2.2 && f.time < 2.4) {  // the noise alone: some energy, but below silenceRms
            EXPECT_GT(f.energy, 0.0f);
            EXPECT_LT(f.energy, 1e-5f);
            EXPECT_EQ(*std::max_element(f.treble.begin(), f.treble.end()), 0.0f);
        }
    }
    EXPECT_NEAR(extractor.tuningCents(), 20.0, 5.0);
}

TEST(ChromaTest, StreamingBlockSizesGiveIdenticalFrames) {
    const PianoSynth synth;
    std::vector<float> x;
    synth.addNote(x, 43, -17.0, 0.0, 0.8, 0.3);
    synth.addNote(x, 62, -17.0, 0.0, 0.8, 0.2);
    synth.addNote(x, 71, -17.0, 0.1, 0.7, 0.2);
    synth.addNote(x, 48, -17.0, 0.9, 1.0, 0.3);
    synth.addNote(x, 64, -17.0, 0.9, 1.0, 0.2);
    synth.addNote(x, 79, -17.0, 1.2, 0.4, 0.2);
    x.resize(x.size() + 1234, 0.0f);  // not a multiple of the hop
    const std::vector<ChromaFrame> whole = computeChroma(x);
    ASSERT_EQ(whole.size(), (x.size() + 2047) / 2048);
    for (std::size_t block : {std::size_t{1}, std::size_t{333}, std::size_t{65536}}) {
        ChromaExtractor extractor;
        std::vector<ChromaFrame> frames;
        for (std::size_t i = 0; i < x.size(); i += block) {
            extractor.process(std::span<const float>(x).subspan(i, std::min(block, x.size() - i)));
            extractor.takeFrames(frames);
        }
        extractor.finish();
        extractor.takeFrames(frames);
        ASSERT_EQ(frames.size(), whole.size()) << "block " << block;
        for (std::size_t i = 0; i < frames.size(); ++i) {
            EXPECT_EQ(frames[i].time, whole[i].time);
            EXPECT_EQ(frames[i].energy, whole[i].energy) << "block " << block << " frame " << i;
            EXPECT_EQ(frames[i].treble, whole[i].treble) << "block " << block << " frame " << i;
            EXPECT_EQ(frames[i].bass, whole[i].bass) << "block " << block << " frame " << i;
        }
    }
}

TEST(ChromaTest, FrameTimesCallbackAndReset) {
    ChromaConfig config;
    ChromaExtractor extractor(config);
    std::vector<ChromaFrame> viaCallback;
    extractor.setFrameCallback([&](const ChromaFrame& f) { viaCallback.push_back(f); });
    const std::vector<float> x(10000, 0.0f);
    extractor.process(x);
    extractor.finish();
    extractor.finish();  // idempotent
    ASSERT_EQ(viaCallback.size(), 5u);  // centres 0, 2048, ..., 8192 < 10000
    for (std::size_t i = 0; i < viaCallback.size(); ++i)
        EXPECT_DOUBLE_EQ(viaCallback[i].time, static_cast<double>(i) * 2048.0 / 44100.0);
    std::vector<ChromaFrame> queued;
    EXPECT_EQ(extractor.takeFrames(queued), 0u);
    EXPECT_THROW(extractor.process(x), std::logic_error);
    extractor.reset();
    viaCallback.clear();
    extractor.process(std::span<const float>(x).first(2048));
    extractor.finish();
    EXPECT_EQ(viaCallback.size(), 1u);
    EXPECT_TRUE(computeChroma({}).empty());
    EXPECT_EQ(extractor.noteActivations().size(), 88u);
}

TEST(ChromaTest, RejectsBadConfiguration) {
    auto bad = [](auto edit) {
        ChromaConfig c;
        edit(c);
        return c;
    };
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.frameSize = 5000; })), std::invalid_argument);
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.hop = 0; })), std::invalid_argument);
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.hop = 9000; })), std::invalid_argument);
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.binsPerSemitone = 2; })), std::invalid_argument);
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.harmonicDecay = 1.0; })), std::invalid_argument);
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.sampleRate = 8000; })), std::invalid_argument);  // C8 > Nyquist
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.minPitch = 90, c.maxPitch = 80; })), std::invalid_argument);
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.bassFundamentalShare = 1.5; })), std::invalid_argument);
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.bassFundamentalShare = std::nan(""); })), std::invalid_argument);
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.bassPeakShare = -0.1; })), std::invalid_argument);
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.bassPeakShare = std::nan(""); })), std::invalid_argument);
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.bassPeakBoost = -1.0; })), std::invalid_argument);
    EXPECT_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.bassPeakBoost = 1e39; })), std::invalid_argument);
    EXPECT_NO_THROW(ChromaExtractor(bad([](ChromaConfig& c) { c.frameSize = 4096, c.hop = 1024; })));
}

// A generated MidiFile: C major (C2 bass, E4 G4 C5) for 1 s, a rest, then
// A minor over its third (C3 bass, A3 E4 A4). Frames at the audio path's times.
TEST(ChromaTest, MidiChromaGivesNotePitchClasses) {
    MidiFile midi;
    auto add = [&](int pitch, double start, double end, int velocity) {
        MidiNote n;
        n.pitch = pitch;
        n.start = start;
        n.end = end;
        n.velocity = velocity;
        midi.notes.push_back(n);
    };
    for (int p : {36, 64, 67, 72}) add(p, 0.0, 1.0, 90);
    for (int p : {48, 57, 64, 69}) add(p, 1.5, 2.5, 70);
    midi.duration = 3.0;
    const std::vector<ChromaFrame> frames = midiChroma(midi, 2048, kSampleRate);
    ASSERT_EQ(frames.size(), static_cast<std::size_t>(std::ceil(3.0 * kSampleRate / 2048)));
    const std::vector<ChromaFrame> audio = computeChroma(std::vector<float>(static_cast<std::size_t>(3.0 * kSampleRate)));
    ASSERT_EQ(frames.size(), audio.size());
    for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_DOUBLE_EQ(frames[i].time, audio[i].time);

    const PitchClassMask cMajor = (1u << 0) | (1u << 4) | (1u << 7);
    const PitchClassMask aMinor = (1u << 9) | (1u << 0) | (1u << 4);
    for (const ChromaFrame& f : frames) {
        Chroma treble{}, bass{};
        for (std::size_t c = 0; c < 12; ++c) {
            treble[c] = f.treble[c];
            bass[c] = f.bass[c];
        }
        if (f.time > 0.03 && f.time < 0.97) {
            EXPECT_TRUE(topBinsAre(treble, cMajor, 3)) << "t = " << f.time;
            EXPECT_EQ(argmax(bass), 0) << "t = " << f.time;
            EXPECT_FLOAT_EQ(*std::max_element(f.treble.begin(), f.treble.end()), 1.0f);
            EXPECT_EQ(f.treble[2], 0.0f);
        } else if (f.time > 1.53 && f.time < 2.47) {
            EXPECT_TRUE(topBinsAre(treble, aMinor, 3)) << "t = " << f.time;
            EXPECT_EQ(argmax(bass), 0) << "t = " << f.time;  // the lowest note, C3
        } else if ((f.time > 1.03 && f.time < 1.47) || f.time > 2.53) {
            EXPECT_EQ(f.energy, 0.0f) << "t = " << f.time;
            EXPECT_EQ(*std::max_element(f.treble.begin(), f.treble.end()), 0.0f);
        }
    }
    // Energy: 4 notes at velocity 90 at onset, decaying gently; louder than the
    // second chord at velocity 70.
    const auto at = [&](double t) { return frames[static_cast<std::size_t>(std::lround(t * kSampleRate / 2048))]; };
    EXPECT_NEAR(at(0.5).energy, 4.0 * 90.0 / 127.0 * (0.25 + 0.75 * std::exp(-0.5 / 1.5)), 0.02);
    EXPECT_GT(at(0.5).energy, at(2.0).energy);
    EXPECT_GT(at(0.2).energy, at(0.9).energy);
    // Duration weighting: a note that covers half of a frame's window counts half.
    MidiFile half;
    MidiNote n;
    n.pitch = 60;
    n.start = 0.0;
    n.end = 0.5 * 2048 / kSampleRate;  // the first frame's window is [-hop/2, hop/2]
    half.notes.push_back(n);
    half.duration = 1.0;
    const std::vector<ChromaFrame> h = midiChroma(half, 2048, kSampleRate);
    const double expected =
        100.0 / 127.0 * (0.25 * n.end + 0.75 * 1.5 * (1.0 - std::exp(-n.end / 1.5))) / (2048 / kSampleRate);
    EXPECT_NEAR(h[0].energy, expected, 1e-5);
    EXPECT_EQ(h[1].energy, 0.0f);
}

// The same notes rendered by the synth and read by the audio path agree with
// MIDI notes are exact, so the symbolic register takes a bass up to middle
// C and beyond: a D major chord whose lowest note is D4 (a left hand in the
// tenor) has D as its bass. The audio register (full only up to C3, out by
// C4) sees no bass there at all.
TEST(ChromaTest, MidiBassReachesATenorLeftHand) {
    MidiFile midi;
    for (int p : {62, 66, 69, 74}) {
        MidiNote n;
        n.pitch = p;
        n.start = 0.0;
        n.end = 1.0;
        midi.notes.push_back(n);
    }
    midi.duration = 1.0;
    const auto symbolic = midiChroma(midi, 2048, kSampleRate);
    const auto audioRegister = midiChroma(midi, 2048, kSampleRate, ChromaConfig{});
    const ChromaFrame& f = symbolic[10];
    EXPECT_EQ(std::max_element(f.bass.begin(), f.bass.end()) - f.bass.begin(), 2);   // D
    EXPECT_GT(f.bass[2], 2.0f * std::max(f.bass[6], f.bass[9]));   // the lowest note outweighs F# and A
    EXPECT_EQ(*std::max_element(audioRegister[10].bass.begin(), audioRegister[10].bass.end()), 0.0f);
}

// A broken-chord accompaniment, D3 G3 B3 as eighths at 0.15 s (each note
// released as the next begins, no pedal): its bass is D throughout, though G
// and B are the lowest sounding note while they play. A lower note (C3) or
// one a step above (F2 to G2) ends the hold at once; after the hold's time
// the bass is what sounds.
TEST(ChromaTest, MidiBassHoldsTheLowestNoteOfABrokenChord) {
    MidiFile midi;
    auto add = [&](int pitch, double start, double end) {
        MidiNote n;
        n.pitch = pitch;
        n.start = start;
        n.end = end;
        n.velocity = 80;
        midi.notes.push_back(n);
    };
    for (int rep = 0; rep < 4; ++rep) {
        const double t = 0.45 * rep;
        add(50, t, t + 0.15);          // D3
        add(55, t + 0.15, t + 0.3);    // G3
        add(59, t + 0.3, t + 0.45);    // B3
    }
    add(48, 1.8, 1.95);   // C3
    add(59, 1.95, 3.0);   // B3, held long
    add(41, 3.0, 3.15);   // F2, then the bass steps up
    add(43, 3.2, 3.5);    // G2
    midi.duration = 4.0;
    auto bassAt = [](const std::vector<ChromaFrame>& frames, double t) {
        const ChromaFrame& f = frames[static_cast<std::size_t>(std::lround(t * kSampleRate / 2048))];
        return static_cast<int>(std::max_element(f.bass.begin(), f.bass.end()) - f.bass.begin());
    };
    const std::vector<ChromaFrame> held = midiChroma(midi, 2048, kSampleRate);
    ChromaConfig plain;
    plain.midiBassHoldSeconds = 0.0;
    const std::vector<ChromaFrame> sounding = midiChroma(midi, 2048, kSampleRate, plain);
    for (double t : {0.22, 0.37, 0.67, 1.27}) {
        EXPECT_EQ(bassAt(held, t), 2) << "t = " << t;   // D
        EXPECT_NE(bassAt(sounding, t), 2) << "t = " << t;
    }
    EXPECT_EQ(bassAt(held, 2.05), 0);    // C3, lower, ended D's hold; held 0.1 s after its release
    EXPECT_EQ(bassAt(held, 2.6), 11);    // then B, the note that sounds
    EXPECT_EQ(bassAt(held, 3.17), 5);    // F2 held through the gap
    EXPECT_EQ(bassAt(held, 3.35), 7);    // G2, a step above, ends F's hold
    // The treble chroma is the notes that sound, hold or not.
    for (double t : {0.22, 0.37, 2.6}) {
        const auto i = static_cast<std::size_t>(std::lround(t * kSampleRate / 2048));
        EXPECT_EQ(held[i].treble, sounding[i].treble) << "t = " << t;
    }
}

// General MIDI's channel 10 is drums: its note numbers name instruments (36
// a bass drum, 38 a snare, 42 a hi-hat), not the C2, D2 and F#2 they would be
// on any other channel. A C major chord under a drum beat gives the chord's
// chroma alone, treble and bass, frame for frame.
TEST(ChromaTest, MidiDrumsHaveNoPitchClass) {
    MidiFile chord;
    for (int p : {48, 64, 67, 72}) chord.notes.push_back({0.0, 2.0, p, 80, 0, 0});
    chord.duration = 2.0;
    MidiFile withDrums = chord;
    for (int beat = 0; beat < 8; ++beat) {
        const double t = 0.25 * beat;
        withDrums.notes.push_back({t, t + 0.05, 42, 90, kPercussionChannel, 0});
        withDrums.notes.push_back({t, t + 0.05, beat % 2 == 0 ? 36 : 38, 110, kPercussionChannel, 0});
    }
    const auto plain = midiChroma(chord, 2048, kSampleRate);
    const auto drummed = midiChroma(withDrums, 2048, kSampleRate);
    ASSERT_EQ(plain.size(), drummed.size());
    for (std::size_t i = 0; i < plain.size(); ++i) {
        EXPECT_EQ(plain[i].treble, drummed[i].treble) << "frame " << i;
        EXPECT_EQ(plain[i].bass, drummed[i].bass) << "frame " << i;
        EXPECT_EQ(plain[i].energy, drummed[i].energy) << "frame " << i;
    }
    // The same notes on another channel are pitches.
    MidiFile pitched = withDrums;
    for (MidiNote& n : pitched.notes) n.channel = 0;
    EXPECT_NE(midiChroma(pitched, 2048, kSampleRate)[5].bass, plain[5].bass);
}

// midiChroma: frame-wise cosine similarity of the treble chroma and agreement
// of the bass maximum over the sounding frames.
TEST(ChromaTest, MidiChromaAgreesWithAudioChroma) {
    const PianoSynth synth;
    MidiFile midi;
    std::mt19937 rng(11);
    const std::array<std::array<int, 4>, 4> progression = {{{36, 60, 64, 67}, {41, 60, 65, 69}, {43, 62, 65, 71}, {36, 55, 64, 72}}};
    double t = 0.0;
    for (int bar = 0; bar < 8; ++bar) {
        for (int p : progression[static_cast<std::size_t>(bar % 4)]) {
            MidiNote n;
            n.pitch = p;
            n.start = t;
            n.end = t + 0.9;
            n.velocity = 60 + static_cast<int>(rng() % 40);
            midi.notes.push_back(n);
        }
        t += 1.0;
    }
    midi.duration = t;
    std::vector<float> x;
    for (const MidiNote& n : midi.notes) synth.addNote(x, n.pitch, 0.0, n.start, n.end - n.start, 0.3 * n.velocity / 127.0);
    x.resize(static_cast<std::size_t>(t * kSampleRate), 0.0f);
    const std::vector<ChromaFrame> audio = computeChroma(x);
    const std::vector<ChromaFrame> symbolic = midiChroma(midi, 2048, kSampleRate);
    ASSERT_EQ(audio.size(), symbolic.size());
    double cosine = 0.0;
    int frames = 0, bassAgree = 0;
    for (std::size_t i = 0; i < audio.size(); ++i) {
        const double phase = std::fmod(audio[i].time, 1.0);
        if (phase < 0.15 || phase > 0.85) continue;  // away from the changes
        double dot = 0.0, na = 0.0, nb = 0.0;
        Chroma ab{}, sb{};
        for (std::size_t c = 0; c < 12; ++c) {
            const auto a = static_cast<double>(audio[i].treble[c]);
            const auto b = static_cast<double>(symbolic[i].treble[c]);
            dot += a * b;
            na += a * a;
            nb += b * b;
            ab[c] = audio[i].bass[c];
            sb[c] = symbolic[i].bass[c];
        }
        cosine += dot / std::sqrt(na * nb);
        bassAgree += argmax(ab) == argmax(sb) ? 1 : 0;
        ++frames;
    }
    std::printf("[chroma] audio vs MIDI chroma: treble cosine %.3f, bass maximum agrees %.1f %% (%d frames)\n",
                cosine / frames, 100.0 * bassAgree / frames, frames);
    EXPECT_GE(cosine / frames, 0.85);
    EXPECT_GE(static_cast<double>(bassAgree) / frames, 0.95);
}

}  // namespace
}  // namespace swarmpaint::music
