#include "audio_player.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/music/audio.hpp"

#include <RtAudio.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace swarmpaint::app {
namespace {

constexpr double kRate = music::kAnalysisRate;   // Hz, what the reader delivers and the stream plays

// ALSA, PulseAudio and JACK print their probing (no card, no server) on
// stderr; the window reports the outcome in one notice instead.
class QuietStderr {
public:
    QuietStderr() {
        std::fflush(stderr);
        m_saved = ::dup(2);
        const int null = ::open("/dev/null", O_WRONLY);
        if (m_saved >= 0 && null >= 0) ::dup2(null, 2);
        if (null >= 0) ::close(null);
    }
    ~QuietStderr() {
        std::fflush(stderr);
        if (m_saved >= 0) {
            ::dup2(m_saved, 2);
            ::close(m_saved);
        }
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

private:
    int m_saved = -1;
};

}  // namespace

AudioPlayer::AudioPlayer(const std::string& path, bool useDevice) : m_path(path) {
    m_samples = music::readAudioFile(path);
    if (!useDevice) {
        m_notice = "silent (no sound device used)";
        return;
    }
    try {
        QuietStderr quiet;
        m_audio = std::make_unique<RtAudio>();
        m_audio->showWarnings(false);
        if (m_audio->getDeviceCount() == 0) {
            m_notice = "no sound device: the music plays silently";
            m_audio.reset();
            return;
        }
        RtAudio::StreamParameters out;
        out.deviceId = m_audio->getDefaultOutputDevice();
        out.nChannels = 2;
        // 512 frames: 11.6 ms at 44.1 kHz, short enough for the painting to follow.
        unsigned int frames = 512;
        m_audio->openStream(&out, nullptr, RTAUDIO_FLOAT32, static_cast<unsigned int>(kRate), &frames, &AudioPlayer::callback, this);
        m_audio->startStream();
        m_streaming = true;
    } catch (const std::exception& e) {
        m_notice = std::string("the sound device did not open (") + e.what() + "): the music plays silently";
        m_audio.reset();
        m_streaming = false;
    }
}

AudioPlayer::~AudioPlayer() {
    if (m_audio && m_streaming) {
        try {
            QuietStderr quiet;
            if (m_audio->isStreamRunning()) m_audio->stopStream();
            if (m_audio->isStreamOpen()) m_audio->closeStream();
        } catch (const std::exception&) {
            // Closing a stream that is already gone: nothing left to do.
        }
    }
}

int AudioPlayer::callback(void* output, void*, unsigned int frames, double, unsigned int, void* self) {
    auto* p = static_cast<AudioPlayer*>(self);
    auto* out = static_cast<float*>(output);
    const std::size_t total = p->m_samples.size();
    const std::size_t start = p->m_frame.load(std::memory_order_relaxed);
    const bool playing = p->m_playing.load(std::memory_order_relaxed);
    std::size_t f = start;
    for (unsigned int i = 0; i < frames; ++i) {
        const float s = (playing && f < total) ? p->m_samples[f++] : 0.0f;
        out[2 * i] = s;
        out[2 * i + 1] = s;
    }
    if (playing) {
        if (f >= total) p->m_playing.store(false, std::memory_order_relaxed);
        // A seek from the UI while we copied wins: store only if nobody moved the position.
        std::size_t expected = start;
        p->m_frame.compare_exchange_strong(expected, f, std::memory_order_relaxed);
    }
    return 0;
}

void AudioPlayer::play() {
    if (m_frame.load() >= m_samples.size()) m_frame.store(0);
    m_playing.store(true);
}

void AudioPlayer::pause() { m_playing.store(false); }

void AudioPlayer::seek(double seconds) {
    const double s = std::isfinite(seconds) ? std::clamp(seconds, 0.0, duration()) : 0.0;
    m_frame.store(std::min(m_samples.size(), static_cast<std::size_t>(std::llround(s * kRate))));
}

double AudioPlayer::position() const { return static_cast<double>(m_frame.load(std::memory_order_relaxed)) / kRate; }

double AudioPlayer::duration() const { return static_cast<double>(m_samples.size()) / kRate; }

void AudioPlayer::tick(double wallSeconds) {
    if (m_streaming || !playing() || !(wallSeconds > 0.0)) return;
    const std::size_t f = m_frame.load() + static_cast<std::size_t>(std::llround(wallSeconds * kRate));
    if (f >= m_samples.size()) {
        m_frame.store(m_samples.size());
        m_playing.store(false);
    } else {
        m_frame.store(f);
    }
}

}  // namespace swarmpaint::app
