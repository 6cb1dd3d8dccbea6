#include "swarmpaint/music/analyzer.hpp"

#include "swarmpaint/music/audio.hpp"
#include "swarmpaint/music/beat_tracker.hpp"
#include "swarmpaint/music/chroma.hpp"
#include "swarmpaint/music/midi_file.hpp"
#include "swarmpaint/music/onset_beats.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

namespace swarmpaint::music {
namespace {

constexpr int kHop = kChromaHop;

// Each span's key for the chord model's context bias. Offline: the local key
// at the span's middle. Online: the running key as known lagSeconds after the
// span's end (what a live decoder has heard when it decides).
void attachSpanKeys(std::vector<ChromaSpan>& spans, const MusicFeatures& f, const std::vector<KeySegment>& localKeys,
                    const AnalysisOptions& o) {
    if (!o.online) {
        for (auto& s : spans) s.key = keyIndex(keyAt(localKeys, 0.5 * (s.start + s.end)));
        return;
    }
    const auto running = estimateRunningKeys(f.frames, o.runningKeySeconds, o.keys);
    std::size_t k = 0;
    for (auto& s : spans) {
        const double known = s.end + o.lagSeconds;
        while (k + 1 < f.frames.size() && f.frames[k + 1].time <= known) ++k;
        s.key = running.empty() ? -1 : running[k];
    }
}

std::vector<ChordSegment> decode(const ChordModel& model, const MusicFeatures& f,
                                 const std::vector<KeySegment>& localKeys, const AnalysisOptions& o) {
    const auto frames = std::span<const ChromaFrame>(f.frames);
    if (o.beatSynchronous) {
        const auto bounds = spanBoundaries(f.beats, f.duration, o.beatSubdivisions, o.maxSpanSeconds);
        auto spans = poolChroma(frames, bounds);
        attachSpanKeys(spans, f, localKeys, o);
        if (o.online) return decodeChordSpansOnline(model, spans, o.lagSeconds, o.posteriorDecoding);
        return o.posteriorDecoding ? decodeChordSpansPosterior(model, spans) : decodeChordSpans(model, spans);
    }
    if (!o.online) return decodeChords(model, frames);
    const int lag = static_cast<int>(std::lround(o.lagSeconds * kAnalysisRate / kHop));
    return decodeChordsOnline(model, frames, lag);
}

// The cadential 6-4: the tonic triad over the dominant in the bass, going on
// to V or V7 over the same bass. Its sixth and fourth are appoggiaturas to
// V's fifth and third, so analysts (and the function table) read it as V.
bool isCadentialSixFour(const Chord& c, const Chord& next, const Key& key) {
    const int dominant = (key.tonic + 7) % 12;
    const ChordQuality tonic = key.minor ? ChordQuality::Min : ChordQuality::Maj;
    const bool sixFour = c.root == key.tonic && c.quality == tonic && c.bassInterval() == 7;
    const bool toDominant = next.root == dominant && next.bassInterval() == 0 &&
                            (next.quality == ChordQuality::Maj || next.quality == ChordQuality::Dom7);
    return sixFour && toDominant;
}

// The German augmented sixth: a 7 chord on the lowered sixth degree (Ab C Eb
// Gb in C, which sounds as Ab C Eb F#) going on to the dominant (V or V7, any
// inversion) or to the cadential 6-4 (the tonic triad over the dominant).
bool isAugmentedSixth(const Chord& c, const Chord& next, const Key& key) {
    if (c.quality != ChordQuality::Dom7 || c.root != (key.tonic + 8) % 12) return false;
    const int dominant = (key.tonic + 7) % 12;
    const ChordQuality tonic = key.minor ? ChordQuality::Min : ChordQuality::Maj;
    const bool toDominant =
        next.root == dominant && (next.quality == ChordQuality::Maj || next.quality == ChordQuality::Dom7);
    const bool toSixFour = next.root == key.tonic && next.quality == tonic && next.bassInterval() == 7;
    return toDominant || toSixFour;
}

// Turns decoded chords into segments with their local key and harmonic
// function. The cadential 6-4 (sixFour) and the augmented sixth are known
// once the chord after them is: offline that is the whole segment; causally
// (lookAhead >= 0) only its last lookAhead seconds, which are decided after
// the next chord has begun.
void attachKeysAndFunctions(Analysis& a, const std::vector<ChordSegment>& chords, bool sixFour, bool augmentedSixth,
                            double lookAhead) {
    auto push = [&a](AnalysedSegment s) {
        s.function = classify(s.chord, s.key);
        a.segments.push_back(s);
    };
    // Keeps the part of s decided before the next chord began as it was.
    auto splitOffUndecided = [&](AnalysedSegment& s) {
        const double from = lookAhead >= 0.0 ? std::max(s.start, s.end - lookAhead) : s.start;
        if (from > s.start) {
            AnalysedSegment before = s;
            before.end = from;
            push(before);
            s.start = from;
        }
    };
    for (std::size_t i = 0; i < chords.size(); ++i) {
        const ChordSegment& c = chords[i];
        AnalysedSegment s;
        s.start = c.start;
        s.end = std::min(c.end, std::max(a.duration, c.start));
        if (s.end <= s.start) continue;
        s.chord = c.chord;
        s.key = keyAt(a.localKeys, 0.5 * (s.start + s.end));
        s.confidence = c.confidence;
        const Chord* next = i + 1 < chords.size() ? &chords[i + 1].chord : nullptr;
        if (sixFour && next && isCadentialSixFour(c.chord, *next, s.key)) {
            splitOffUndecided(s);
            s.chord = makeChord((s.key.tonic + 7) % 12, ChordQuality::Maj);
        } else if (augmentedSixth && next && isAugmentedSixth(c.chord, *next, s.key)) {
            splitOffUndecided(s);
            s.function = HarmonicFunction::Augmented;   // not classify(): the label still reads as a 7 chord
            a.segments.push_back(s);
            continue;
        }
        push(s);
    }
}

double medianChordSeconds(const std::vector<AnalysedSegment>& segments) {
    std::vector<double> d;
    for (const auto& c : segments) {
        if (!c.chord.isNoChord()) d.push_back(c.end - c.start);
    }
    if (d.empty()) return 0.0;
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    return d[d.size() / 2];
}

// Whether the piece has a harmony to read at all (AnalysisOptions::
// harmonyPitchClasses): that many pitch classes each sound, at harmonyShare
// of its frame's strongest in the treble chroma, in frames carrying at
// least harmonyTimeShare of the piece's energy. How often a pitch class
// sounds, not how much of it there is: a drone outweighs every note of the
// melody above it, and a melody may dwell on one tone. Not the bass chroma:
// each frame's is scaled to its strongest note, so where hardly any bass
// sounds its noise counts in full (a lone C4 showed E and G there).
bool hasHarmony(std::span<const ChromaFrame> frames, const AnalysisOptions& o) {
    std::array<double, 12> sounding{};   // energy of the frames each pitch class sounds in
    double energy = 0.0;
    for (const auto& fr : frames) {
        const auto e = static_cast<double>(fr.energy);
        const float top = *std::max_element(fr.treble.begin(), fr.treble.end());
        if (!(e > 0.0) || !(top > 0.0f)) continue;
        energy += e;
        for (std::size_t pc = 0; pc < 12; ++pc) {
            if (static_cast<double>(fr.treble[pc]) >= o.harmonyShare * static_cast<double>(top)) sounding[pc] += e;
        }
    }
    if (!(energy > 0.0)) return false;
    const auto often = std::count_if(sounding.begin(), sounding.end(), [&](double v) { return v >= o.harmonyTimeShare * energy; });
    return often >= o.harmonyPitchClasses;
}

// The options as they apply to these features: exact notes (MIDI) take the
// symbolic span exponent and key concentration.
AnalysisOptions optionsFor(const MusicFeatures& f, const AnalysisOptions& options) {
    AnalysisOptions o = options;
    if (f.symbolic) {
        o.chords.spanEvidenceExponent = options.symbolicSpanEvidenceExponent;
        o.keys.concentration = options.symbolicKeyConcentration;
    }
    return o;
}

Analysis analyseFrames(const MusicFeatures& f, const AnalysisOptions& options) {
    const AnalysisOptions o = optionsFor(f, options);
    const auto frames = std::span<const ChromaFrame>(f.frames);
    Analysis a;
    a.duration = f.duration;
    std::vector<ChordSegment> chords;
    if (o.harmonyPitchClasses > 0 && (a.duration < o.harmonyMinSeconds || !hasHarmony(frames, o))) {
        // No harmony to read: one N over the piece, and no key (none decoded).
        chords.assign(1, ChordSegment{0.0, a.duration, Chord{}, 0.0});
    } else {
        ChordModelConfig cc = o.chords;
        cc.frameSeconds = kHop / kAnalysisRate;
        const ChordModel model(cc);
        a.globalKey = estimateGlobalKey(frames, o.keys);
        a.localKeys = estimateLocalKeys(frames, o.keys);
        // The key finder works in whole blocks; the last one ends with the music.
        while (!a.localKeys.empty() && a.localKeys.back().start >= a.duration) a.localKeys.pop_back();
        if (!a.localKeys.empty()) a.localKeys.back().end = std::min(a.localKeys.back().end, a.duration);
        chords = decode(model, f, a.localKeys, o);
        holdChordsThroughRests(chords, o.restHoldSeconds);
    }
    attachKeysAndFunctions(a, chords, o.cadentialSixFour, o.augmentedSixth, o.online ? o.lagSeconds : -1.0);
    return a;
}

}  // namespace

double chooseBeatLevel(double trackedBpm, double medianChordSeconds, double onsetsPerSecond, const BeatLevelConfig& c,
                       bool threeTatums) {
    if (!(trackedBpm > 0.0)) return 0.0;
    const double factors[] = {0.25, 1.0 / 3.0, 0.5, 1.0, 2.0, 3.0};
    double best = trackedBpm, bestScore = -1e300;
    for (double f : factors) {
        const double bpm = trackedBpm * f;
        if (bpm < 20.0 || bpm > 300.0 || (threeTatums && f == 2.0)) continue;
        const bool ternary = f == 3.0 || f == 1.0 / 3.0;
        if (ternary && c.ternaryPenalty >= 1e3) continue;
        // Prior on beat tempi: log-normal around priorBpm.
        const double octaves = std::log2(bpm / c.priorBpm);
        double score = -0.5 * octaves * octaves / (c.priorOctaves * c.priorOctaves);
        // Harmonic rhythm: chords usually last one to four beats (beatsPerChord).
        if (medianChordSeconds > 0.0) {
            const double beatsPerChord = medianChordSeconds * bpm / 60.0;
            const double o2 = std::log2(beatsPerChord / c.beatsPerChord);
            score += -0.5 * o2 * o2 / (c.rhythmOctaves * c.rhythmOctaves);
        }
        // Surface rhythm: not fewer than a couple of notes to the beat.
        if (onsetsPerSecond > 0.0 && c.onsetOctaves > 0.0) {
            const double o3 = std::min(0.0, std::log2(onsetsPerSecond * 60.0 / bpm / c.onsetsPerBeat));
            score += -0.5 * o3 * o3 / (c.onsetOctaves * c.onsetOctaves);
        }
        // aubio's own level is right more often than not on fast music.
        if (f == 1.0) score += c.trackerBonus;
        if (ternary) score -= c.ternaryPenalty;
        if (score > bestScore) {
            bestScore = score;
            best = bpm;
        }
    }
    return best;
}

double ternaryGrouping(const std::vector<AnalysedSegment>& segments, const std::vector<double>& beats, int* counted) {
    // Position of a time among the tracked beats, in half-beats; -1 outside them.
    auto halfBeats = [&](double t) {
        if (beats.size() < 2 || t < beats.front() || t >= beats.back()) return -1.0;
        const auto k = static_cast<std::size_t>(std::upper_bound(beats.begin(), beats.end(), t) - beats.begin()) - 1;
        return 2.0 * (static_cast<double>(k) + (t - beats[k]) / (beats[k + 1] - beats[k]));
    };
    int threes = 0, others = 0, sixes = 0;
    double last = -1.0;   // half-beat position of the last change, -1: none yet
    int lastRoot = segments.empty() ? -2 : segments.front().chord.root;
    for (std::size_t i = 1; i < segments.size(); ++i) {
        // A new bass or seventh over the same root is the same harmony.
        if (segments[i].chord.root == lastRoot) continue;
        lastRoot = segments[i].chord.root;
        const double at = halfBeats(segments[i].start);
        if (at >= 0.0 && last >= 0.0) {
            const double units = at - last;
            const double whole = std::round(units);
            if (std::abs(units - whole) <= 0.25 && whole >= 2.0 && whole <= 12.0) {
                const int n = static_cast<int>(whole);
                if (n == 3 || n == 9) {
                    ++threes;
                } else if (n == 6 || n == 12) {
                    ++sixes;
                } else {
                    ++others;
                }
            }
        }
        last = at;
    }
    if (counted) *counted = threes + others;
    // Changes every bar of three tracked beats (6 half-beats) outnumbering
    // the 3s: the tracker is on the beat of a triple metre, not on two thirds of it.
    if (sixes > threes) return 0.0;
    return (threes + 0.5) / (others + 0.5);
}

OnsetCount countOnsets(std::span<const float> envelope, double rate) {
    const std::size_t n = envelope.size();
    if (n < 8 || !(rate > 0.0)) return {};
    std::vector<double> prefix(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + static_cast<double>(envelope[i]);
    const auto half = static_cast<std::size_t>(std::max(1.0, rate));    // 1 s each side
    const auto near = static_cast<std::size_t>(std::max(1.0, std::round(0.035 * rate)));
    std::size_t peaks = 0, maxima = 0, strong = 0;
    const float top = *std::max_element(envelope.begin(), envelope.end());
    const auto strongFloor = static_cast<float>(kStrongOnsetShare) * top;
    for (std::size_t i = near; i + near < n; ++i) {
        const float v = envelope[i];
        if (!(v > 0.0f)) continue;
        bool peak = true;
        for (std::size_t j = i - near; j <= i + near && peak; ++j) peak = j == i || envelope[j] <= v;
        if (!peak) continue;
        ++maxima;
        const std::size_t lo = i > half ? i - half : 0, hi = std::min(n, i + half + 1);
        const double mean = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
        if (static_cast<double>(v) > 2.0 * mean) {
            ++peaks;
            if (v >= strongFloor) ++strong;
        }
    }
    OnsetCount out;
    out.perSecond = static_cast<double>(peaks) * rate / static_cast<double>(n);
    out.clarity = maxima > 0 ? static_cast<double>(peaks) / static_cast<double>(maxima) : 0.0;
    out.strong = strong;
    return out;
}

double onsetDensity(std::span<const float> envelope, double rate) { return countOnsets(envelope, rate).perSecond; }

double loudLevel(std::span<const float> samples) {
    const auto block = static_cast<std::size_t>(kAnalysisRate / 2.0);
    std::vector<double> rms;
    for (std::size_t i = 0; i < samples.size();) {
        std::size_t n = std::min(block, samples.size() - i);
        if (samples.size() - i - n < block / 2) n = samples.size() - i;   // a short last part joins this block
        const auto part = samples.subspan(i, n);
        i += n;
        double mean = 0.0;
        for (float v : part) mean += static_cast<double>(v);
        mean /= static_cast<double>(n);
        double squares = 0.0;
        for (float v : part) squares += (static_cast<double>(v) - mean) * (static_cast<double>(v) - mean);
        const double r = std::sqrt(squares / static_cast<double>(n));
        rms.push_back(std::isfinite(r) ? r : 0.0);   // NaN or Inf samples are no level
    }
    if (rms.empty()) return 0.0;
    // Nearest rank: the smallest value with at least 90 % of the blocks at or under it.
    const auto rank = static_cast<std::size_t>(std::ceil(0.9 * static_cast<double>(rms.size()))) - 1;
    const auto at = rms.begin() + static_cast<std::ptrdiff_t>(rank);
    std::nth_element(rms.begin(), at, rms.end());
    return *at;
}

double gainForLevel(double level) {
    if (!std::isfinite(level) || !(level >= kNoiseFloorRms)) return 1.0;
    return kAnalysisLevelRms / level;
}

MusicFeatures extractAudioFeatures(std::span<const float> samples, const ProgressFn& progress,
                                   const ChromaConfig& chromaConfig, double requestedGain) {
    MusicFeatures f;
    f.duration = static_cast<double>(samples.size()) / kAnalysisRate;
    ChromaConfig cc = chromaConfig;
    cc.sampleRate = kAnalysisRate;
    cc.hop = kHop;
    ChromaExtractor chroma(cc);
    BeatTracker beats;
    f.frames.reserve(samples.size() / kHop + 2);
    const double gain = requestedGain > 0.0 ? requestedGain : analysisGain(samples);
    // A DC offset is no music, but a window's edges turn it into energy at
    // the lowest notes (a constant 0.5 was read as Bb diminished). A one-pole
    // high-pass at kDcCutoffHz takes it out; it starts from the first sample,
    // so an offset present from the start leaves no step.
    const double pole = std::exp(-2.0 * std::numbers::pi * kDcCutoffHz / kAnalysisRate);
    double lastIn = !samples.empty() && std::isfinite(samples[0]) ? static_cast<double>(samples[0]) : 0.0;
    double lastOut = 0.0;
    const std::size_t block = 1u << 16;
    std::vector<float> scaled(std::min(block, samples.size()));
    for (std::size_t i = 0; i < samples.size(); i += block) {
        const auto in = samples.subspan(i, std::min(block, samples.size() - i));
        const std::span<float> part(scaled.data(), in.size());
        for (std::size_t j = 0; j < in.size(); ++j) {
            const double x = std::isfinite(in[j]) ? static_cast<double>(in[j]) : 0.0;
            lastOut = x - lastIn + pole * lastOut;
            lastIn = x;
            part[j] = static_cast<float>(gain * lastOut);
        }
        chroma.process(part);
        beats.process(part);
        chroma.takeFrames(f.frames);
        if (progress) progress(0.9 * static_cast<double>(i + part.size()) / static_cast<double>(samples.size()));
    }
    chroma.finish();
    chroma.takeFrames(f.frames);
    f.beats = beats.beats();
    f.onsetEnvelope = beats.onsetEnvelope();
    f.onsetRate = beats.rate() / beats.hop();
    return f;
}

namespace {

// Seconds of score time -> quarter notes through the tempo map.
double quartersAt(const MidiFile& midi, double t) {
    double q = 0.0, at = 0.0, usPerQuarter = 500000.0;
    for (const auto& tc : midi.tempos) {
        if (tc.time > t) break;
        q += (tc.time - at) * 1e6 / usPerQuarter;
        at = tc.time;
        usPerQuarter = tc.microsecondsPerQuarter;
    }
    return q + (t - at) * 1e6 / usPerQuarter;
}

// A file timed in quarter notes has a beat grid, its tempo map's, which is
// Standard MIDI's 120 BPM where it sets no tempo at all; one timed by SMPTE
// frames has none unless it sets tempi (a clock, not a metre).
bool hasBeatGrid(const MidiFile& midi) { return !midi.tempos.empty() || !(midi.ticksPerSecond > 0.0); }

}  // namespace

// The onset strength recurring after dotted quarters (and dotted halves) at
// least this much more than after quarters (and halves) marks a compound
// metre (6/8, 9/8, 12/8). Measured on the dev score MIDIs: compound and 3/8
// 1.13-3.4, the simple metres 0.46-0.87.
constexpr double kCompoundRatio = 1.0;

bool tempoMapFitsOnsets(const MidiFile& midi) {
    if (midi.notes.size() < 16) return true;
    // A quantised (score) file puts its onsets on a few places of the beat:
    // the sixteenths, triplets, 32nds, grace-note offsets of its notation. A
    // performance recorded against a nominal tempo spreads them over every
    // tick. Measured on the dev MIDIs: the 12 most common places hold >= 90 %
    // of every score's onsets, <= 30 % of every performance's.
    const long tpq = std::max(1, midi.ticksPerQuarter);
    std::vector<long> places;
    places.reserve(midi.notes.size());
    for (const auto& n : midi.notes) {
        const long tick = std::lround(quartersAt(midi, n.start) * static_cast<double>(tpq));
        places.push_back(((tick % tpq) + tpq) % tpq);
    }
    std::sort(places.begin(), places.end());
    std::vector<std::size_t> counts;
    for (std::size_t i = 0; i < places.size();) {
        std::size_t j = i;
        while (j < places.size() && places[j] == places[i]) ++j;
        counts.push_back(j - i);
        i = j;
    }
    std::sort(counts.begin(), counts.end(), std::greater<>());
    std::size_t top = 0;
    for (std::size_t k = 0; k < counts.size() && k < 12; ++k) top += counts[k];
    return static_cast<double>(top) >= 0.6 * static_cast<double>(midi.notes.size());
}

bool looksCompound(const MidiFile& midi) {
    // Onset strength on a grid of 1/24 quarters (sixteenths and triplets are
    // whole): each note adds its length in quarters (at most 4), so the long
    // notes and full chords that mark the beat and the bar count most.
    std::vector<double> weight;
    std::size_t onsets = 0;
    for (const auto& n : midi.notes) {
        const double q = quartersAt(midi, n.start);
        const long k = std::lround(q * 24.0);
        if (k < 0) continue;
        if (static_cast<std::size_t>(k) >= weight.size()) weight.resize(static_cast<std::size_t>(k) + 1, 0.0);
        if (weight[static_cast<std::size_t>(k)] == 0.0) ++onsets;
        weight[static_cast<std::size_t>(k)] += std::clamp(quartersAt(midi, n.end) - q, 1.0 / 24.0, 4.0);
    }
    if (onsets < 16) return false;
    auto correlation = [&](std::size_t lag) {
        double sum = 0.0;
        for (std::size_t i = 0; i + lag < weight.size(); ++i) sum += weight[i] * weight[i + lag];
        return sum;
    };
    // Compound when the strength recurs more after a dotted quarter than
    // after a quarter (the beat) and more after a dotted half than after a
    // half (the bar of 6/8 against 2/4): 3/4 recurs after a dotted half
    // only, a 2/4 full of triplets after a dotted quarter only.
    const double beat = correlation(36) / std::max(correlation(24), 1e-12);
    const double bar = correlation(72) / std::max(correlation(48), 1e-12);
    return std::min(beat, bar) > kCompoundRatio;
}

double beatQuarters(const MidiFile& midi) {
    if (midi.timeSignatures.empty()) return looksCompound(midi) ? 1.5 : 1.0;
    // The time signature in force longest names the beat: the note value of
    // its denominator (the half in 2/2, the eighth in 3/8), three of them in
    // a compound metre (6/8, 9/8, 12/8, 6/4, 9/16 ...).
    const TimeSignatureEvent* longest = nullptr;
    double longestSeconds = -1.0;
    for (std::size_t i = 0; i < midi.timeSignatures.size(); ++i) {
        const double end = i + 1 < midi.timeSignatures.size() ? midi.timeSignatures[i + 1].time : midi.duration;
        const double seconds = end - midi.timeSignatures[i].time;
        if (seconds > longestSeconds) {
            longestSeconds = seconds;
            longest = &midi.timeSignatures[i];
        }
    }
    const double unit = 4.0 / static_cast<double>(std::max(1, longest->denominator));   // quarters
    const bool compound = longest->numerator > 3 && longest->numerator % 3 == 0 && longest->denominator >= 4;
    return compound ? 3.0 * unit : unit;
}

MusicFeatures extractMidiFeatures(const MidiFile& midi) {
    MusicFeatures f;
    f.duration = midi.duration;
    f.frames = midiChroma(midi, kHop, kAnalysisRate);
    f.symbolic = true;
    {
        // A struck drum sounds for a moment even when its note-off is at once.
        constexpr double kShortestSound = 0.1;   // s
        std::vector<std::pair<double, double>> notes;
        notes.reserve(midi.notes.size());
        for (const MidiNote& n : midi.notes) notes.emplace_back(n.start, std::max(n.end, n.start + kShortestSound));
        std::sort(notes.begin(), notes.end());
        for (const auto& n : notes) {
            if (!f.sounding.empty() && n.first <= f.sounding.back().second) {
                f.sounding.back().second = std::max(f.sounding.back().second, n.second);
            } else {
                f.sounding.push_back(n);
            }
        }
    }
    if (tempoMapFitsOnsets(midi) && hasBeatGrid(midi)) {
        // The file's own beat grid: quarter notes through the tempo map.
        const double total = quartersAt(midi, midi.duration);
        std::size_t k = 0;
        double t = 0.0, at = 0.0, q0 = 0.0, us = 500000.0;
        for (double q = 0.0; q <= total; q += 1.0) {
            while (k < midi.tempos.size() && quartersAt(midi, midi.tempos[k].time) <= q + 1e-9) {
                q0 = quartersAt(midi, midi.tempos[k].time);
                at = midi.tempos[k].time;
                us = midi.tempos[k].microsecondsPerQuarter;
                ++k;
            }
            t = at + (q - q0) * us * 1e-6;
            f.beats.push_back(t);
        }
    } else {
        std::vector<std::pair<double, double>> onsets;
        onsets.reserve(midi.notes.size());
        for (const auto& n : midi.notes) onsets.emplace_back(n.start, n.velocity / 127.0);
        f.beats = trackBeatsFromOnsets(onsets, midi.duration).beats;
        // Onsets per second, the notes of a chord (within 40 ms) as one.
        std::size_t count = 0;
        double last = -1.0;
        for (const auto& n : midi.notes) {
            if (last < 0.0 || n.start - last > 0.04) {
                ++count;
                last = n.start;
            }
        }
        if (midi.duration > 0.0) f.onsetsPerSecond = static_cast<double>(count) / midi.duration;
    }
    return f;
}

namespace {

// The onset envelope's largest value within 30 ms of time t (value k belongs
// to the window ending at (k + 1) / rate s); 0 outside it.
double onsetStrengthAt(std::span<const float> envelope, double rate, double t) {
    const double centre = t * rate - 1.0;
    const auto reach = std::max(1.0, 0.03 * rate);
    const auto lo = static_cast<long>(std::floor(centre - reach)), hi = static_cast<long>(std::ceil(centre + reach));
    double best = 0.0;
    for (long k = std::max(0L, lo); k <= hi && k < static_cast<long>(envelope.size()); ++k)
        best = std::max(best, static_cast<double>(envelope[static_cast<std::size_t>(k)]));
    return best;
}

// Beats at another metrical level of the same pulse. ratio = the level's
// tempo / the beats' tempo: 2 or 3 put beats between the given ones, 1/2,
// 1/3 or 1/4 keep every second, third or fourth, 2/3 one in one and a half
// (between two given beats). Of the phases that keep given beats (or half-way
// points for 2/3), the one whose beats fall on the strongest onsets of
// `envelope` (rate values per second; empty: the first beat's phase).
std::vector<double> beatsAtLevel(const std::vector<double>& beats, double ratio, std::span<const float> envelope, double rate) {
    if (beats.size() < 2 || !(ratio > 0.0) || std::abs(ratio - 1.0) < 1e-6) return beats;
    const double step = 1.0 / ratio;   // given beats per beat of the level
    const double last = static_cast<double>(beats.size() - 1);
    auto timeAt = [&](double x) {
        const auto i = std::min(static_cast<std::size_t>(x), beats.size() - 2);
        const double f = x - static_cast<double>(i);
        return beats[i] + f * (beats[i + 1] - beats[i]);
    };
    auto place = [&](double phase) {
        std::vector<double> out;
        for (long n = 0;; ++n) {
            const double x = phase + static_cast<double>(n) * step;
            if (x > last + 1e-9) break;
            out.push_back(timeAt(std::min(x, last)));
        }
        return out;
    };
    const bool whole = std::abs(step - std::round(step)) < 0.01;
    const double increment = whole ? 1.0 : 0.5;
    std::vector<double> best = place(0.0);
    if (step <= 1.0 || envelope.empty() || !(rate > 0.0)) return best;
    double bestScore = -1.0;
    for (double phase = 0.0; phase < step - 1e-9; phase += increment) {
        std::vector<double> candidate = place(phase);
        if (candidate.empty()) continue;
        double sum = 0.0;
        for (double t : candidate) sum += onsetStrengthAt(envelope, rate, t);
        const double score = sum / static_cast<double>(candidate.size());
        if (score > bestScore) {
            bestScore = score;
            best = std::move(candidate);
        }
    }
    return best;
}

// A silence before the music starts or after it stops (in a stream: so far)
// is no rest within it from this long on: no beat goes on through it.
constexpr double kEdgeSilenceSeconds = 1.0;   // s

// Stretches [start, end) s in which every chroma frame is under `energy` for
// at least minSeconds (edgeSeconds at the start and the end): the music is
// silent there (a long lead-in, the end of a recording, a pause a live
// stream is in), not resting.
std::vector<std::pair<double, double>> silentStretches(const std::vector<ChromaFrame>& frames, double energy, double minSeconds,
                                                       double edgeSeconds) {
    std::vector<std::pair<double, double>> out;
    std::size_t i = 0;
    while (i < frames.size()) {
        if (static_cast<double>(frames[i].energy) >= energy) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < frames.size() && static_cast<double>(frames[j].energy) < energy) ++j;
        const double hop = frames.size() > 1 ? frames[1].time - frames[0].time : 0.0;
        const double start = i == 0 ? 0.0 : frames[i].time - 0.5 * hop;
        const double end = j < frames.size() ? frames[j].time - 0.5 * hop : frames.back().time + 0.5 * hop;
        const bool edge = i == 0 || j == frames.size();
        if (end - start >= (edge ? edgeSeconds : minSeconds)) out.emplace_back(start, end);
        i = j;
    }
    return out;
}

// True when time t lies in one of the stretches.
bool within(const std::vector<std::pair<double, double>>& stretches, double t) {
    return std::any_of(stretches.begin(), stretches.end(), [t](const auto& s) { return t >= s.first && t < s.second; });
}

// The silences of f of at least AnalysisOptions::beatSilenceSeconds, and
// those from kEdgeSilenceSeconds before the music and after it: for MIDI
// the gaps between its sounding notes (drums too), for audio the stretches
// of quiet frames.
std::vector<std::pair<double, double>> silences(const MusicFeatures& f, const AnalysisOptions& o) {
    const double shortest = o.beatSilenceSeconds;
    if (!(shortest > 0.0)) return {};
    const double edge = std::min(shortest, kEdgeSilenceSeconds);
    if (!f.symbolic || f.sounding.empty()) return silentStretches(f.frames, o.chords.silenceEnergy, shortest, edge);
    std::vector<std::pair<double, double>> out;
    double from = 0.0;
    bool first = true;   // the gap before the first note is an edge
    for (const auto& [start, end] : f.sounding) {
        if (start - from >= (first ? edge : shortest)) out.emplace_back(from, start);
        from = std::max(from, end);
        first = false;
    }
    if (f.duration - from >= edge) out.emplace_back(from, f.duration);
    return out;
}

// The beats at the level chosen (beatsAtLevel), none in the `quiet`
// stretches or past the end.
std::vector<double> placeBeats(const std::vector<double>& beats, double ratio, const MusicFeatures& f,
                               const std::vector<std::pair<double, double>>& quiet) {
    std::vector<double> out;
    for (double t : beatsAtLevel(beats, ratio, f.onsetEnvelope, f.onsetRate)) {
        if (!within(quiet, t) && (!(f.duration > 0.0) || t <= f.duration)) out.push_back(t);
    }
    return out;
}

std::vector<double> onsetTrackedBeats(const MusicFeatures& f, const OnsetBeatConfig& config) {
    std::vector<std::pair<double, double>> onsets;
    onsets.reserve(f.onsetEnvelope.size());
    for (std::size_t k = 0; k < f.onsetEnvelope.size(); ++k) {
        const double v = f.onsetEnvelope[k];
        if (v > 0.0) onsets.emplace_back(static_cast<double>(k + 1) / f.onsetRate, v);
    }
    return trackBeatsFromOnsets(onsets, f.duration, config).beats;
}

}  // namespace

Analysis analyseFeatures(const MusicFeatures& features, const AnalysisOptions& options) {
    const bool haveEnvelope = !features.onsetEnvelope.empty() && features.onsetRate > 0.0;
    std::vector<double> tracked;
    if (haveEnvelope && (options.onsetBeatsForTempo || options.onsetBeatsForChords)) tracked = onsetTrackedBeats(features, options.onsetBeats);
    MusicFeatures spanSource;   // the features with the beats the chord spans follow
    const MusicFeatures* chordFeatures = &features;
    if (haveEnvelope && options.onsetBeatsForChords) {
        spanSource.duration = features.duration;
        spanSource.symbolic = features.symbolic;
        spanSource.frames = features.frames;
        spanSource.beats = tracked;
        chordFeatures = &spanSource;
    }
    Analysis a = analyseFrames(*chordFeatures, options);
    a.beats = haveEnvelope && options.onsetBeatsForTempo ? tracked : features.beats;
    const TempoEstimate tempo = estimateTempoFromBeats(a.beats, features.duration);
    const BeatLevelConfig& level = options.beatLevel;
    const OnsetCount count = haveEnvelope ? countOnsets(features.onsetEnvelope, features.onsetRate) : OnsetCount{};
    // A steady tone has no beat, however regular the ripples the tracker
    // finds in it (a square wave was read at 46 BPM, mains hum too).
    constexpr std::size_t kMinStrongOnsets = 4;
    if (haveEnvelope && count.strong < kMinStrongOnsets) {
        a.beats.clear();
        a.tempoBpm = 0.0;
        return a;
    }
    double density = features.onsetsPerSecond;   // exact for MIDI
    if (!(density > 0.0) && haveEnvelope) {
        // Counted in the envelope only where onsets stand out of it (not a
        // bowed legato's): 0, not known, leaves the surface rhythm out.
        density = count.clarity >= level.minOnsetClarity ? count.perSecond : 0.0;
    }
    // Onsets per second of music: a long silence (a lead-in, a recording's
    // tail) is not a slow surface rhythm. The short edge silences stay in
    // the count's time (leaving them out moved a slow movement's level).
    const auto quiet = silences(features, options);
    double silent = 0.0;
    for (const auto& [from, to] : quiet) {
        if (to - from >= options.beatSilenceSeconds) silent += to - from;
    }
    if (features.duration > silent) density *= features.duration / (features.duration - silent);
    double trackedBpm = tempo.bpm;
    bool threeTatums = false;
    if (level.ternaryChangeRatio > 0.0) {
        int counted = 0;
        const double ratio = ternaryGrouping(a.segments, a.beats, &counted);
        threeTatums = counted >= level.ternaryMinChanges && ratio > level.ternaryChangeRatio;
        if (threeTatums) trackedBpm *= 2.0 / 3.0;
    }
    a.tempoBpm = chooseBeatLevel(trackedBpm, medianChordSeconds(a.segments), density, level, threeTatums);
    const double scale = tempo.bpm > 0.0 ? a.tempoBpm / tempo.bpm : 1.0;
    // The curve and the beats at that level, and nothing in silences.
    for (const auto& [t, bpm] : tempo.curve) {
        if (!within(quiet, t)) a.tempoCurve.emplace_back(t, bpm * scale);
    }
    a.beats = placeBeats(a.beats, scale, features, quiet);
    return a;
}

Analysis analyseAudio(std::span<const float> samples, const AnalysisOptions& options, const ProgressFn& progress) {
    const MusicFeatures f = extractAudioFeatures(samples, progress, {}, options.audioGain);
    Analysis a = analyseFeatures(f, options);
    if (progress) progress(1.0);
    return a;
}

Analysis analyseMidi(const MidiFile& midi, const AnalysisOptions& options) {
    const MusicFeatures f = extractMidiFeatures(midi);
    // A performance: beats tracked from the onsets, tempo as for audio.
    if (!hasBeatGrid(midi) || !tempoMapFitsOnsets(midi)) return analyseFeatures(f, options);
    Analysis a = analyseFrames(f, options);
    a.beats = f.beats;
    // Tempo from the file's own tempo map: the time-weighted median of the
    // quarter-note tempo, or of the dotted quarter in a compound metre.
    {
        // The map in force: Standard MIDI's 120 BPM until the first tempo
        // event, then only the changes made while the music plays (a change
        // after the last note lasts no time).
        std::vector<std::pair<double, double>> changes;   // (time s, quarter notes per minute)
        for (const auto& t : midi.tempos) {
            const double time = std::max(0.0, t.time);
            const double qpm = 60e6 / t.microsecondsPerQuarter;
            if (changes.empty() && time > 0.0) changes.emplace_back(0.0, 60e6 / kMidiDefaultMicrosecondsPerQuarter);
            if (time > 0.0 && time >= midi.duration) break;
            if (!changes.empty() && changes.back().first == time) {
                changes.back().second = qpm;
            } else {
                changes.emplace_back(time, qpm);
            }
        }
        if (changes.empty()) changes.emplace_back(0.0, 60e6 / kMidiDefaultMicrosecondsPerQuarter);   // no tempo event at all
        std::vector<std::pair<double, double>> spans;   // (qpm, seconds)
        for (std::size_t i = 0; i < changes.size(); ++i) {
            const double end = i + 1 < changes.size() ? changes[i + 1].first : std::max(midi.duration, changes[i].first);
            spans.emplace_back(changes[i].second, end - changes[i].first);
            a.tempoCurve.emplace_back(changes[i].first, changes[i].second / beatQuarters(midi));
        }
        const double qpm = weightedMedian(spans);
        // A map whose changes all last no time: the lowest tempo it names.
        a.tempoBpm = (qpm > 0.0 ? qpm : std::min_element(spans.begin(), spans.end())->first) / beatQuarters(midi);
    }
    // The map's quarters, as beats of the metre (dotted quarters in 6/8,
    // from the first bar line).
    a.beats = placeBeats(f.beats, 1.0 / beatQuarters(midi), f, silences(f, options));
    return a;
}

std::string toLab(const Analysis& analysis) {
    std::string out;
    char buf[128];
    for (const auto& s : analysis.segments) {
        std::snprintf(buf, sizeof buf, "%.6f\t%.6f\t", s.start, s.end);
        out += buf;
        out += toHarte(s.chord);
        out += '\n';
    }
    return out;
}

bool hasKey(const Analysis& analysis) {
    return std::any_of(analysis.segments.begin(), analysis.segments.end(),
                       [](const AnalysedSegment& s) { return s.chord.quality != ChordQuality::None; });
}

std::string keyName(const Analysis& analysis) { return hasKey(analysis) ? toString(analysis.globalKey) : "no key"; }

std::string tempoName(const Analysis& analysis) {
    if (!(analysis.tempoBpm > 0.0)) return "no beat";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f BPM", analysis.tempoBpm);
    return text;
}

}  // namespace swarmpaint::music
