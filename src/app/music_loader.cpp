#include "swarmpaint/app/music_loader.hpp"

#include "swarmpaint/core/error.hpp"

namespace swarmpaint::app {

MusicLoadOptions playbackOptions(MusicLoadOptions options) {
    options.keepAudio = true;
    options.viaAudio = true;   // MIDI plays through the synth
    return options;
}

MusicLoader::~MusicLoader() {
    if (m_thread.joinable()) m_thread.join();
}

bool MusicLoader::start(const std::string& path, MusicLoadOptions options) {
    if (m_busy.load()) return false;
    if (m_thread.joinable()) m_thread.join();
    {
        std::lock_guard lock(m_mutex);
        m_path = path;
        m_stage = "opening";
        m_result.reset();
        m_error.reset();
    }
    m_progress.store(0.0);
    m_busy.store(true);
    m_thread = std::thread([this, path, options = playbackOptions(options)] {
        try {
            LoadedMusic m = loadMusic(path, options, [this](double f, const char* stage) {
                {
                    std::lock_guard lock(m_mutex);
                    m_stage = stage;
                }
                m_progress.store(f);
            });
            std::lock_guard lock(m_mutex);
            m_result = std::move(m);
        } catch (const InputError& e) {
            std::lock_guard lock(m_mutex);
            m_error = e.what();
        } catch (const std::exception& e) {
            std::lock_guard lock(m_mutex);
            m_error = std::string("internal error: ") + e.what();
        }
        m_busy.store(false);
    });
    return true;
}

std::string MusicLoader::stage() const {
    std::lock_guard lock(m_mutex);
    return m_stage;
}

std::string MusicLoader::path() const {
    std::lock_guard lock(m_mutex);
    return m_path;
}

std::optional<LoadedMusic> MusicLoader::takeResult() {
    if (m_busy.load()) return std::nullopt;
    std::lock_guard lock(m_mutex);
    auto r = std::move(m_result);
    m_result.reset();
    return r;
}

std::optional<std::string> MusicLoader::takeError() {
    if (m_busy.load()) return std::nullopt;
    std::lock_guard lock(m_mutex);
    auto e = std::move(m_error);
    m_error.reset();
    return e;
}

}  // namespace swarmpaint::app
