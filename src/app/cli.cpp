#include "swarmpaint/app/cli.hpp"

#include "commands.hpp"
#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/version.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <map>
#include <optional>
#include <tuple>

namespace swarmpaint::app {
namespace {

const char* const kUsage = R"(swarmpaint - a simulated robot swarm paints with coverage control

Usage:
  swarmpaint simulate SCENARIO.json [options]   paint a scenario headless into a PNG
  swarmpaint analyze FILE [options]             chords, key, functions and tempo of audio or MIDI
  swarmpaint setups                             list the paper's 13 robot setups (Table I)
  swarmpaint gui [SCENARIO.json] [options]      the artist's window: paint live, click to move the colours
  swarmpaint screenshot [SCENARIO.json] --out ui.png   the window drawn off-screen (no display needed)
  swarmpaint help [COMMAND]                     this text, or a command's options
  swarmpaint --version

Run 'swarmpaint help simulate' for the options of simulate.
A bundled scenario: assets/scenarios/demo.json. Exit codes: 0 ok, 1 internal error, 2 bad input.
)";

const char* const kSimulateUsage = R"(Usage: swarmpaint simulate SCENARIO.json [options]

Runs the scenario's robots over its colour densities at a fixed time step and
writes the painting as a PNG (the run's settings go into its text chunks).

Options:
  --out FILE         the painting (default: <scenario name>.png in this folder)
  --seconds S        simulated seconds (default: the scenario's duration_s)
  --setup N|FILE     robots, L and w from the paper's setup N (1-13) or a setup file
  --L METRES         the unicycle look-ahead L (turn rate scale 1/L), > 0
  --width W          trail width w in paper units (1/300 of the canvas width), >= 0
  --light            light painting: additive LED colour on black
  --size PIXELS      painting width in pixels (16-8192; height follows the canvas)
  --seed S           seed for random robot layouts
  --trace FILE       CSV of every robot's pose, command, masses and centroids
  --trace-every K    write every K-th step to the trace (default 1)
  --quiet            no progress bar
)";

const char* const kAnalyzeUsage = R"(Usage: swarmpaint analyze FILE [options]

Finds the chords (Harte labels), the global and local keys, each chord's
harmonic function and the tempo of an audio file (WAV, FLAC, OGG, MP3, ...)
or a Standard MIDI file.

Options:
  --lab FILE       chord segments as 'start end label' lines (seconds)
  --json FILE      everything: key, tempo_bpm, tempo_curve, beats, local_keys,
                   segments [{start, end, chord, key, function, confidence}]
  --online         decode chords causally (as for live music)
  --lag SECONDS    the online decoder's delay (default 0.5)
  --quiet          no progress bar
Without --lab or --json the segments are printed.
)";

const char* const kGuiUsage = R"(Usage: swarmpaint gui [SCENARIO.json] [options]

Opens the artist's window on a scenario (default: the bundled demo). Click or
drag on the canvas to move the colour densities; L and w act at once.
Needs a display (under no display, use 'swarmpaint screenshot').

Options:
  --setup N|FILE      robots, L and w from the paper's setup N (1-13) or a setup file
  --config FILE       settings file (default: $XDG_CONFIG_HOME/swarmpaint/settings.json,
                      else ~/.config/swarmpaint/settings.json; the layout goes beside it)
  --music FILE        play an audio file (WAV, FLAC, OGG, MP3, ...); the painting follows its
                      clock (no sound card: it plays silently, with a notice)
  --bench-frames N    draw N frames as fast as possible, print frames per second, quit
)";

const char* const kScreenshotUsage = R"(Usage: swarmpaint screenshot [SCENARIO.json] --out ui.png [options]

Draws the whole window (canvas and panels) off-screen with OSMesa after a
number of simulated seconds; no display and no GPU needed.

Options:
  --out FILE          the PNG (required)
  --setup N|FILE      robots, L and w from the paper's setup N (1-13) or a setup file
  --seconds S         simulated seconds before the picture (default 10)
  --size WxH          window size in pixels (default 1280x800; 200-8192 a side)
  --bench-frames N    then draw N running frames and print frames per second
)";

[[noreturn]] void usageError(const std::string& message) { throw InputError("", "", message); }

double parseDouble(const std::string& option, const std::string& text) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
        usageError(option + ": expected a number, got '" + text + "'");
    }
    return v;
}

long long parseInteger(const std::string& option, const std::string& text, long long lo, long long hi) {
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE) usageError(option + ": expected a whole number, got '" + text + "'");
    if (v < lo || v > hi) {
        usageError(option + ": must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + text);
    }
    return v;
}

// Walks a command's arguments: options as "--name value" or "--name=value",
// the rest positional.
class ArgWalker {
public:
    ArgWalker(const std::vector<std::string>& args, std::string command) : m_args(args), m_command(std::move(command)) {}

