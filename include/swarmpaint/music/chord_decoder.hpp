#pragma once
// Chords from chroma: a hidden Markov model over a chord vocabulary, decoded
// offline (Viterbi over the whole piece) or causally (fixed-lag Viterbi: each
// frame is decided `lag` frames after it arrives, for live music).
//
// States: N (no chord) and every root x quality x bass of the vocabulary.
// Emission (log-likelihood of a frame under chord c, up to a constant):
//     trebleWeight * sum_i t_i log q_i(c)  +  bassWeight * sum_i b_i log r_i(c)
// with t, b the frame's treble and bass chroma scaled to sum 1, q(c) the
// chord's tone profile (1 - floor spread over its tones, floor over the rest)
// and r(c) its bass profile (1 - bassFloor on the bass pitch class). A chord
// with more tones spreads its profile thinner, so a triad that sounds as a
// triad is not read as a seventh (Occam). N has flat profiles, and quiet
// frames favour it through an energy term.
// Transitions: stay with probability 1 - 1/(expected chord length in frames),
// otherwise move to any other state with probability proportional to its
// quality's prior. Both decoders are O(states) per frame.

#include "swarmpaint/music/chord.hpp"
#include "swarmpaint/music/chroma.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace swarmpaint::music {

struct ChordModelConfig {
    // Qualities the decoder may output (N is always there).
    std::vector<ChordQuality> qualities{ChordQuality::Maj,  ChordQuality::Min,  ChordQuality::Dom7,
                                        ChordQuality::Maj7, ChordQuality::Min7, ChordQuality::Dim,
                                        ChordQuality::Dim7, ChordQuality::Hdim7, ChordQuality::Aug,
                                        ChordQuality::Maj6, ChordQuality::Min6, ChordQuality::Sus4};
    // Inversions: chords may have their 3rd or 5th in the bass (and the 7th
    // or 6th for four-note chords) besides the root.
    bool inversions = true;
    double trebleWeight = 3.0;       // concentration of the treble term per ~46 ms frame
    double bassWeight = 1.0;         // concentration of the bass term per frame
    double toneFloor = 0.25;         // share of the treble profile outside the chord's tones (real chroma carries passing notes and partials)
    double bassFloor = 0.35;         // share of the bass profile off the bass note
    double meanChordSeconds = 1.2;   // expected time between chord changes
    double frameSeconds = 2048.0 / 44100.0;   // the chroma hop
    double silenceEnergy = 1e-4;     // frame energy under which N is favoured
    // Log prior of a quality relative to maj (0): rarer qualities need more evidence.
    double minPrior = -0.2, seventhPrior = -0.7, otherPrior = -1.6, inversionPrior = -0.9;
};

class ChordModel {
public:
    explicit ChordModel(const ChordModelConfig& config = {});

    std::size_t stateCount() const { return m_chords.size(); }
    const Chord& chord(std::size_t state) const { return m_chords[state]; }
    const ChordModelConfig& config() const { return m_config; }
    // State 0 is N.
    static constexpr std::size_t kNoChord = 0;

    // Log emission score of every state for one frame into `out` (size stateCount()).
    void emissions(const ChromaFrame& frame, std::span<double> out) const;
    double logStay() const { return m_logStay; }
    // Log probability of switching into `state` (from any other).
    double logEnter(std::size_t state) const { return m_logEnter[state]; }

private:
    ChordModelConfig m_config;
    std::vector<Chord> m_chords;
    std::vector<std::array<float, 12>> m_logTone;   // log q(c) per pitch class
    std::vector<std::array<float, 12>> m_logBass;   // log r(c)
    std::vector<double> m_logEnter;
    double m_logStay = 0.0;
};

struct ChordSegment {
    double start = 0.0;        // s
    double end = 0.0;          // s
    Chord chord;
    double confidence = 0.0;   // [0, 1]: mean posterior-like margin of the chosen chord
};

// Offline: the most likely chord sequence of a whole piece, as segments.
std::vector<ChordSegment> decodeChords(const ChordModel& model, std::span<const ChromaFrame> frames);

// Causal fixed-lag Viterbi: push frames as they come; each call returns the
// frames decided so far (frame index, state), `lag` frames behind the input.
// finish() decides the rest.
class OnlineChordDecoder {
public:
    OnlineChordDecoder(const ChordModel& model, int lagFrames);

    // Appends the decisions this frame makes possible to `decided`.
    void push(const ChromaFrame& frame, std::vector<std::pair<std::size_t, std::size_t>>& decided);
    void finish(std::vector<std::pair<std::size_t, std::size_t>>& decided);
    std::size_t framesSeen() const { return m_frames; }

private:
    const ChordModel& m_model;
    int m_lag;
    std::size_t m_frames = 0;
    std::size_t m_decided = 0;
    std::vector<double> m_score, m_next, m_emit;
    std::vector<std::vector<std::uint16_t>> m_back;   // ring of back-pointers, lag + 1 frames
};

// Decodes causally and returns segments (for comparing with decodeChords).
std::vector<ChordSegment> decodeChordsOnline(const ChordModel& model, std::span<const ChromaFrame> frames,
                                             int lagFrames);

}  // namespace swarmpaint::music
