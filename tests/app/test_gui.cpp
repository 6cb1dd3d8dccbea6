// The window without a display or a GPU: panel logic, the fixed-step
// accumulator, determinism of an untouched session, and scripted input
// through HeadlessUi (a click on the canvas moves the densities; the L
// slider changes the turn rate at once).
#include "testing.hpp"

#include "swarmpaint/app/gui.hpp"
#include "swarmpaint/render/canvas_texture.hpp"
#include "swarmpaint/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace swarmpaint;
using app::Command;
using app::HeadlessUi;
using app::InjectedInput;

sim::Scenario shortScenario() { return sim::loadScenario(swarmpaint::testing::sourcePath("shared/short_scenario.json").string()); }

constexpr int kWidth = 1100;
constexpr int kHeight = 700;

TEST(GuiPanels, SwarmEditsKeepEveryRobotPainting) {
    app::SwarmState s;
    app::resizeSwarm(s, 3);
    ASSERT_EQ(s.equipment.size(), 3u);
    EXPECT_EQ(s.equipment[2].letters(), "CMY");
    EXPECT_TRUE(app::togglePigment(s, 0, 0));   // CMY -> MY
    EXPECT_TRUE(app::togglePigment(s, 0, 1));   // MY -> Y
    EXPECT_FALSE(app::togglePigment(s, 0, 2));  // the last pigment stays
    EXPECT_EQ(s.equipment[0].letters(), "Y");
    EXPECT_FALSE(app::togglePigment(s, 7, 0));  // no such robot
    app::resizeSwarm(s, 0);
    EXPECT_EQ(s.equipment.size(), 1u);
    app::resizeSwarm(s, 1000);
    EXPECT_EQ(static_cast<int>(s.equipment.size()), app::kMaxRobots);
}

TEST(GuiPanels, CentringMovesTheMassCentreOnly) {
    coverage::DensityField f;
    f[0].terms.push_back({Vec2(2, 2), Vec2(1, 1), 1.0});
    f[2].terms.push_back({Vec2(6, 2), Vec2(2, 1), 3.0});
    const auto c = coverage::massCentre(f);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->x(), 5.0, 1e-12);   // (1*2 + 3*6) / 4
    const auto moved = app::centredAt(f, Vec2(10, 10));
    const auto c2 = coverage::massCentre(moved);
    EXPECT_NEAR(c2->x(), 10.0, 1e-12);
    EXPECT_NEAR(c2->y(), 10.0, 1e-12);
    EXPECT_NEAR((moved[2].terms[0].mean - moved[0].terms[0].mean).x(), 4.0, 1e-12);   // shape kept
    EXPECT_EQ(moved[2].terms[0].sigma, f[2].terms[0].sigma);
    EXPECT_FALSE(coverage::massCentre(coverage::DensityField{}));
}

TEST(GuiSession, AccumulatorStepsAtTheFixedRate) {
    app::GuiSession s(shortScenario());
    int steps = 0;
    for (int i = 0; i < 60; ++i) steps += s.advance(1.0 / 60.0);   // one second of 60 Hz frames
    EXPECT_EQ(steps, 100);                                          // dt = 0.01 s
    EXPECT_NEAR(s.sim().time(), 1.0, 1e-9);
    // A stalled frame is capped, not caught up.
    EXPECT_EQ(s.advance(5.0), s.maxStepsPerAdvance());
    s.apply({.kind = Command::Kind::SetPaused, .flag = true});
    EXPECT_EQ(s.advance(1.0), 0);
    s.apply({.kind = Command::Kind::StepOnce});
    EXPECT_EQ(s.sim().stepIndex(), 100 + s.maxStepsPerAdvance() + 1);
}

TEST(GuiSession, UntouchedSessionPaintsWhatSimulatePaints) {
    // Frames of uneven length: the painting depends on simulated time only.
    app::GuiSession s(shortScenario());
    const double frames[] = {0.016, 0.033, 0.007, 0.1, 0.016};
    for (int i = 0; i < 40; ++i) s.advance(frames[i % 5]);
    sim::Simulation reference(shortScenario());
    while (reference.stepIndex() < s.sim().stepIndex()) reference.step();
    EXPECT_EQ(reference.stateDigest(), s.sim().stateDigest());
}

