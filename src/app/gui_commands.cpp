// `swarmpaint gui` (the GLFW window, following ImGui's example_glfw_opengl3
// loop: set up -> {poll, new frames, panels, render, swap} -> shut down in
// reverse) and `swarmpaint screenshot` (the same window drawn off-screen).
#include "commands.hpp"

#include "gui_app.hpp"
#include "gui_settings.hpp"
#include "swarmpaint/app/gui.hpp"
#include "swarmpaint/app/kiosk.hpp"
#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/file.hpp"
#include "swarmpaint/render/gl_loader.hpp"
#include "swarmpaint/render/imgui_renderer.hpp"
#include "swarmpaint/sim/assets.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

namespace swarmpaint::app {
namespace {

using Clock = std::chrono::steady_clock;

sim::Scenario loadGuiScenario(const std::optional<std::string>& path, const std::optional<std::string>& setup) {
    sim::Scenario s = sim::loadScenario(path ? *path : sim::assetPath("scenarios/demo.json").string());
    if (setup) sim::applySetup(s, sim::loadSetupArgument(*setup));
    sim::validate(s);
    return s;
}

const char* const kNoDisplay =
    "gui: no display (DISPLAY and WAYLAND_DISPLAY are not set); run it under 'xvfb-run -s \"-screen 0 1400x900x24\"', "
    "or use 'swarmpaint screenshot [SCENARIO] --out ui.png' for a picture of the window without one";

// Ctrl-C or a kill in the terminal closes the window as the close button
// does, so settings and layout are still saved.
volatile std::sig_atomic_t g_stopRequested = 0;
void requestStop(int) { g_stopRequested = 1; }

// Files dropped on the window go to the scenario panel (GLFW calls back
// from glfwPollEvents, on the UI thread).
UiState* g_dropTarget = nullptr;
void onDrop(GLFWwindow*, int count, const char** paths) {
    if (g_dropTarget == nullptr) return;
    for (int i = 0; i < count; ++i) g_dropTarget->scenario.dropped.emplace_back(paths[i]);
}

void glfwError(int code, const char* text) { std::fprintf(stderr, "swarmpaint: glfw error %d: %s\n", code, text); }

// Frames per second, averaged over half a second.
class FpsMeter {
public:
    void tick(Clock::time_point now) {
        ++m_frames;
        const double span = std::chrono::duration<double>(now - m_start).count();
        if (span >= 0.5) {
            m_stats.fps = m_frames / span;
            m_stats.frameMs = 1000.0 * span / m_frames;
            m_frames = 0;
            m_start = now;
        }
    }
    const FrameStats& stats() const { return m_stats; }

private:
    Clock::time_point m_start = Clock::now();
    int m_frames = 0;
    FrameStats m_stats;
};

}  // namespace

int runGui(const GuiOptions& o) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((display == nullptr || display[0] == '\0') && (wayland == nullptr || wayland[0] == '\0')) throw InputError(kNoDisplay);

    sim::Scenario scenario = loadGuiScenario(o.scenarioPath, o.setup);
    // A piece named on the command line that is not there is refused before
    // a window opens, as a scenario is (a damaged one is reported in the
    // window: decoding it takes the loader's time).
    // (Not for a kiosk, which waits for its pieces: a stick may not be in yet.)
    if (o.music && !o.kiosk) requireInputFile(*o.music);
    // The kiosk's playlist and folder are checked before a window opens.
    std::optional<KioskOptions> kiosk;
    if (o.kiosk) {
        KioskOptions k;
        if (o.music) {
            k.playlist = {*o.music};
        } else {
            k.playlist = musicFilesIn(o.playlist ? std::filesystem::path(*o.playlist) : sim::assetDir() / "music");
        }
        k.saveDir = o.saveTo ? std::filesystem::path(*o.saveTo) : defaultKioskDir();
        kiosk = std::move(k);
    }
    const auto paths = settingsPaths(o.config);
    GuiSettings settings;
    if (paths) {
        std::string warning;
        settings = loadSettings(paths->settings, o.config.has_value(), &warning);
        warn(warning);
    }

