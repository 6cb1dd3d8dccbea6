#pragma once
// Keys from chroma: the global key of a piece and its local keys
// (modulations), major and minor.
//
// Each key has a pitch-class profile (Temperley's Kostka-Payne profiles,
// rotated to the tonic, scaled to sum 1). The global key maximises
// the log-likelihood of the piece's summed chroma (treble plus weighted
// bass) under the profile. Local keys come from a 24-state hidden Markov
// model over blocks of about a second: emission = concentration x
// log-likelihood of the chroma of a window of contextSeconds around the block
// (one chord is not a key: IV and V of a cadence must not read as modulations), transitions stay with probability
// 1 - block/meanKeySeconds and otherwise favour closely related keys (one step
// on the circle of fifths, relative and parallel keys).

#include "swarmpaint/music/chord.hpp"
#include "swarmpaint/music/chroma.hpp"

#include <span>
#include <vector>

namespace swarmpaint::music {

struct KeyConfig {
    double blockSeconds = 1.0;        // chroma is averaged over blocks this long, s
    double meanKeySeconds = 40.0;     // expected time between modulations, s
    double contextSeconds = 8.0;      // each block's evidence is the chroma of this window around it, s
    double concentration = 6.0;       // weight of one block's evidence
    double bassWeight = 0.5;          // bass chroma's weight against treble
};

struct KeySegment {
    double start = 0.0;   // s
    double end = 0.0;     // s
    Key key;
};

// Index 0..23: majors C..B then minors C..B.
inline int keyIndex(const Key& k) { return (k.minor ? 12 : 0) + k.tonic; }
inline Key keyFromIndex(int i) { return Key{i % 12, i >= 12}; }

// Log-likelihood of a pitch-class distribution (sum 1) under each of the 24 keys.
std::array<double, 24> keyLogLikelihoods(const std::array<double, 12>& distribution);

Key estimateGlobalKey(std::span<const ChromaFrame> frames, const KeyConfig& config = {});
std::vector<KeySegment> estimateLocalKeys(std::span<const ChromaFrame> frames, const KeyConfig& config = {});

// Causal keys, one per frame (key index, -1 before any sound): the key of the
// chroma heard so far, each frame's distribution weighted by
// exp(-age / timeConstantSeconds). For live music, where the local-key HMM
// (which looks ahead) cannot run.
std::vector<int> estimateRunningKeys(std::span<const ChromaFrame> frames, double timeConstantSeconds,
                                     const KeyConfig& config = {});

// The local key in force at time t (the first or last segment outside them).
Key keyAt(std::span<const KeySegment> keys, double time);

}  // namespace swarmpaint::music
