#pragma once
// Beat tracking over a stream of mono samples (aubio's tempo tracker), and a
// tempo estimate from the beats it finds.

#include "swarmpaint/music/audio.hpp"

#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace swarmpaint::music {

// Streaming wrapper over aubio_tempo ("default" onset method). process() takes
// blocks of any size and feeds aubio exactly `hop` samples at a time, so the
// beats found do not depend on how the stream is cut into blocks.
//
// All memory is taken at construction; process() allocates nothing, except
// when the beat list or the onset envelope outgrows the room reserved for it (a few thousand beats, 10 minutes of envelope).
//
// aubio reports no beat in a hop it considers silent (below -90 dB), so
// digital silence, also between the clicks of a synthetic click track, gives
// no beats. Not copyable; movable.
class BeatTracker {
public:
    // rate: Hz, a whole number (normally kAnalysisRate, which aubio's tempo
    // tracker is tuned for); hop: samples between analysis frames, >= 1;
    // window: analysis frame length in samples, a power of two >= 2 and >= hop.
    // Throws InputError for other values.
    explicit BeatTracker(double rate = kAnalysisRate, int hop = 512, int window = 1024);
    ~BeatTracker();
    BeatTracker(BeatTracker&&) noexcept;
    BeatTracker& operator=(BeatTracker&&) noexcept;
    BeatTracker(const BeatTracker&) = delete;
    BeatTracker& operator=(const BeatTracker&) = delete;

    void process(std::span<const float> samples);

    // Beat times so far, in s from the first sample processed, increasing.
    const std::vector<double>& beats() const;
    // Vibrato-suppressed spectral flux of every hop so far (each bin's rise in
    // log magnitude over the largest of it and its neighbours two hops
    // before): value k belongs to the window ending at sample (k + 1) * hop. >= 0.
    const std::vector<float>& onsetEnvelope() const;
    // aubio's current tempo estimate in BPM (0 before it has one).
    double lastBpm() const;
    // aubio's confidence in that estimate (0 when it has none; not bounded by 1).
    double confidence() const;

    double rate() const;                   // Hz
    int hop() const;                       // samples
    std::size_t samplesProcessed() const;  // samples given to process() so far

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

struct TempoEstimate {
    double bpm = 0.0;                                 // from the median inter-beat interval; 0 with fewer than 2 beats
    std::vector<std::pair<double, double>> curve;     // (t s, bpm): window centre, the window's median tempo
};

// Tempo over all beats: the median of (b[k+4] - b[k]) / 4 with more than 8
// beats, else the median inter-beat interval; and the median interval over sliding windows of
// `window` s moved by `hop` s from 0 (windows [s, s + window) holding both
// beats of an interval; a window with no interval gives no curve point; when
// the piece is shorter than one window, one window covers it). `beats` are
// times in s (sorted here; non-increasing neighbours ignored); `duration` is
// the piece's length in s (<= 0: up to the last beat). No choice of metrical
// level: the tempo is that of the beats as given.
TempoEstimate estimateTempoFromBeats(const std::vector<double>& beats, double duration,
                                     double window = 8.0, double hop = 1.0);

// The weighted median of (value, weight) pairs: the smallest value at which
// its weight and the weights of the values below it reach half the total.
// A pair whose weight is not a positive number counts for nothing; 0 when
// none is left. (A tempo map's median over time, a stream's over beats.)
double weightedMedian(std::vector<std::pair<double, double>> valueWeights);

}  // namespace swarmpaint::music