    // Moves to the next argument; false at the end.
    bool next() {
        if (m_i >= m_args.size()) return false;
        m_arg = m_args[m_i++];
        m_hasValue = false;
        if (m_arg.rfind("--", 0) == 0) {
            if (const auto eq = m_arg.find('='); eq != std::string::npos) {
                m_value = m_arg.substr(eq + 1);
                m_arg = m_arg.substr(0, eq);
                m_hasValue = true;
            }
        }
        return true;
    }
    const std::string& arg() const { return m_arg; }
    bool isOption() const { return m_arg.size() > 1 && m_arg[0] == '-'; }
    // The current option's value (after '=' or the next argument).
    std::string value() {
        if (m_hasValue) return m_value;
        if (m_i >= m_args.size()) usageError(m_arg + ": needs a value (see 'swarmpaint help " + m_command + "')");
        return m_args[m_i++];
    }
    // The one positional argument of the command, named `what` in messages.
    static std::string single(const std::vector<std::string>& positional, const std::string& command,
                              const std::string& what) {
        if (positional.empty()) usageError(command + ": missing " + what + " (see 'swarmpaint help " + command + "')");
        if (positional.size() > 1) usageError(command + ": one " + what + " at a time, got '" + positional[1] + "' too");
        return positional[0];
    }
    [[noreturn]] void unknown() const {
        usageError("unknown option '" + m_arg + "' for " + m_command + " (see 'swarmpaint help " + m_command + "')");
    }

private:
    const std::vector<std::string>& m_args;
    std::string m_command;
    std::size_t m_i = 0;
    std::string m_arg, m_value;
    bool m_hasValue = false;
};

int simulateCommand(const std::vector<std::string>& args) {
    SimulateOptions o;
    std::vector<std::string> positional;
    ArgWalker w(args, "simulate");
    while (w.next()) {
        const std::string& arg = w.arg();
        auto take = [&] { return w.value(); };
        if (arg == "--help" || arg == "-h") {
            std::fputs(kSimulateUsage, stdout);
            return kExitOk;
        } else if (arg == "--out" || arg == "-o") {
            o.out = take();
        } else if (arg == "--seconds") {
            const double s = parseDouble(arg, take());
            if (s <= 0.0) usageError("--seconds: must be > 0");
            o.seconds = s;
        } else if (arg == "--setup") {
            o.setup = take();
        } else if (arg == "--L") {
            const double L = parseDouble(arg, take());
            if (L <= 0.0) usageError("--L: must be > 0 metres");
            o.L = L;
        } else if (arg == "--width") {
            const double width = parseDouble(arg, take());
            if (width < 0.0) usageError("--width: must be >= 0");
            o.trailWidth = width;
        } else if (arg == "--light") {
            o.light = true;
        } else if (arg == "--size") {
            o.widthPx = static_cast<int>(parseInteger(arg, take(), 16, 8192));
        } else if (arg == "--seed") {
            o.seed = parseInteger(arg, take(), 0, 9007199254740992LL);
        } else if (arg == "--trace") {
            o.trace = take();
        } else if (arg == "--trace-every") {
            o.traceEvery = static_cast<int>(parseInteger(arg, take(), 1, 1000000));
        } else if (arg == "--quiet" || arg == "-q") {
            o.quiet = true;
        } else if (w.isOption()) {
            w.unknown();
        } else {
            positional.push_back(arg);
        }
    }
    o.scenarioPath = ArgWalker::single(positional, "simulate", "SCENARIO.json");
    return runSimulate(o);
}

int analyzeCommand(const std::vector<std::string>& args) {
    AnalyzeOptions o;
    std::vector<std::string> positional;
    ArgWalker w(args, "analyze");
    while (w.next()) {
        const std::string& arg = w.arg();
        auto take = [&] { return w.value(); };
        if (arg == "--help" || arg == "-h") {
            std::fputs(kAnalyzeUsage, stdout);
            return kExitOk;
        } else if (arg == "--lab") {
            o.lab = take();
        } else if (arg == "--json") {
            o.json = take();
        } else if (arg == "--online") {
            o.online = true;
        } else if (arg == "--lag") {
            const double lag = parseDouble(arg, take());
            if (lag < 0.0 || lag > 10.0) usageError("--lag: must be between 0 and 10 seconds");
            o.lagSeconds = lag;
        } else if (arg == "--quiet" || arg == "-q") {
            o.quiet = true;
        } else if (w.isOption()) {
            w.unknown();
        } else {
            positional.push_back(arg);
        }
    }
    o.path = ArgWalker::single(positional, "analyze", "FILE");
    return runAnalyze(o);
}

// "1280x800" -> width, height (200..8192 each).
std::pair<int, int> parseSize(const std::string& option, const std::string& text) {
    const auto x = text.find('x');
    if (x == std::string::npos) usageError(option + ": expected WIDTHxHEIGHT, got '" + text + "'");
    const auto w = parseInteger(option + " width", text.substr(0, x), 200, 8192);
    const auto h = parseInteger(option + " height", text.substr(x + 1), 200, 8192);
    return {static_cast<int>(w), static_cast<int>(h)};
}

