#include "swarmpaint/music/synth.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/music/chroma.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>

namespace swarmpaint::music {
namespace {

// A partial fades below this share of its start (-80 dB) and is dropped.
constexpr double kSilent = 1e-4;

// A General MIDI drum (channel 10; the note number picks the instrument).
// Bodies are sines swept down in pitch, skins and metal are noise (white for
// snares, differenced so it is brighter for hi-hats and cymbals).
struct DrumVoice {
    double bodyHz = 0.0;       // 0: no body
    double bodyDropHz = 0.0;   // the body starts this much higher and falls within 40 ms
    double bodySeconds = 0.0;  // decay time constant of the body
    double bodyLevel = 0.0;
    double noiseSeconds = 0.0; // decay time constant of the noise
    double noiseLevel = 0.0;
    bool bright = false;       // differenced noise

    // s until the hit has faded below kSilent.
    double seconds() const { return std::max(bodySeconds, noiseSeconds) * std::log(1.0 / kSilent); }
};

DrumVoice drumVoice(int key) {
    switch (key) {
    case 35: case 36: return {52.0, 110.0, 0.16, 1.0, 0.01, 0.15, false};   // bass drums
    case 37: return {420.0, 0.0, 0.02, 0.4, 0.02, 0.3, true};                // side stick
    case 38: case 39: case 40: return {185.0, 40.0, 0.05, 0.4, 0.09, 0.6, false};   // snares, hand clap
    case 41: case 43: case 45: case 47: case 48: case 50:                     // toms, low to high
        return {70.0 * std::pow(2.0, (key - 41) / 12.0), 30.0, 0.25, 0.8, 0.03, 0.1, false};
    case 42: case 44: return {0.0, 0.0, 0.0, 0.0, 0.035, 0.5, true};         // closed and pedal hi-hat
    case 46: return {0.0, 0.0, 0.0, 0.0, 0.25, 0.3, true};                    // open hi-hat
    case 49: case 52: case 55: case 57: return {0.0, 0.0, 0.0, 0.0, 1.0, 0.35, true};   // crash, china, splash
    case 51: case 53: case 59: return {0.0, 0.0, 0.0, 0.0, 0.5, 0.25, true};  // rides
    default: return {0.0, 0.0, 0.0, 0.0, 0.08, 0.3, true};                    // tambourine, cowbell, Latin ...
    }
}

// One drum hit mixed into `mix` from sample `start`. Drums are one-shot: the
// note's end does not matter. The noise comes from a generator seeded by the
// hit, so a piece always sounds the same.
void addDrum(std::vector<double>& mix, const MidiNote& note, std::size_t start, double rate) {
    const DrumVoice v = drumVoice(note.pitch);
    const double loud = std::pow(note.velocity / 127.0, 1.5);
    const std::size_t room = mix.size() - std::min(mix.size(), start);
    const std::size_t length = std::min(room, static_cast<std::size_t>(std::ceil(v.seconds() * rate)));
    std::uint32_t seed = 2166136261u ^ static_cast<std::uint32_t>(start) ^ (static_cast<std::uint32_t>(note.pitch) << 24);
    double previous = 0.0, phase = 0.0;
    for (std::size_t i = 0; i < length; ++i) {
        const double t = static_cast<double>(i) / rate;
        double x = 0.0;
        if (v.bodyLevel > 0.0) {
            phase += 2.0 * std::numbers::pi * (v.bodyHz + v.bodyDropHz * std::exp(-t / 0.04)) / rate;
            x += v.bodyLevel * std::exp(-t / v.bodySeconds) * std::sin(phase);
        }
        seed = seed * 1664525u + 1013904223u;   // linear congruential
        const double white = static_cast<double>(seed >> 8) / static_cast<double>(1u << 24) * 2.0 - 1.0;
        x += v.noiseLevel * std::exp(-t / v.noiseSeconds) * (v.bright ? 0.5 * (white - previous) : white);
        previous = white;
        const double ramp = t < 0.001 ? t / 0.001 : 1.0;   // 1 ms attack: no click
        mix[start + i] += loud * ramp * x;
    }
}

}  // namespace

std::vector<float> synthesize(const MidiFile& piece, const SynthOptions& o,
                              const std::function<void(double)>& progress) {
    if (!(o.sampleRate >= 8000.0 && o.sampleRate <= 384000.0)) {
        throw InputError("", "sample rate", "must be between 8000 and 384000 Hz");
    }
    if (o.partials < 1 || o.partials > 32) throw InputError("", "partials", "must be between 1 and 32");
    if (!(o.decaySeconds > 0.0) || !(o.releaseSeconds > 0.0) || !(o.peak > 0.0 && o.peak <= 1.0) ||
        !(o.inharmonicity >= 0.0 && o.inharmonicity < 0.01)) {
        throw InputError("", "synth options", "decay and release must be > 0, peak in (0, 1], B in [0, 0.01)");
    }
    const double rate = o.sampleRate;
    // Long enough for the last note's release to fade.
    double end = piece.duration;
    const double tail = o.releaseSeconds * std::log(1.0 / kSilent);
    for (const auto& n : piece.notes) {
        // A drum rings on past its note's end; the tail covers a note's release.
        end = std::max(end, isPercussion(n) ? n.start + drumVoice(n.pitch).seconds() - tail : n.end);
    }
    const auto total = static_cast<std::size_t>(std::ceil((end + tail) * rate));
    std::vector<double> mix(total, 0.0);

    const double attack = 0.004 * rate;   // samples
    std::size_t done = 0;
    const auto noteDone = [&] {
        if (progress && (++done & 63u) == 0) progress(0.95 * static_cast<double>(done) / static_cast<double>(piece.notes.size()));
    };
    for (const auto& note : piece.notes) {
        if (isPercussion(note)) {
            addDrum(mix, note, static_cast<std::size_t>(std::llround(note.start * rate)), rate);
            noteDone();
            continue;
        }
        const double f0 = pitchToHz(note.pitch);
        const double loud = std::pow(note.velocity / 127.0, 1.5);
        // Lower notes ring longer; each octave up shortens the decay by ~30 %.
        const double tau = o.decaySeconds * std::pow(2.0, -(note.pitch - 60) / 24.0);
        const auto start = static_cast<std::size_t>(std::llround(note.start * rate));
        const auto off = static_cast<std::size_t>(std::llround(note.end * rate));
        const double releasePerSample = std::exp(-1.0 / (o.releaseSeconds * rate));
        for (int k = 1; k <= o.partials; ++k) {
            const double f = k * f0 * std::sqrt(1.0 + o.inharmonicity * k * k);
            if (f >= 0.45 * rate) break;
            // Brighter with velocity: higher partials gain with loudness.
            const double amp = loud * std::pow(static_cast<double>(k), -1.2 - 0.8 * (1.0 - loud));
            const double partialTau = tau / (1.0 + 0.5 * (k - 1));
            const double decayPerSample = std::exp(-1.0 / (partialTau * rate));
            const double w = 2.0 * std::numbers::pi * f / rate;
            const std::complex<double> step(std::cos(w), std::sin(w));
            // Phase from the note and the partial, so chords do not start in phase.
            std::complex<double> z = std::polar(1.0, 0.37 * k + 0.11 * note.pitch);
            double env = amp;
            for (std::size_t i = start; i < total; ++i) {
                const double n = static_cast<double>(i - start);
                const double ramp = n < attack ? n / attack : 1.0;
                mix[i] += env * ramp * z.imag();
                z *= step;
                env *= i < off ? decayPerSample : decayPerSample * releasePerSample;
                if (((i - start) & 1023u) == 1023u) z /= std::abs(z);   // keep |z| = 1
                if (env < kSilent * amp) break;
            }
        }
        noteDone();
    }
    double peak = 0.0;
    for (const double x : mix) peak = std::max(peak, std::fabs(x));
    const double gain = peak > 0.0 ? o.peak / peak : 0.0;
    std::vector<float> out(total);
    for (std::size_t i = 0; i < total; ++i) out[i] = static_cast<float>(mix[i] * gain);
    if (progress) progress(1.0);
    return out;
}

}  // namespace swarmpaint::music
