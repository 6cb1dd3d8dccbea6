#pragma once
// Beats from note onsets, for music that carries no trustworthy tempo map
// (MIDI recorded from a performance: its ticks run at one nominal tempo while
// the player speeds up and slows down).
//
// After Ellis 2007, "Beat tracking by dynamic programming":
//   1. An onset envelope at envelopeRate: each onset adds its weight at its
//      time, smoothed by a Gaussian (performers spread a chord's notes over
//      a few tens of ms).
//   2. The beat period: the autocorrelation of the envelope over windows of
//      windowSeconds (each window's normalised, then summed, so that a
//      rubato performance still shows one peak per level), plus levelWeight
//      times its values at half and twice the period, times a log-normal
//      prior on the tempo around priorBpm.
//   3. Beats: the path through the envelope maximising onset strength minus
//      tightness * log(interval / period)^2 at each step (dynamic programming
//      over the envelope samples), so the beats follow the tempo as it drifts.
//      Unlike Ellis, each beat's onset strength is weighed by the time it
//      covers (interval / period): a path earns as much for a slow stretch
//      in its few long beats as for a fast one in many short beats. Counted
//      per beat, as in Ellis, an extra beat slipped into a ritardando earns
//      its onsets for nothing (dense piano textures have an onset wherever
//      it lands), so the beats kept the period of the fast stretches and a
//      rubato performance came out 4-16 % fast; with nothing to gain from
//      extra beats the tracker can follow the tempo more loosely.

#include <span>
#include <utility>
#include <vector>

namespace swarmpaint::music {

struct OnsetBeatConfig {
    double envelopeRate = 100.0;    // Hz: samples of the onset envelope per second
    double smoothingSeconds = 0.02; // s: standard deviation of the Gaussian spread of an onset
    double minBpm = 30.0;           // tempo search range, beats per minute
    double maxBpm = 240.0;
    double priorBpm = 100.0;        // centre of the log-normal tempo prior, BPM
    double priorOctaves = 2.0;      // its standard deviation, octaves (wide: the level check below does most of the work)
    double windowSeconds = 8.0;     // s: autocorrelation window (hop: half of it)
    double tightness = 20.0;        // weight of a beat interval's deviation from the period (per log^2)
    // A beat interval lies within [minInterval, maxInterval] times the
    // period. Loose as the tracker is, wider limits let it count a bar of
    // 3/4 in two and three beats by turns.
    double minInterval = 0.7;
    double maxInterval = 1.4;
    // Weight of the autocorrelation at half and twice a candidate period in
    // its strength (0 = the period's own autocorrelation only).
    double levelWeight = 0.5;
};

struct OnsetBeats {
    double periodSeconds = 0.0;     // the period the tracker used (0: too few onsets)
    std::vector<double> beats;      // s, increasing
};

// onsets: (time s, weight > 0), in any order; duration s (<= 0: up to the last onset).
OnsetBeats trackBeatsFromOnsets(std::span<const std::pair<double, double>> onsets, double duration,
                                const OnsetBeatConfig& config = {});

}  // namespace swarmpaint::music
