#include "swarmpaint/music/streaming_analyzer.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/music/audio.hpp"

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
    m_state.key = a.globalKey;
    if (a.tempoBpm > 0.0) m_state.tempoBpm = a.tempoBpm;
    const double horizon = final ? now : now - m_config.lagSeconds;
    for (AnalysedSegment s : a.segments) {
        s.start += offset;
        s.end = std::min(s.end + offset, horizon);
        // The window's first moments lack context (and their beginning
        // was decided by an earlier window): decide keeps only what is new.
        decide(std::move(s));
    }
}

std::vector<AnalysedSegment> StreamingAnalyzer::takeNew() {
    std::vector<AnalysedSegment> out(m_decided.begin() + static_cast<std::ptrdiff_t>(m_handedOut), m_decided.end());
    m_handedOut = m_decided.size();
    return out;
}

}  // namespace swarmpaint::music
