#include "gui_app.hpp"

#include "swarmpaint/app/audio_player.hpp"
#include "swarmpaint/core/error.hpp"
#include "swarmpaint/mapping/emotion.hpp"
#include "swarmpaint/mapping/palette.hpp"
#include "swarmpaint/mapping/settings.hpp"
#include "swarmpaint/music/audio.hpp"
#include "swarmpaint/sim/assets.hpp"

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
    case Kind::OpenAudio:
        if (c.text.empty()) {
            m_state.message = "open: type a music file name first";
        } else if (!m_loader.start(c.text)) {
            m_state.message = "still loading " + m_loader.path();
        } else {
            m_state.message = "loading " + c.text;
        }
        return true;
    case Kind::PlayPause:
        if (m_player) m_player->playing() ? m_player->pause() : m_player->play();
        return true;
    case Kind::SeekMusic:
        if (m_player) m_player->seek(c.value);
        return true;
    case Kind::RestartMusic:
        if (m_player) {
            m_player->seek(0.0);
            m_player->play();
        }
        return true;
    case Kind::SetVolume:
        m_state.music.volume = std::clamp(c.value, 0.0, 1.0);
        if (m_player) m_player->setVolume(m_state.music.volume);
        return true;
    default:
        return false;
    }
}

std::string GuiApp::installMusic(LoadedMusic music) {
    mapping::MusicPainter painter(mapping::MappingSettings{}, mapping::loadPalette(sim::assetPath("palettes/plutchik.json").string()),
                                  m_session.scenario().canvas);
    painter.setMusic(music.analysis);
    if (!m_player) m_player = std::make_unique<AudioPlayer>(m_soundDevice);
    m_player->setVolume(m_state.music.volume);
    m_player->load(std::move(music.audio), music::kAnalysisRate);
    music.audio.clear();
    const std::string path = music.path;
    m_music = std::move(music);
    m_session.setMusic(std::move(painter));
    m_player->play();

    // The timeline: each chord in the colour of its function's first emotion.
    MusicUiState& m = m_state.music;
    m.timeline.clear();
    const auto& palette = m_session.painter()->palette();
    for (const auto& seg : m_music->analysis.segments) {
        MusicUiState::Segment t;
        t.start = seg.start;
        t.end = seg.end;
        t.chord = music::toHarte(seg.chord);
        const auto emotions = mapping::emotionsOf(seg.function);
        if (!emotions.empty()) t.colour = palette.cmy(emotions.front());
        m.timeline.push_back(std::move(t));
    }
    m.title = m_music->title;
    m.key = music::toString(m_music->analysis.globalKey);
    rememberRecent(m_state.scenario.recent, path);
    if (!m_soundDevice) return "playing " + path + " (silent, off-screen)";
    return "playing " + path + (m_player->output() == AudioPlayer::Output::Silent ? " (" + m_player->notice() + ")" : "");
}

void GuiApp::pollMusicLoad() {
    if (m_loader.busy()) return;
    if (auto music = m_loader.takeResult()) {
        try {
            m_state.message = installMusic(std::move(*music));
        } catch (const std::exception& e) {
            m_state.message = std::string("open failed: ") + e.what();
        }
    } else if (auto error = m_loader.takeError()) {
        m_state.message = "open failed: " + *error;
    }
}

void GuiApp::syncMusic() {
    MusicUiState& m = m_state.music;
    m.loading = m_loader.busy();
    if (m.loading) {
        m.loadStage = m_loader.stage();
        m.loadProgress = m_loader.progress();
    }
    m.loaded = m_player != nullptr && m_music.has_value();
    m.playing = m.loaded && m_player->playing();
    m.positionSeconds = m.loaded ? m_player->position() : 0.0;
    m.durationSeconds = m.loaded ? m_player->duration() : 0.0;
    // Off-screen windows never ask for a sound card: say so in their own words.
    m.playerNotice = !m.loaded ? std::string() : m_soundDevice ? m_player->notice() : "silent (off-screen: no sound card used)";
    const mapping::MusicPainter* painter = m_session.painter();
    m.available = painter != nullptr;
    if (!painter) return;
    // What is being painted now (the painter's state at its last step).
    const auto& ps = painter->state();
    m.tempoBpm = ps.tempoBpm;
    m.currentChord.reset();
    m.chord = "N";
    m.function.clear();
    if (ps.chord) {
        m.currentChord = ps.chord->chord;
        m.chord = music::toHarte(ps.chord->chord);
        m.key = music::toString(ps.chord->key);
        m.function = std::string(music::functionId(ps.chord->function));
    }
    m.emotions.clear();
    for (const auto e : ps.emotions) {
        EmotionSwatch sw;
        sw.name = std::string(mapping::emotionName(e));
        sw.weight = ps.transition;
        sw.colour = painter->palette().cmy(e);
        m.emotions.push_back(std::move(sw));
    }
}

void GuiApp::syncFromSession() {
    const sim::Simulation& sim = m_session.sim();
    // The sliders show what the simulation runs (a preset brings its own L and w).
    m_state.painting.L = m_session.userL();   // with music the tempo scales it in the simulation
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
    if (m_player && m_music) {
        // With music open, its clock drives the painting: paused music holds
        // the robots, a seek moves the painter (GuiSession::advanceMusic).
        m_session.advanceMusic(m_player->position());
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
        drawMusicPanel(ctx);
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
