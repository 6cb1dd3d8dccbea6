#include "swarmpaint/music/chroma.hpp"

#include "fft.hpp"
#include "swarmpaint/music/midi_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace swarmpaint::music {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kReferenceHz = 440.0;   // A4, the tuning reference
constexpr double kReferencePitch = 69.0; // MIDI pitch of A4

// The frame queue's reserved size: 512 frames = 24 s at the default hop, more
// than any sensible block of input.
constexpr std::size_t kQueueReserve = 512;
// A sweep of the NNLS solver that changes no activation by more than this share
// of the largest one ends the solve: far below what shows in a chroma.
constexpr float kNnlsTolerance = 1e-4f;
// Bins of the Hann window's transform on either side of a partial that the
// dictionary models: the main lobe (+-2 bins) and the first side lobes
// (-31 dB); the rest is below -40 dB.
constexpr int kPartialSpreadBins = 3;

// MIDI envelope of midiChroma: floor + (1 - floor) exp(-t / decay).
constexpr double kMidiDecaySeconds = 1.5;  // a mid-register piano tone loses ~6 dB in its first second or so
constexpr double kMidiEnvelopeFloor = 0.25; // held notes (organ, strings, the pedal) stay present

double hzToPitch(double hz) { return kReferencePitch + 12.0 * std::log2(hz / kReferenceHz); }

int pitchClass(int pitch) { return ((pitch % 12) + 12) % 12; }

// 1 on [low, high], a raised-cosine fall to 0 over `taper` semitones outside.
double registerWeight(double pitch, double low, double high, double taper) {
    if (pitch >= low && pitch <= high) return 1.0;
    const double d = pitch < low ? low - pitch : pitch - high;
    if (taper <= 0.0 || d >= taper) return 0.0;
    const double c = std::cos(0.5 * kPi * d / taper);
    return c * c;
}

// |transform| of a periodic Hann window at `d` bins from its centre, relative
// to the centre: sinc(d) / (1 - d^2).
double hannResponse(double d) {
    const double a = std::abs(d);
    if (a < 1e-9) return 1.0;
    if (std::abs(a - 1.0) < 1e-9) return 0.5;
    const double x = kPi * a;
    return std::abs(std::sin(x) / (x * (1.0 - a * a)));
}

// Register profiles and the rest of step 6, shared by audio and MIDI.
struct NoteProfiles {
    int firstPitch = 21;
    std::vector<float> treble;  // per note
    std::vector<float> bass;    // per note
    float lowestEmphasis = 1.0f;
    ChromaNormalisation normalisation = ChromaNormalisation::Max;
};

NoteProfiles makeProfiles(const ChromaConfig& c, int firstPitch, int noteCount) {
    NoteProfiles p;
    p.firstPitch = firstPitch;
    p.treble.resize(static_cast<std::size_t>(noteCount));
    p.bass.resize(static_cast<std::size_t>(noteCount));
    for (int n = 0; n < noteCount; ++n) {
        const double pitch = firstPitch + n;
        p.treble[static_cast<std::size_t>(n)] =
            static_cast<float>(registerWeight(pitch, c.trebleLow, c.trebleHigh, c.trebleTaper));
        p.bass[static_cast<std::size_t>(n)] = static_cast<float>(registerWeight(pitch, c.bassLow, c.bassHigh, c.bassTaper));
    }
    p.lowestEmphasis = static_cast<float>(c.bassLowestEmphasis);
    p.normalisation = c.normalisation;
    return p;
}

void normalise(std::array<float, 12>& chroma, ChromaNormalisation how) {
    float scale = 0.0f;
    if (how == ChromaNormalisation::Max) {
        for (float v : chroma) scale = std::max(scale, v);
    } else if (how == ChromaNormalisation::L1) {
        for (float v : chroma) scale += v;
    } else {
        return;
    }
    if (scale > 0.0f)
        for (float& v : chroma) v /= scale;
}

// notes: activation per note for the treble chroma; bassNotes (same size)
// for the bass chroma.
void notesToChroma(std::span<const float> notes, std::span<const float> bassNotes, const NoteProfiles& p,
                   ChromaFrame& frame) {
    frame.treble.fill(0.0f);
    frame.bass.fill(0.0f);
    float largestBass = 0.0f;
    for (std::size_t n = 0; n < notes.size(); ++n) {
        const int pc = pitchClass(p.firstPitch + static_cast<int>(n));
        frame.treble[static_cast<std::size_t>(pc)] += notes[n] * p.treble[n];
        largestBass = std::max(largestBass, bassNotes[n] * p.bass[n]);
    }
    if (largestBass > 0.0f) {
        // Soft "lowest note": each note is damped by the bass-weighted
        // activation sounding below it.
        float below = 0.0f;
        for (std::size_t n = 0; n < notes.size(); ++n) {
            const float a = bassNotes[n] * p.bass[n];
            if (a <= 0.0f) continue;
            const int pc = pitchClass(p.firstPitch + static_cast<int>(n));
            frame.bass[static_cast<std::size_t>(pc)] += a * std::exp(-p.lowestEmphasis * below / largestBass);
            below += a;
        }
    }
    normalise(frame.treble, p.normalisation);
    normalise(frame.bass, p.normalisation);
}

