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
#include "swarmpaint/music/onset_beats.hpp"

#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace swarmpaint::music {

struct MidiFile;

// Weights of the metrical-level choice (chooseBeatLevel).
struct BeatLevelConfig {
    double priorBpm = 100.0;          // centre of the log-normal prior on beat tempi, BPM
    double priorOctaves = 0.7;        // its width, octaves
    double beatsPerChord = 2.0;       // the harmonic rhythm expected, beats per chord change
    double rhythmOctaves = 1.0;       // how far it may stray, octaves
    double trackerBonus = 0.3;        // log-score for keeping the tracker's own level
    double ternaryPenalty = 0.0;      // log-score against x3 and x1/3 (>= 1000: never)
    // Surface rhythm: a beat holds at least a couple of notes (the tatum,
    // the fastest regular note value, is a subdivision of it), so levels
    // with fewer onsets per beat than this are penalised; more is fine (a
    // prelude in running sixteenths has four to its beat, a minuet two)...
    double onsetsPerBeat = 2.0;
    double onsetOctaves = 0.2;        // ... by a log-normal flank this many octaves wide (0: not used)
    // Harmony in threes: when the times between chord changes are 3 or 9
    // half-beats of the tracked beat clearly more often than other counts
    // off the multiples of three (ternaryGrouping() above this ratio), the
    // beat holds three of the tracked half-beats: the tracker counted a 6/8
    // in quarters or a triplet Andante in twos, and the level is chosen
    // from 2/3 of its tempo. 0 = never.
    double ternaryChangeRatio = 1.5;
    int ternaryMinChanges = 16;       // counted intervals needed before the ratio is trusted
    // Audio: the surface-rhythm flank is left out when the onsets counted in
    // the envelope are less clear than this (countOnsets): a string
    // ensemble's count was a fifth of its notes and put its levels at a
    // quarter of the beat.
    double minOnsetClarity = 0.12;
};