TEST(GuiSession, DirtyRectanglesCoverEveryPaintedPixel) {
    // Converting only the reported rectangles each frame must give the same
    // picture as converting the whole canvas at the end.
    app::GuiSession s(shortScenario());
    render::CanvasConverter partial, full;
    bool wholeCanvas = false;
    for (int frame = 0; frame < 90; ++frame) {
        s.advance(1.0 / 60.0);
        const auto rects = s.takeDirty(wholeCanvas);
        if (wholeCanvas) {
            partial.reset(s.sim().canvas());
            partial.convert(s.sim().canvas(), {0, 0, 256, 256});
        }
        for (const auto& r : rects) partial.convert(s.sim().canvas(), r);
    }
    full.reset(s.sim().canvas());
    full.convert(s.sim().canvas(), {0, 0, 256, 256});
    EXPECT_EQ(partial.rgba(), full.rgba());
}

TEST(GuiSession, DisplayConversionIsWithinOneByteOfThePng) {
    sim::Simulation sim(shortScenario());
    sim.runUntil(1.0);
    render::CanvasConverter c;
    c.reset(sim.canvas());
    c.convert(sim.canvas(), {0, 0, 256, 256});
    const auto png = sim.canvas().toImage();
    int worst = 0;
    for (std::size_t i = 0; i < 256u * 256u; ++i) {
        for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(int(c.rgba()[4 * i + ch]) - int(png.rgb[3 * i + ch])));
    }
    EXPECT_LE(worst, 1);
}

TEST(GuiSession, BadCommandsGiveNoticesNotCrashes) {
    app::GuiSession s(shortScenario());
    EXPECT_FALSE(s.apply({.kind = Command::Kind::SetL, .value = -1.0}).empty());
    EXPECT_DOUBLE_EQ(s.sim().scenario().L, 1.0);
    EXPECT_FALSE(s.apply({.kind = Command::Kind::ApplySetup, .number = 99}).empty());
    EXPECT_FALSE(s.apply({.kind = Command::Kind::Save, .text = "/no/such/folder/x.png"}).empty());
    Command empty{.kind = Command::Kind::ApplySwarm};
    empty.equipment = {PigmentSet(1), PigmentSet()};
    EXPECT_NE(s.apply(empty).find("pigment"), std::string::npos);
    EXPECT_EQ(s.sim().equipment().size(), 6u);
}

TEST(GuiSession, PresetsAndSwarmEditsRestart) {
    app::GuiSession s(shortScenario());
    s.advance(0.5);
    s.apply({.kind = Command::Kind::ApplySetup, .number = 3});
    EXPECT_EQ(s.sim().equipment().size(), 12u);
    EXPECT_EQ(s.sim().stepIndex(), 0);
    Command c{.kind = Command::Kind::ApplySwarm};
    c.equipment = {PigmentSet(1), PigmentSet(2), PigmentSet(4)};
    s.apply(c);
    EXPECT_EQ(s.sim().equipment().size(), 3u);
    EXPECT_EQ(s.sim().equipment()[1].letters(), "M");
}

InjectedInput at(app::ScreenPoint p, bool down) { return {.mouse = p, .leftDown = down}; }

// A click at p: the pointer there, pressed, released (a frame each).
void click(HeadlessUi& ui, app::ScreenPoint p) {
    ui.frame(0.0, at(p, false));
    ui.frame(0.0, at(p, true));
    ui.frame(0.0, at(p, false));
}

// The canvas widget's point for a position in metres.
app::ScreenPoint canvasPoint(const HeadlessUi& ui, const Vec2& metres, const Rect& area) {
    const auto& r = ui.widgets().at("canvas");
    return {r.min.x + static_cast<float>((metres.x() - area.min.x()) / area.width()) * (r.max.x - r.min.x),
            r.min.y + static_cast<float>((area.max.y() - metres.y()) / area.height()) * (r.max.y - r.min.y)};
}

