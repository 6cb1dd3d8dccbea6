#include "swarmpaint/app/live_analysis.hpp"

#include "swarmpaint/music/audio.hpp"

#include <chrono>

namespace swarmpaint::app {

LiveAnalysis::LiveAnalysis()
    // Eight seconds of slack: the analysis may fall that far behind before samples drop.
    : m_ring(static_cast<std::size_t>(8.0 * music::kAnalysisRate)) {
    m_thread = std::thread([this] { run(); });
}

LiveAnalysis::~LiveAnalysis() {
    m_stop.store(true);
    if (m_thread.joinable()) m_thread.join();
}

void LiveAnalysis::feed(std::span<const float> samples) { m_ring.push(samples); }

void LiveAnalysis::run() {
    std::vector<float> block(4096);
    std::size_t received = 0;
    while (!m_stop.load()) {
        const std::size_t n = m_ring.pop(block);
        if (n == 0) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            continue;
        }
        m_analyzer.process({std::span<const float>(block.data(), n), static_cast<double>(received) / music::kAnalysisRate});
        received += n;
        auto fresh = m_analyzer.takeNew();
        std::lock_guard lock(m_mutex);
        for (auto& s : fresh) m_decided.push_back(std::move(s));
        m_state = m_analyzer.state();
    }
}

void LiveAnalysis::poll(std::vector<music::AnalysedSegment>& segments, music::LiveMusicState& state) {
    std::lock_guard lock(m_mutex);
    segments.insert(segments.end(), m_decided.begin(), m_decided.end());
    m_decided.clear();
    state = m_state;
}

}  // namespace swarmpaint::app