void require(bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("ChromaConfig: ") + what);
}

void validate(const ChromaConfig& c) {
    require(std::isfinite(c.sampleRate) && c.sampleRate >= 1000.0, "sampleRate must be >= 1000 Hz");
    require(c.frameSize >= 256 && (c.frameSize & (c.frameSize - 1)) == 0, "frameSize must be a power of two >= 256");
    require(c.hop >= 1 && c.hop <= c.frameSize, "hop must be in 1..frameSize");
    require(std::isfinite(c.minPitch) && std::isfinite(c.maxPitch) && std::lround(c.minPitch) >= 0 &&
                std::lround(c.minPitch) <= std::lround(c.maxPitch),
            "need 0 <= minPitch <= maxPitch");
    require(c.binsPerSemitone >= 3 && c.binsPerSemitone % 2 == 1 && c.binsPerSemitone <= 15,
            "binsPerSemitone must be odd, 3..15");
    require(pitchToHz(static_cast<double>(std::lround(c.maxPitch)) + 0.5) < 0.5 * c.sampleRate,
            "maxPitch must lie below the Nyquist frequency");
    require(std::isfinite(c.tuningCents) && c.tuningCents >= -50.0 && c.tuningCents <= 50.0,
            "tuningCents must be in [-50, 50]");
    require(c.harmonicDecay > 0.0 && c.harmonicDecay < 1.0, "harmonicDecay must be in (0, 1)");
    require(c.partials >= 1 && c.partials <= 64, "partials must be in 1..64");
    require(c.whitening >= 0.0 && c.whitening <= 1.0, "whitening must be in [0, 1]");
    require(c.whiteningWindow > 0.0 && c.whiteningWindow <= 120.0, "whiteningWindow must be in (0, 120] semitones");
    require(c.whiteningFloor >= 0.0 && std::isfinite(c.whiteningFloor), "whiteningFloor must be >= 0");
    require(c.nnlsSweeps >= 1, "nnlsSweeps must be >= 1");
    require(c.trebleTaper >= 0.0 && c.bassTaper >= 0.0 && c.trebleLow <= c.trebleHigh && c.bassLow <= c.bassHigh,
            "register profiles need low <= high and tapers >= 0");
    require(c.bassLowestEmphasis >= 0.0 && std::isfinite(c.bassLowestEmphasis), "bassLowestEmphasis must be >= 0");
    require(c.bassFundamentalShare >= 0.0 && c.bassFundamentalShare <= 1.0, "bassFundamentalShare must be in [0, 1]");
    require(c.bassPeakShare >= 0.0 && c.bassPeakShare <= 1.0, "bassPeakShare must be in [0, 1]");
    require(c.bassPeakBoost >= 0.0 && c.bassPeakBoost <= 1000.0, "bassPeakBoost must be in [0, 1000]");
    require(c.silenceRms >= 0.0 && std::isfinite(c.silenceRms), "silenceRms must be >= 0");
}

}  // namespace

double pitchToHz(double pitch) { return kReferenceHz * std::exp2((pitch - kReferencePitch) / 12.0); }

struct ChromaExtractor::Impl {
    ChromaConfig cfg;
    std::size_t n = 0;       // frame size, samples
    std::size_t hop = 0;     // samples
    std::size_t bins = 0;    // FFT bins 0..n/2
    int bps = 3;             // log bins per semitone
    int firstPitch = 21;     // MIDI pitch of note 0
    std::size_t notes = 0;   // notes firstPitch..
    std::size_t logBins = 0; // notes * bps
    double centre = 1.0;     // log bin index of note 0's centre, (bps - 1) / 2

    RealFft fft;
    std::vector<float> window, frame, re, im, mag;
    double energyScale = 0.0;    // mean square = energyScale * sum |X_k|^2 over the band
    std::size_t bandLo = 0, bandHi = 0;  // FFT bins the log spectrum reads, inclusive

    // Log-frequency mapping, one row per log bin: weights of FFT bins
    // rowFirst .. rowFirst + rowLength - 1 at rowWeights[rowOffset ...].
    std::vector<std::uint32_t> rowFirst, rowLength, rowOffset;
    std::vector<float> rowWeights;