TEST(GuiInteraction, ClickAndDragOnTheCanvasMoveTheDensities) {
    HeadlessUi ui(shortScenario(), kWidth, kHeight, false);
    ui.frame(0.0);
    const Rect area = ui.session().sim().scenario().canvas;
    const Vec2 target(4.0, 15.0);
    ui.frame(0.0, at(canvasPoint(ui, target, area), false));   // hover
    ui.frame(0.01, at(canvasPoint(ui, target, area), true));   // press; the step comes first, the command after
    ASSERT_TRUE(ui.session().heldCentre());
    EXPECT_NEAR(ui.session().heldCentre()->x(), target.x(), 0.05);
    EXPECT_NEAR(ui.session().heldCentre()->y(), target.y(), 0.05);
    ui.frame(0.01, at(canvasPoint(ui, target, area), true));   // this step uses the held centre
    auto c = coverage::massCentre(ui.session().sim().densities());
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->x(), target.x(), 0.05);
    EXPECT_NEAR(c->y(), target.y(), 0.05);

    const Vec2 dragged(15.0, 6.0);
    ui.frame(0.0, at(canvasPoint(ui, dragged, area), true));   // drag
    ui.frame(0.01, at(canvasPoint(ui, dragged, area), true));
    c = coverage::massCentre(ui.session().sim().densities());
    EXPECT_NEAR(c->x(), dragged.x(), 0.05);
    EXPECT_NEAR(c->y(), dragged.y(), 0.05);

    ui.frame(0.0, at(canvasPoint(ui, dragged, area), false));  // release: held until released
    EXPECT_FALSE(ui.session().heldCentre());
    ui.frame(0.01);
    c = coverage::massCentre(ui.session().sim().densities());
    const auto own = coverage::massCentre(ui.session().scenario().densitiesAt(ui.session().sim().time() - 0.01));
    EXPECT_NEAR(c->x(), own->x(), 1e-9);   // the scenario's own densities again
}

TEST(GuiInteraction, HoldUntilNextChordKeepsTheCentreAfterRelease) {
    HeadlessUi ui(shortScenario(), kWidth, kHeight, false);
    ui.state().view.hold = app::HoldMode::UntilNextChord;
    ui.frame(0.0);
    const app::ScreenPoint p = ui.widgets().at("canvas").centre();
    ui.frame(0.0, at(p, false));
    ui.frame(0.0, at(p, true));
    ui.frame(0.0, at(p, false));
    ASSERT_TRUE(ui.session().heldCentre());
    ui.session().onChordChange();   // the music hook lets go
    EXPECT_FALSE(ui.session().heldCentre());
}

TEST(GuiInteraction, TheLSliderChangesTheTurnRateAtOnce) {
    // Two windows in lock step; in one the user drags L from 1 m to about 5 m.
    HeadlessUi moved(shortScenario(), kWidth, kHeight, false);
    HeadlessUi still(shortScenario(), kWidth, kHeight, false);
    for (int i = 0; i < 30; ++i) {
        moved.frame(1.0 / 60.0);
        still.frame(1.0 / 60.0);
    }
    const auto slider = moved.widgets().at("L");
    // 0.2..10 m on a log scale: 82 % of the way is about 5 m (the grab's padding moves it up a little).
    const app::ScreenPoint p{slider.min.x + 0.82f * (slider.max.x - slider.min.x), slider.centre().y};
    moved.frame(0.0, at(p, false));
    moved.frame(0.0, at(p, true));
    moved.frame(0.0, at(p, false));
    const double L = moved.session().sim().scenario().L;
    EXPECT_GT(L, 3.5);
    EXPECT_LT(L, 10.0);
    EXPECT_DOUBLE_EQ(moved.state().painting.L, L);

    // One step each from the same poses: omega = (1/L) [-sin, cos] . u, so omega * L agrees.
    moved.frame(0.01);
    still.frame(0.01);
    const auto& a = moved.session().sim().commands();
    const auto& b = still.session().sim().commands();
    ASSERT_EQ(a.size(), b.size());
    int compared = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::abs(b[i].turnRate) < 1e-6 || std::abs(b[i].turnRate) >= 29.9) continue;   // none or saturated
        EXPECT_NEAR(a[i].turnRate * L, b[i].turnRate * 1.0, 1e-9 * std::abs(b[i].turnRate));
        EXPECT_LT(std::abs(a[i].turnRate), std::abs(b[i].turnRate));
        ++compared;
    }
    EXPECT_GT(compared, 0);
}

