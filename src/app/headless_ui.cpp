#include "swarmpaint/app/gui.hpp"

#include "gui_app.hpp"
#include "swarmpaint/app/audio_player.hpp"
#include "swarmpaint/app/music_loader.hpp"
#include "swarmpaint/app/music_run.hpp"
#include "swarmpaint/render/imgui_renderer.hpp"
#include "swarmpaint/render/offscreen_context.hpp"

#include <imgui.h>

#include <stdexcept>

namespace swarmpaint::app {

struct HeadlessUi::Impl {
    ImGuiContext* imgui = nullptr;
    std::unique_ptr<render::OffscreenContext> gl;
    std::unique_ptr<render::ImGuiRenderer> renderer;
    std::unique_ptr<GuiApp> app;
    int width = 0;
    int height = 0;

    void makeCurrent() {
        ImGui::SetCurrentContext(imgui);
        if (gl) gl->makeCurrent();
    }
};

HeadlessUi::HeadlessUi(sim::Scenario scenario, int width, int height, bool gpu) : m_impl(std::make_unique<Impl>()) {
    if (width < 200 || height < 200 || width > 8192 || height > 8192) {
        throw std::invalid_argument("window size must be 200..8192 pixels a side");
    }
    m_impl->width = width;
    m_impl->height = height;
    if (gpu) m_impl->gl = std::make_unique<render::OffscreenContext>(width, height);
    m_impl->imgui = ImGui::CreateContext();
    ImGui::SetCurrentContext(m_impl->imgui);
    ImGuiIO& io = ImGui::GetIO();
    // No settings file: every headless window starts from the default layout.
    // Panels move only by their title bars: two quick clicks on a panel's
    // empty space had dragged the controls half off the screen.
    io.ConfigWindowsMoveFromTitleBarOnly = true;
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    ImGui::StyleColorsDark();
    if (gpu) {
        m_impl->renderer = std::make_unique<render::ImGuiRenderer>();
    } else {
        // With no renderer the font atlas is built here (example_null does the same).
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    }
    m_impl->app = std::make_unique<GuiApp>(std::move(scenario), gpu);
}

HeadlessUi::~HeadlessUi() {
    if (m_impl->imgui == nullptr) return;
    m_impl->makeCurrent();
    m_impl->app.reset();
    m_impl->renderer.reset();
    ImGui::DestroyContext(m_impl->imgui);
}

void HeadlessUi::frame(double wallSeconds, const InjectedInput& input, const FrameStats& stats) {
    m_impl->makeCurrent();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(m_impl->width), static_cast<float>(m_impl->height));
    io.DeltaTime = 1.0f / 60.0f;
    // ImGui 1.86 reads the mouse from these fields (the event API came in 1.87).
    io.MousePos = input.mouse.x < 0.0f ? ImVec2(-FLT_MAX, -FLT_MAX) : ImVec2(input.mouse.x, input.mouse.y);
    io.MouseDown[0] = input.leftDown;
    io.MouseWheel = input.wheel;
    if (m_impl->renderer) m_impl->renderer->newFrame();
    ImGui::NewFrame();
    m_impl->app->frame(wallSeconds, stats);
    ImGui::Render();
    if (m_impl->renderer) m_impl->renderer->render(m_impl->width, m_impl->height);
}

void HeadlessUi::openMusic(const std::string& path) {
    m_impl->makeCurrent();
    // Loaded as the window's loader loads (MIDI through the synth), but now.
    const std::string installed = m_impl->app->installMusic(loadMusic(path, playbackOptions()));
    // Off-screen the painting follows the simulated clock, not a player: the
    // player stays paused (its Play button says so) and the status says what
    // happens instead of "playing".
    m_impl->app->player()->pause();
    m_impl->app->player()->seek(0.0);
    m_impl->app->state().music.audioPath = path;
    const auto warning = installed.find("; warning: ");
    m_impl->app->state().message =
        "painting " + path + " on the simulated clock (silent, off-screen)" +
        (warning == std::string::npos ? std::string() : installed.substr(warning));
}

void HeadlessUi::seekMusic(double seconds) {
    if (AudioPlayer* p = m_impl->app->player()) p->seek(seconds);
}

void HeadlessUi::setKiosk(KioskOptions options) { m_impl->app->setKiosk(std::move(options)); }
int HeadlessUi::kioskPaintings() const { return m_impl->app->kioskPaintings(); }
void HeadlessUi::setLive(bool on) { m_impl->app->setLive(on); }

canvas::Image8 HeadlessUi::screenshot() const {
    if (!m_impl->gl) throw std::logic_error("HeadlessUi::screenshot needs gpu = true");
    return m_impl->gl->readPixels();
}

GuiSession& HeadlessUi::session() { return m_impl->app->session(); }
UiState& HeadlessUi::state() { return m_impl->app->state(); }
const WidgetRects& HeadlessUi::widgets() const { return m_impl->app->widgets(); }

}  // namespace swarmpaint::app
