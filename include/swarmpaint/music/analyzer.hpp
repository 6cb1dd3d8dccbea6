#pragma once
// The whole analysis of a piece: chroma -> chords (offline Viterbi or the
// causal fixed-lag decoder) -> local and global keys -> harmonic function of
// each chord against its local key; beats and tempo with a choice of
// metrical level. Audio and MIDI feed the same models (MIDI through exact
// pitch-class activity instead of chroma).
//
// This first version analyses a whole signal at once (the offline driver);
// the streaming analyser for live input builds on the same pieces.

#include "swarmpaint/music/chord.hpp"
#include "swarmpaint/music/chord_decoder.hpp"
#include "swarmpaint/music/harmonic_function.hpp"
#include "swarmpaint/music/key_finder.hpp"

#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace swarmpaint::music {

struct MidiFile;

struct AnalysisOptions {
    bool online = false;          // causal chord decoding (for live music)
    double lagSeconds = 0.5;      // the online decoder's decision delay, s
    ChordModelConfig chords;
    KeyConfig keys;
};

struct AnalysedSegment {
    double start = 0.0;           // s
    double end = 0.0;             // s
    Chord chord;
    Key key;                      // the local key in force at the segment's middle
    HarmonicFunction function = HarmonicFunction::None;
    double confidence = 0.0;      // [0, 1]
};

struct Analysis {
    double duration = 0.0;                             // s
    Key globalKey;
    std::vector<KeySegment> localKeys;
    double tempoBpm = 0.0;                             // the chosen beat level
    std::vector<std::pair<double, double>> tempoCurve; // (t s, bpm)
    std::vector<double> beats;                         // s
    std::vector<AnalysedSegment> segments;
};

using ProgressFn = std::function<void(double fraction)>;

// Mono samples at kAnalysisRate.
Analysis analyseAudio(std::span<const float> samples, const AnalysisOptions& options = {},
                      const ProgressFn& progress = {});
Analysis analyseMidi(const MidiFile& midi, const AnalysisOptions& options = {});

// The metrical level: aubio's tracker often locks onto 2-4x the beat on slow
// music. Picks the multiple or division of `trackedBpm` (x 1/4, 1/3, 1/2, 1,
// 2, 3) most plausible as the beat, given the median time between chord
// changes (harmony moves once or twice a bar, rarely faster than the beat).
double chooseBeatLevel(double trackedBpm, double medianChordSeconds);

// The segments as a .lab file (start end label, seconds, Harte labels).
std::string toLab(const Analysis& analysis);

}  // namespace swarmpaint::music