TEST(GuiInteraction, PanelsRunWithoutAGpuAndButtonsWork) {
    HeadlessUi ui(shortScenario(), kWidth, kHeight, false);
    ui.frame(0.0);
    const app::ScreenPoint pause = ui.widgets().at("pause").centre();
    ui.frame(0.0, at(pause, false));
    ui.frame(0.0, at(pause, true));
    ui.frame(0.0, at(pause, false));
    EXPECT_TRUE(ui.session().paused());
    ui.frame(1.0);
    EXPECT_EQ(ui.session().sim().stepIndex(), 0);
    const app::ScreenPoint setup = ui.widgets().at("setup 3").centre();
    ui.frame(0.0, at(setup, false));
    ui.frame(0.0, at(setup, true));
    ui.frame(0.0, at(setup, false));
    EXPECT_EQ(ui.session().sim().equipment().size(), 12u);
    EXPECT_EQ(ui.state().swarm.equipment.size(), 12u);
}

// Save PNG twice keeps both paintings: the second goes to painting-2.png
// (it wrote over the first without a word).
TEST(GuiInteraction, SavePngNeverWritesOverAnEarlierPainting) {
    const auto dir = swarmpaint::testing::scratchDir("gui-save-twice");
    HeadlessUi ui(shortScenario(), kWidth, kHeight, false);
    ui.state().painting.savePath = (dir / "painting.png").string();
    ui.frame(0.0);
    const app::ScreenPoint save = ui.widgets().at("save").centre();
    click(ui, save);
    ASSERT_TRUE(std::filesystem::exists(dir / "painting.png")) << ui.state().message;
    const std::string first = swarmpaint::testing::readFile(dir / "painting.png");
    ui.frame(0.5);   // the robots paint on
    click(ui, save);
    EXPECT_TRUE(std::filesystem::exists(dir / "painting-2.png")) << ui.state().message;
    EXPECT_EQ(swarmpaint::testing::readFile(dir / "painting.png"), first);
    EXPECT_NE(ui.state().message.find("painting-2.png"), std::string::npos) << ui.state().message;
    EXPECT_EQ(app::unusedPath((dir / "painting.png").string()), (dir / "painting-3.png").string());
    EXPECT_EQ(app::unusedPath((dir / "new.png").string()), (dir / "new.png").string());
}

}  // namespace

// Settings and layout paths (a private header of src/app).
#include "gui_settings.hpp"

#include "swarmpaint/core/error.hpp"

#include <cstdlib>
#include <fstream>