    // No callback yet: a failed start is reported in the one error line below.
    glfwSetErrorCallback(nullptr);
    if (!glfwInit()) {
        const char* why = nullptr;
        glfwGetError(&why);
        throw InputError(std::string("gui: could not open the display '") + (display ? display : "") + "' (" +
                         (why ? why : "unknown reason") +
                         "); run it under xvfb-run, or use 'swarmpaint screenshot [SCENARIO] --out ui.png'");
    }
    glfwSetErrorCallback(glfwError);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    // A kiosk takes the whole primary screen, unless asked for a window.
    GLFWmonitor* fullScreen = kiosk && !o.windowed ? glfwGetPrimaryMonitor() : nullptr;
    int windowWidth = settings.windowWidth, windowHeight = settings.windowHeight;
    if (fullScreen != nullptr) {
        if (const GLFWvidmode* mode = glfwGetVideoMode(fullScreen)) {
            windowWidth = mode->width;
            windowHeight = mode->height;
        }
    } else if (GLFWmonitor* screen = glfwGetPrimaryMonitor()) {
        // A size saved on a larger screen (or typed into the settings) is
        // cut to this one's work area: no control may open off-screen.
        int x = 0, y = 0, w = 0, h = 0;
        glfwGetMonitorWorkarea(screen, &x, &y, &w, &h);
        if (w >= 320 && h >= 240) {
            windowWidth = std::min(windowWidth, w);
            windowHeight = std::min(windowHeight, h);
        }
    }
    GLFWwindow* window = glfwCreateWindow(windowWidth, windowHeight, "swarmpaint", fullScreen, nullptr);
    if (window == nullptr) {
        glfwTerminate();
        throw InputError("gui: this display gives no OpenGL 3.3 core window; try 'swarmpaint screenshot --out ui.png'");
    }
    glfwMakeContextCurrent(window);
    // Benchmarks measure drawing, not the display's refresh.
    glfwSwapInterval(o.benchFrames ? 0 : 1);

    int exitCode = 0;
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    // Panels move only by their title bars: two quick clicks on a panel's
    // empty space had dragged the controls half off the screen.
    io.ConfigWindowsMoveFromTitleBarOnly = true;
    // The layout goes to the config folder, never imgui.ini in the working directory.
    std::string iniPath;
    // A kiosk's full-screen canvas is not the artist's layout: it is not saved.
    if (paths && !kiosk) {
        std::error_code ec;
        std::filesystem::create_directories(paths->layout.parent_path(), ec);
        iniPath = paths->layout.string();
        io.IniFilename = iniPath.c_str();
    } else {
        io.IniFilename = nullptr;
    }
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    try {
        render::loadGl(&glfwGetProcAddress);
        render::ImGuiRenderer renderer;
        GuiApp app(std::move(scenario), true, /*soundDevice=*/true);
        app.state().view = settings.view;
        app.state().scenario.recent = settings.recent;
        app.state().music.volume = settings.volume;
        if (o.scenarioPath) rememberRecent(app.state().scenario.recent, std::filesystem::absolute(*o.scenarioPath).string());
        // The bundled demo piece plays when nothing else is asked for.
        std::optional<std::string> music = o.music;
        if (!music && !o.noMusic && !o.scenarioPath) {
            std::error_code ec;
            const auto demo = sim::assetDir() / "music" / "bach-prelude-c-major-bwv846.mid";
            if (std::filesystem::exists(demo, ec)) music = demo.string();
        }
        app.setLive(o.live);
        if (kiosk) {
            app.setKiosk(std::move(*kiosk));
        } else if (music) {
            app.state().music.audioPath = *music;
            app.requestMusic(*music);
        }
        g_dropTarget = &app.state();
        glfwSetDropCallback(window, onDrop);
        g_stopRequested = 0;
        const auto oldInt = std::signal(SIGINT, requestStop);
        const auto oldTerm = std::signal(SIGTERM, requestStop);
        app.state().painting.savePath = settings.savePath;
        app.session().apply({.kind = Command::Kind::SetSpeed, .value = settings.speed});

        // Without a benchmark the loop is held to the monitor's refresh rate
        // even where swapping does not wait for it (Xvfb, some drivers), so
        // an idle window does not take a whole core on a shared machine.
        int refreshHz = 60;
        if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) {
            if (const GLFWvidmode* mode = glfwGetVideoMode(monitor); mode != nullptr && mode->refreshRate > 0) refreshHz = mode->refreshRate;
        }
        const auto framePeriod = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / refreshHz));
        FpsMeter meter;
        auto last = Clock::now();
        const auto benchStart = last;
        int frames = 0;
        while (!glfwWindowShouldClose(window)) {
            glfwPollEvents();
            if (g_stopRequested) break;
            const auto now = Clock::now();
            // Wall time since the last frame; a stall (window dragged) counts as at most 0.25 s.
            const double wall = std::clamp(std::chrono::duration<double>(now - last).count(), 0.0, 0.25);
            last = now;
            renderer.newFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            app.frame(wall, meter.stats());
            ImGui::Render();
            int fbWidth = 0, fbHeight = 0;
            glfwGetFramebufferSize(window, &fbWidth, &fbHeight);
            renderer.render(fbWidth, fbHeight);
            glfwSwapBuffers(window);
            if (!o.benchFrames) std::this_thread::sleep_until(now + framePeriod);
            meter.tick(Clock::now());
            if (o.benchFrames && ++frames >= *o.benchFrames) {
                const double span = std::chrono::duration<double>(Clock::now() - benchStart).count();
                std::printf("gui: %d frames in %.2f s: %.1f frames per second (%dx%d, N = %zu)\n", frames, span, frames / span,
                            fbWidth, fbHeight, app.session().sim().scenario().robots.size());
                break;
            }
        }
        std::signal(SIGINT, oldInt);
        std::signal(SIGTERM, oldTerm);
        glfwSetDropCallback(window, nullptr);
        g_dropTarget = nullptr;
        settings.view = app.state().view;
        settings.recent = app.state().scenario.recent;
        settings.volume = app.state().music.volume;
        settings.savePath = app.state().painting.savePath;
        settings.speed = app.session().speed();
        if (fullScreen == nullptr) glfwGetWindowSize(window, &settings.windowWidth, &settings.windowHeight);
        if (app.kiosk()) std::printf("kiosk: %d %s saved\n", app.kioskPaintings(), app.kioskPaintings() == 1 ? "painting" : "paintings");
    } catch (...) {
        g_dropTarget = nullptr;
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        glfwDestroyWindow(window);
        glfwTerminate();
        throw;
    }
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();   // writes the layout to the ini file
    glfwDestroyWindow(window);
    glfwTerminate();
    if (paths && !o.benchFrames) {
        std::string error;
        if (!saveSettings(paths->settings, settings, &error)) warn(error);
    }
    return exitCode;
}

