#include "swarmpaint/music/analyzer.hpp"

#include "swarmpaint/music/audio.hpp"
#include "swarmpaint/music/beat_tracker.hpp"
#include "swarmpaint/music/chroma.hpp"
#include "swarmpaint/music/midi_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace swarmpaint::music {
namespace {

constexpr int kHop = 2048;   // chroma hop, samples at kAnalysisRate (46 ms)

std::vector<ChordSegment> decode(const ChordModel& model, std::span<const ChromaFrame> frames,
                                 const AnalysisOptions& o) {
    if (!o.online) return decodeChords(model, frames);
    const int lag = static_cast<int>(std::lround(o.lagSeconds * kAnalysisRate / kHop));
    return decodeChordsOnline(model, frames, lag);
}

// Turns decoded chords into segments with their local key and harmonic function.
void attachKeysAndFunctions(Analysis& a, const std::vector<ChordSegment>& chords) {
    for (const auto& c : chords) {
        AnalysedSegment s;
        s.start = c.start;
        s.end = std::min(c.end, std::max(a.duration, c.start));
        if (s.end <= s.start) continue;
        s.chord = c.chord;
        s.key = keyAt(a.localKeys, 0.5 * (s.start + s.end));
        s.function = classify(s.chord, s.key);
        s.confidence = c.confidence;
        a.segments.push_back(s);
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

Analysis analyseFrames(std::span<const ChromaFrame> frames, double duration, const AnalysisOptions& o) {
    Analysis a;
    a.duration = duration;
    ChordModelConfig cc = o.chords;
    cc.frameSeconds = kHop / kAnalysisRate;
    const ChordModel model(cc);
    const auto chords = decode(model, frames, o);
    a.globalKey = estimateGlobalKey(frames, o.keys);
    a.localKeys = estimateLocalKeys(frames, o.keys);
    attachKeysAndFunctions(a, chords);
    return a;
}

}  // namespace

double chooseBeatLevel(double trackedBpm, double medianChordSeconds) {
    if (!(trackedBpm > 0.0)) return 0.0;
    const double factors[] = {0.25, 1.0 / 3.0, 0.5, 1.0, 2.0, 3.0};
    double best = trackedBpm, bestScore = -1e300;
    for (double f : factors) {
        const double bpm = trackedBpm * f;
        if (bpm < 20.0 || bpm > 300.0) continue;
        // Prior on beat tempi: log-normal around 100 BPM, about an octave wide.
        const double octaves = std::log2(bpm / 100.0);
        double score = -0.5 * octaves * octaves / (0.7 * 0.7);
        // Harmonic rhythm: chords usually last one to four beats.
        if (medianChordSeconds > 0.0) {
            const double beatsPerChord = medianChordSeconds * bpm / 60.0;
            const double o2 = std::log2(beatsPerChord / 2.0);
            score += -0.5 * o2 * o2 / (1.0 * 1.0);
        }
        // aubio's own level is right more often than not on fast music.
        if (f == 1.0) score += 0.3;
        if (score > bestScore) {
            bestScore = score;
            best = bpm;
        }
    }
    return best;
}

Analysis analyseAudio(std::span<const float> samples, const AnalysisOptions& options, const ProgressFn& progress) {
    const double duration = static_cast<double>(samples.size()) / kAnalysisRate;
    ChromaConfig cc;
    cc.sampleRate = kAnalysisRate;
    cc.hop = kHop;
    ChromaExtractor chroma(cc);
    BeatTracker beats;
    std::vector<ChromaFrame> frames;
    const std::size_t block = 1u << 16;
    for (std::size_t i = 0; i < samples.size(); i += block) {
        const auto part = samples.subspan(i, std::min(block, samples.size() - i));
        chroma.process(part);
        beats.process(part);
        chroma.takeFrames(frames);
        if (progress) progress(0.9 * static_cast<double>(i + part.size()) / static_cast<double>(samples.size()));
    }
    chroma.finish();
    chroma.takeFrames(frames);

    Analysis a = analyseFrames(frames, duration, options);
    a.beats = beats.beats();
    const TempoEstimate tempo = estimateTempoFromBeats(a.beats, duration);
    a.tempoBpm = chooseBeatLevel(tempo.bpm, medianChordSeconds(a.segments));
    const double scale = tempo.bpm > 0.0 ? a.tempoBpm / tempo.bpm : 1.0;
    for (const auto& [t, bpm] : tempo.curve) a.tempoCurve.emplace_back(t, bpm * scale);
    if (progress) progress(1.0);
    return a;
}

Analysis analyseMidi(const MidiFile& midi, const AnalysisOptions& options) {
    const auto frames = midiChroma(midi, kHop, kAnalysisRate);
    Analysis a = analyseFrames(frames, midi.duration, options);
    // Tempo from the file's own tempo map: the time-weighted median of the
    // quarter-note tempo, then the beat level of the time signature.
    if (!midi.tempos.empty()) {
        std::vector<std::pair<double, double>> spans;   // (bpm, seconds)
        for (std::size_t i = 0; i < midi.tempos.size(); ++i) {
            const double start = midi.tempos[i].time;
            const double end = i + 1 < midi.tempos.size() ? midi.tempos[i + 1].time : midi.duration;
            spans.emplace_back(60e6 / midi.tempos[i].microsecondsPerQuarter, std::max(0.0, end - start));
            a.tempoCurve.emplace_back(start, spans.back().first);
        }
        std::sort(spans.begin(), spans.end());
        double total = 0.0;
        for (const auto& s : spans) total += s.second;
        double acc = 0.0;
        double qpm = spans.front().first;
        for (const auto& s : spans) {
            acc += s.second;
            if (acc >= 0.5 * total) {
                qpm = s.first;
                break;
            }
        }
        a.tempoBpm = qpm;
    } else {
        a.tempoBpm = 120.0;
    }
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

}  // namespace swarmpaint::music