namespace {

using namespace swarmpaint;

TEST(GuiSettings, XdgFolderAndOverride) {
    const char* oldXdg = std::getenv("XDG_CONFIG_HOME");
    const std::string keep = oldXdg ? oldXdg : "";
    const char* oldHome = std::getenv("HOME");
    const std::string keepHome = oldHome ? oldHome : "";
    setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
    EXPECT_EQ(app::configDir()->string(), "/tmp/xdg-test/swarmpaint");
    EXPECT_EQ(app::settingsPaths(std::nullopt)->layout.string(), "/tmp/xdg-test/swarmpaint/imgui.ini");
    // A relative XDG_CONFIG_HOME is invalid by the spec: fall back to ~/.config.
    setenv("XDG_CONFIG_HOME", "relative", 1);
    setenv("HOME", "/home/painter", 1);
    EXPECT_EQ(app::configDir()->string(), "/home/painter/.config/swarmpaint");
    const auto over = app::settingsPaths(std::string("/tmp/my.json"));
    EXPECT_EQ(over->settings.string(), "/tmp/my.json");
    EXPECT_EQ(over->layout.string(), "/tmp/my.json.imgui.ini");
    if (oldXdg) setenv("XDG_CONFIG_HOME", keep.c_str(), 1);
    else unsetenv("XDG_CONFIG_HOME");
    if (oldHome) setenv("HOME", keepHome.c_str(), 1);
    else unsetenv("HOME");
}

TEST(GuiSettings, RoundTripAndBrokenFiles) {
    const auto dir = swarmpaint::testing::scratchDir("gui-settings");
    app::GuiSettings s;
    s.view.overlays.voronoi = {false, true, true};
    s.view.overlays.heatmap = true;
    s.view.hold = app::HoldMode::UntilNextChord;
    s.speed = 2.0;
    s.recent = {"/a.json", "/b.json"};
    s.volume = 0.3;
    s.windowWidth = 1400;
    std::string error;
    ASSERT_TRUE(app::saveSettings(dir / "sub" / "settings.json", s, &error)) << error;
    const auto back = app::loadSettings(dir / "sub" / "settings.json", true, nullptr);
    EXPECT_EQ(back.view.overlays.voronoi, s.view.overlays.voronoi);
    EXPECT_TRUE(back.view.overlays.heatmap);
    EXPECT_EQ(back.view.hold, app::HoldMode::UntilNextChord);
    EXPECT_DOUBLE_EQ(back.speed, 2.0);
    EXPECT_EQ(back.recent, s.recent);
    EXPECT_DOUBLE_EQ(back.volume, 0.3);
    EXPECT_EQ(back.windowWidth, 1400);
    // Missing: defaults, no fuss.
    EXPECT_DOUBLE_EQ(app::loadSettings(dir / "none.json", true, nullptr).speed, 1.0);
    // Broken: an error for --config, a warning otherwise.
    std::ofstream(dir / "broken.json") << "{\"speed\": ";
    EXPECT_THROW(app::loadSettings(dir / "broken.json", true, nullptr), InputError);
    std::string warning;
    EXPECT_DOUBLE_EQ(app::loadSettings(dir / "broken.json", false, &warning).speed, 1.0);
    EXPECT_FALSE(warning.empty());
    std::ofstream(dir / "odd.json") << "{\"hold\": \"forever\"}";
    EXPECT_THROW(app::loadSettings(dir / "odd.json", true, nullptr), InputError);
}

TEST(GuiInteraction, DroppedScenariosOpenAndAreRemembered) {
    app::HeadlessUi ui(shortScenario(), kWidth, kHeight, false);
    ui.frame(0.0);
    ui.state().scenario.dropped = {"/no/such/scenario.json"};
    ui.frame(0.0);
    EXPECT_NE(ui.state().message.find("open failed"), std::string::npos);
    EXPECT_EQ(ui.session().sim().equipment().size(), 6u);
    EXPECT_TRUE(ui.state().scenario.recent.empty());
    const std::string jump = swarmpaint::testing::sourcePath("shared/jump_scenario.json").string();
    ui.state().scenario.dropped = {jump};
    ui.frame(0.0);
    EXPECT_EQ(ui.session().scenario().sourceFile.empty(), false);
    ASSERT_EQ(ui.state().scenario.recent.size(), 1u);
    EXPECT_EQ(ui.state().scenario.recent[0], jump);
    std::vector<std::string> recent;
    for (int i = 0; i < 12; ++i) app::rememberRecent(recent, std::to_string(i % 10));
    EXPECT_EQ(recent.size(), app::kMaxRecent);
    EXPECT_EQ(recent[0], "1");
}

}  // namespace

#include "swarmpaint/app/music_run.hpp"
#include "swarmpaint/mapping/palette.hpp"
#include "swarmpaint/music/chord.hpp"
#include "swarmpaint/music/midi_file.hpp"
#include "swarmpaint/sim/assets.hpp"

#include <chrono>
#include <thread>

namespace {

using namespace swarmpaint;

std::string demoMusic() { return (std::filesystem::path(SWARMPAINT_TEST_SOURCE_DIR) / ".." / "assets" / "music" / "lament-a-minor.mid").string(); }

TEST(GuiMusic, ThePieceDrivesDensitiesLAndThePanels) {
    // Tall enough for the Music section to be on screen (a click needs it visible).
    app::HeadlessUi ui(shortScenario(), kWidth, 1400, false);
    ui.openMusic(demoMusic());
    ui.frame(0.0);
    ASSERT_TRUE(ui.state().music.available);
    EXPECT_TRUE(ui.state().music.loaded);
    EXPECT_FALSE(ui.state().music.playing);   // headless: paused until a frame or a seek says otherwise
    // ... and the panels say the same: the file in its field, no "playing" in the status.
    EXPECT_EQ(ui.state().music.audioPath, demoMusic());
    EXPECT_EQ(ui.state().message.rfind("painting " + demoMusic() + " on the simulated clock", 0), 0u) << ui.state().message;
    EXPECT_FALSE(ui.state().music.timeline.empty());
    EXPECT_EQ(ui.session().sim().stepIndex(), 0);

    // The player's position is the clock: two seconds of music, two seconds painted
    // (a jump forward paints its last 0.25 s).
    ui.seekMusic(0.2);
    ui.frame(0.0);
    EXPECT_EQ(ui.session().sim().stepIndex(), 20);
    EXPECT_NEAR(ui.session().musicTime(), 0.2, 1e-9);
    ui.seekMusic(2.0);
    ui.frame(0.0);
    EXPECT_EQ(ui.session().sim().stepIndex(), 20 + ui.session().maxStepsPerAdvance());
    EXPECT_NEAR(ui.session().musicTime(), 2.0, 1e-9);
    // A seek back paints nothing; the painter replays from there.
    ui.seekMusic(1.0);
    ui.frame(0.0);
    EXPECT_EQ(ui.session().sim().stepIndex(), 20 + ui.session().maxStepsPerAdvance());
    EXPECT_NEAR(ui.session().musicTime(), 1.0, 1e-9);

    // The densities and L are the painter's.
    const auto* painter = ui.session().painter();
    ASSERT_NE(painter, nullptr);
    coverage::DensityField expected;
    painter->densities(expected);
    const auto a = coverage::massCentre(expected), b = coverage::massCentre(ui.session().sim().densities());
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->x(), b->x(), 1e-9);
    EXPECT_DOUBLE_EQ(ui.session().sim().scenario().L, painter->effectiveL(ui.session().userL()));
    // The panel shows what is painted.
    ASSERT_TRUE(painter->state().chord);
    EXPECT_EQ(ui.state().music.chord, music::toHarte(painter->state().chord->chord));
    EXPECT_EQ(ui.state().music.emotions.size(), painter->state().emotions.size());
    EXPECT_GT(ui.state().music.tempoBpm, 0.0);
}

