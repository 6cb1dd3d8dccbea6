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
#include <cstdio>
#include <filesystem>

namespace swarmpaint::app {
namespace {

// A chord on the timeline, in the colour of its function's first emotion.
MusicUiState::Segment timelineEntry(const music::AnalysedSegment& seg, const mapping::Palette& palette) {
    MusicUiState::Segment t;
    t.start = seg.start;
    t.end = seg.end;
    t.chord = music::toHarte(seg.chord);
    const auto emotions = mapping::emotionsOf(seg.function);
    if (!emotions.empty()) t.colour = palette.srgb(emotions.front());
    return t;
}

}  // namespace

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
        } else if (!m_loader.start(c.text, {.analyse = !m_live})) {
            m_state.message = "still loading " + m_loader.path();
        } else {
            m_state.message = "loading " + c.text;
        }
        return true;
    case Kind::PlayPause:
        if (!m_player) return true;
        if (m_player->playing()) {
            m_player->pause();
        } else {
            // Play after the end plays the piece again (not while it is analysed live).
            if (m_player->finished() && m_liveAnalysis) {
                m_state.message = "the piece has ended; to hear it again while it is analysed live, open it again";
                return true;
            }
            if (m_player->finished()) m_player->seek(0.0);
            m_player->play();
        }
        return true;
    case Kind::SeekMusic:
        if (m_liveAnalysis) {
            m_state.message = "seeking is off while the music is analysed live";
        } else if (m_player) {
            m_player->seek(c.value);
        }
        return true;
    case Kind::RestartMusic:
        if (m_liveAnalysis) {
            m_state.message = "restart is off while the music is analysed live (open the piece again)";
        } else if (m_player) {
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
    mapping::MusicPainter painter(mapping::MappingSettings{}, bundledPalette(),
                                  m_session.scenario().canvas);
    if (m_live) {
        // Heard, not read ahead: the painter starts empty and the live analysis fills it.
        music::Analysis heard;
        heard.duration = music.analysis.duration;
        music.analysis = heard;
    }
    painter.setMusic(music.analysis);
    if (!m_player) m_player = std::make_unique<AudioPlayer>(m_soundDevice);
    m_player->setVolume(m_state.music.volume);
    // The callback must not hand samples to an analysis that is going away:
    // untap, reload (load() stops the stream), then tap the new one.
    m_player->setTap(nullptr);
    m_player->load(std::move(music.audio), music::kAnalysisRate);
    m_liveAnalysis.reset();
    m_liveFed = 0;
    if (m_live) {
        m_liveAnalysis = std::make_unique<LiveAnalysis>();
        if (m_player->output() == AudioPlayer::Output::Device) m_player->setTap(m_liveAnalysis.get());
    }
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
        m.timeline.push_back(timelineEntry(seg, palette));
    }
    m.title = m_music->title;
    m.key = m_live ? "(listening)" : music::keyName(m_music->analysis);
    rememberRecent(m_state.scenario.recent, path);
    const std::string warning = m_music->warning.empty() ? "" : "; warning: " + m_music->warning;
    if (!m_soundDevice) return "playing " + path + " (silent, off-screen)" + warning;
    return "playing " + path + (m_player->output() == AudioPlayer::Output::Silent ? " (" + m_player->notice() + ")" : "") +
           warning;
}