    std::vector<float> logSpec, tuned, white;
    std::vector<double> prefix, prefixSq;
    std::vector<float> patternRe, patternIm;  // exp(-2 pi i j / bps)
    double phasorRe = 0.0, phasorIm = 0.0;    // running sum of the semitone-periodic component
    double shiftBins = 0.0;                   // tuning, log bins

    // Dictionary: note columns (unit L2 norm) contiguous, nonzero in
    // [colFirst, colEnd); Gram matrix D^T D row-major.
    std::vector<float> dict;
    std::vector<std::uint32_t> colFirst, colEnd;
    std::vector<float> gram;
    std::vector<float> rhs, grad, act;
    std::vector<float> bassAct;   // act with ghost notes discounted, for the bass chroma
    NoteProfiles profiles;

    // Streaming: the last n samples of the zero-padded signal.
    std::vector<float> ring;
    std::uint64_t written = 0;    // padded samples written so far
    std::uint64_t nextFrame = 0;  // index of the next frame to analyse
    bool finished = false;
    std::vector<ChromaFrame> queue;
    FrameCallback callback;

    explicit Impl(const ChromaConfig& c);
    double logPosition(double hz) const { return centre + bps * (hzToPitch(hz) - firstPitch); }
    void buildMapping();
    void mapToLog(std::span<const float> magnitude, std::span<float> out) const;
    void buildDictionary();
    void restart();
    void write(std::span<const float> samples);
    void writeZeros(std::size_t count);
    void analyse();
    void solveNnls();
    float noteMagnitude(std::size_t note) const;
    void bassActivations();     // act -> bassAct (ghost notes out, the lowest peak raised)
    void emit(ChromaFrame& made);
};

ChromaExtractor::Impl::Impl(const ChromaConfig& c)
    : cfg(c), fft((validate(c), static_cast<std::size_t>(c.frameSize))) {
    n = static_cast<std::size_t>(cfg.frameSize);
    hop = static_cast<std::size_t>(cfg.hop);
    bins = n / 2 + 1;
    bps = cfg.binsPerSemitone;
    firstPitch = static_cast<int>(std::lround(cfg.minPitch));
    notes = static_cast<std::size_t>(std::lround(cfg.maxPitch) - firstPitch + 1);
    logBins = notes * static_cast<std::size_t>(bps);
    centre = 0.5 * (bps - 1);

    window.resize(n);
    double sumSquares = 0.0;
    for (std::size_t t = 0; t < n; ++t) {
        const double w = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(t) / static_cast<double>(n));
        window[t] = static_cast<float>(w);
        sumSquares += w * w;
    }
    // Parseval: a sinusoid of amplitude A has one-sided sum |X_k|^2 =
    // n sumSquares A^2 / 4, and mean square A^2 / 2.
    energyScale = 2.0 / (static_cast<double>(n) * sumSquares);
    frame.resize(n);
    re.resize(bins);
    im.resize(bins);
    mag.assign(bins, 0.0f);

    buildMapping();
    logSpec.resize(logBins);
    tuned.resize(logBins);
    white.resize(logBins);
    prefix.resize(logBins + 1);
    prefixSq.resize(logBins + 1);
    patternRe.resize(logBins);
    patternIm.resize(logBins);
    for (std::size_t j = 0; j < logBins; ++j) {
        const double a = -2.0 * kPi * static_cast<double>(j) / bps;
        patternRe[j] = static_cast<float>(std::cos(a));
        patternIm[j] = static_cast<float>(std::sin(a));
    }
    buildDictionary();
    rhs.resize(notes);
    grad.resize(notes);
    act.assign(notes, 0.0f);
    bassAct.assign(notes, 0.0f);
    profiles = makeProfiles(cfg, firstPitch, static_cast<int>(notes));
    ring.assign(n, 0.0f);
    queue.reserve(kQueueReserve);
    restart();
}