TEST(GuiMusic, UntouchedWindowPaintsWhatRenderPaints) {
    // The window's music clock in uneven frames (none longer than 0.25 s)
    // against MusicRun, the driver of `swarmpaint render`: the same steps at
    // the same music times, so the same robots and pixels, bit for bit.
    app::HeadlessUi ui(shortScenario(), kWidth, kHeight, false);
    ui.openMusic(demoMusic());
    const double frames[] = {0.016, 0.033, 0.007, 0.2, 0.016};
    double t = 0.0;
    for (int i = 0; i < 60; ++i) {
        t += frames[i % 5];
        ui.seekMusic(t);
        ui.frame(0.0);
    }
    app::MusicLoadOptions options;
    options.viaAudio = true;
    const app::LoadedMusic music = app::loadMusic(demoMusic(), options);
    mapping::MusicPainter painter(mapping::MappingSettings{},
                                  app::bundledPalette(),
                                  shortScenario().canvas);
    painter.setMusic(music.analysis);
    app::MusicRun run(shortScenario(), painter);
    while (run.simulation().stepIndex() < ui.session().sim().stepIndex()) run.step();
    EXPECT_GT(run.simulation().stepIndex(), 300);   // 3.3 s of music
    EXPECT_EQ(run.simulation().stateDigest(), ui.session().sim().stateDigest());
}

TEST(GuiMusic, AClickHoldsThePaintersCentre) {
    app::HeadlessUi ui(shortScenario(), kWidth, kHeight, false);
    ui.openMusic(demoMusic());
    ui.frame(0.0);
    const Rect area = ui.session().sim().scenario().canvas;
    const Vec2 target(5.0, 15.0);
    ui.frame(0.0, at(canvasPoint(ui, target, area), false));
    ui.frame(0.0, at(canvasPoint(ui, target, area), true));
    ui.seekMusic(0.5);
    ui.frame(0.0, at(canvasPoint(ui, target, area), true));
    EXPECT_TRUE(ui.session().painter()->state().centreHeld);
    EXPECT_NEAR(ui.session().painter()->state().centre.x(), target.x(), 0.05);
    ui.frame(0.0, at(canvasPoint(ui, target, area), false));   // released: the painter follows the music again
    ui.seekMusic(0.6);
    ui.frame(0.0);
    EXPECT_FALSE(ui.session().painter()->state().centreHeld);
}