std::optional<std::string> optionalSingle(const std::vector<std::string>& positional, const std::string& command) {
    if (positional.empty()) return std::nullopt;
    return ArgWalker::single(positional, command, "SCENARIO.json");
}

int guiCommand(const std::vector<std::string>& args) {
    GuiOptions o;
    std::vector<std::string> positional;
    ArgWalker w(args, "gui");
    while (w.next()) {
        const std::string& arg = w.arg();
        if (arg == "--help" || arg == "-h") {
            std::fputs(kGuiUsage, stdout);
            return kExitOk;
        } else if (arg == "--setup") {
            o.setup = w.value();
        } else if (arg == "--config") {
            o.config = w.value();
        } else if (arg == "--music") {
            o.music = w.value();
        } else if (arg == "--bench-frames") {
            o.benchFrames = static_cast<int>(parseInteger(arg, w.value(), 1, 1000000));
        } else if (w.isOption()) {
            w.unknown();
        } else {
            positional.push_back(arg);
        }
    }
    o.scenarioPath = optionalSingle(positional, "gui");
    return runGui(o);
}

int screenshotCommand(const std::vector<std::string>& args) {
    ScreenshotOptions o;
    std::vector<std::string> positional;
    ArgWalker w(args, "screenshot");
    bool haveOut = false;
    while (w.next()) {
        const std::string& arg = w.arg();
        if (arg == "--help" || arg == "-h") {
            std::fputs(kScreenshotUsage, stdout);
            return kExitOk;
        } else if (arg == "--out" || arg == "-o") {
            o.out = w.value();
            haveOut = true;
        } else if (arg == "--setup") {
            o.setup = w.value();
        } else if (arg == "--seconds") {
            const double s = parseDouble(arg, w.value());
            if (s < 0.0 || s > 86400.0) usageError("--seconds: must be between 0 and 86400");
            o.seconds = s;
        } else if (arg == "--size") {
            std::tie(o.width, o.height) = parseSize(arg, w.value());
        } else if (arg == "--bench-frames") {
            o.benchFrames = static_cast<int>(parseInteger(arg, w.value(), 1, 1000000));
        } else if (w.isOption()) {
            w.unknown();
        } else {
            positional.push_back(arg);
        }
    }
    if (!haveOut || o.out.empty()) usageError("screenshot: --out FILE is required (see 'swarmpaint help screenshot')");
    o.scenarioPath = optionalSingle(positional, "screenshot");
    return runScreenshot(o);
}

int dispatch(const std::vector<std::string>& args) {
    if (args.empty()) {
        std::fputs(kUsage, stderr);
        return kExitBadInput;
    }
    const std::string& cmd = args[0];
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (cmd == "--help" || cmd == "-h") {
        std::fputs(kUsage, stdout);
        return kExitOk;
    }
    if (cmd == "--version" || cmd == "-V") {
        std::printf("swarmpaint %s\n", versionString());
        return kExitOk;
    }
    if (cmd == "help") {
        if (rest.empty()) std::fputs(kUsage, stdout);
        else if (rest[0] == "simulate") std::fputs(kSimulateUsage, stdout);
        else if (rest[0] == "analyze") std::fputs(kAnalyzeUsage, stdout);
        else if (rest[0] == "gui") std::fputs(kGuiUsage, stdout);
        else if (rest[0] == "screenshot") std::fputs(kScreenshotUsage, stdout);
        else if (rest[0] == "setups") std::puts("Usage: swarmpaint setups\n\nLists the paper's Table I setups.");
        else usageError("help: no command '" + rest[0] + "'");
        return kExitOk;
    }
    if (cmd == "simulate") return simulateCommand(rest);
    if (cmd == "analyze" || cmd == "analyse") return analyzeCommand(rest);
    if (cmd == "gui") return guiCommand(rest);
    if (cmd == "screenshot") return screenshotCommand(rest);
    if (cmd == "setups") {
        if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
            std::puts("Usage: swarmpaint setups\n\nLists the paper's Table I setups.");
            return kExitOk;
        }
        if (!rest.empty()) usageError("setups: takes no arguments");
        return runListSetups();
    }
    usageError("unknown command '" + cmd + "' (see 'swarmpaint --help')");
}

}  // namespace

int runCli(const std::vector<std::string>& args) {
    try {
        return dispatch(args);
    } catch (const InputError& e) {
        std::fprintf(stderr, "swarmpaint: error: %s\n", e.what());
        return kExitBadInput;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "swarmpaint: error: out of memory\n");
        return kExitFailure;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "swarmpaint: internal error: %s\n", e.what());
        return kExitFailure;
    }
}

int runCli(int argc, char** argv) {
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
    return runCli(args);
}

}  // namespace swarmpaint::app
