#pragma once
// Chords from chroma: a hidden Markov model over a chord vocabulary, decoded
// offline (Viterbi over the whole piece) or causally (fixed-lag Viterbi: each
// frame is decided `lag` frames after it arrives, for live music).
//
// States: N (no chord) and every root x quality x bass of the vocabulary.
// Emission (log-likelihood of a frame under chord c, up to a constant):
//     trebleWeight * sum_i t_i log q_i(c)  +  bassWeight * p * sum_i b_i log r_i(c)
//     - missingRootPenalty * max(0, 1 - t_root / mean of t over c's tones)
// with t, b the frame's treble and bass chroma scaled to sum 1, p how much
// of the frame has a bass at all, q(c) the chord's tone profile (1 - floor
// spread over its tones, a tone beyond the triad weighing
// extensionToneWeight of the others, floor over the rest) and r(c) its bass
// profile (1 - bassFloor on the bass pitch class). A chord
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
    // Concentration of the bass term per frame. 0.5 since the rest hold and
    // the cadential 6-4 rule: dev majmin audio 0.746 -> 0.750, MIDI 0.780 ->
    // 0.788 (1.0 before; 0.3 and 0.7 no better).
    double bassWeight = 0.5;
    // Scale the bass term by how much of the frame or span has a bass (see
    // emissions()): a bass note that leaks into one frame of a span no longer
    // counts as the span's whole bass. Dev majmin MIDI +0.003, audio +0.001.
    bool bassByPresence = true;
    double toneFloor = 0.2;          // share of the treble profile outside the chord's tones (real chroma carries passing notes and partials)
    // Weight of a tone beyond the triad (the seventh, the added sixth, the
    // sus4's fourth, the sus2's second) in its chord's share of the treble
    // profile, against 1 for the root, third and fifth: it is one voice,
    // often a passing or suspended one, where the triad's tones are doubled.
    // Not for dim7 and aug, whose tones are all alike. Dev functions / sevenths audio +0.004 /
    // +0.003 (0.6 and 0.8 alike), online +0.003 / +0.003, MIDI +0.003 /
    // +0.003, TimGM6mb renders +0.002 / +0.002; majmin +0.001.
    double extensionToneWeight = 0.7;
    double bassFloor = 0.35;         // share of the bass profile off the bass note
    double meanChordSeconds = 1.2;   // expected time between chord changes
    double frameSeconds = 2048.0 / 44100.0;   // the chroma hop
    double silenceEnergy = 1e-4;     // frame energy under which N is favoured
    // Log-likelihood per frame taken from N in frames that are not quiet: N's
    // flat profile otherwise wins every frame whose chroma is spread out
    // (arpeggios, runs, dense textures), where a chord still sounds.
    double noChordPenalty = 2.0;
    // ... but only where the treble chroma has a shape: the penalty fades out
    // as the chroma's mean / max grows from flatLow to flatHigh. Noise and
    // clusters give flat chroma (frames of white noise: median 0.36, pooled
    // spans flatter still); piano music 0.18 (median), 0.34 (99th percentile).
    double noChordFlatLow = 0.35;
    double noChordFlatHigh = 0.5;
    // Musical context: log-likelihood per frame taken from a chord for each of
    // its tones (bass included) outside the scale of the local key (major:
    // the diatonic scale; minor: natural minor plus the raised 6th and 7th),
    // when the frame or span carries a key. Chromatic chords still win on
    // clear evidence; melodic notes no longer turn I into a sus4 or an aug.
    double keyPenalty = 0.3;
    // Log-likelihood per frame given to the key's tonic and dominant chords
    // (I and V/V7 in major; i, V and V7 in minor, any inversion), the two
    // poles of tonal harmony, when a key is known.
    double tonicDominantBonus = 0.5;
    // Log bonus of a chord change whose root falls a fifth (rises a fourth:
    // V -> I, ii -> V, the strongest progression of tonal harmony) or rises a
    // fifth (I -> V, IV -> I). 0 = every change alike. Dev audio with 2 for
    // the falling fifth: majmin +0.006, sevenths +0.006; a rising-fifth bonus
    // added nothing.
    double fallingFifthBonus = 2.0;
    double risingFifthBonus = 0.0;
    // The quality and inversion priors also weigh on every frame, times this:
    // a rare reading (sus4, aug, a 6th chord, an inversion) must be borne out
    // by the chroma throughout, not only where it begins.
    double framePriorWeight = 0.6;
    // Log-likelihood per frame taken from a chord whose root is weaker than
    // its tones on average, times (1 - root / mean tone) in the treble chroma:
    // a chord is heard from its root, so B D F is vii o rather than a rootless
    // G7, and a passing tone does not make a triad a chord on a missing root.
    // Not for dim7 and aug, whose roots are notational. Dev functions audio
    // +0.005, MIDI +0.006 (0.25; 0.15-0.5 similar, 1 costs majmin).
    double missingRootPenalty = 0.25;
    // Spans (beat-synchronous decoding): a span of n frames weighs n^this frames.
    double spanEvidenceExponent = 0.7;
    // Log prior of a quality relative to maj (0): rarer qualities need more evidence.
    // diminishedPrior: dim, hdim7 (functional chords of common-practice
    // harmony: leading-tone chords); otherPrior: aug, maj6, min6, sus4 (mostly
    // surface readings of suspensions and added tones).
    // dominantSeventhPrior: the 7 chord (V7 and applied dominants, common in
    // tonal music); seventhPrior: maj7 and min7 (rarer, and often a triad
    // with a passing or suspended tone).
    double minPrior = -0.2, dominantSeventhPrior = -0.2, seventhPrior = -1.2, diminishedPrior = -0.8, otherPrior = -1.6,
           inversionPrior = -0.2;
    // Added to the inversion prior for a chord with its fifth in the bass: the
    // 6-4 position is the rarest of common-practice harmony (passing,
    // pedal and cadential uses only). Dev MIDI majmin +0.003, audio +0.000.
    double sixFourPrior = -0.3;
    // The diminished seventh (vii o7, applied or not: a common chord of the
    // period whose four minor thirds nothing else has) no rarer than maj:
    // dev audio functions 0.537 -> 0.550 (its category, 10 % of the time,
    // was mostly read as a rootless 7 chord), majmin 0.750 -> 0.749.
    double diminishedSeventhPrior = 0.0;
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
    // Per-frame log bias of every state under key index k (0..23, see
    // key_finder.hpp): -keyPenalty x (tones outside the key's scale).
    std::span<const float> keyBias(int keyIndex) const {
        return std::span<const float>(m_keyBias).subspan(static_cast<std::size_t>(keyIndex) * m_chords.size(), m_chords.size());
    }
    // Log prior of entering `state` when the chord changes (sums to 1 over states).
    double logPrior(std::size_t state) const { return m_logPrior[state]; }
    // Log probability of switching into `state` (from any other).
    double logEnter(std::size_t state) const { return m_logEnter[state]; }

