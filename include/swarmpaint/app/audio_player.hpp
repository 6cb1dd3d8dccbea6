#pragma once
// Plays a piece's samples through the sound card (RtAudio) and is the clock
// the live painting follows. Without a sound card (or when opening one fails)
// it is a silent clock running at the same pace, with a notice saying so:
// never a crash, and the painting still follows the music's time.
//
// Threads: the sound card's callback only copies samples from the loaded
// buffer (no allocation, no locks) and advances an atomic frame counter;
// every other call is for one thread (the UI). load() stops playback before
// it swaps the buffer, so the callback never sees a half-replaced one.

#include <atomic>
#include <chrono>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace swarmpaint::app {

class LiveAnalysis;

class AudioPlayer {
public:
    enum class Output { Device, Silent };

    // Tries the default output device unless `useDevice` is false.
    explicit AudioPlayer(bool useDevice = true);
    ~AudioPlayer();
    AudioPlayer(const AudioPlayer&) = delete;
    AudioPlayer& operator=(const AudioPlayer&) = delete;

    // Replaces what plays (mono at `rate` Hz) and rewinds; paused afterwards.
    void load(std::vector<float> mono, double rate);
    void play();
    void pause();
    // Jumps to `seconds` (clamped to the piece), keeping play / pause.
    void seek(double seconds);

    bool playing() const { return m_playing.load(); }
    // Seconds of the piece played so far (the sound card's, or the silent clock's).
    double position() const;
    double duration() const;
    bool finished() const { return position() >= duration(); }
    Output output() const { return m_device ? Output::Device : Output::Silent; }
    // Why there is no sound, when there is none ("no audio output device").
    const std::string& notice() const { return m_notice; }
    // Output gain, 0..1 (applied in the callback).
    void setVolume(double gain);

    // Live analysis: the sound card's callback also hands what it plays to
    // `tap` (null: nobody). Without a sound card there is no callback: the
    // caller feeds the tap itself from samples() as position() advances.
    void setTap(LiveAnalysis* tap) { m_tap.store(tap); }
    std::span<const float> samples() const { return m_samples; }

    // For the RtAudio callback (public for it only).
    int fill(float* out, unsigned frames, unsigned channels);

private:
    struct Device;
    // Stops and closes the sound card's stream, if one is open.
    void closeStream();
    std::unique_ptr<Device> m_device;    // set while the sound card is used
    std::string m_notice;
    std::vector<float> m_samples;
    double m_rate = 44100.0;
    std::atomic<std::size_t> m_frame{0};     // next sample to play
    std::atomic<bool> m_playing{false};
    std::atomic<float> m_volume{0.8f};
    std::atomic<LiveAnalysis*> m_tap{nullptr};
    // Silent clock: position = m_silentBase + (now - m_silentStart) while playing.
    double m_silentBase = 0.0;
    std::chrono::steady_clock::time_point m_silentStart;
};

}  // namespace swarmpaint::app