// At the end of the piece the window stops saying it plays: the button
// reads Play and the status "finished" (they had said Pause and "playing"),
// and Play then plays the piece again from its start.
TEST(GuiMusic, ThePieceEndsAndPlayPlaysItAgain) {
    app::HeadlessUi ui(shortScenario(), kWidth, kHeight, false);
    ui.openMusic(demoMusic());
    ui.state().message = "playing " + demoMusic();
    ui.frame(0.0);
    const double duration = ui.state().music.durationSeconds;
    ASSERT_GT(duration, 1.0);
    const app::ScreenPoint play = ui.widgets().at("play music").centre();
    click(ui, play);
    ASSERT_TRUE(ui.state().music.playing);
    ui.seekMusic(duration);   // to the end
    ui.frame(0.0);
    EXPECT_FALSE(ui.state().music.playing);
    EXPECT_EQ(ui.state().message.rfind("finished ", 0), 0u) << ui.state().message;
    click(ui, play);
    EXPECT_TRUE(ui.state().music.playing);
    EXPECT_LT(ui.state().music.positionSeconds, 1.0);
}

TEST(GuiMusic, DroppedMusicLoadsOnAWorkerThread) {
    app::HeadlessUi ui(shortScenario(), kWidth, kHeight, false);
    ui.frame(0.0);
    auto untilLoaded = [&ui] {
        for (int i = 0; i < 1000 && (ui.frame(0.0), ui.state().music.loading); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        ui.frame(0.0);
    };
    ui.state().scenario.dropped = {"/no/such/piece.ogg"};   // not JSON: music
    ui.frame(0.0);
    untilLoaded();
    EXPECT_NE(ui.state().message.find("open failed"), std::string::npos) << ui.state().message;
    EXPECT_FALSE(ui.state().music.loaded);
    ui.state().scenario.dropped = {demoMusic()};
    ui.frame(0.0);
    EXPECT_TRUE(ui.state().music.loading);
    untilLoaded();
    EXPECT_TRUE(ui.state().music.loaded) << ui.state().message;
    EXPECT_TRUE(ui.state().music.available);
}

// The gallery kiosk: the playlist plays through and wraps, each finished
// painting is saved, a broken piece is skipped, and a playlist of nothing
// playable gives up with one notice instead of looping.
TEST(GuiKiosk, PlaysThePlaylistSavesEachPaintingAndSkipsBrokenPieces) {
    const auto dir = swarmpaint::testing::scratchDir("gui-kiosk");
    auto piece = [&](const char* name, std::vector<int> chord) {
        music::MidiFile m;
        for (int p : chord) m.notes.push_back({0.0, 0.6, p, 90, 0, 0});
        m.duration = 0.6;
        music::writeMidiFile((dir / name).string(), m);
        return (dir / name).string();
    };
    const std::string a = piece("a.mid", {60, 64, 67});
    { std::ofstream(dir / "b.mid") << "not a MIDI file"; }
    const std::string c = piece("c.mid", {57, 60, 64});
    EXPECT_EQ(app::musicFilesIn(dir), (std::vector<std::string>{a, (dir / "b.mid").string(), c}));

    app::HeadlessUi ui(shortScenario(), kWidth, kHeight, false);
    app::KioskOptions k;
    k.playlist = app::musicFilesIn(dir);
    k.saveDir = dir / "paintings";
    k.showSeconds = 0.1;
    ui.setKiosk(k);
    ASSERT_TRUE(std::filesystem::is_directory(k.saveDir));
    // The silent player keeps wall-clock time: run frames until two paintings
    // (a, then c after skipping b) and the wrap back to a are done.
    const auto start = std::chrono::steady_clock::now();
    bool sawSkip = false;
    while (ui.kioskPaintings() < 3 && std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
        ui.frame(1.0 / 60.0);
        sawSkip = sawSkip || ui.state().message.find("b.mid") != std::string::npos;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_EQ(ui.kioskPaintings(), 3);
    EXPECT_TRUE(sawSkip);
    EXPECT_TRUE(std::filesystem::exists(k.saveDir / "0001-a.png"));
    EXPECT_TRUE(std::filesystem::exists(k.saveDir / "0002-c.png"));
    EXPECT_TRUE(std::filesystem::exists(k.saveDir / "0003-a.png"));
    // Each painting shows its own piece's paint.
    const auto first = canvas::readPng((k.saveDir / "0001-a.png").string());
    EXPECT_EQ(first.width, ui.session().sim().canvas().spec().widthPx);

    // A kiosk started again on the same folder numbers on from the last
    // painting there and leaves the earlier ones as they were (a restart
    // each morning had written over the days before).
    EXPECT_EQ(app::lastKioskNumber(k.saveDir), 3);
    const std::string firstBytes = swarmpaint::testing::readFile(k.saveDir / "0001-a.png");
    {
        std::ofstream(k.saveDir / "notes.png") << "x";            // not a kiosk name: not counted
        std::ofstream(k.saveDir / "0012-x.txt") << "x";           // not a PNG: not counted
        std::ofstream(k.saveDir / "20261222-photo.png") << "x";   // a date, not a number of ours
    }
    EXPECT_EQ(app::lastKioskNumber(k.saveDir), 3);
    app::HeadlessUi again(shortScenario(), kWidth, kHeight, false);
    again.setKiosk(k);
    const auto restart = std::chrono::steady_clock::now();
    while (again.kioskPaintings() < 1 && std::chrono::steady_clock::now() - restart < std::chrono::seconds(60)) {
        again.frame(1.0 / 60.0);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_TRUE(std::filesystem::exists(k.saveDir / "0004-a.png"));
    EXPECT_EQ(swarmpaint::testing::readFile(k.saveDir / "0001-a.png"), firstBytes);
    EXPECT_EQ(app::lastKioskNumber(k.saveDir), 4);
    EXPECT_EQ(app::lastKioskNumber(dir / "no-such-folder"), 0);

    app::HeadlessUi broken(shortScenario(), kWidth, kHeight, false);
    app::KioskOptions nothing;
    nothing.playlist = {(dir / "b.mid").string(), (dir / "missing.mid").string()};
    nothing.saveDir = dir / "none";
    broken.setKiosk(nothing);
    for (int i = 0; i < 400 && broken.state().message.find("kiosk: none") == std::string::npos; ++i) {
        broken.frame(1.0 / 60.0);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_NE(broken.state().message.find("kiosk: none of the 2 pieces could be played"), std::string::npos)
        << broken.state().message;
    EXPECT_NE(broken.state().message.find("trying again in 60 s"), std::string::npos) << broken.state().message;
    EXPECT_EQ(broken.kioskPaintings(), 0);
    // After the wait it tries again: a piece that has become readable plays.
    piece("b.mid", {62, 65, 69});
    broken.frame(app::kKioskRetrySeconds + 1.0);
    const auto retry = std::chrono::steady_clock::now();
    while (broken.kioskPaintings() < 1 && std::chrono::steady_clock::now() - retry < std::chrono::seconds(60)) {
        broken.frame(1.0 / 60.0);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_EQ(broken.kioskPaintings(), 1) << broken.state().message;
    EXPECT_THROW(app::musicFilesIn(dir / "none"), InputError);   // a folder without music
}

// Live analysis (gui --live): the piece is heard, not read ahead. Samples go
// through the ring to the analysis thread; decided chords reach the painter,
// the panels and the timeline while it plays.
TEST(GuiLive, ChordsArriveWhileThePiecePlays) {
    const auto dir = swarmpaint::testing::scratchDir("gui-live");
    music::MidiFile m;
    const std::vector<std::vector<int>> chords = {{48, 60, 64, 67}, {43, 59, 62, 67}};
    for (int k = 0; k < 4; ++k) {
        for (int p : chords[static_cast<std::size_t>(k) % 2]) m.notes.push_back({1.0 * k, 1.0 * k + 0.95, p, 90, 0, 0});
    }
    m.duration = 4.0;
    music::writeMidiFile((dir / "live.mid").string(), m);

    app::HeadlessUi ui(shortScenario(), kWidth, kHeight, false);
    ui.setLive(true);
    ui.state().scenario.dropped = {(dir / "live.mid").string()};
    const auto start = std::chrono::steady_clock::now();
    // The silent player keeps wall-clock time: frames for the piece's 4 s and a little more.
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(30)) {
        ui.frame(1.0 / 60.0);
        if (ui.state().music.loaded && ui.state().music.positionSeconds >= 3.9 && ui.state().music.timeline.size() >= 2) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(ui.state().music.loaded) << ui.state().message;
    EXPECT_GE(ui.state().music.timeline.size(), 2u);           // decided while playing
    const auto* painter = ui.session().painter();
    ASSERT_NE(painter, nullptr);
    EXPECT_FALSE(painter->events().empty());
    EXPECT_TRUE(ui.state().music.available);
    EXPECT_NE(ui.state().music.chord, "N");
    EXPECT_GT(ui.session().musicTime(), 1.0);   // the painting went on meanwhile
}

}  // namespace
