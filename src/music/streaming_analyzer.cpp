#include "swarmpaint/music/streaming_analyzer.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/music/audio.hpp"
#include "swarmpaint/music/beat_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace swarmpaint::music {
namespace {

std::size_t samplesOf(double seconds) { return static_cast<std::size_t>(std::llround(seconds * kAnalysisRate)); }

// How fast the held level of the loud passages follows a stream that got
// quieter (a soft movement after a loud one): 6 dB a minute, so a pause of
// a minute raises its noise by 6 dB at most.
constexpr double kLevelFallDbPerMinute = 6.0;

}  // namespace

double medianTempoOverBeats(const std::vector<std::pair<double, double>>& history) {
    std::vector<std::pair<double, double>> weighted;   // (BPM, beats: BPM)
    for (const auto& point : history) weighted.emplace_back(point.second, point.second);
    return weightedMedian(std::move(weighted));
}

StreamingAnalyzer::StreamingAnalyzer(StreamingConfig config) : m_config(std::move(config)) {
    const auto& c = m_config;
    if (!(c.windowSeconds > 0.0) || !(c.updateSeconds > 0.0) || c.updateSeconds > c.windowSeconds || !(c.lagSeconds >= 0.0)) {
        throw InputError("", "streaming analyser", "needs window > 0, 0 < update <= window and lag >= 0 (seconds)");
    }
    m_config.analysis.online = true;
    m_config.analysis.lagSeconds = std::min(m_config.analysis.lagSeconds, c.lagSeconds);
    m_window.reserve(samplesOf(c.windowSeconds) + samplesOf(c.updateSeconds));
    m_nextUpdate = samplesOf(c.updateSeconds);
}

void StreamingAnalyzer::process(const AudioBlock& block) {
    std::span<const float> rest = block.samples;
    while (!rest.empty()) {
        // Up to the next update, so updates do not depend on block sizes.
        const std::size_t take = std::min(rest.size(), m_nextUpdate - m_received);
        m_window.insert(m_window.end(), rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(take));
        m_received += take;
        rest = rest.subspan(take);
        if (m_received == m_nextUpdate) {
            // Trim to the window only now: between updates it may hold up to
            // one update more (reserved), so blocks never move the samples.
            trimWindow();
            update(false);
            m_nextUpdate += samplesOf(m_config.updateSeconds);
        }
    }
    m_state.time = static_cast<double>(m_received) / kAnalysisRate;
}

void StreamingAnalyzer::trimWindow() {
    const std::size_t windowSamples = samplesOf(m_config.windowSeconds);
    if (m_window.size() <= windowSamples) return;
    const std::size_t drop = m_window.size() - windowSamples;
    m_window.erase(m_window.begin(), m_window.begin() + static_cast<std::ptrdiff_t>(drop));
    m_windowStart += drop;
}

void StreamingAnalyzer::finish() {
    if (m_received == 0) return;
    trimWindow();
    update(true);
}

void StreamingAnalyzer::decide(AnalysedSegment s) {
    s.start = std::max(s.start, m_decidedUntil);
    if (s.end <= s.start + 1e-9) return;
    m_decided.push_back(s);
    m_decidedUntil = s.end;
    m_state.chord = s;
}

