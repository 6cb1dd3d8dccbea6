#include "swarmpaint/music/beat_tracker.hpp"

#include "swarmpaint/core/error.hpp"

#include <aubio/aubio.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace swarmpaint::music {
namespace {

static_assert(sizeof(smpl_t) == sizeof(float), "aubio must be built with single-precision samples");

constexpr std::size_t kReservedBeats = 8192;   // 45 minutes at 180 BPM before the list reallocates

struct TempoDeleter {
    void operator()(aubio_tempo_t* tempo) const { del_aubio_tempo(tempo); }
};
struct VectorDeleter {
    void operator()(fvec_t* vector) const { del_fvec(vector); }
};
struct PvocDeleter {
    void operator()(aubio_pvoc_t* p) const { del_aubio_pvoc(p); }
};
struct CvecDeleter {
    void operator()(cvec_t* p) const { del_cvec(p); }
};

bool isPowerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

double median(std::vector<double>& values) {
    const std::size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
    const double upper = values[mid];
    if (values.size() % 2 == 1) return upper;
    const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
    return 0.5 * (lower + upper);
}

}  // namespace

struct BeatTracker::Impl {
    std::unique_ptr<aubio_tempo_t, TempoDeleter> tempo;
    std::unique_ptr<fvec_t, VectorDeleter> input;    // hop samples
    std::unique_ptr<fvec_t, VectorDeleter> output;   // [0]: beat in this hop (fraction of the hop, 0 none)
    double rate = kAnalysisRate;
    int hop = 512;
    std::size_t fill = 0;         // samples waiting in input
    std::size_t processed = 0;    // samples given to process()
    std::vector<double> beats;
    // Onset envelope: vibrato-suppressed spectral flux of each hop (the same
    // window and hop as the tempo tracker), for our own beat tracker.
    std::unique_ptr<aubio_pvoc_t, PvocDeleter> pvoc;
    std::unique_ptr<cvec_t, CvecDeleter> grain;
    std::vector<float> envelope;
    // Log magnitudes of the last kFluxLag + 1 hops (a ring).
    std::vector<std::vector<float>> logMagnitudes;
    std::size_t hops = 0;
    float vibratoSuppressedFlux();
};

// Spectral flux that a vibrato does not excite: each bin's log magnitude
// against the largest of its bin and its two neighbours kFluxLag hops
// before, half-wave rectified and summed. A string section's vibrato moves
// its partials up and down by a bin or so several times a second, which
// plain flux hears as a stream of onsets at the vibrato's rate (on renders of
// the dev scores for strings, the tempo was within 4 % of a beat level in
// under a tenth of the pieces); a new note raises bins that were low all
// around. The log keeps a loud partial from drowning a soft onset.
constexpr std::size_t kFluxLag = 2;           // hops (23 ms at 512 / 44.1 kHz)
constexpr double kFluxCompression = 100.0;    // log(1 + k |X|): loud partials do not drown soft onsets

float BeatTracker::Impl::vibratoSuppressedFlux() {
    const std::size_t bins = grain->length;
    std::vector<float>& now = logMagnitudes[hops % logMagnitudes.size()];
    for (std::size_t j = 0; j < bins; ++j) now[j] = static_cast<float>(std::log1p(kFluxCompression * static_cast<double>(grain->norm[j])));
    double sum = 0.0;
    if (hops >= kFluxLag) {
        const std::vector<float>& before = logMagnitudes[(hops - kFluxLag) % logMagnitudes.size()];
        for (std::size_t j = 0; j < bins; ++j) {
            float reference = before[j];
            if (j > 0) reference = std::max(reference, before[j - 1]);
            if (j + 1 < bins) reference = std::max(reference, before[j + 1]);
            sum += static_cast<double>(std::max(0.0f, now[j] - reference));
        }
    } else {
        for (std::size_t j = 0; j < bins; ++j) sum += static_cast<double>(now[j]);
    }
    ++hops;
    return static_cast<float>(sum);
}

