#pragma once
// The analyser for music that arrives as it plays (the live input of a later
// issue, or a file streamed block by block): an AudioSink that keeps the last
// `windowSeconds` of samples and, every `updateSeconds` of new audio,
// analyses that window causally (the online chord decoder, the window's key
// and tempo). Segments that end at least `lagSeconds` before the newest
// sample are decided: they never change afterwards and come out in time order.
// The same models as the offline analyser (analyseAudio) run on each window.
//
// Updates fall on whole multiples of updateSeconds of samples, whatever the
// block sizes, so a stream gives the same segments however it is cut.
// Cost: one window analysis per update (at ~240x real time, a 16 s window
// each second takes about 7 % of a core). process() allocates while the
// window fills, then reuses its buffers; it is not meant for the sound
// card's callback (feed it from an analysis thread through a ring buffer).

#include "swarmpaint/music/analyzer.hpp"
#include "swarmpaint/music/audio_stream.hpp"

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace swarmpaint::music {

struct StreamingConfig {
    double windowSeconds = 16.0;   // s of audio each update analyses (context for key and tempo)
    double updateSeconds = 1.0;    // s of new audio between updates
    double lagSeconds = 0.5;       // s: how far behind the newest sample a segment must end to be decided
    AnalysisOptions analysis;      // .online is forced on; harmonyPitchClasses goes to 0 once a window has had a harmony
};

// What the music is doing now, as far as the stream has been heard.
struct LiveMusicState {
    double time = 0.0;                         // s of audio received
    std::optional<AnalysedSegment> chord;      // the last decided chord (none yet: nullopt)
    Key key;                                   // the key of the last window that had one
    double tempoBpm = 0.0;                     // the window's tempo (0 until known)
    int updates = 0;                           // window analyses so far
};

// The median over beats of a tempo history ((s, BPM) points, one per
// update, each standing for the same stretch of time): a point weighs its
// BPM, the beats that stretch holds, as the median of a performer's
// beat-to-beat tempo counts a slow stretch by its beats, not its seconds.
// 0 for an empty history.
double medianTempoOverBeats(const std::vector<std::pair<double, double>>& history);

class StreamingAnalyzer : public AudioSink {
public:
    // Throws InputError for a config out of range (window <= 0, update <= 0
    // or longer than the window, negative lag).
    explicit StreamingAnalyzer(StreamingConfig config = {});

    void process(const AudioBlock& block) override;
    // Decides everything still open (the stream has ended).
    void finish() override;

    // Every decided segment so far, in time order, back to back from 0 s.
    // A chord that lasts over several updates comes as consecutive pieces
    // of the same chord (a consumer merges them; MusicPainter does).
    const std::vector<AnalysedSegment>& decided() const { return m_decided; }
    // The segments decided since the last call (for a consumer such as the
    // mapping's MusicPainter::appendSegment).
    std::vector<AnalysedSegment> takeNew();
    const LiveMusicState& state() const { return m_state; }
    // Beats decided so far (s from the stream's start, increasing): each
    // window's beats up to its decision horizon, after the last one decided.
    const std::vector<double>& decidedBeats() const { return m_beats; }
    // (s of audio heard, BPM) after each update whose window had a beat.
    const std::vector<std::pair<double, double>>& tempoHistory() const { return m_tempoHistory; }
    // The stream's tempo so far (0: no beat heard): see medianTempoOverBeats.
    double overallTempo() const { return medianTempoOverBeats(m_tempoHistory); }

private:
    void update(bool final);
    // Drops what is older than the window (only before an update).
    void trimWindow();
    // Appends the part of `s` after what is already decided, if any.
    void decide(AnalysedSegment s);
    // A window's tempo at the metrical level held so far (see the .cpp).
    double holdLevel(double bpm);

    StreamingConfig m_config;
    std::vector<float> m_window;         // the last windowSeconds of samples
    std::size_t m_windowStart = 0;       // absolute index of m_window[0]
    std::size_t m_received = 0;          // samples so far
    std::size_t m_nextUpdate = 0;        // absolute sample index of the next update
    double m_decidedUntil = 0.0;         // s: the end of the last decided segment
    // RMS (full scale = 1) of the loud passages heard so far, falling by
    // 6 dB a minute while the stream is quieter: each window is
    // analysed at gainForLevel of it, so a pause keeps the music's gain
    // instead of raising the room's noise to the music's level.
    double m_loudLevel = 0.0;
    std::vector<AnalysedSegment> m_decided;
    std::vector<double> m_beats;
    std::vector<std::pair<double, double>> m_tempoHistory;
    std::size_t m_handedOut = 0;
    int m_otherLevelUpdates = 0;         // updates in a row that heard the tempo at m_otherLevel
    double m_otherLevel = 0.0;           // that level over the held one (0: none)
    LiveMusicState m_state;
};

}  // namespace swarmpaint::music