void GuiApp::pollMusicLoad() {
    if (m_loader.busy()) return;
    bool failed = false;
    if (auto music = m_loader.takeResult()) {
        try {
            m_state.message = installMusic(std::move(*music));
            m_kioskFailures = 0;
            m_kioskSaved = false;
        } catch (const std::exception& e) {
            m_state.message = std::string("open failed: ") + e.what();
            failed = true;
        }
    } else if (auto error = m_loader.takeError()) {
        m_state.message = "open failed: " + *error;
        failed = true;
    }
    if (failed && m_kiosk) {
        // Skip the piece (and tell the operator's log); when none of the
        // playlist plays, wait and try it all again (a network share or a
        // USB stick may come back), rather than loop or stop for good.
        std::fprintf(stderr, "swarmpaint: kiosk: skipped: %s\n", m_state.message.c_str());
        if (++m_kioskFailures >= m_kiosk->playlist.size()) {
            m_kioskGaveUp = true;
            m_kioskWaited = 0.0;
            char retry[64];
            std::snprintf(retry, sizeof retry, "; trying again in %.0f s", kKioskRetrySeconds);
            m_state.message = "kiosk: none of the " + std::to_string(m_kiosk->playlist.size()) +
                              " pieces could be played (last: " + m_state.message + ")" + retry;
            std::fprintf(stderr, "swarmpaint: %s\n", m_state.message.c_str());
        } else {
            kioskNext();
        }
    }
}

void GuiApp::setKiosk(KioskOptions options) {
    if (options.playlist.empty()) throw InputError("gui: --kiosk needs at least one piece to play");
    std::error_code ec;
    std::filesystem::create_directories(options.saveDir, ec);
    if (!std::filesystem::is_directory(options.saveDir, ec)) {
        throw InputError(options.saveDir.string(), "", "cannot make the folder for the kiosk's paintings");
    }
    // Numbered on from the paintings already there: a kiosk restarted each
    // morning keeps the days before.
    m_kioskNumber = lastKioskNumber(options.saveDir);
    m_kiosk = std::move(options);
    m_kioskIndex = 0;
    m_kioskStarted = false;
}

void GuiApp::kioskNext() {
    m_kioskIndex = (m_kioskIndex + 1) % m_kiosk->playlist.size();
    m_kioskSaved = false;
    m_kioskShown = 0.0;
    requestMusic(m_kiosk->playlist[m_kioskIndex]);
}

void GuiApp::kioskFrame(double wallSeconds) {
    if (!m_kiosk || m_loader.busy() || !m_pendingMusic.empty()) return;
    if (m_kioskGaveUp) {
        m_kioskWaited += wallSeconds;
        if (m_kioskWaited < kKioskRetrySeconds) return;
        m_kioskGaveUp = false;
        m_kioskFailures = 0;
        kioskNext();
        return;
    }
    if (!m_kioskStarted) {
        m_kioskStarted = true;
        requestMusic(m_kiosk->playlist[m_kioskIndex]);
        return;
    }
    if (!m_player || !m_music || !m_player->finished()) return;
    if (!m_kioskSaved) {
        // The piece has ended: keep the painting before anything else happens to it.
        std::filesystem::path path;
        std::error_code ec;
        do {   // never over a painting already there (another program may have put one)
            path = m_kiosk->saveDir / kioskPaintingName(++m_kioskNumber, m_music->path);
        } while (std::filesystem::exists(path, ec));
        m_state.message = m_session.apply({.kind = Command::Kind::Save, .text = path.string()});
        if (m_state.message.rfind("saved", 0) == 0) ++m_kioskPaintings;
        std::fprintf(stderr, "swarmpaint: kiosk: %s\n", m_state.message.c_str());
        m_kioskSaved = true;
        m_kioskShown = 0.0;
        return;
    }
    m_kioskShown += wallSeconds;
    if (m_kioskShown >= m_kiosk->showSeconds) kioskNext();
}