int runScreenshot(const ScreenshotOptions& o) {
    sim::Scenario scenario = loadGuiScenario(o.scenarioPath, o.setup);
    std::vector<NamedPath> inputs;
    if (o.scenarioPath) inputs.push_back({"the scenario", *o.scenarioPath});
    if (o.music) inputs.push_back({"the music", *o.music});
    checkOutputs(inputs, {{"--out", o.out, ".png"}});
    HeadlessUi ui(std::move(scenario), o.width, o.height, true);
    double seconds = o.seconds;
    if (o.music) {
        ui.openMusic(*o.music);
        // The window paints as the music plays and stops at its end: so
        // does its screenshot (as render does).
        ui.frame(0.0);
        seconds = std::min(seconds, ui.state().music.durationSeconds);
    }
    ui.session().runUntil(seconds);
    ui.seekMusic(ui.session().sim().time());
    // ImGui sizes new windows over their first frames; three frames settle the layout.
    for (int i = 0; i < 3; ++i) ui.frame(0.0);
    const canvas::Image8 image = ui.screenshot();
    const auto& sim = ui.session().sim();
    canvas::PngText text = sim::runMetadata(sim);
    text.emplace_back("Software", "swarmpaint screenshot");
    canvas::writePng(o.out, image, text);
    std::fprintf(reportStream(), "wrote %s (%dx%d window after %.2f s simulated)\n", std::filesystem::absolute(o.out).c_str(), image.width,
                image.height, sim.time());

    if (o.benchFrames) {
        // Running frames: 1/60 s of simulated time each, as a 60 Hz display would ask.
        const auto start = Clock::now();
        for (int i = 0; i < *o.benchFrames; ++i) ui.frame(1.0 / 60.0);
        const double span = std::chrono::duration<double>(Clock::now() - start).count();
        std::fprintf(reportStream(), "screenshot: %d frames in %.2f s: %.1f frames per second (%dx%d off-screen, N = %zu)\n", *o.benchFrames, span,
                    *o.benchFrames / span, o.width, o.height, sim.scenario().robots.size());
    }
    return 0;
}

}  // namespace swarmpaint::app