void StreamingAnalyzer::update(bool final) {
    if (m_window.empty()) return;
    const double offset = static_cast<double>(m_windowStart) / kAnalysisRate;
    const double now = static_cast<double>(m_received) / kAnalysisRate;
    const double fall = std::pow(10.0, -kLevelFallDbPerMinute / 20.0 * m_config.updateSeconds / 60.0);
    m_loudLevel = std::max(loudLevel(m_window), m_loudLevel * fall);
    AnalysisOptions options = m_config.analysis;
    options.audioGain = gainForLevel(m_loudLevel);
    const Analysis a = analyseAudio(m_window, options);
    ++m_state.updates;
    if (hasKey(a)) {
        m_state.key = a.globalKey;
        // Once the stream has had a harmony, a window of one line (a unison
        // passage, a held note) is read in it, as the whole piece is offline:
        // the no-harmony rule would paint it N for good.
        m_config.analysis.harmonyPitchClasses = 0;
    }
    // The window's tempo over the one held: 1, or the level it was folded from.
    double fold = 1.0;
    if (a.tempoBpm > 0.0) {
        m_state.tempoBpm = holdLevel(a.tempoBpm);
        fold = a.tempoBpm / m_state.tempoBpm;
        // The final update can fall where the last regular one did.
        if (!m_tempoHistory.empty() && m_tempoHistory.back().first == now) m_tempoHistory.pop_back();
        m_tempoHistory.emplace_back(now, m_state.tempoBpm);
    } else {
        m_otherLevel = 0.0;   // no beat heard: no run of another level either
        m_otherLevelUpdates = 0;
    }
    const double horizon = final ? now : now - m_config.lagSeconds;
    // The window's beats up to the horizon, after those decided before, at
    // the level held: a beat closer than 3/4 of the held period to the last
    // one is that beat heard again or a subdivision of it. A window read at
    // a half or a third of the held level has its gaps of two or three held
    // periods filled evenly (only those: a rest or a silence stays empty).
    const double period = m_state.tempoBpm > 0.0 ? 60.0 / m_state.tempoBpm : 0.0;   // s
    const double perWindowBeat = fold < 0.9 ? std::round(1.0 / fold) : 1.0;       // held beats per window beat
    for (double b : a.beats) {
        const double t = b + offset;
        if (t > horizon) break;
        if (m_beats.empty()) {
            m_beats.push_back(t);
            continue;
        }
        const double gap = t - m_beats.back();
        if (gap < std::max(0.05, 0.75 * period)) continue;
        if (perWindowBeat > 1.0 && std::abs(gap / period - perWindowBeat) < 0.25 * perWindowBeat) {
            const double n = perWindowBeat;
            const double from = m_beats.back();
            for (double k = 1.0; k < n; k += 1.0) m_beats.push_back(from + k * gap / n);
        }
        m_beats.push_back(t);
    }
    for (AnalysedSegment s : a.segments) {
        s.start += offset;
        s.end = std::min(s.end + offset, horizon);
        // The window's first moments lack context (and their beginning
        // was decided by an earlier window): decide keeps only what is new.
        decide(std::move(s));
    }
}

// Each window chooses its own metrical level, and in a 16 s window the
// evidence for it can tip: a prelude analysed whole at 66 BPM came out at 132
// in a third of its windows, which would halve and double the painting's L
// from one second to the next. A tempo that is the one held so far at
// another level (x2, x3, x1/2, x1/3, x3/2, x2/3, within 6 %) is read at the
// level held, until kLevelSwitchUpdates updates in a row have heard the
// other one.
double StreamingAnalyzer::holdLevel(double bpm) {
    constexpr int kLevelSwitchUpdates = 10;
    constexpr double kSameTempo = 0.06;
    const double held = m_state.tempoBpm;
    if (!(held > 0.0)) return bpm;
    if (std::abs(bpm / held - 1.0) < kSameTempo) {
        m_otherLevelUpdates = 0;
        m_otherLevel = 0.0;
        return bpm;
    }
    for (double f : {2.0, 0.5, 3.0, 1.0 / 3.0, 1.5, 2.0 / 3.0}) {
        if (std::abs(bpm / (held * f) - 1.0) < kSameTempo) {
            // The same other level as the update before, or a new run.
            m_otherLevelUpdates = f == m_otherLevel ? m_otherLevelUpdates + 1 : 1;
            m_otherLevel = f;
            if (m_otherLevelUpdates >= kLevelSwitchUpdates) {
                m_otherLevelUpdates = 0;
                m_otherLevel = 0.0;
                return bpm;
            }
            return bpm / f;
        }
    }
    m_otherLevelUpdates = 0;   // a tempo of its own: the music changed
    m_otherLevel = 0.0;
    return bpm;
}

std::vector<AnalysedSegment> StreamingAnalyzer::takeNew() {
    std::vector<AnalysedSegment> out(m_decided.begin() + static_cast<std::ptrdiff_t>(m_handedOut), m_decided.end());
    m_handedOut = m_decided.size();
    return out;
}

}  // namespace swarmpaint::music
