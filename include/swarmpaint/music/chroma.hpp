#pragma once
// Chroma features for chord recognition: the audio front end and its MIDI twin.
//
// Audio (ChromaExtractor), after Mauch & Dixon 2010, "Approximate note
// transcription for the improved identification of difficult chords" (NNLS
// Chroma), per frame of frameSize samples every hop samples:
//   1. Hann window, real FFT, magnitude spectrum.
//   2. Log-frequency spectrum: binsPerSemitone bins per semitone from minPitch
//      to maxPitch (note p's centre bin is the middle one of its group), by a
//      sparse matrix from the FFT bins built at construction. Each log bin is a
//      raised-cosine (cos^2) kernel binsPerSemitone log bins wide where the FFT
//      is fine enough, and an interpolation between FFT bins (a cos^2 kernel two
//      FFT bins wide) below that (under ~185 Hz at 8192 / 44.1 kHz).
//   3. Tuning: the phase of the spectrum's component with a period of one
//      semitone (binsPerSemitone bins), summed over all frames so far (a running
//      global estimate), says where partials sit between the bins; the log
//      spectrum is shifted (linear interpolation) so that they sit on the centre
//      bins. The kernel width of step 2 makes this phase exact for an isolated
//      sinusoid (the kernel's transform vanishes at all aliases of that period).
//   4. Standardisation (spectral whitening): subtract the running mean over one
//      octave of log bins, divide by the running standard deviation (to the
//      power `whitening`); bins below the mean become 0.
//   5. NNLS approximate transcription: x >= 0 minimising ||D x - y|| where the
//      columns of D are note profiles (partials k = 1..partials at k f0 with
//      amplitude harmonicDecay^(k-1), put through the same window, FFT and
//      log-frequency mapping, unit L2 norm), one note per semitone from minPitch
//      to maxPitch. Solved by coordinate descent on the normal equations with a
//      fixed sweep budget, warm-started from the previous frame.
//   6. Chroma: treble = note activations weighted by a mid-register profile and
//      folded to pitch classes; bass = activations weighted by a low-register
//      profile and by how few notes sound below them (the lowest strong note
//      dominates), each first discounted when its fundamental and octave are
//      missing from the spectrum (a ghost). Each normalised as
//      `normalisation` says.
// Why notes rather than partials: the 3rd harmonic of every note lies a twelfth
// (a fifth) above it, so plain FFT chroma of piano music leans a fifth up.
//
// MIDI (midiChroma): the same frames from note events, so that symbolic input
// and audio feed the same chord recogniser.
//
// Pitch classes: index 0 = C ... 11 = B, as in chord.hpp.

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace swarmpaint::music {

struct MidiFile;

// Equal-tempered frequency of a (fractional) MIDI pitch, A4 = 69 = 440 Hz.
double pitchToHz(double pitch);

enum class ChromaNormalisation {
    None,  // raw weighted activations (scale follows the whitened spectrum)
    Max,   // strongest pitch class = 1: the shape independent of loudness and note count
    L1     // sum over pitch classes = 1: a distribution
};

struct ChromaConfig {
    // Hz. The rate of the samples given to process().
    double sampleRate = 44100;
    // Samples, a power of two >= 256. 8192 at 44.1 kHz = 186 ms. Its FFT bins
    // are 5.4 Hz apart, so tones a semitone apart (2 bins with the Hann
    // window) separate from about F#3 (185 Hz) up; a bass note below that is
    // recognised through its partials 2..4, which lie there. A chord of a fast
    // movement (2-4 changes per second) still fills most of a window. 16384
    // (NNLS Chroma's choice) resolves an octave lower but smears chord changes
    // over 372 ms and costs 2.5x the time; on synthetic piano chords it was
    // slightly worse (treble top-k exact 95-96 % vs 96-98 %, bass 100 % both).
    // 4096 cannot separate semitones below ~F#4.
    int frameSize = 8192;
    // Samples, 1..frameSize. 2048 = 46 ms at 44.1 kHz: ~21.5 frames/s, fine
    // enough for beat tracking to place chord changes on beats.
    int hop = 2048;
    // MIDI pitch (rounded to an integer) of the lowest and highest note of the
    // transcription, and the range of the log-frequency spectrum: A0..C8, the
    // piano's 88 keys.
    double minPitch = 21;
    double maxPitch = 108;
    // Log-frequency bins per semitone, odd and >= 3. Three (as NNLS Chroma):
    // the minimum that shows where between two semitones a partial lies
    // (tuning) and keeps a centre bin per note.
    int binsPerSemitone = 3;
    // Estimate the tuning from the signal (a running global estimate). When
    // false, tuningCents is used as given.
    bool estimateTuning = true;
    // Cents relative to A4 = 440 Hz: the tuning assumed when estimateTuning is
    // false. Unused otherwise.
    double tuningCents = 0;
    // Dimensionless, in (0, 1): partial k of a dictionary note has amplitude
    // harmonicDecay^(k-1). 0.7 (NNLS Chroma's default): close to a piano's
    // 1/k..1/k^1.5 over the first partials that carry most of the energy.
    double harmonicDecay = 0.7;
    // Partials per dictionary note (those above the top of the log spectrum or
    // the Nyquist frequency are left out). 12: beyond that, piano partials are
    // weak and detuned by inharmonicity.
    int partials = 12;
    // Exponent in [0, 1] on the running standard deviation in the
    // standardisation: 1 = full whitening (NNLS Chroma's default), 0 = only
    // subtract the running mean.
    double whitening = 1.0;
    // Semitones: the width of the running mean / standard deviation window.
    // One octave: wider than the peaks of a chord's notes, narrower than the
    // slope of the spectral envelope (timbre) that whitening is to remove.
    double whiteningWindow = 12;
    // Dimensionless: the running standard deviation is floored at this share
    // of the frame's overall standard deviation (across all log bins), so an
    // octave holding only leakage is not blown up to the level of the notes.
    double whiteningFloor = 0.1;
    // Coordinate-descent sweeps per frame at most (the solver stops earlier
    // when a sweep changes no activation by more than 1e-4 of the largest).
    // With the warm start from the previous frame, 30 sweeps converge on a
    // steady chord; a change of chord needs more, and 30 bounds the cost.
    int nnlsSweeps = 30;
    // MIDI pitches: treble chroma takes notes fully from trebleLow to trebleHigh
    // (C3..C6, the register of chords' middle voices), fading to 0 over
    // trebleTaper semitones on either side (raised cosine).
    double trebleLow = 48;
    double trebleHigh = 84;
    double trebleTaper = 12;
    // MIDI pitches: bass chroma takes notes fully from bassLow to bassHigh
    // (E1..C3, where bass notes of piano music lie, Alberti basses included),
    // fading to 0 over bassTaper semitones (so a note is out from bassHigh +
    // bassTaper = C4 up). C3 rather than G2: dev audio majmin +0.004,
    // functions +0.007, key +0.005.
    double bassLow = 28;
    double bassHigh = 48;
    double bassTaper = 12;
    // Dimensionless >= 0: bass chroma weighs a note by
    // exp(-bassLowestEmphasis * (bass-weighted activation below it) / (largest
    // bass-weighted activation)), so the lowest strong note dominates the bass
    // chroma even when a chord tone above it is louder. 0 = no such weighting.
    double bassLowestEmphasis = 1.0;
    // Audio (ChromaExtractor) only, dimensionless in [0, 1] (0 = off): ghost
    // notes out of the bass chroma. NNLS explains a chord's upper notes
    // (C4 G4 C5) as partials 4, 6 and 8 of a note two octaves down (C2),
    // although nothing sounds at that note's fundamental or octave, and the
    // lowest-note weighting then made the ghost the bass (C under E3 G4 C5
    // in a first inversion). In the bass chroma a note's activation is
    // scaled by min(1, m / bassFundamentalShare), m = the larger of the
    // spectrum's magnitudes at its fundamental and at its octave, relative
    // to the frame's largest (unwhitened log spectrum, +-1/3 semitone). The
    // treble is unchanged. On dev score renders the bass pitch class agrees
    // with the labelled chord's bass in 61 % of the frames whose lowest
    // note lies in C3..B3 (33 % without), and audio majmin gains 0.010,
    // functions 0.016 at 0.6 (0.1: +0.003, 0.2: +0.006, 0.35: +0.009,
    // 1.0: +0.009).
    double bassFundamentalShare = 0.6;
    // Audio only, dimensionless in [0, 1] (0 = off): the lowest clear peak
    // of the spectrum in the bass register is the bass. The transcription
    // can hand a bass note's energy to other notes (a louder tenor chord, a
    // ghost below it whose partials it is), so that in the bass chroma the
    // bass of a 6-4 or a soft left hand under a full chord lost to a tenor
    // note. A listener hears the lowest note that stands out: the lowest
    // note of the bass register (bass weight > 0) whose magnitude at its
    // fundamental (unwhitened log spectrum, +-1/3 semitone) is at least
    // bassPeakShare of the frame's largest and no smaller than either
    // semitone neighbour's gets bassPeakBoost times the frame's largest
    // bass-weighted activation added to its own bass-weighted activation,
    // before the lowest-note weighting and the normalisation (a note in the
    // register's taper gets the same boost as one fully in it). An octave
    // error (a weak fundamental under its second partial) keeps the pitch
    // class. Below F#2 the FFT bins are wider than a semitone, and a bass
    // there needs about half the chord's amplitude to pass. On dev score
    // renders the audio bass pitch class agrees with the MIDI bass in 60.6 %
    // of the frames (56.9 % without); audio majmin +0.005, sevenths +0.007,
    // functions +0.007, key -0.004 (one minor movement read in its relative
    // major) at 0.15 and 5. With boost 1, share 0.08 / 0.15 / 0.2 / 0.3 /
    // 0.5: majmin +0.001 / +0.003 / +0.002 / +0.001 / -0.001; at 0.15, boost
    // 0.5 / 2 / 20: +0.002 / +0.004 / +0.005.
    double bassPeakShare = 0.15;
    // Dimensionless in [0, 1000]: see bassPeakShare. From 5 up the lowest
    // peak is the bass chroma's strongest pitch class (the lowest-note
    // emphasis damps the notes above it).
    double bassPeakBoost = 5.0;
    // MIDI (midiChroma) only, s >= 0: in the bass chroma a note sounds on
    // for up to this long after its release, until a note at or below it,
    // or at most a whole tone above it (the bass moving on by step), begins.
    // A staccato bass note still governs the harmony through its rest, and
    // the bass of a broken-chord accompaniment (D3 G3 B3, D3 G3 B3) is its
    // lowest note, D, though G and B are the lowest sounding note once D is
    // released. Dev MIDI majmin +0.010, functions +0.010, key +0.005 at
    // 0.4 s (0.3-0.45 alike; 1.0 nothing; without the step rule the key
    // gained 0.011 but chords 0.003 less). Audio keeps what the spectrum
    // holds (the same hold there cost 0.005 majmin).
    double midiBassHoldSeconds = 0.4;
    ChromaNormalisation normalisation = ChromaNormalisation::Max;
    // RMS amplitude (full scale = 1) between minPitch and maxPitch below which a
    // frame is silent: chroma all 0, the NNLS warm start cleared, the tuning
    // estimate not updated. 1e-5 = -100 dBFS, under 16-bit dither. The
    // analyser feeds samples already scaled to one level (analyzer.hpp,
    // kAnalysisLevelRms): there it is 70 dB under the music's loud passages.
    double silenceRms = 1e-5;
};

struct ChromaFrame {
    double time = 0;                 // s, the centre of the analysis window
    std::array<float, 12> treble{};  // pitch classes C..B, normalised (see ChromaConfig)
    std::array<float, 12> bass{};    // pitch classes C..B, normalised
    // Audio: RMS amplitude (full scale = 1) of the frame between minPitch and
    // maxPitch, Hann weighted (of the scaled samples, in the analyser). MIDI:
    // sum over sounding notes of velocity / 127 times their decay envelope
    // (0..1). 0 = silence.
    float energy = 0;
};

// Streaming chroma from mono audio. Frame i is centred on sample i * hop (the
// signal is zero-padded by frameSize / 2 before its start and after its end);
// finish() emits the frames centred before the end, ceil(samples / hop) in all.
// Frames do not depend on how the signal is cut into blocks.
// After construction nothing allocates, except the internal frame queue when
// more than 512 frames wait in it (without a callback, call takeFrames()).
class ChromaExtractor {
public:
    using FrameCallback = std::function<void(const ChromaFrame&)>;

    // Throws std::invalid_argument for a configuration outside the ranges above.
    explicit ChromaExtractor(const ChromaConfig& config = {});
    ~ChromaExtractor();
    ChromaExtractor(ChromaExtractor&&) noexcept;
    ChromaExtractor& operator=(ChromaExtractor&&) noexcept;
    ChromaExtractor(const ChromaExtractor&) = delete;
    ChromaExtractor& operator=(const ChromaExtractor&) = delete;

    // Mono samples at config.sampleRate, full scale +-1, any block size
    // (also empty). Throws std::logic_error after finish() (until reset()).
    void process(std::span<const float> samples);
    // Pads the end with zeros and emits the remaining frames.
    void finish();
    // Forgets the signal and the tuning estimate, ready for a new one.
    void reset();

    // Frames go to the callback as they are made (when set), else to a queue
    // that takeFrames() appends to `out` and empties; returns how many.
    void setFrameCallback(FrameCallback callback);
    std::size_t takeFrames(std::vector<ChromaFrame>& out);

    // Cents relative to A4 = 440 Hz: the tuning used for the latest frame, in
    // [-50, 50). 0 before any non-silent frame (when estimated).
    double tuningCents() const;
    // NNLS activation of each note minPitch..maxPitch in the latest frame
    // (before chroma weighting; 0 in silence).
    std::span<const float> noteActivations() const;
    const ChromaConfig& config() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

// The register profiles for exact notes (MIDI): the bass register takes
// notes fully up to middle C (C4) and fades out by C5, the lowest note
// outweighs the notes above it more (bassLowestEmphasis 3), and the treble
// takes notes fully from C2 (trebleLow 36). From audio a high bass register
// takes in the chords' partials and the transcription's ghost notes, and a
// low treble the bass's partials; exact notes have neither, and a left hand
// in the tenor register (Alberti figures around C4) is still the bass. Dev
// MIDI, with the bass hold: majmin 0.798 -> 0.802, functions 0.631 ->
// 0.639, key 0.948 -> 0.951 for the bass register (C3 and emphasis 1
// before; full up to F#4 or C5, or emphasis 5: no better), then majmin
// 0.804, functions 0.640 with the treble from C2 (from C1 or G1 the same;
// from C4 0.782).
ChromaConfig symbolicChromaConfig();

// All frames of a whole signal (process + finish).
std::vector<ChromaFrame> computeChroma(std::span<const float> samples, const ChromaConfig& config = {});

// Frames of a MIDI piece at the audio path's times: frame i at i * hop /
// sampleRate s, for i = 0 .. ceil(duration * sampleRate / hop) - 1. Each note
// sounding in [t - hop/2, t + hop/2] adds velocity / 127 times its envelope
// (0.25 + 0.75 exp(-(time since onset) / 1.5 s): a piano's gentle decay, with a
// floor so that held notes stay present), averaged over that window (so a note
// covering half of it counts half), to its pitch's activation. The activations
// then become treble and bass chroma exactly as the audio path's notes do (the
// same register profiles, lowest-note emphasis and normalisation, from
// `profiles`; notes outside minPitch..maxPitch and drums, isPercussion(), are
// ignored). hop in samples.
std::vector<ChromaFrame> midiChroma(const MidiFile& midi, double hop, double sampleRate,
                                    const ChromaConfig& profiles = symbolicChromaConfig());

}  // namespace swarmpaint::music
