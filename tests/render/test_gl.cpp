// The window drawn off-screen with OSMesa (label gl): a golden screenshot of
// the whole window with a per-channel tolerance and a cap on the share of
// differing pixels, and the canvas texture against the CPU canvas.
#include "testing.hpp"

#include "swarmpaint/app/gui.hpp"
#include "swarmpaint/render/offscreen_context.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

using namespace swarmpaint;

sim::Scenario shortScenario() { return sim::loadScenario(swarmpaint::testing::sourcePath("shared/short_scenario.json").string()); }

TEST(Gl, OffscreenContextClearsAndReadsBack) {
    render::OffscreenContext gl(64, 32);
    const auto image = gl.readPixels();
    EXPECT_EQ(image.width, 64);
    EXPECT_EQ(image.height, 32);
    EXPECT_THROW(render::OffscreenContext(0, 10), std::runtime_error);
}

TEST(Gl, GuiScreenshotMatchesGolden) {
    app::HeadlessUi ui(shortScenario(), 960, 600, true);
    ui.state().view.overlays.voronoi = {true, false, false};
    ui.state().view.overlays.centroids = true;
    ui.session().runUntil(2.0);
    for (int i = 0; i < 3; ++i) ui.frame(0.0);
    const auto image = ui.screenshot();
    // Text and lines are rasterised by llvmpipe; another Mesa may move edges by a shade.
    EXPECT_TRUE(swarmpaint::testing::matchesGolden(image, "gui_short", 24, 0.01));
}

TEST(Gl, MusicWindowMatchesGolden) {
    // The bundled lament through the synth and the analysis, 4 s in: the
    // Music panel with chord, key, function, emotions, wheel and timeline.
    app::HeadlessUi ui(shortScenario(), 960, 700, true);
    ui.openMusic((std::filesystem::path(SWARMPAINT_TEST_SOURCE_DIR) / ".." / "assets" / "music" / "lament-a-minor.mid").string());
    ui.session().runUntil(4.0);
    ui.seekMusic(4.0);
    ui.state().message.clear();   // it names the file's absolute path, which depends on the checkout
    ui.state().music.audioPath.clear();   // so does the Open field
    for (int i = 0; i < 3; ++i) ui.frame(0.0);
    EXPECT_TRUE(swarmpaint::testing::matchesGolden(ui.screenshot(), "gui_music", 24, 0.01));
}

TEST(Gl, CanvasOnScreenShowsThePainting) {
    // The canvas fills its widget: the screenshot's pixel at a painted spot
    // has the painting's colour (within filtering), a blank spot is paper.
    app::HeadlessUi ui(shortScenario(), 960, 600, true);
    ui.state().view.overlays.robots = false;
    ui.session().runUntil(3.0);
    for (int i = 0; i < 3; ++i) ui.frame(0.0);
    const auto shot = ui.screenshot();
    const auto painting = ui.session().sim().canvas().toImage();
    const auto r = ui.widgets().at("canvas");
    int checked = 0;
    for (int y = 8; y < 256; y += 16) {
        for (int x = 8; x < 256; x += 16) {
            const auto* p = painting.pixel(x, y);
            // Compare only where the painting is flat (the 3x3 around it is the same).
            bool flat = true;
            for (int dy = -3; dy <= 3 && flat; ++dy)
                for (int dx = -3; dx <= 3 && flat; ++dx)
                    for (int c = 0; c < 3; ++c) flat = flat && std::abs(painting.pixel(x + dx, y + dy)[c] - p[c]) <= 2;
            if (!flat) continue;
            const int sx = static_cast<int>(r.min.x + (static_cast<float>(x) + 0.5f) / 256.0f * (r.max.x - r.min.x));
            const int sy = static_cast<int>(r.min.y + (static_cast<float>(y) + 0.5f) / 256.0f * (r.max.y - r.min.y));
            const auto* s = shot.pixel(sx, sy);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(s[c], p[c], 3) << "at canvas pixel " << x << "," << y;
            ++checked;
        }
    }
    EXPECT_GT(checked, 50);
}

TEST(Gl, ScreenshotCommandWithoutADisplay) {
    namespace fs = std::filesystem;
    const auto dir = swarmpaint::testing::scratchDir("gl-screenshot-command");
    const std::string scenario = swarmpaint::testing::sourcePath("shared/short_scenario.json").string();
    const std::string cmd = "cd '" + dir.string() + "' && env -u DISPLAY -u WAYLAND_DISPLAY XDG_CONFIG_HOME='" + dir.string() +
                            "/xdg' '" SWARMPAINT_EXE "' screenshot '" + scenario +
                            "' --seconds 1 --size 640x400 --out ui.png >/dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    const auto image = canvas::readPng((dir / "ui.png").string());
    EXPECT_EQ(image.width, 640);
    EXPECT_EQ(image.height, 400);
    // No layout file in the working directory, nor in the config folder (screenshots read no settings).
    EXPECT_FALSE(fs::exists(dir / "imgui.ini"));
    EXPECT_FALSE(fs::exists(dir / "xdg"));
}

// A screenshot asked for after the music's end shows the window where it
// stops painting, at the music's end (it had gone on painting the last chord
// for as long as --seconds said, which the window never shows).
TEST(Gl, ScreenshotCommandStopsWithTheMusic) {
    const auto dir = swarmpaint::testing::scratchDir("gl-screenshot-music-end");
    const std::string music = (std::filesystem::path(SWARMPAINT_TEST_SOURCE_DIR) / ".." / "assets" / "music" / "lament-a-minor.mid").string();
    const auto r = swarmpaint::testing::runCommand("'" SWARMPAINT_EXE "' screenshot --music '" + music +
                                                       "' --seconds 1000 --size 640x400 --out ui.png",
                                                   dir, "env -u DISPLAY -u WAYLAND_DISPLAY XDG_CONFIG_HOME='" + dir.string() + "/xdg'");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto at = r.out.find("window after ");
    ASSERT_NE(at, std::string::npos) << r.out;
    const double simulated = std::stod(r.out.substr(at + 13));
    // The piece lasts 74 s with its last notes' release: well under 1000.
    EXPECT_GT(simulated, 60.0) << r.out;
    EXPECT_LT(simulated, 90.0) << r.out;
}

}  // namespace
