#pragma once
// The commands behind the command line. Each takes parsed options and
// returns an exit code; bad input surfaces as swarmpaint::InputError.

#include <optional>
#include <string>

namespace swarmpaint::app {

struct SimulateOptions {
    std::string scenarioPath;
    std::optional<std::string> setup;       // number or file
    std::optional<double> seconds;
    std::optional<std::string> out;
    std::optional<std::string> trace;
    int traceEvery = 1;
    bool light = false;
    std::optional<int> widthPx;
    std::optional<long long> seed;
    std::optional<double> L;
    std::optional<double> trailWidth;
    bool quiet = false;
};

int runSimulate(const SimulateOptions& options);
int runListSetups();

}  // namespace swarmpaint::app

namespace swarmpaint::app {

struct AnalyzeOptions {
    std::string path;
    std::optional<std::string> lab;
    std::optional<std::string> json;
    bool online = false;
    std::optional<double> lagSeconds;
    bool quiet = false;
};

int runAnalyze(const AnalyzeOptions& options);

}  // namespace swarmpaint::app

namespace swarmpaint::app {

// swarmpaint gui / screenshot (gui_commands.cpp).
struct GuiOptions {
    std::optional<std::string> scenarioPath;   // default: the bundled demo
    std::optional<std::string> setup;          // number or file
    std::optional<std::string> config;         // settings file instead of the XDG one
    std::optional<std::string> music;          // an audio file to play from the start
    std::optional<int> benchFrames;            // draw this many frames, print the rate, quit
};

struct ScreenshotOptions {
    std::optional<std::string> scenarioPath;
    std::optional<std::string> setup;
    double seconds = 10.0;                     // simulated before the picture
    int width = 1280;                          // window pixels
    int height = 800;
    std::string out;
    std::optional<int> benchFrames;            // then draw this many running frames and print the rate
};

int runGui(const GuiOptions& options);
int runScreenshot(const ScreenshotOptions& options);

}  // namespace swarmpaint::app
