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

#include "swarmpaint/app/kiosk.hpp"
#include "swarmpaint/app/live_analysis.hpp"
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

    // Kiosk mode (kiosk.hpp): the playlist plays forever, each painting saved
    // when its piece ends; only the canvas and a caption are drawn. Creates
    // the save folder; throws InputError when it cannot.
    void setKiosk(KioskOptions options);
    bool kiosk() const { return m_kiosk.has_value(); }
    // Live analysis (`gui --live`): pieces opened from now on are analysed as
    // they play (LiveAnalysis), not read ahead; seeking is then off.
    void setLive(bool on) { m_live = on; }
    bool live() const { return m_live; }
    int kioskPaintings() const { return m_kioskPaintings; }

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
    // Declared before the player so it outlives the player's callback.
    std::unique_ptr<LiveAnalysis> m_liveAnalysis;
    bool m_live = false;
    std::size_t m_liveFed = 0;               // samples fed so far when there is no sound card
    void liveFrame();
    MusicLoader m_loader;                    // reads and analyses on a worker thread
    std::unique_ptr<AudioPlayer> m_player;   // made with the first piece
    std::optional<LoadedMusic> m_music;      // the piece playing (its analysis; the audio is in the player)
    std::string m_pendingMusic;

    // Kiosk: which piece, what is done with it.
    void drawControls(PanelContext& ctx, const PanelLayout& layout);
    // Queued file opens, Space, then every command of the frame.
    void finishFrame();
    void kioskFrame(double wallSeconds);
    void kioskNext();
    void drawKioskCaption();
    std::optional<KioskOptions> m_kiosk;
    std::size_t m_kioskIndex = 0;      // the piece playing or loading
    int m_kioskPaintings = 0;          // paintings saved so far
    int m_kioskNumber = 0;             // the number the last painting was named with (on from an earlier run's)
    std::size_t m_kioskFailures = 0;   // pieces in a row that could not be played
    bool m_kioskStarted = false;
    bool m_kioskSaved = false;         // the piece playing has been saved
    bool m_kioskGaveUp = false;        // no piece played: waiting kKioskRetrySeconds to try again
    double m_kioskWaited = 0.0;        // s of wall time since it gave up
    double m_kioskShown = 0.0;         // s the finished painting has been on show
};

}  // namespace swarmpaint::app
