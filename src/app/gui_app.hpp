#pragma once
// One frame of the window, the same for the GLFW window, the OSMesa
// screenshot and the GPU-free panel tests (the caller owns the ImGui context,
// the platform input and the GL context):
//   1. the fixed-step accumulator advances the simulation by the frame's time
//   2. UiState catches up with the simulation (live L, w, a new swarm)
//   3. the canvas texture gets the pixels painted since the last frame
//   4. the panels draw and queue commands
//   5. the commands are applied (they act from the next step on)

#include "panels.hpp"
#include "swarmpaint/app/gui.hpp"
#include "swarmpaint/render/canvas_texture.hpp"

#include "swarmpaint/app/music_loader.hpp"

#include <memory>
#include <optional>

namespace swarmpaint::app {

class AudioPlayer;

class GuiApp {
public:
    // gpu: a GL context is current and the GL table loaded (textures are made).
    // soundDevice: music opened in the window plays through the sound card
    // (false: silently, on the frame clock; tests and screenshots).
    GuiApp(sim::Scenario scenario, bool gpu, bool soundDevice = false);
    ~GuiApp();

    // Between ImGui::NewFrame and ImGui::Render.
    void frame(double wallSeconds, const FrameStats& stats);

    // Opens `path` as music at the end of the next frame (a bad file gives a notice).
    void requestMusic(const std::string& path) { m_pendingMusic = path; }

    GuiSession& session() { return m_session; }
    UiState& state() { return m_state; }
    const WidgetRects& widgets() const { return m_widgets; }

private:
    void syncFromSession();
    void updateTextures();
    // The music's commands; false when `c` is not one of them.
    bool applyMusicCommand(const Command& c);
    void syncMusic();
    // Takes over a piece whose loading finished.
    void pollMusicLoad();
public:
    // Plays `music` (its audio moves into the player) and paints it from 0 s.
    // Returns a notice. Also used by HeadlessUi::openMusic.
    std::string installMusic(LoadedMusic music);
    // The player of the piece open, or null.
    AudioPlayer* player() { return m_music ? m_player.get() : nullptr; }
private:

    GuiSession m_session;
    UiState m_state;
    bool m_gpu = false;
    int m_generation = -1;
    std::unique_ptr<render::CanvasTexture> m_canvasTexture;
    std::unique_ptr<render::RgbaTexture> m_heatmapTexture;
    long long m_heatmapStep = -1;
    WidgetRects m_widgets;
    std::vector<Command> m_commands;
    bool m_soundDevice = false;
    MusicLoader m_loader;                    // reads and analyses on a worker thread
    std::unique_ptr<AudioPlayer> m_player;   // made with the first piece
    std::optional<LoadedMusic> m_music;      // the piece playing (its analysis; the audio is in the player)
    std::string m_pendingMusic;
};

}  // namespace swarmpaint::app