BeatTracker::BeatTracker(double rate, int hop, int window) : m_impl(std::make_unique<Impl>()) {
    if (!(rate >= 1.0 && rate <= 4294967295.0) || rate != std::round(rate)) {
        throw InputError("beat tracker", "rate", std::to_string(rate) + " Hz is not a whole number in 1..4294967295");
    }
    if (hop < 1) throw InputError("beat tracker", "hop", std::to_string(hop) + " samples, expected at least 1");
    if (window < 2 || !isPowerOfTwo(window)) {
        throw InputError("beat tracker", "window", std::to_string(window) + " samples, expected a power of two >= 2");
    }
    if (window < hop) {
        throw InputError("beat tracker", "window",
                         std::to_string(window) + " samples is shorter than the hop of " + std::to_string(hop));
    }
    Impl& d = *m_impl;
    d.rate = rate;
    d.hop = hop;
    d.tempo.reset(new_aubio_tempo("default", static_cast<uint_t>(window), static_cast<uint_t>(hop), static_cast<uint_t>(rate)));
    d.input.reset(new_fvec(static_cast<uint_t>(hop)));
    d.output.reset(new_fvec(2));
    if (!d.tempo || !d.input || !d.output) {
        throw InputError("beat tracker", "", "aubio cannot make a tempo tracker for " + std::to_string(rate) +
                                                 " Hz, hop " + std::to_string(hop) + ", window " + std::to_string(window));
    }
    d.beats.reserve(kReservedBeats);
    d.pvoc.reset(new_aubio_pvoc(static_cast<uint_t>(window), static_cast<uint_t>(hop)));
    d.grain.reset(new_cvec(static_cast<uint_t>(window)));
    if (!d.pvoc || !d.grain) {
        throw InputError("beat tracker", "", "aubio cannot make an onset detector for window " + std::to_string(window));
    }
    d.logMagnitudes.assign(kFluxLag + 1, std::vector<float>(d.grain->length, 0.0f));
    // 10 minutes at 86 hops per second before the envelope reallocates.
    d.envelope.reserve(static_cast<std::size_t>(600.0 * rate / hop));
}

BeatTracker::~BeatTracker() = default;
BeatTracker::BeatTracker(BeatTracker&&) noexcept = default;
BeatTracker& BeatTracker::operator=(BeatTracker&&) noexcept = default;

void BeatTracker::process(std::span<const float> samples) {
    Impl& d = *m_impl;
    const auto hop = static_cast<std::size_t>(d.hop);
    std::size_t pos = 0;
    while (pos < samples.size()) {
        const std::size_t take = std::min(samples.size() - pos, hop - d.fill);
        std::copy_n(samples.begin() + static_cast<std::ptrdiff_t>(pos), take, d.input->data + d.fill);
        d.fill += take;
        pos += take;
        d.processed += take;
        if (d.fill < hop) break;
        d.fill = 0;
        aubio_pvoc_do(d.pvoc.get(), d.input.get(), d.grain.get());
        d.envelope.push_back(d.vibratoSuppressedFlux());
        aubio_tempo_do(d.tempo.get(), d.input.get(), d.output.get());
        if (d.output->data[0] == 0.0f) continue;
        // aubio_tempo_get_last: the beat in samples from the start, minus aubio's
        // fixed delay; an unsigned result past what was processed has wrapped.
        const uint_t last = aubio_tempo_get_last(d.tempo.get());
        const double time = last > d.processed ? 0.0 : static_cast<double>(last) / d.rate;
        if (d.beats.empty() || time > d.beats.back()) d.beats.push_back(time);
    }
}

