// `swarmpaint gui` and `swarmpaint screenshot` as a user meets them: no
// display gives one clear line and exit 2; bad options exit 2; a screenshot
// (tests/render/test_gl.cpp) is written with no display.
#include "testing.hpp"

#include "swarmpaint/canvas/image.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <algorithm>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

using Result = swarmpaint::testing::CommandResult;

Result run(const std::string& args, const fs::path& dir) {
    // No display, and a config folder inside the scratch directory.
    return swarmpaint::testing::runCommand("'" SWARMPAINT_EXE "' " + args, dir,
                                           "env -u DISPLAY -u WAYLAND_DISPLAY XDG_CONFIG_HOME='" + dir.string() + "/xdg'");
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(GuiCli, NoDisplaySaysSoAndSuggestsScreenshot) {
    const auto dir = swarmpaint::testing::scratchDir("gui-cli-nodisplay");
    const Result r = run("gui", dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("swarmpaint screenshot"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err), 1);
}

TEST(GuiCli, BadOptionsExitTwo) {
    const auto dir = swarmpaint::testing::scratchDir("gui-cli-bad");
    for (const std::string args : {"screenshot", "screenshot --out", "screenshot --size 10x10 --out a.png",
                                   "screenshot --size big --out a.png", "screenshot no-such.json --out a.png",
                                   "screenshot --seconds -1 --out a.png", "screenshot --setup 99 --out a.png",
                                   "screenshot --out /no/such/folder/a.png", "gui --bench-frames 0", "gui --frobnicate",
                                   "gui a.json b.json", "gui --music x.mid --no-music",
                                   "screenshot --music /no/such.mid --out a.png", "gui --playlist .", "gui --windowed",
                                   "gui --kiosk --no-music", "gui --kiosk --playlist . --music x.mid"}) {
        const Result r = run(args, dir);
        EXPECT_EQ(r.code, 2) << args << ": " << r.err;
        EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "a.png"));
}

// A piece on the command line that is not there is refused before a window
// opens, as a missing scenario is (it opened the window with the error in it).
TEST(GuiCli, AMissingPieceIsRefusedBeforeTheWindow) {
    const auto dir = swarmpaint::testing::scratchDir("gui-cli-missing-music");
    // A display that is named but never reached: the file is checked first.
    const Result r = swarmpaint::testing::runCommand("'" SWARMPAINT_EXE "' gui --music no-such.wav", dir,
                                                     "env DISPLAY=:4242 XDG_CONFIG_HOME='" + dir.string() + "/xdg'");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no-such.wav: no such file"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST(GuiCli, HelpNamesTheCommands) {
    const auto dir = swarmpaint::testing::scratchDir("gui-cli-help");
    EXPECT_EQ(run("help gui", dir).code, 0);
    EXPECT_EQ(run("screenshot --help", dir).code, 0);
}

}  // namespace
