#pragma once
// Music analysed as it plays, in the threads of style.md:
//   sound card callback --feed()--> SPSC ring --> analysis thread
//   (StreamingAnalyzer) --> decided segments + latest state, under a mutex
//   held only to append or to take --> UI thread (poll()) --> MusicPainter.
// feed() never blocks or allocates (a full ring drops and counts); poll()
// only swaps out what has been decided. The window uses it with `gui --live`
// (the piece is heard, not read ahead); a microphone will use the same path.

#include "swarmpaint/core/spsc_ring.hpp"
#include "swarmpaint/music/streaming_analyzer.hpp"

#include <atomic>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

namespace swarmpaint::app {

class LiveAnalysis {
public:
    // Segments are reported on the stream's clock: 0 s at its first sample.
    LiveAnalysis();
    ~LiveAnalysis();   // stops and joins the analysis thread
    LiveAnalysis(const LiveAnalysis&) = delete;
    LiveAnalysis& operator=(const LiveAnalysis&) = delete;

    // The samples just played (mono, kAnalysisRate). Any one thread, never blocks.
    void feed(std::span<const float> samples);
    // The segments decided since the last call (appended to `segments`) and
    // the analyser's latest state. UI thread.
    void poll(std::vector<music::AnalysedSegment>& segments, music::LiveMusicState& state);
    // Samples that did not fit the ring (the analysis fell behind).
    std::size_t dropped() const { return m_ring.dropped(); }

private:
    void run();

    SpscRing<float> m_ring;
    music::StreamingAnalyzer m_analyzer;   // the analysis thread's only
    std::atomic<bool> m_stop{false};
    std::mutex m_mutex;                    // guards the two below, held briefly
    std::vector<music::AnalysedSegment> m_decided;
    music::LiveMusicState m_state;
    std::thread m_thread;
};

}  // namespace swarmpaint::app