void ChromaExtractor::Impl::buildMapping() {
    const double binHz = cfg.sampleRate / static_cast<double>(n);
    const double half = 0.5 * bps;  // kernel half-width, log bins
    rowFirst.resize(logBins);
    rowLength.resize(logBins);
    rowOffset.resize(logBins);
    rowWeights.clear();
    bandLo = bins;
    bandHi = 0;
    for (std::size_t j = 0; j < logBins; ++j) {
        const double pitch = firstPitch + (static_cast<double>(j) - centre) / bps;
        const double f = pitchToHz(pitch);
        const double fLo = pitchToHz(pitch - half / bps);
        const double fHi = pitchToHz(pitch + half / bps);
        // The log kernel where it spans at least two FFT bins; else interpolate
        // between FFT bins (half-width one bin) so no log bin falls in a gap.
        const bool logKernel = 0.5 * (fHi - fLo) >= binHz;
        const double lo = logKernel ? fLo : f - binHz;
        const double hi = logKernel ? fHi : f + binHz;
        const auto kLo = static_cast<std::size_t>(std::max(1.0, std::ceil(lo / binHz)));
        const auto kHi = static_cast<std::size_t>(std::min(static_cast<double>(bins - 1), std::floor(hi / binHz)));
        rowOffset[j] = static_cast<std::uint32_t>(rowWeights.size());
        rowFirst[j] = static_cast<std::uint32_t>(kLo);
        for (std::size_t k = kLo; k <= kHi; ++k) {
            const double fk = static_cast<double>(k) * binHz;
            const double u = logKernel ? (logPosition(fk) - static_cast<double>(j)) / half : (fk - f) / binHz;
            const double c = std::abs(u) < 1.0 ? std::cos(0.5 * kPi * u) : 0.0;
            rowWeights.push_back(static_cast<float>(c * c));
        }
        rowLength[j] = static_cast<std::uint32_t>(rowWeights.size() - rowOffset[j]);
        if (kHi >= kLo) {
            bandLo = std::min(bandLo, kLo);
            bandHi = std::max(bandHi, kHi);
        }
    }
}

void ChromaExtractor::Impl::mapToLog(std::span<const float> magnitude, std::span<float> out) const {
    for (std::size_t j = 0; j < logBins; ++j) {
        const float* w = rowWeights.data() + rowOffset[j];
        const float* m = magnitude.data() + rowFirst[j];
        float sum = 0.0f;
        for (std::uint32_t k = 0; k < rowLength[j]; ++k) sum += w[k] * m[k];
        out[j] = sum;
    }
}

void ChromaExtractor::Impl::buildDictionary() {
    const double binHz = cfg.sampleRate / static_cast<double>(n);
    const double top = static_cast<double>(logBins) - 1.0 + 0.5 * bps;  // log position past which nothing maps
    dict.assign(notes * logBins, 0.0f);
    colFirst.resize(notes);
    colEnd.resize(notes);
    std::vector<float> spectrum(bins, 0.0f);
    std::vector<float> column(logBins);
    for (std::size_t note = 0; note < notes; ++note) {
        std::fill(spectrum.begin(), spectrum.end(), 0.0f);
        const double f0 = pitchToHz(static_cast<double>(firstPitch) + static_cast<double>(note));
        double amplitude = 1.0;
        for (int k = 1; k <= cfg.partials; ++k, amplitude *= cfg.harmonicDecay) {
            const double f = k * f0;
            if (f >= 0.5 * cfg.sampleRate || logPosition(f) > top) break;
            const double position = f / binHz;
            const auto nearest = static_cast<long>(std::floor(position));
            for (long i = nearest - kPartialSpreadBins; i <= nearest + kPartialSpreadBins + 1; ++i) {
                if (i < 1 || i >= static_cast<long>(bins)) continue;
                spectrum[static_cast<std::size_t>(i)] +=
                    static_cast<float>(amplitude * hannResponse(position - static_cast<double>(i)));
            }
        }
        mapToLog(spectrum, column);
        double norm = 0.0;
        for (float v : column) norm += static_cast<double>(v) * static_cast<double>(v);
        norm = std::sqrt(norm);
        float* col = dict.data() + note * logBins;
        std::size_t first = logBins, end = 0;
        for (std::size_t j = 0; j < logBins; ++j) {
            col[j] = norm > 0.0 ? static_cast<float>(static_cast<double>(column[j]) / norm) : 0.0f;
            if (col[j] > 0.0f) {
                first = std::min(first, j);
                end = j + 1;
            }
        }
        if (end == 0) first = 0;
        colFirst[note] = static_cast<std::uint32_t>(first);
        colEnd[note] = static_cast<std::uint32_t>(end);
    }
    gram.assign(notes * notes, 0.0f);
    for (std::size_t a = 0; a < notes; ++a) {
        for (std::size_t b = a; b < notes; ++b) {
            const std::size_t lo = std::max(colFirst[a], colFirst[b]);
            const std::size_t hi = std::min(colEnd[a], colEnd[b]);
            double s = 0.0;
            for (std::size_t j = lo; j < hi; ++j)
                s += static_cast<double>(dict[a * logBins + j]) * static_cast<double>(dict[b * logBins + j]);
            gram[a * notes + b] = gram[b * notes + a] = static_cast<float>(s);
        }
    }
    // A note without any mapped partial (impossible with a valid range, but
    // keep the solver safe): a unit diagonal and no right-hand side.
    for (std::size_t a = 0; a < notes; ++a)
        if (gram[a * notes + a] <= 0.0f) gram[a * notes + a] = 1.0f;
}

