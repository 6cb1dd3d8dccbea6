// swarmpaint analyze: chords, keys, functions and tempo of an audio or MIDI file.
#include "commands.hpp"

#include "swarmpaint/app/music_run.hpp"
#include "swarmpaint/app/progress.hpp"
#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/file.hpp"
#include "swarmpaint/music/analyzer.hpp"
#include "swarmpaint/music/audio.hpp"
#include "swarmpaint/music/audio_stream.hpp"
#include "swarmpaint/music/midi_file.hpp"
#include "swarmpaint/music/streaming_analyzer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

namespace swarmpaint::app {
namespace {

nlohmann::json toJson(const music::Analysis& a) {
    nlohmann::json j;
    // Silence, noise or drums alone: no key (null), not the default C major.
    const bool keyed = music::hasKey(a);
    const auto keyJson = [keyed](const music::Key& k) { return keyed ? nlohmann::json(music::toString(k)) : nlohmann::json(); };
    j["key"] = keyJson(a.globalKey);
    j["tempo_bpm"] = a.tempoBpm;
    j["duration_s"] = a.duration;
    auto curve = nlohmann::json::array();
    for (const auto& [t, bpm] : a.tempoCurve) curve.push_back({t, bpm});
    j["tempo_curve"] = curve;
    j["beats"] = a.beats;
    auto keys = nlohmann::json::array();
    for (const auto& k : a.localKeys) {
        if (keyed) keys.push_back({{"start", k.start}, {"end", k.end}, {"key", music::toString(k.key)}});
    }
    j["local_keys"] = keys;
    auto segs = nlohmann::json::array();
    for (const auto& s : a.segments) {
        segs.push_back({{"start", s.start},
                        {"end", s.end},
                        {"chord", music::toHarte(s.chord)},
                        {"key", keyJson(s.key)},
                        {"function", std::string(music::functionId(s.function))},
                        {"confidence", s.confidence}});
    }
    j["segments"] = segs;
    return j;
}

// Written beside the target (a device or pipe in place, see outputPlace),
// then moved into place by commitText: a run whose second output fails leaves
// neither, not a half-written file or one output of two.
OutputPlace writeTextBeside(const std::string& path, const std::string& text) {
    const OutputPlace place = outputPlace(path);
    std::FILE* out = openOutputFile(place);
    if (!out) {
        const int error = errno;
        discardOutput(place);
        throw InputError(path, "", std::string("cannot write the file: ") + std::strerror(error));
    }
    const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size();
    if (std::fclose(out) != 0 || !written) {
        discardOutput(place);
        throw InputError(path, "", "error while writing (disk full?)");
    }
    return place;
}

void commitText(const OutputPlace& place) {
    if (const int error = commitOutput(place)) {
        throw InputError(place.target, "", std::string("cannot move the file into place: ") + std::strerror(error));
    }
}

// The file through the streaming analyser in 4096-sample blocks, as live
// input would arrive: the decided segments and beats, the last window's key,
// the tempo each update heard and their median.
music::Analysis analyseStreaming(const AnalyzeOptions& o, const music::AnalysisOptions& options) {
    music::AudioFileReader reader(o.path);
    music::StreamingConfig config;
    config.analysis = options;
    if (o.lagSeconds) config.lagSeconds = *o.lagSeconds;
    music::StreamingAnalyzer analyzer(config);
    ProgressBar bar("streaming", 1.0, !o.quiet);
    music::streamFile(reader, analyzer, 4096, [&](double f) { bar.update(f); });
    bar.finish();
    warn(reader.truncationNote());
    music::Analysis a;
    // The decided pieces, a chord that went on over several updates as one segment.
    for (const auto& s : analyzer.decided()) {
        if (!a.segments.empty() && a.segments.back().chord == s.chord && a.segments.back().function == s.function) {
            a.segments.back().end = s.end;
        } else {
            a.segments.push_back(s);
        }
    }
    a.duration = analyzer.state().time;
    if (a.duration <= 0.0) throw InputError(o.path, "", "holds no audio samples");
    a.globalKey = analyzer.state().key;
    // The stream's tempo: the median over beats of the tempi its updates
    // heard (the last window alone may be a closing ritardando).
    a.tempoCurve = analyzer.tempoHistory();
    a.tempoBpm = analyzer.overallTempo();
    a.beats = analyzer.decidedBeats();
    // The local keys: the decided segments' keys, run by run.
    for (const auto& s : a.segments) {
        if (!a.localKeys.empty() && a.localKeys.back().key == s.key) {
            a.localKeys.back().end = s.end;
        } else {
            a.localKeys.push_back({s.start, s.end, s.key});
        }
    }
    return a;
}

}  // namespace

int runAnalyze(const AnalyzeOptions& o) {
    std::vector<NamedPath> outputs;
    if (o.lab) outputs.push_back({"--lab", *o.lab});
    if (o.json) outputs.push_back({"--json", *o.json});
    requireInputFile(o.path);
    checkOutputs({{"the music", o.path}}, outputs);
    music::AnalysisOptions options;
    options.online = o.online;
    if (o.lagSeconds) options.lagSeconds = *o.lagSeconds;

    const auto start = std::chrono::steady_clock::now();
    music::Analysis analysis;
    if (o.stream) {
        if (looksLikeMidi(o.path)) throw InputError(o.path, "", "--stream reads audio; a MIDI file has its notes already");
        analysis = analyseStreaming(o, options);
    } else if (looksLikeMidi(o.path)) {
        analysis = music::analyseMidi(readMidiWithNotes(o.path), options);
    } else {
        ProgressBar bar("analysing", 1.0, !o.quiet);
        std::string truncation;
        const auto samples = music::readAudioFile(o.path, [&](double f) { bar.update(0.3 * f); }, &truncation);
        if (samples.empty()) throw InputError(o.path, "", "holds no audio samples");
        analysis = music::analyseAudio(samples, options, [&](double f) { bar.update(0.3 + 0.7 * f); });
        bar.finish();
        warn(truncation);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::optional<OutputPlace> lab, json;
    if (o.lab) lab = writeTextBeside(*o.lab, music::toLab(analysis));
    try {
        if (o.json) json = writeTextBeside(*o.json, toJson(analysis).dump(1) + "\n");
    } catch (...) {
        if (lab) discardOutput(*lab);
        throw;
    }
    try {
        if (lab) commitText(*lab);
    } catch (...) {
        if (json) discardOutput(*json);
        throw;
    }
    if (json) commitText(*json);
    // With no --lab or --json the chords go to stdout, to be piped or saved,
    // and the summary to stderr, so the two do not mix.
    const bool labToStdout = !o.lab && !o.json;
    const std::size_t segments = analysis.segments.size();
    std::fprintf(labToStdout ? stderr : reportStream(), "%s: %s, %s, %zu chord %s, %.*f s analysed in %.2f s (%.0fx real time)\n",
                 o.path.c_str(), music::keyName(analysis).c_str(), music::tempoName(analysis).c_str(), segments,
                 segments == 1 ? "segment" : "segments", analysis.duration < 1.0 ? 2 : 1, analysis.duration, wall,
                 wall > 0.0 ? analysis.duration / wall : 0.0);
    if (labToStdout) std::fputs(music::toLab(analysis).c_str(), stdout);
    return 0;
}

}  // namespace swarmpaint::app