private:
    ChordModelConfig m_config;
    std::vector<Chord> m_chords;
    std::vector<std::array<float, 12>> m_logTone;   // log q(c) per pitch class
    std::vector<std::array<float, 12>> m_logBass;   // log r(c)
    std::vector<double> m_logEnter;
    std::vector<double> m_logPrior;
    std::vector<float> m_keyBias;   // 24 x states
    std::vector<double> m_framePrior;   // framePriorWeight x the state's prior
    std::vector<std::uint8_t> m_rootGroup;   // root 0..11 of each state, 12 for N
    std::vector<std::uint8_t> m_rootHeard;   // 1: the missing-root penalty applies
    std::vector<PitchClassMask> m_tones;     // each state's pitch classes
    std::array<double, 12> m_motion{};       // log bonus by root interval (semitones up)

public:
    // Root group of a state (0..11 the root, 12 for N) and the bonus of a
    // change by `interval` semitones up between roots.
    std::uint8_t rootGroup(std::size_t state) const { return m_rootGroup[state]; }
    double motionBonus(int interval) const { return m_motion[static_cast<std::size_t>(interval)]; }
    bool hasRootMotion() const { return m_config.fallingFifthBonus != 0.0 || m_config.risingFifthBonus != 0.0; }
    double m_logStay = 0.0;
};

struct ChordSegment {
    double start = 0.0;        // s
    double end = 0.0;          // s
    Chord chord;
    // [0, 1]. decodeChordSpansPosterior: the posterior of the segment's root
    // and triad. The other decoders (Viterbi, and the online ones): the mean
    // emission posterior of the chosen chord under flat priors (evidence
    // alone, without context). The span decoders multiply it by the
    // toneSupport of the chord in each span: a lone note or an open fifth
    // fits a chord without showing it, and is not a sure one.
    double confidence = 0.0;
};

// A chroma's tone is sounding when it has at least this share of the
// strongest of the chord's tones (treble + bass).
inline constexpr double kSoundingShare = 0.25;

// How much of `chord` sounds in `chroma`: the mean over its tones of
// min(1, tone / (kSoundingShare x its strongest tone)), treble plus bass.
// 1 when every tone sounds; a lone note of a triad gives 1/3, an open fifth
// 2/3. 1 for N (no chord has nothing to show), 0 for a silent chroma.
double toneSupport(const ChromaFrame& chroma, const Chord& chord);

// Offline: the most likely chord sequence of a whole piece, as segments.
std::vector<ChordSegment> decodeChords(const ChordModel& model, std::span<const ChromaFrame> frames);

