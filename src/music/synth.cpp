#include "swarmpaint/music/synth.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/music/chroma.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace swarmpaint::music {
namespace {

// A partial fades below this share of its start (-80 dB) and is dropped.
constexpr double kSilent = 1e-4;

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
    for (const auto& n : piece.notes) end = std::max(end, n.end);
    const double tail = o.releaseSeconds * std::log(1.0 / kSilent);
    const auto total = static_cast<std::size_t>(std::ceil((end + tail) * rate));
    std::vector<double> mix(total, 0.0);

    const double attack = 0.004 * rate;   // samples
    std::size_t done = 0;
    for (const auto& note : piece.notes) {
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
        if (progress && (++done & 63u) == 0) progress(0.95 * static_cast<double>(done) / static_cast<double>(piece.notes.size()));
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
