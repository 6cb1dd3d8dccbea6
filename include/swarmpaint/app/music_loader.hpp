#pragma once
// Loads and analyses a piece on a worker thread, so the window keeps drawing
// (and the old piece keeps painting) while a new one is read: progress and
// stage are polled from the UI thread; the result is taken once, when done.
// A MIDI file is played through the synth (the window needs audio to play).

#include "swarmpaint/app/music_run.hpp"

#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace swarmpaint::app {

// `options` as a window loads music: the samples kept for playback and MIDI
// played through the synth (MusicLoader forces these; HeadlessUi loads so too).
MusicLoadOptions playbackOptions(MusicLoadOptions options = {});

class MusicLoader {
public:
    MusicLoader() = default;
    ~MusicLoader();   // waits for a running load (it cannot be interrupted mid-analysis)
    MusicLoader(const MusicLoader&) = delete;
    MusicLoader& operator=(const MusicLoader&) = delete;

    // Starts loading `path` with playbackOptions(options); false (and nothing
    // started) while another load runs.
    bool start(const std::string& path, MusicLoadOptions options = {});
    bool busy() const { return m_busy.load(); }
    double progress() const { return m_progress.load(); }   // 0..1 of the current stage
    std::string stage() const;                                // "reading", "analysing", ...
    std::string path() const;

    // Once a load has finished: its music, or its error message (one line).
    // Each result is handed out once.
    std::optional<LoadedMusic> takeResult();
    std::optional<std::string> takeError();

private:
    std::thread m_thread;
    std::atomic<bool> m_busy{false};
    std::atomic<double> m_progress{0.0};
    mutable std::mutex m_mutex;   // guards the strings and the results
    std::string m_stage, m_path;
    std::optional<LoadedMusic> m_result;
    std::optional<std::string> m_error;
};

}  // namespace swarmpaint::app