// Beat-synchronous decoding. A span is a stretch of frames (a beat or part of
// one) decoded as one observation: its chroma is the mean of its frames, and
// it counts as `frames`^spanEvidenceExponent frames of evidence (frames of one
// chord are far from independent, so less than their number). A chord lasts
// an exponential time of mean meanChordSeconds, so it survives a span of d s
// with probability exp(-d / meanChordSeconds). Chord changes then fall on span
// boundaries, where harmony moves, and a passing note inside a beat is
// outvoted by the rest of the beat.
struct ChromaSpan {
    double start = 0.0;    // s
    double end = 0.0;      // s
    ChromaFrame chroma;    // mean of the frames whose centres lie in [start, end)
    int frames = 0;        // how many
    int key = -1;          // local key index 0..23 (key_finder.hpp) for the context bias; -1: none
};

// Frames pooled between consecutive `boundaries` (s, increasing; the first
// span starts at boundaries.front()). Frames outside are dropped; a span
// holding no frame centre is merged into the next one.
std::vector<ChromaSpan> poolChroma(std::span<const ChromaFrame> frames, std::span<const double> boundaries);

// Span boundaries from beats: each inter-beat interval cut into `subdivisions`
// equal parts; before the first beat, after the last and over gaps longer than
// maxSpanSeconds, spans of at most maxSpanSeconds. Covers [0, duration].
std::vector<double> spanBoundaries(std::span<const double> beats, double duration, int subdivisions,
                                   double maxSpanSeconds);

// Offline Viterbi over spans.
std::vector<ChordSegment> decodeChordSpans(const ChordModel& model, std::span<const ChromaSpan> spans);

// Posterior probability of every state in every span (forward-backward over
// the same model decodeChordSpans maximises), span-major: value k * n + s for
// span k and state s (n = model.stateCount()). Each span's values sum to 1.
std::vector<double> chordSpanPosteriors(const ChordModel& model, std::span<const ChromaSpan> spans);

// Offline, span by span the reading most likely to be right rather than the
// single most likely sequence (minimum Bayes risk for the majmin comparison
// of chord labels): per span the root and triad (major, minor, diminished,
// augmented, suspended, or N) with the largest summed posterior, within it
// the quality (the triad, a sixth or a seventh chord) with the largest, then
// its likeliest bass. So G, G7 and G/B, three readings of one harmony, pool
// their evidence against a C/G that is likelier than each alone. A segment's
// confidence is the posterior of its root and triad, averaged over its time.
std::vector<ChordSegment> decodeChordSpansPosterior(const ChordModel& model, std::span<const ChromaSpan> spans);

// Causal fixed-lag Viterbi over spans: span i is decided once a span ending
// at or after spans[i].end + lagSeconds has arrived (so a decision comes at
// most lagSeconds after its span ends). Appends (span index, state).
//
// With `posterior`, each span is decided as decodeChordSpansPosterior
// decides it, from its fixed-lag posterior: the forward pass up to the
// newest span and a backward pass over the spans still waiting (fixed-lag
// smoothing), instead of the Viterbi trace-back.
class OnlineSpanDecoder {
public:
    OnlineSpanDecoder(const ChordModel& model, double lagSeconds, bool posterior = false);
    void push(const ChromaSpan& span, std::vector<std::pair<std::size_t, std::size_t>>& decided);
    void finish(std::vector<std::pair<std::size_t, std::size_t>>& decided);

private:
    void decideUpTo(std::size_t last, std::vector<std::pair<std::size_t, std::size_t>>& decided);
    const ChordModel& m_model;
    double m_lag;
    std::size_t m_spans = 0;
    std::size_t m_decided = 0;
    std::vector<double> m_ends;                       // ring: end time of each pending span
    // Viterbi mode: scores, scratch and a ring of back-pointers.
    std::vector<double> m_score, m_next, m_emit;
    std::vector<std::vector<std::uint16_t>> m_back;
    std::vector<std::size_t> m_trace;                 // scratch for trace-back
    // Posterior mode: rings of each pending span's log alpha, evidence and
    // transition (stay, leave), and scratch for the backward pass.
    bool m_posterior = false;
    std::vector<std::vector<double>> m_alpha, m_evidence;
    std::vector<std::pair<double, double>> m_transition;
    std::vector<std::size_t> m_triad;
    std::vector<double> m_beta, m_nextBeta, m_ahead, m_post;
};

std::vector<ChordSegment> decodeChordSpansOnline(const ChordModel& model, std::span<const ChromaSpan> spans,
                                                 double lagSeconds, bool posterior = false);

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

// A harmony holds through a rest: the first `seconds` of every N segment that
// follows a chord become that chord (merged into its segment); a longer
// silence is N from then on. Causal (a span's reading depends only on what
// came before it), so the online decoders use it too. Analysts' chords and
// the painting both carry on through a rest in a phrase; without this every
// staccato gap and breath in MIDI and dry recordings reads as "no chord".
void holdChordsThroughRests(std::vector<ChordSegment>& segments, double seconds);

}  // namespace swarmpaint::music
