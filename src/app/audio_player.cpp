#include "swarmpaint/app/audio_player.hpp"

#include "swarmpaint/app/live_analysis.hpp"
#include "swarmpaint/core/quiet_stderr.hpp"

#include <RtAudio.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace swarmpaint::app {

struct AudioPlayer::Device {
    RtAudio audio;
    unsigned rate = 44100;
    bool open = false;
};

namespace {

int callback(void* out, void* /*in*/, unsigned frames, double /*time*/, RtAudioStreamStatus /*status*/, void* user) {
    auto* player = static_cast<AudioPlayer*>(user);
    return player->fill(static_cast<float*>(out), frames, 2);
}

}  // namespace

AudioPlayer::AudioPlayer(bool useDevice) {
    if (!useDevice) {
        m_notice = "sound is off (--mute)";
        return;
    }
    // ALSA and PulseAudio print a dozen lines of their own while RtAudio
    // probes a machine without a sound card; we give one notice instead.
    const QuietStderr quiet;
    try {
        m_device = std::make_unique<Device>();
        m_device->audio.showWarnings(false);   // its own stderr lines; we report in one notice
        if (m_device->audio.getDeviceCount() == 0) {
            m_notice = "no audio output device: playing silently";
            m_device.reset();
            return;
        }
    } catch (const std::exception& e) {
        m_notice = std::string("no sound (") + e.what() + "): playing silently";
        m_device.reset();
    }
}

AudioPlayer::~AudioPlayer() { closeStream(); }

void AudioPlayer::closeStream() {
    if (!m_device || !m_device->open) return;
    try {
        if (m_device->audio.isStreamRunning()) m_device->audio.stopStream();
        m_device->audio.closeStream();
    } catch (const std::exception&) {
        // Closing (shutting down or loading anew): nothing useful to tell.
    }
    m_device->open = false;
}

int AudioPlayer::fill(float* out, unsigned frames, unsigned channels) {
    const std::size_t start = m_frame.load(std::memory_order_relaxed);
    const float gain = m_volume.load(std::memory_order_relaxed);
    const bool on = m_playing.load(std::memory_order_relaxed);
    std::size_t k = start;
    for (unsigned i = 0; i < frames; ++i) {
        const float v = (on && k < m_samples.size()) ? gain * m_samples[k++] : 0.0f;
        for (unsigned c = 0; c < channels; ++c) out[i * channels + c] = v;
    }
    if (on && k > start) {
        if (LiveAnalysis* tap = m_tap.load(std::memory_order_acquire)) tap->feed(std::span<const float>(m_samples.data() + start, k - start));
    }
    // A seek between the load and this store wins: only advance from where we read.
    std::size_t expected = start;
    m_frame.compare_exchange_strong(expected, k, std::memory_order_relaxed);
    return 0;
}

void AudioPlayer::load(std::vector<float> mono, double rate) {
    pause();
    closeStream();
    m_samples = std::move(mono);
    m_rate = rate > 0.0 ? rate : 44100.0;
    m_frame.store(0);
    m_silentBase = 0.0;
    if (!m_device) return;
    const QuietStderr quiet;
    try {
        RtAudio::StreamParameters params;
        params.deviceId = m_device->audio.getDefaultOutputDevice();
        params.nChannels = 2;
        unsigned bufferFrames = 512;
        m_device->rate = static_cast<unsigned>(m_rate);
        m_device->audio.openStream(&params, nullptr, RTAUDIO_FLOAT32, m_device->rate, &bufferFrames, &callback, this);
        m_device->audio.startStream();
        m_device->open = true;
    } catch (const std::exception& e) {
        m_notice = std::string("cannot open the sound card (") + e.what() + "): playing silently";
        m_device.reset();
    }
}

void AudioPlayer::play() {
    if (m_playing.load()) return;
    if (output() == Output::Silent) {
        m_silentStart = std::chrono::steady_clock::now();
    }
    m_playing.store(true);
}

void AudioPlayer::pause() {
    if (!m_playing.load()) return;
    if (output() == Output::Silent) m_silentBase = position();
    m_playing.store(false);
}

void AudioPlayer::seek(double seconds) {
    const double t = std::clamp(seconds, 0.0, duration());
    m_frame.store(static_cast<std::size_t>(t * m_rate));
    m_silentBase = t;
    m_silentStart = std::chrono::steady_clock::now();
}

double AudioPlayer::position() const {
    if (output() == Output::Device) return std::min(duration(), static_cast<double>(m_frame.load()) / m_rate);
    if (!m_playing.load()) return m_silentBase;
    const double run = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_silentStart).count();
    return std::min(duration(), m_silentBase + run);
}

double AudioPlayer::duration() const { return static_cast<double>(m_samples.size()) / m_rate; }

void AudioPlayer::setVolume(double gain) { m_volume.store(static_cast<float>(std::clamp(gain, 0.0, 1.0))); }

}  // namespace swarmpaint::app