void ChromaExtractor::Impl::restart() {
    std::fill(ring.begin(), ring.end(), 0.0f);
    written = n / 2;  // the zero padding before the signal
    nextFrame = 0;
    finished = false;
    phasorRe = phasorIm = 0.0;
    shiftBins = cfg.estimateTuning ? 0.0 : cfg.tuningCents * bps / 100.0;
    std::fill(act.begin(), act.end(), 0.0f);
    queue.clear();
}

void ChromaExtractor::Impl::write(std::span<const float> samples) {
    std::size_t done = 0;
    while (done < samples.size()) {
        const std::uint64_t frameEnd = nextFrame * hop + n;
        const auto need = static_cast<std::size_t>(frameEnd - written);
        const std::size_t take = std::min(need, samples.size() - done);
        std::size_t pos = static_cast<std::size_t>(written % n);
        std::size_t left = take;
        const float* src = samples.data() + done;
        while (left > 0) {
            const std::size_t run = std::min(left, n - pos);
            std::copy(src, src + run, ring.begin() + static_cast<std::ptrdiff_t>(pos));
            src += run;
            left -= run;
            pos = 0;
        }
        written += take;
        done += take;
        if (written == frameEnd) analyse();
    }
}

void ChromaExtractor::Impl::writeZeros(std::size_t count) {
    while (count > 0) {
        const std::uint64_t frameEnd = nextFrame * hop + n;
        const std::size_t take = std::min(count, static_cast<std::size_t>(frameEnd - written));
        std::size_t pos = static_cast<std::size_t>(written % n);
        std::size_t left = take;
        while (left > 0) {
            const std::size_t run = std::min(left, n - pos);
            std::fill(ring.begin() + static_cast<std::ptrdiff_t>(pos), ring.begin() + static_cast<std::ptrdiff_t>(pos + run),
                      0.0f);
            left -= run;
            pos = 0;
        }
        written += take;
        count -= take;
        if (written == frameEnd) analyse();
    }
}

void ChromaExtractor::Impl::analyse() {
    // 1. Window the last n samples (the ring starts at written % n) and transform.
    const std::size_t start = static_cast<std::size_t>(written % n);
    const std::size_t firstRun = n - start;
    for (std::size_t t = 0; t < firstRun; ++t) frame[t] = ring[start + t] * window[t];
    for (std::size_t t = firstRun; t < n; ++t) frame[t] = ring[t - firstRun] * window[t];
    fft.forward(frame, re, im);
    double power = 0.0;
    for (std::size_t k = bandLo; k <= bandHi; ++k) {
        const float p = re[k] * re[k] + im[k] * im[k];
        power += static_cast<double>(p);
        mag[k] = std::sqrt(p);
    }
    ChromaFrame out;
    out.time = static_cast<double>(nextFrame * hop) / cfg.sampleRate;
    const double rms = std::sqrt(energyScale * power);
    out.energy = static_cast<float>(rms);
    if (!(rms > cfg.silenceRms)) {
        std::fill(act.begin(), act.end(), 0.0f);
        emit(out);
        return;
    }

    // 2. Log-frequency spectrum.
    mapToLog(mag, logSpec);

    // 3. Tuning: the running sum of the semitone-periodic component; its phase
    // is minus 2 pi (offset of the partials from the centre bins) / bps.
    if (cfg.estimateTuning) {
        double sr = 0.0, si = 0.0;
        for (std::size_t j = 0; j < logBins; ++j) {
            sr += static_cast<double>(logSpec[j] * patternRe[j]);
            si += static_cast<double>(logSpec[j] * patternIm[j]);
        }
        phasorRe += sr;
        phasorIm += si;
        if (phasorRe != 0.0 || phasorIm != 0.0) {
            // Rotate by exp(+2 pi i centre / bps) so that in-tune partials give phase 0.
            const double a = 2.0 * kPi * centre / bps;
            const double rr = phasorRe * std::cos(a) - phasorIm * std::sin(a);
            const double ri = phasorRe * std::sin(a) + phasorIm * std::cos(a);
            shiftBins = -bps * std::atan2(ri, rr) / (2.0 * kPi);
            if (shiftBins >= 0.5 * bps) shiftBins -= bps;  // keep [-bps/2, bps/2): [-50, 50) cents
        }
    }
    // Sample the spectrum at j + shift (linear interpolation; 0 outside).
    {
        const double base = std::floor(shiftBins);
        const auto whole = static_cast<long>(base);
        const auto frac = static_cast<float>(shiftBins - base);
        const auto size = static_cast<long>(logBins);
        for (long j = 0; j < size; ++j) {
            const long i0 = j + whole;
            const float a = (i0 >= 0 && i0 < size) ? logSpec[static_cast<std::size_t>(i0)] : 0.0f;
            const float b = (i0 + 1 >= 0 && i0 + 1 < size) ? logSpec[static_cast<std::size_t>(i0 + 1)] : 0.0f;
            tuned[static_cast<std::size_t>(j)] = a + frac * (b - a);
        }
    }

    // 4. Standardisation over a running window of whiteningWindow semitones.
    prefix[0] = prefixSq[0] = 0.0;
    for (std::size_t j = 0; j < logBins; ++j) {
        const double v = tuned[j];
        prefix[j + 1] = prefix[j] + v;
        prefixSq[j + 1] = prefixSq[j] + v * v;
    }
    const double count = static_cast<double>(logBins);
    const double globalMean = prefix[logBins] / count;
    const double globalVar = std::max(0.0, prefixSq[logBins] / count - globalMean * globalMean);
    const double floorStd = cfg.whiteningFloor * std::sqrt(globalVar);
    const auto reach = static_cast<std::size_t>(std::lround(0.5 * cfg.whiteningWindow * bps));
    for (std::size_t j = 0; j < logBins; ++j) {
        const std::size_t lo = j >= reach ? j - reach : 0;
        const std::size_t hi = std::min(logBins, j + reach + 1);
        const double m = static_cast<double>(hi - lo);
        const double mean = (prefix[hi] - prefix[lo]) / m;
        const double var = std::max(0.0, (prefixSq[hi] - prefixSq[lo]) / m - mean * mean);
        const double sd = std::max(std::sqrt(var), floorStd);
        const double v = static_cast<double>(tuned[j]) - mean;
        // pow() only for a partial whitening; 1 and 0 are the common cases.
        const double divisor = cfg.whitening == 1.0 ? sd : cfg.whitening == 0.0 ? 1.0 : std::pow(sd, cfg.whitening);
        white[j] = (v > 0.0 && sd > 0.0) ? static_cast<float>(v / divisor) : 0.0f;
    }

    // 5. Notes, then 6. chroma.
    solveNnls();
    bassActivations();
    notesToChroma(act, bassAct, profiles, out);
    emit(out);
}

