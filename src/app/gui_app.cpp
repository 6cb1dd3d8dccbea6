#include "gui_app.hpp"

#include "audio_player.hpp"
#include "swarmpaint/core/error.hpp"

#include <algorithm>
#include <chrono>

namespace swarmpaint::app {

GuiApp::GuiApp(sim::Scenario scenario, bool gpu, bool soundDevice)
    : m_session(std::move(scenario)), m_gpu(gpu), m_soundDevice(soundDevice) {
    if (m_gpu) {
        m_canvasTexture = std::make_unique<render::CanvasTexture>();
        m_heatmapTexture = std::make_unique<render::RgbaTexture>();
    }
    m_state.painting.mode = m_session.scenario().mode;
    m_state.scenario.path = m_session.scenario().sourceFile;
    syncFromSession();
}

GuiApp::~GuiApp() = default;

bool GuiApp::applyMusicCommand(const Command& c) {
    using Kind = Command::Kind;
    switch (c.kind) {
    case Kind::OpenAudio: {
        if (c.text.empty()) {
            m_state.message = "open: type an audio file name first";
            return true;
        }
        if (m_loading.valid()) {
            m_state.message = "still loading " + m_loadingPath;
            return true;
        }
        // Decoding a long file takes seconds: a worker thread does it (it
        // touches nothing but its own player) and the frame loop picks the
        // player up when it is ready.
        m_loadingPath = c.text;
        const bool device = m_soundDevice;
        m_loading = std::async(std::launch::async, [path = c.text, device] { return std::make_unique<AudioPlayer>(path, device); });
        m_state.message = "loading " + c.text;
        return true;
    }
    case Kind::PlayPause:
        if (m_player) m_player->playing() ? m_player->pause() : m_player->play();
        return true;
    case Kind::SeekMusic:
        if (m_player) {
            m_player->seek(c.value);
            m_lastMusicPosition = m_player->position();
        }
        return true;
    case Kind::RestartMusic:
        if (m_player) {
            m_player->seek(0.0);
            m_lastMusicPosition = 0.0;
            m_player->play();
        }
        return true;
    default:
        return false;
    }
}

void GuiApp::pollMusicLoad() {
    if (!m_loading.valid() || m_loading.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    try {
        m_player = m_loading.get();
        m_lastMusicPosition = 0.0;
        m_player->play();
        m_state.message = "playing " + m_loadingPath + (m_player->silent() ? " (" + m_player->notice() + ")" : "");
        rememberRecent(m_state.scenario.recent, m_loadingPath);
    } catch (const std::exception& e) {
        m_state.message = std::string("open failed: ") + e.what();
    }
    m_loading = {};
}

void GuiApp::syncMusic() {
    MusicUiState& m = m_state.music;
    m.loaded = m_player != nullptr;
    m.loading = m_loading.valid();
    m.playing = m_player && m_player->playing();
    m.positionSeconds = m_player ? m_player->position() : 0.0;
    m.durationSeconds = m_player ? m_player->duration() : 0.0;
    m.playerNotice = m_player ? m_player->notice() : std::string();
}

void GuiApp::syncFromSession() {
    const sim::Simulation& sim = m_session.sim();
    // The sliders show what the simulation runs (a preset brings its own L and w).
    m_state.painting.L = sim.scenario().L;
    m_state.painting.trailWidth = sim.scenario().trailWidth;
    m_state.painting.mode = sim.scenario().mode;
    m_state.painting.paused = m_session.paused();
    m_state.painting.speed = m_session.speed();
    if (m_generation != m_session.generation()) {
        // A new swarm: the grid shows it; pending edits of the old one are gone.
        m_state.swarm = swarmOf(sim);
        m_generation = m_session.generation();
        m_heatmapStep = -1;
    }
    m_session.setHoldMode(m_state.view.hold);
}

void GuiApp::updateTextures() {
    bool full = false;
    const auto rects = m_session.takeDirty(full);
    if (!m_gpu) return;
    const auto& canvas = m_session.sim().canvas();
    if (full) {
        m_canvasTexture->uploadAll(canvas);
    } else if (!rects.empty()) {
        m_canvasTexture->uploadRects(canvas, rects);
    }
    // The heat map: 64 x 64 samples (the texture's filtering smooths them),
    // recomputed every 5 steps (0.05 s at dt = 0.01): densities move slowly,
    // and sampling every Gaussian costs about a millisecond.
    const long long step = m_session.sim().stepIndex();
    if (m_state.view.overlays.heatmap && (m_heatmapStep < 0 || step - m_heatmapStep >= 5 || step < m_heatmapStep ||
                                          (m_session.heldCentre() && step != m_heatmapStep))) {
        constexpr int kHeatmapSize = 64;
        m_heatmapTexture->upload(kHeatmapSize, kHeatmapSize,
                                 render::heatmapImage(m_session.sim().densities(), m_session.sim().scenario().canvas, kHeatmapSize));
        m_heatmapStep = step;
    }
}

void GuiApp::frame(double wallSeconds, const FrameStats& stats) {
    pollMusicLoad();
    if (m_player) {
        // With music open, its clock drives the painting: paused music pauses
        // the robots, and a seek forward is not caught up (at most a frame's
        // worth of steps, as for a stall).
        m_player->tick(wallSeconds);
        const double position = m_player->position();
        m_session.advanceBy(std::max(0.0, position - m_lastMusicPosition));
        m_lastMusicPosition = position;
    } else {
        m_session.advance(wallSeconds);
    }
    syncMusic();
    syncFromSession();
    updateTextures();

    PanelLayout layout = defaultLayout(ImGui::GetIO().DisplaySize);
    if (m_state.resetLayout) {
        layout.cond = ImGuiCond_Always;
        m_state.resetLayout = false;
    }
    m_commands.clear();
    PanelContext ctx{m_state, m_session, m_commands, m_widgets, stats};
    CanvasImages images;
    if (m_gpu) {
        images.canvas = m_canvasTexture->id();
        images.heatmap = m_heatmapStep >= 0 ? m_heatmapTexture->id() : 0;
    }
    drawCanvasPanel(ctx, layout, images);

    ImGui::SetNextWindowPos(layout.controlsPos, layout.cond);
    ImGui::SetNextWindowSize(layout.controlsSize, layout.cond);
    if (ImGui::Begin("Controls", nullptr, ImGuiWindowFlags_NoCollapse)) {
        ImGui::PushItemWidth(-90.0f);
        // The order an artist reaches for them: live parameters and music
        // first, the swarm editor and the file list lower down.
        drawPaintingPanel(ctx);
        drawMusicPanel(ctx);   // HOOK: the music panels
        drawOverlaysPanel(ctx);
        drawSwarmPanel(ctx);
        drawScenarioPanel(ctx);
        ImGui::PopItemWidth();
    }
    ImGui::End();
    drawStatusPanel(ctx, layout);

    if (!m_pendingMusic.empty()) {
        m_commands.push_back({.kind = Command::Kind::OpenAudio, .text = m_pendingMusic});
        m_pendingMusic.clear();
    }
    // Space pauses and runs, unless a text field has the keyboard.
    if (!ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false)) {
        m_state.painting.paused = !m_session.paused();
        m_commands.push_back({.kind = Command::Kind::SetPaused, .flag = m_state.painting.paused});
    }

    // The hold mode may have changed in the panel: set it before the release is applied.
    m_session.setHoldMode(m_state.view.hold);
    for (const Command& c : m_commands) {
        if (applyMusicCommand(c)) continue;
        const int before = m_session.generation();
        std::string notice = m_session.apply(c);
        if (!notice.empty()) m_state.message = std::move(notice);
        if (c.kind == Command::Kind::OpenScenario && m_session.generation() != before) {
            rememberRecent(m_state.scenario.recent, c.text);
            m_state.scenario.path = c.text;
        }
    }
    // The state ends the frame as the simulation now is (a preset's L, a new swarm).
    if (!m_commands.empty()) {
        syncFromSession();
        syncMusic();
    }
}

}  // namespace swarmpaint::app
