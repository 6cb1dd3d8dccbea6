// The music analysis on a generated 30 s piece (piano-like additive tones, a
// chord progression with a bass line and eighth-note motion at 100 BPM): the
// whole offline analysis, its two halves (features: chroma + aubio beats;
// decoding: chords, keys, functions, tempo) and the online decoder.
// "realtime" is seconds of audio analysed per second of CPU: the issue's
// target for the offline analysis is >= 100 on one core.
#include "swarmpaint/music/analyzer.hpp"
#include "swarmpaint/music/audio.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

using namespace swarmpaint::music;

constexpr double kSeconds = 30.0;

// Adds a decaying harmonic tone (partials 1/k, slight inharmonicity).
void addNote(std::vector<float>& out, int pitch, double start, double length, double gain) {
    const double rate = kAnalysisRate;
    const double f0 = 440.0 * std::pow(2.0, (pitch - 69) / 12.0);
    const auto a = static_cast<std::size_t>(start * rate);
    const auto b = std::min(out.size(), static_cast<std::size_t>((start + length) * rate));
    for (int k = 1; k <= 8; ++k) {
        const double f = k * f0 * std::sqrt(1.0 + 2e-4 * k * k);
        if (f > 0.45 * rate) break;
        const double w = 2.0 * std::numbers::pi * f / rate;
        for (std::size_t i = a; i < b; ++i) {
            const double t = static_cast<double>(i - a) / rate;
            out[i] += static_cast<float>(gain / k * std::exp(-t * (0.8 + 0.3 * k)) * std::sin(w * static_cast<double>(i - a)));
        }
    }
}

const std::vector<float>& piece() {
    static const std::vector<float> samples = [] {
        std::vector<float> out(static_cast<std::size_t>(kSeconds * kAnalysisRate), 0.0f);
        // I vi IV V7 in C, one bar (2.4 s at 100 BPM) each.
        const int chords[4][4] = {{48, 64, 67, 72}, {45, 64, 69, 72}, {41, 65, 69, 72}, {43, 65, 71, 74}};
        const double beat = 0.6;
        for (int bar = 0; bar * 4 * beat < kSeconds; ++bar) {
            const auto& c = chords[bar % 4];
            for (int b = 0; b < 4; ++b) {
                const double t = (bar * 4 + b) * beat;
                addNote(out, c[0], t, beat, 0.05);
                addNote(out, c[1 + b % 3], t, beat * 0.5, 0.03);
                addNote(out, c[1 + (b + 1) % 3], t + 0.5 * beat, beat * 0.5, 0.03);
            }
        }
        return out;
    }();
    return samples;
}

void setRealtime(benchmark::State& state) {
    state.counters["realtime"] =
        benchmark::Counter(kSeconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_AnalyseAudio(benchmark::State& state) {
    const auto& s = piece();
    for (auto _ : state) benchmark::DoNotOptimize(analyseAudio(s));
    setRealtime(state);
}

void BM_AnalyseAudioOnline(benchmark::State& state) {
    const auto& s = piece();
    AnalysisOptions o;
    o.online = true;
    for (auto _ : state) benchmark::DoNotOptimize(analyseAudio(s, o));
    setRealtime(state);
}

void BM_ExtractFeatures(benchmark::State& state) {
    const auto& s = piece();
    for (auto _ : state) benchmark::DoNotOptimize(extractAudioFeatures(s));
    setRealtime(state);
}

void BM_DecodeFeatures(benchmark::State& state) {
    const MusicFeatures f = extractAudioFeatures(piece());
    for (auto _ : state) benchmark::DoNotOptimize(analyseFeatures(f));
    setRealtime(state);
}

BENCHMARK(BM_AnalyseAudio)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnalyseAudioOnline)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExtractFeatures)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodeFeatures)->Unit(benchmark::kMillisecond);

}  // namespace