// The tuned (unwhitened) log spectrum's magnitude at a note's centre, +-1
// log bin (a third of a semitone); 0 past the top note.
float ChromaExtractor::Impl::noteMagnitude(std::size_t note) const {
    if (note >= notes) return 0.0f;
    const std::size_t c = note * static_cast<std::size_t>(bps) + static_cast<std::size_t>(centre);
    float m = tuned[c];
    if (c > 0) m = std::max(m, tuned[c - 1]);
    if (c + 1 < logBins) m = std::max(m, tuned[c + 1]);
    return m;
}

void ChromaExtractor::Impl::bassActivations() {
    std::copy(act.begin(), act.end(), bassAct.begin());
    float top = 0.0f;
    for (std::size_t j = 0; j < logBins; ++j) top = std::max(top, tuned[j]);
    if (!(top > 0.0f)) return;
    // Ghost notes (ChromaConfig::bassFundamentalShare): a low note counts
    // only as far as its fundamental or octave is heard.
    const auto share = static_cast<float>(cfg.bassFundamentalShare);
    if (share > 0.0f) {
        for (std::size_t a = 0; a < notes; ++a) {
            if (act[a] <= 0.0f || profiles.bass[a] <= 0.0f) continue;
            const float heard = std::max(noteMagnitude(a), noteMagnitude(a + 12)) / top;
            bassAct[a] = act[a] * std::min(1.0f, heard / share);
        }
    }
    // The lowest clear peak (ChromaConfig::bassPeakShare) is raised.
    const auto peakShare = static_cast<float>(cfg.bassPeakShare);
    if (!(peakShare > 0.0f) || !(cfg.bassPeakBoost > 0.0)) return;
    float largest = 0.0f;
    for (std::size_t a = 0; a < notes; ++a) largest = std::max(largest, bassAct[a] * profiles.bass[a]);
    if (!(largest > 0.0f)) return;   // nothing in the bass register to raise it against
    for (std::size_t a = 0; a < notes; ++a) {
        if (profiles.bass[a] <= 0.0f) continue;
        const float m = noteMagnitude(a);
        const float below = a > 0 ? noteMagnitude(a - 1) : 0.0f;
        if (m >= peakShare * top && m >= below && m >= noteMagnitude(a + 1)) {
            bassAct[a] += static_cast<float>(cfg.bassPeakBoost) * largest / profiles.bass[a];
            return;
        }
    }
}