void GuiApp::drawKioskCaption() {
    const MusicUiState& m = m_state.music;
    // Top left: clear of the canvas's own pointer label at the bottom.
    ImGui::SetNextWindowPos(ImVec2(12.0f, 12.0f), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.55f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs;
    if (ImGui::Begin("Kiosk caption", nullptr, flags)) {
        if (m_kioskGaveUp) {
            ImGui::TextUnformatted(m_state.message.c_str());
        } else if (m.loading || !m.loaded) {
            ImGui::Text("next: %s", std::filesystem::path(m_kiosk->playlist[m_kioskIndex]).filename().c_str());
        } else {
            ImGui::Text("%s   %s", m.title.c_str(), m.key.c_str());
            ImGui::Text("%s  %s", m.chord.c_str(), m.function.c_str());
            for (const auto& e : m.emotions) {
                const ImVec4 colour(static_cast<float>(e.colour.r), static_cast<float>(e.colour.g),
                                    static_cast<float>(e.colour.b), 1.0f);
                ImGui::ColorButton(e.name.c_str(), colour, ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
                ImGui::SameLine();
                ImGui::TextUnformatted(e.name.c_str());
                ImGui::SameLine();
            }
            ImGui::NewLine();
            if (m_player && m_player->finished()) ImGui::TextUnformatted("finished: the painting is saved");
        }
    }
    ImGui::End();
}

void GuiApp::liveFrame() {
    if (!m_liveAnalysis || !m_player || !m_music) return;
    // No sound card, no callback: feed what the silent clock has played.
    if (m_player->output() == AudioPlayer::Output::Silent) {
        const auto samples = m_player->samples();
        const auto upTo = std::min(samples.size(), static_cast<std::size_t>(m_player->position() * music::kAnalysisRate));
        if (upTo > m_liveFed) {
            m_liveAnalysis->feed(samples.subspan(m_liveFed, upTo - m_liveFed));
            m_liveFed = upTo;
        }
    }
    std::vector<music::AnalysedSegment> fresh;
    music::LiveMusicState live;
    m_liveAnalysis->poll(fresh, live);
    mapping::MusicPainter* painter = m_session.painter();
    if (!painter) return;
    for (const auto& seg : fresh) {
        painter->appendSegment(seg);
        m_state.music.timeline.push_back(timelineEntry(seg, painter->palette()));
    }
    if (live.tempoBpm > 0.0) painter->setTempo(live.time, live.tempoBpm);
}

void GuiApp::syncMusic() {
    MusicUiState& m = m_state.music;
    m.loading = m_loader.busy();
    if (m.loading) {
        m.loadStage = m_loader.stage();
        m.loadProgress = m_loader.progress();
    }
    m.loaded = m_player != nullptr && m_music.has_value();
    if (m.loaded && m_player->playing() && m_player->finished()) {
        // The end of the piece: it no longer plays, and the status says so.
        m_player->pause();
        if (m_state.message.rfind("playing ", 0) == 0) {
            const std::string warning = m_music->warning.empty() ? "" : "; warning: " + m_music->warning;
            m_state.message = "finished " + m_music->path + warning;
        }
    }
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
        sw.colour = painter->palette().srgb(e);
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
    kioskFrame(wallSeconds);
    liveFrame();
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
    if (m_kiosk) {
        // The painting fills the screen; visitors may still call the colours with a click.
        layout.canvasPos = ImVec2(0, 0);
        layout.canvasSize = ImGui::GetIO().DisplaySize;
        layout.cond = ImGuiCond_Always;
        layout.bareCanvas = true;
        drawCanvasPanel(ctx, layout, images);
        drawKioskCaption();
    } else {
        drawCanvasPanel(ctx, layout, images);
        drawControls(ctx, layout);
    }
    finishFrame();
}

void GuiApp::drawControls(PanelContext& ctx, const PanelLayout& layout) {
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
}

void GuiApp::finishFrame() {
    if (!m_pendingMusic.empty()) {
        m_commands.push_back({.kind = Command::Kind::OpenAudio, .text = m_pendingMusic});
        m_pendingMusic.clear();
    }
    // Space pauses and runs, unless a text field has the keyboard (a kiosk never pauses).
    if (!m_kiosk && !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false)) {
        m_state.painting.paused = !m_session.paused();
        m_commands.push_back({.kind = Command::Kind::SetPaused, .flag = m_state.painting.paused});
    }

    // The hold mode may have changed in the panel: set it before the release is applied
    // (the one place it is handed over: nothing earlier in a frame reads it).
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
