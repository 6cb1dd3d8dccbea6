#pragma once
// Plays an audio file through the sound card with RtAudio and gives the
// window its music clock. No device (or a device that will not open) is
// not an error: the player then runs silently on the frame clock and says so
// in notice().
//
// Threads: the whole file is decoded on opening (mono, 44.1 kHz). The audio
// callback only copies samples and advances an atomic frame counter; the UI
// thread reads position() and sets play/pause/seek through atomics. No lock.

#include <atomic>
#include <memory>
#include <string>
#include <vector>

class RtAudio;

namespace swarmpaint::app {

class AudioPlayer {
public:
    // Decodes `path` (whatever music::AudioFileReader reads). useDevice:
    // try the default output device (false: always silent, for tests and
    // screenshots). Throws InputError naming the file when it cannot be read.
    AudioPlayer(const std::string& path, bool useDevice);
    ~AudioPlayer();
    AudioPlayer(const AudioPlayer&) = delete;
    AudioPlayer& operator=(const AudioPlayer&) = delete;

    void play();
    void pause();
    // Moves to `seconds` (clamped to the piece).
    void seek(double seconds);
    bool playing() const { return m_playing.load(std::memory_order_relaxed); }
    // Seconds from the start of the piece.
    double position() const;
    double duration() const;
    const std::string& path() const { return m_path; }
    // True when no sound card plays the music.
    bool silent() const { return !m_streaming; }
    // Why the player is silent, or empty.
    const std::string& notice() const { return m_notice; }

    // The silent clock: advances `wallSeconds` while playing (the device's
    // callback does this when there is one). Call once a frame.
    void tick(double wallSeconds);

private:
    static int callback(void* output, void* input, unsigned int frames, double streamTime, unsigned int status, void* self);

    std::string m_path;
    std::vector<float> m_samples;              // mono at 44.1 kHz
    std::atomic<std::size_t> m_frame{0};       // the next sample to play
    std::atomic<bool> m_playing{false};
    std::unique_ptr<RtAudio> m_audio;
    bool m_streaming = false;
    std::string m_notice;
};

}  // namespace swarmpaint::app