void ChromaExtractor::Impl::solveNnls() {
    // Right-hand side D^T y.
    for (std::size_t a = 0; a < notes; ++a) {
        const float* col = dict.data() + a * logBins;
        float s = 0.0f;
        for (std::uint32_t j = colFirst[a]; j < colEnd[a]; ++j) s += col[j] * white[j];
        rhs[a] = s;
    }
    // Gradient G x - b at the warm start (the previous frame's activations).
    for (std::size_t a = 0; a < notes; ++a) {
        const float* g = gram.data() + a * notes;
        float s = -rhs[a];
        for (std::size_t b = 0; b < notes; ++b) s += g[b] * act[b];
        grad[a] = s;
    }
    // Cyclic coordinate descent: each step minimises exactly along one note,
    // clamped at 0; a note at 0 with a non-negative gradient stays there.
    for (int sweep = 0; sweep < cfg.nnlsSweeps; ++sweep) {
        float largestStep = 0.0f;
        float largest = 0.0f;
        for (std::size_t a = 0; a < notes; ++a) {
            const float x = act[a];
            if (x == 0.0f && grad[a] >= 0.0f) continue;
            const float* g = gram.data() + a * notes;
            const float updated = std::max(0.0f, x - grad[a] / g[a]);
            const float step = updated - x;
            if (step == 0.0f) continue;
            act[a] = updated;
            for (std::size_t b = 0; b < notes; ++b) grad[b] += step * g[b];
            largestStep = std::max(largestStep, std::abs(step));
            largest = std::max(largest, updated);
        }
        for (float v : act) largest = std::max(largest, v);
        if (largestStep <= kNnlsTolerance * largest) break;
    }
}

void ChromaExtractor::Impl::emit(ChromaFrame& made) {
    ++nextFrame;
    if (callback)
        callback(made);
    else
        queue.push_back(made);
}

ChromaExtractor::ChromaExtractor(const ChromaConfig& config) : m_impl(std::make_unique<Impl>(config)) {}
ChromaExtractor::~ChromaExtractor() = default;
ChromaExtractor::ChromaExtractor(ChromaExtractor&&) noexcept = default;
ChromaExtractor& ChromaExtractor::operator=(ChromaExtractor&&) noexcept = default;

void ChromaExtractor::process(std::span<const float> samples) {
    if (m_impl->finished) throw std::logic_error("ChromaExtractor::process after finish (call reset first)");
    m_impl->write(samples);
}

void ChromaExtractor::finish() {
    Impl& s = *m_impl;
    if (s.finished) return;
    const std::uint64_t signal = s.written - s.n / 2;
    while (s.nextFrame * s.hop < signal) s.writeZeros(static_cast<std::size_t>(s.nextFrame * s.hop + s.n - s.written));
    s.finished = true;
}

void ChromaExtractor::reset() { m_impl->restart(); }

void ChromaExtractor::setFrameCallback(FrameCallback callback) { m_impl->callback = std::move(callback); }

std::size_t ChromaExtractor::takeFrames(std::vector<ChromaFrame>& out) {
    const std::size_t count = m_impl->queue.size();
    out.insert(out.end(), m_impl->queue.begin(), m_impl->queue.end());
    m_impl->queue.clear();
    return count;
}

double ChromaExtractor::tuningCents() const { return m_impl->shiftBins * 100.0 / m_impl->bps; }

std::span<const float> ChromaExtractor::noteActivations() const { return m_impl->act; }

const ChromaConfig& ChromaExtractor::config() const { return m_impl->cfg; }

std::vector<ChromaFrame> computeChroma(std::span<const float> samples, const ChromaConfig& config) {
    ChromaExtractor extractor(config);
    std::vector<ChromaFrame> frames;
    frames.reserve(samples.size() / static_cast<std::size_t>(config.hop) + 1);
    extractor.setFrameCallback([&frames](const ChromaFrame& f) { frames.push_back(f); });
    extractor.process(samples);
    extractor.finish();
    return frames;
}

ChromaConfig symbolicChromaConfig() {
    ChromaConfig c;
    c.bassHigh = 60;
    c.bassTaper = 12;
    c.bassLowestEmphasis = 3.0;
    c.trebleLow = 36;
    return c;
}