const std::vector<double>& BeatTracker::beats() const { return m_impl->beats; }
const std::vector<float>& BeatTracker::onsetEnvelope() const { return m_impl->envelope; }
double BeatTracker::lastBpm() const { return static_cast<double>(aubio_tempo_get_bpm(m_impl->tempo.get())); }
double BeatTracker::confidence() const { return static_cast<double>(aubio_tempo_get_confidence(m_impl->tempo.get())); }
double BeatTracker::rate() const { return m_impl->rate; }
int BeatTracker::hop() const { return m_impl->hop; }
std::size_t BeatTracker::samplesProcessed() const { return m_impl->processed; }

// ------------------------------------------------------------ tempo from beats

TempoEstimate estimateTempoFromBeats(const std::vector<double>& beats, double duration, double window, double hop) {
    if (!(window > 0.0) || !std::isfinite(window)) throw InputError("tempo estimate", "window", "must be a positive number of seconds");
    if (!(hop > 0.0) || !std::isfinite(hop)) throw InputError("tempo estimate", "hop", "must be a positive number of seconds");

    std::vector<double> sorted;
    sorted.reserve(beats.size());
    for (double b : beats) {
        if (std::isfinite(b)) sorted.push_back(b);
    }
    std::sort(sorted.begin(), sorted.end());

    struct Interval {
        double start, end;   // s
    };
    std::vector<Interval> intervals;
    std::vector<double> lengths;
    for (std::size_t k = 1; k < sorted.size(); ++k) {
        if (sorted[k] <= sorted[k - 1]) continue;
        intervals.push_back({sorted[k - 1], sorted[k]});
        lengths.push_back(sorted[k] - sorted[k - 1]);
    }

    TempoEstimate estimate;
    if (intervals.empty()) return estimate;
    // The global tempo from spans of kSpan intervals: beat times come on a
    // grid (aubio's 11.6 ms hop, a 10 ms onset envelope), so single intervals
    // take only a few values (at 130 BPM, 0.46 s +- 2 % steps) and their
    // median is off by up to a step; a span of four averages that out while
    // the median still ignores a spurious or missing beat.
    constexpr std::size_t kSpan = 4;
    if (sorted.size() > 2 * kSpan) {
        std::vector<double> spans;
        std::vector<double> unique{sorted.front()};
        for (double b : sorted) {
            if (b > unique.back()) unique.push_back(b);
        }
        for (std::size_t k = kSpan; k < unique.size(); ++k) spans.push_back((unique[k] - unique[k - kSpan]) / kSpan);
        estimate.bpm = spans.empty() ? 60.0 / median(lengths) : 60.0 / median(spans);
    } else {
        estimate.bpm = 60.0 / median(lengths);
    }

    const double end = duration > 0.0 && std::isfinite(duration) ? duration : sorted.back();
    const auto windowTempo = [&](double from, double to, bool closed) {
        lengths.clear();
        for (const Interval& i : intervals) {
            if (i.start >= from && (closed ? i.end <= to : i.end < to)) lengths.push_back(i.end - i.start);
        }
        if (!lengths.empty()) estimate.curve.emplace_back(0.5 * (from + to), 60.0 / median(lengths));
    };
    if (end <= window) {
        windowTempo(0.0, end, true);
    } else {
        constexpr double kSlack = 1e-9;   // s: lets the last window end exactly at `end`
        for (long k = 0;; ++k) {
            const double from = static_cast<double>(k) * hop;
            if (from + window > end + kSlack) break;
            windowTempo(from, from + window, false);
        }
    }
    return estimate;
}

double weightedMedian(std::vector<std::pair<double, double>> valueWeights) {
    std::erase_if(valueWeights, [](const auto& p) { return !(p.second > 0.0) || !std::isfinite(p.second); });
    if (valueWeights.empty()) return 0.0;
    std::sort(valueWeights.begin(), valueWeights.end());
    double total = 0.0;
    for (const auto& p : valueWeights) total += p.second;
    double below = 0.0;
    for (const auto& [value, weight] : valueWeights) {
        below += weight;
        if (below >= 0.5 * total) return value;
    }
    return valueWeights.back().first;
}

}  // namespace swarmpaint::music