struct AnalysisOptions {
    bool online = false;          // causal chord decoding (for live music)
    double lagSeconds = 0.5;      // the online decoder's decision delay, s
    // Beat-synchronous chord decoding: chroma pooled over parts of beats
    // (see poolChroma); false = frame by frame.
    bool beatSynchronous = true;
    // Beat-synchronous decoding by each span's posterior (offline:
    // decodeChordSpansPosterior; online: the fixed-lag posterior of
    // OnlineSpanDecoder) instead of the Viterbi path. Dev majmin audio
    // offline 0.760 -> 0.762, sevenths 0.679 -> 0.682; online 0.741 ->
    // 0.744, 0.661 -> 0.664; MIDI 0.809 -> 0.810, 0.742 -> 0.744.
    bool posteriorDecoding = true;
    int beatSubdivisions = 2;     // spans per beat
    // s: memory of the causal key estimate that gives the online decoder its
    // key context (the offline decoder uses the local-key HMM).
    double runningKeySeconds = 20.0;
    // Audio: beats from our onset tracker (trackBeatsFromOnsets on the
    // spectral-flux envelope) for the tempo and for the chord spans, instead
    // of aubio's tracker.
    bool onsetBeatsForTempo = true;
    bool onsetBeatsForChords = false;   // measured: aubio's beats place the chord spans slightly better
    // Read the local tonic triad with its fifth in the bass (I 6-4 / i 6-4)
    // going on to V or V7 in root position as the dominant: the cadential
    // 6-4, whose sixth and fourth are appoggiaturas to V's fifth and third
    // (C E G over G, then G B D, in C major is V). Measured on dev: audio
    // majmin +0.007, MIDI +0.019 against no rule; the same rule without the
    // V after it cost audio 0.009 (the bass chroma finds a 6-4 where there
    // is none too often).
    bool cadentialSixFour = true;
    // Read a 7 chord on the lowered sixth degree of the local key (Ab C Eb
    // Gb in C) going on to V or to the cadential 6-4 as the German augmented
    // sixth (Ab C Eb F#: the same sound), whose function is `augmented`
    // (shared/docs/harmony.md row 2). The chord label stays Ab:7. On dev such
    // a chord is an augmented sixth in the labels 88-100 % of its time.
    // Dev functions audio +0.002, MIDI +0.003.
    bool augmentedSixth = true;
    // MIDI (exact notes): the chord model's span evidence exponent
    // (ChordModelConfig::spanEvidenceExponent, 0.7 for audio). The frames of
    // a held chord are exact copies of each other, so a span of n of them
    // tells less beyond its first than n frames of audio, whose noise is
    // partly independent. Dev MIDI majmin 0.804 -> 0.809, sevenths +0.003,
    // functions +0.001 at 0.55 (0.45-0.5 alike); on audio 0.55 costs 0.002.
    double symbolicSpanEvidenceExponent = 0.55;
    // MIDI: the key model's concentration (KeyConfig::concentration, 6 for
    // audio). Chroma from exact notes has no partials or noise, so each
    // block's key evidence is sharper and at the audio weight the local key
    // follows every tonicisation. Dev MIDI functions 0.641 -> 0.650, majmin
    // and key unchanged (2: 0.646, 4: 0.648); on audio 3-4 gain nothing
    // (functions +0.001, majmin -0.002).
    double symbolicKeyConcentration = 3.0;
    // s: a chord carries on through the first this many seconds of a rest
    // (holdChordsThroughRests); 0 = every silence is N. Measured on dev:
    // MIDI majmin +0.019, audio +0.009.
    double restHoldSeconds = 4.0;
    // s: a silence at least this long (a lead-in, a recording's tail) holds
    // no beats and no tempo-curve points, and its time is left out of the
    // surface rhythm's onset count; <= 0: no silence is set apart.
    double beatSilenceSeconds = 4.0;
    // A piece needs this many pitch classes to have a harmony at all, each
    // sounding (at harmonyShare of its frame's strongest treble pitch class)
    // in frames that carry harmonyTimeShare of its energy: a melody counts,
    // over a drone or on a reciting tone too (its other notes sound in 7 %
    // of the time, each), and so does a held triad over a doubled root (its
    // third and fifth at 0.35-0.4 of the root). Fewer (a lone pitch, an
    // octave, an open fifth) give no chord and no key: their partials sound
    // at 0.2 of the strongest in up to 7 % of the time, at 0.25 in 3 %, at
    // 0.3 never. A lone C fits the fifth of F minor as well as the root of
    // C major, and was read as F minor. 0: every piece has a harmony (the
    // streaming analyser, once it has heard one).
    int harmonyPitchClasses = 3;
    double harmonyShare = 0.3;
    double harmonyTimeShare = 0.03;
    // s: nor has a piece shorter than this. A 10 ms tone's spectrum spreads
    // over 100 Hz, several semitones, and an A was read as D major in G minor.
    double harmonyMinSeconds = 0.1;
    BeatLevelConfig beatLevel;
    OnsetBeatConfig onsetBeats;   // our onset beat tracker (audio when onsetBeatsFor*, MIDI performances)
    double maxSpanSeconds = 0.5;  // s: longer inter-beat gaps are cut into spans this long at most
    ChordModelConfig chords;
    KeyConfig keys;
    // Audio: > 0 scales the samples by this instead of their analysisGain
    // (the streaming analyser holds one level across its windows, so that a
    // pause does not raise the room's noise to the music's level).
    double audioGain = 0.0;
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

// What the models read from a signal, before any decision: chroma frames and
// beat times. Split from the analysis so that an evaluation or a benchmark can
// decode the same features under several settings.
struct MusicFeatures {
    double duration = 0.0;                 // s
    std::vector<ChromaFrame> frames;       // every kChromaHop samples at kAnalysisRate
    std::vector<double> beats;             // s: aubio's beats (audio) or onset-tracked beats (MIDI)
    // Audio: spectral flux per hop of aubio's tracker (onsetRate per second,
    // value k at the end of hop k); empty for MIDI.
    std::vector<float> onsetEnvelope;
    double onsetRate = 0.0;                // Hz
    // Note onsets per second (chords count once); 0 = not known, analyseFeatures
    // then counts the peaks of onsetEnvelope (onsetDensity).
    double onsetsPerSecond = 0.0;
    bool symbolic = false;                 // from MIDI: exact notes, exact bass
    // MIDI: the times (s) some note sounds, drums too, merged and in order
    // (the frames' chroma leaves drums out). Empty (audio): the frames'
    // energy tells silence.
    std::vector<std::pair<double, double>> sounding;
};

// Samples between chroma frames at kAnalysisRate (46 ms).
inline constexpr int kChromaHop = 2048;

// Every recording is analysed at one level: its samples are scaled first so
// that a quiet microphone or a soft transfer is read as the same music as a
// loud master. The absolute thresholds downstream (the chroma's silenceRms,
// the chord model's silenceEnergy, aubio's silence gate) hold at that level.
inline constexpr double kAnalysisLevelRms = 0.03;   // linear, full scale = 1 (-30 dBFS): the loud passages' RMS
// A loud-passage level under this (-86 dBFS, just above 16-bit dither) is no
// music to bring up: gainForLevel leaves it as it is. So the largest gain is
// kAnalysisLevelRms / kNoiseFloorRms = 600 (56 dB).
inline constexpr double kNoiseFloorRms = 5e-5;
// Hz: extractAudioFeatures takes out a DC offset with a one-pole high-pass
// here (A0, the lowest note analysed, at 27.5 Hz keeps 98 % of its amplitude).
inline constexpr double kDcCutoffHz = 5.0;
// RMS (full scale = 1) of the loud passages of `samples`: over half-second
// blocks (a last part shorter than half a block joins the one before), the
// RMS about each block's mean (a DC offset is no loudness), and of those the
// 90th percentile (nearest rank). 0 for no samples.
double loudLevel(std::span<const float> samples);
// kAnalysisLevelRms / level, or 1 when the level is under kNoiseFloorRms or
// not finite.
double gainForLevel(double level);
inline double analysisGain(std::span<const float> samples) { return gainForLevel(loudLevel(samples)); }

// Mono samples at kAnalysisRate, scaled by `gain` before analysis (0: by
// analysisGain(samples)).
// `chroma`: the chroma settings (its sampleRate and hop are set here to
// kAnalysisRate and kChromaHop).
MusicFeatures extractAudioFeatures(std::span<const float> samples, const ProgressFn& progress = {},
                                   const ChromaConfig& chroma = {}, double gain = 0.0);
// MIDI: chroma from the notes; beats from the tempo map when the notes sit on
// its grid (a score), else tracked from the note onsets (a performance).
MusicFeatures extractMidiFeatures(const MidiFile& midi);
// True when the onsets fall on a few places of the tempo map's beat (at
// least 60 % of them on its 12 most common ticks within a quarter), i.e. the
// file is quantised to its map: a score, not a performance.
bool tempoMapFitsOnsets(const MidiFile& midi);
// True when, on the tempo map's quarter grid, the onsets (weighted by their
// notes' lengths) recur after a dotted quarter more than after a quarter and
// after a dotted half more than after a half: a compound metre, whose beat
// is the dotted quarter.
bool looksCompound(const MidiFile& midi);
// Quarter notes per beat of a score: from the time signature in force
// longest when the file has one (2 in 2/2, 0.5 in 3/8, 1.5 in 6/8, 0.75 in
// 9/16), else 1.5 when looksCompound and 1 otherwise.
double beatQuarters(const MidiFile& midi);
// Chords, keys, functions and tempo from features (audio or MIDI alike).
Analysis analyseFeatures(const MusicFeatures& features, const AnalysisOptions& options = {});

// Mono samples at kAnalysisRate.
Analysis analyseAudio(std::span<const float> samples, const AnalysisOptions& options = {},
                      const ProgressFn& progress = {});
Analysis analyseMidi(const MidiFile& midi, const AnalysisOptions& options = {});

// The metrical level: aubio's tracker often locks onto 2-4x the beat on slow
// music. Picks the multiple or division of `trackedBpm` (x 1/4, 1/3, 1/2, 1,
// 2, 3) most plausible as the beat, given the median time between chord
// changes (harmony moves once or twice a bar, rarely faster than the beat)
// and the note onsets per second (a beat holds a few notes; 0 = not known).
// With `threeTatums`, trackedBpm is that of a beat of three tatums (2/3 of
// the tracker's tempo, see ternaryChangeRatio), and twice it (a beat of one
// and a half tatums) is no candidate.
double chooseBeatLevel(double trackedBpm, double medianChordSeconds, double onsetsPerSecond = 0.0,
                       const BeatLevelConfig& config = {}, bool threeTatums = false);
// How much the harmony groups the tracked beat's halves in threes. The
// changes of root between consecutive segments (N included; a new bass or
// seventh over the same root is no change) are placed on the tracked
// `beats` (s, increasing) in half-beats, and the times between them rounded
// when within a quarter of a whole number from 2 to 12. Returns (3s and 9s
// + 0.5) / (2s, 4s, 5s, 7s, 8s, 10s and 11s + 0.5), or 0 when 6s and 12s
// (a bar of three tracked beats) outnumber the 3s and 9s; sets `counted`
// (when given) to the 3s, 9s and the others. Duple metres with the tracker
// on the beat change harmony after 2, 4 or 8 half-beats; a 6/8 tracked in
// quarters after 3 or 9 (one tracked in quarters with a chord a bar, 6s,
// cannot be told from a 3/4). Changes before the first beat or after the
// last are not counted.
double ternaryGrouping(const std::vector<AnalysedSegment>& segments, const std::vector<double>& beats, int* counted = nullptr);

// Onsets per second in an onset envelope (`rate` values per second): its
// local maxima (within +-35 ms) over twice the mean of the second around
// them. Measured on the dev renders against their MIDI: the median piece
// gets 0.98 of its true onsets (10-90 %: 0.85-1.32).
double onsetDensity(std::span<const float> envelope, double rate);

// The same count and how clearly the onsets stand out: `clarity` is the
// share of the envelope's local maxima that pass the test. A struck or
// plucked instrument's notes rise far above the floor (dev piano and guitar
// renders: 0.15-0.70); a bowed legato's note changes barely do, and most
// maxima are the floor's wiggles (string renders: 0.05-0.10), so the count
// misses most notes there.
// `strong` counts the onsets that also reach kStrongOnsetShare of the
// envelope's largest value: a steady tone (a test tone, mains hum, a held
// organ chord) starts once and then only ripples, at under 1 % of that
// start, where music's onsets stay within a few times of its loudest.
struct OnsetCount {
    double perSecond = 0.0;
    double clarity = 0.0;     // 0..1
    std::size_t strong = 0;
};
inline constexpr double kStrongOnsetShare = 0.03;
OnsetCount countOnsets(std::span<const float> envelope, double rate);

// The segments as a .lab file (start end label, seconds, Harte labels).
std::string toLab(const Analysis& analysis);

// Whether the analysis heard a key: some segment holds a chord. Silence,
// noise and drums alone have none, and their globalKey (and each segment's
// key) is only the default, C major, which means nothing.
bool hasKey(const Analysis& analysis);
// toString(analysis.globalKey), or "no key" when !hasKey(analysis).
std::string keyName(const Analysis& analysis);
// "72.5 BPM", or "no beat" when no tempo was found (tempoBpm 0).
std::string tempoName(const Analysis& analysis);

}  // namespace swarmpaint::music