std::vector<ChromaFrame> midiChroma(const MidiFile& midi, double hop, double sampleRate, const ChromaConfig& profiles) {
    if (!(hop > 0.0) || !(sampleRate > 0.0) || !std::isfinite(hop) || !std::isfinite(sampleRate))
        throw std::invalid_argument("midiChroma: hop and sampleRate must be positive");
    const int firstPitch = static_cast<int>(std::lround(profiles.minPitch));
    const int lastPitch = static_cast<int>(std::lround(profiles.maxPitch));
    if (lastPitch < firstPitch) throw std::invalid_argument("midiChroma: minPitch > maxPitch");
    const auto noteCount = static_cast<std::size_t>(lastPitch - firstPitch + 1);
    const double step = hop / sampleRate;  // s between frames
    const double duration = std::max(0.0, midi.duration);
    // ceil(duration / step), forgiving rounding just above an integer.
    const auto count = static_cast<std::size_t>(std::max(0.0, std::ceil(duration / step - 1e-9)));
    // Adds a note sounding over [start, end) to an activity grid (frames x notes).
    auto addNote = [&](std::vector<float>& grid, const MidiNote& note, double end) {
        if (note.pitch < firstPitch || note.pitch > lastPitch || !(end > note.start) || count == 0) return;
        const double velocity = std::clamp(note.velocity, 0, 127) / 127.0;
        const double first = std::max(0.0, std::floor((note.start - 0.5 * step) / step));
        const double last = std::min(static_cast<double>(count - 1), std::ceil((end + 0.5 * step) / step));
        for (auto i = static_cast<std::size_t>(first); static_cast<double>(i) <= last; ++i) {
            const double t = static_cast<double>(i) * step;
            const double a = std::max(note.start, t - 0.5 * step) - note.start;  // s after onset
            const double b = std::min(end, t + 0.5 * step) - note.start;
            if (!(b > a)) continue;
            // Integral of the envelope floor + (1 - floor) exp(-s / decay) over [a, b].
            const double integral =
                kMidiEnvelopeFloor * (b - a) +
                (1.0 - kMidiEnvelopeFloor) * kMidiDecaySeconds *
                    (std::exp(-a / kMidiDecaySeconds) - std::exp(-b / kMidiDecaySeconds));
            grid[i * noteCount + static_cast<std::size_t>(note.pitch - firstPitch)] +=
                static_cast<float>(velocity * integral / step);
        }
    };
    const NoteProfiles p = makeProfiles(profiles, firstPitch, static_cast<int>(noteCount));
    std::vector<float> activity(count * noteCount, 0.0f);
    // Drums (General MIDI channel 10) have no pitch class: they are rhythm only.
    std::vector<std::size_t> pitched;
    pitched.reserve(midi.notes.size());
    for (std::size_t i = 0; i < midi.notes.size(); ++i) {
        if (!isPercussion(midi.notes[i])) pitched.push_back(i);
    }
    for (std::size_t i : pitched) addNote(activity, midi.notes[i], midi.notes[i].end);
    // The bass grid: notes held on after their release (midiBassHoldSeconds)
    // until a note at or below them, or a step above, begins.
    const double hold = std::max(0.0, profiles.midiBassHoldSeconds);
    std::vector<float> bassActivity;
    if (hold > 0.0) {
        bassActivity.assign(count * noteCount, 0.0f);
        std::vector<std::size_t> order = pitched;
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return midi.notes[a].start < midi.notes[b].start; });
        // A note struck within this of another counts as the same onset (a chord).
        constexpr double kSameOnset = 0.01;   // s
        // A note at most this many semitones above ends a hold too: a bass
        // line moving up by step (F2 G2 under ii6 I6/4) is a new bass note.
        constexpr int kStepAbove = 2;
        for (std::size_t k = 0; k < order.size(); ++k) {
            const MidiNote& note = midi.notes[order[k]];
            // Notes above the bass register have no part in the bass chroma.
            if (note.pitch < firstPitch || note.pitch > lastPitch || p.bass[static_cast<std::size_t>(note.pitch - firstPitch)] <= 0.0f)
                continue;
            // The first such note decides (the notes are in onset order).
            double end = note.end + hold;
            for (std::size_t j = k + 1; j < order.size(); ++j) {
                const MidiNote& later = midi.notes[order[j]];
                if (later.start >= end) break;
                if (later.start > note.start + kSameOnset && later.pitch <= note.pitch + kStepAbove) {
                    end = std::max(note.end, later.start);
                    break;
                }
            }
            addNote(bassActivity, note, end);
        }
    }
    const std::vector<float>& bassGrid = hold > 0.0 ? bassActivity : activity;
    std::vector<ChromaFrame> frames(count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::span<const float> notes(activity.data() + i * noteCount, noteCount);
        const std::span<const float> bassNotes(bassGrid.data() + i * noteCount, noteCount);
        ChromaFrame& f = frames[i];
        f.time = static_cast<double>(i) * step;
        float energy = 0.0f;
        for (float v : notes) energy += v;
        f.energy = energy;
        notesToChroma(notes, bassNotes, p, f);
    }
    return frames;
}

}  // namespace swarmpaint::music
