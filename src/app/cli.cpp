#include "swarmpaint/app/cli.hpp"

#include "commands.hpp"
#include "swarmpaint/app/music_run.hpp"
#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/file.hpp"
#include "swarmpaint/core/version.hpp"
#include "swarmpaint/sim/scenario.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>

namespace swarmpaint::app {
namespace {

const char* const kUsage = R"(swarmpaint - a simulated robot swarm paints with coverage control

Usage:
  swarmpaint simulate SCENARIO.json [options]   paint a scenario headless into a PNG
  swarmpaint render MUSIC [options]             paint a piece of music (audio or MIDI) into a PNG
  swarmpaint gallery MUSIC [options]            the piece painted by each of the 13 setups, side by side
  swarmpaint analyze FILE [options]             chords, key, functions and tempo of audio or MIDI
  swarmpaint synth MIDI --out FILE.wav          play a MIDI file through the built-in piano synth
  swarmpaint wheel --out FILE.png [--key K]     draw the chord wheel: where each chord paints, in which colours
  swarmpaint setups                             list the paper's 13 robot setups (Table I)
  swarmpaint gui [SCENARIO.json|MUSIC] [options]   the artist's window: paint live, click to move the colours
  swarmpaint screenshot [SCENARIO.json|MUSIC] --out ui.png   the window drawn off-screen (no display needed)
  swarmpaint help [COMMAND]                     this text, or a command's options
  swarmpaint --version

Run 'swarmpaint help COMMAND' for a command's options.
Bundled music: assets/music/*.mid; a bundled scenario: assets/scenarios/demo.json. Exit codes: 0 ok, 1 internal error, 2 bad input.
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
  --json FILE      everything: key, tempo_bpm, tempo_curve, beats (at the
                   tempo's level; none before the music, after it or in a
                   silence of 4 s or more), local_keys, segments [{start,
                   end, chord, key, function, confidence}]; the keys are
                   null where no chord was heard at all (silence, noise,
                   drums alone, a lone pitch or an open fifth), tempo_bpm
                   0 with no beat
  --online         decode chords causally (as for live music)
  --stream         audio through the streaming analyser, block by block, as
                   live input arrives (16 s windows, decided 0.5 s behind):
                   beats and local keys as they were decided, tempo_curve
                   the tempo each update heard, tempo_bpm their median
                   over beats, key the last window's
  --lag SECONDS    the online or streaming decoder's delay (default 0.5)
  --quiet          no progress bar
  --               what follows is the FILE, even if it starts with '-'
Without --lab or --json the segments are printed (stdout), the summary
goes to stderr. An output is never left half-written, and when one of the
two cannot be written the other is not kept.
)";

const char* const kRenderUsage = R"(Usage: swarmpaint render MUSIC [options]

Analyses MUSIC (an audio file: WAV, FLAC, OGG, MP3, ...; or a Standard MIDI
file) and lets the swarm paint it: each chord's harmonic function becomes
emotions and Plutchik colours at the chord's place on the circle of fifths,
the tempo sets L. The analysis and the simulation share the music's clock;
the same input and options give the same picture, bit for bit.

Options:
  --out FILE          the painting (default: <music name>.png in this folder)
  --setup N|FILE      robots, L and w from the paper's setup N (1-13, default 9) or a file
  --seconds S         paint only the first S seconds (default: the whole piece)
  --L METRES          the user's L, which the tempo scales (default: the setup's)
  --width W           trail width w in paper units (1/300 of the canvas width)
  --paint-rate R      optical density laid per second under the brush (default 0.6)
  --light             light painting: additive LED colour on black
  --size PIXELS       painting width in pixels (16-8192, default 1024)
  --random-layout     start the robots at random (seeded) instead of on a line
  --seed S            seed for the random layout
  --mapping FILE      mapping settings (JSON; docs/mapping.md lists the fields)
  --via-audio         MIDI input: play it through the built-in synth and analyse the audio
  --online            decode chords causally, as for live music
  --trace FILE        CSV of every robot's pose, command, masses and centroids
  --trace-every K     write every K-th step to the trace (default 1)
  --video FILE        a time-lapse of the painting growing, robots shown (.mp4 or .avi)
  --video-seconds S   length of the time-lapse (default 20)
  --fps F             frames per second of the time-lapse (default 30)
  --quiet             no progress bars
)";

const char* const kGalleryUsage = R"(Usage: swarmpaint gallery MUSIC [options]

Paints MUSIC once with each of the paper's 13 setups (Table I), or the ones
given, and puts the paintings side by side with their labels, as in the
paper's setup figure.

Options:
  --out FILE          the contact sheet (default: gallery.png)
  --setups LIST       setups to paint, e.g. 1,4,5 or 1-13 (default: all)
  --tile PIXELS       width of each painting (64-2048, default 320)
  --columns C         paintings per row (default: about square)
  --seconds S, --L, --width, --paint-rate, --light, --random-layout, --seed, --mapping,
  --via-audio, --online, --quiet      as for render
)";

const char* const kSynthUsage = R"(Usage: swarmpaint synth MIDI --out FILE.wav [--quiet]

Plays a Standard MIDI file through swarmpaint's own additive piano-like
synthesiser into a mono 16-bit WAV at 44.1 kHz (what --via-audio analyses).
Every channel plays piano except General MIDI's drum channel 10, which
plays a small drum kit.
)";

const char* const kWheelUsage = R"(Usage: swarmpaint wheel --out FILE.png [--key KEY] [--size PIXELS] [--mapping FILE]

Draws the chord wheel on the canvas: the major, minor and diminished rings,
each chord at its place on the circle of fifths, coloured by the mix of the
emotions its harmonic function has in KEY (default "C major").

Options:
  --out FILE.png    where to write it (required)
  --key KEY         the key the chords are read in, e.g. "F# minor"
  --size PIXELS     width and height in pixels (200-4096, default 800)
  --mapping FILE    emotion and colour settings (JSON), as for render
)";

const char* const kGuiUsage = R"(Usage: swarmpaint gui [SCENARIO.json | MUSIC] [options]

Opens the artist's window on a scenario (default: the bundled demo) and a
piece of music (default, when neither a scenario nor --music is given: the
bundled Bach prelude). Click or drag on the canvas to move the colour
densities; L and w act at once. Needs a display (under no display, use
'swarmpaint screenshot').

Options:
  --setup N|FILE      robots, L and w from the paper's setup N (1-13) or a setup file
  --config FILE       settings file (default: $XDG_CONFIG_HOME/swarmpaint/settings.json,
                      else ~/.config/swarmpaint/settings.json; the layout goes beside it)
  --music FILE        paint a piece (audio: WAV, FLAC, OGG, MP3, ...; or MIDI, played through
                      the synth); the painting follows its clock (no sound card: silent, with a notice)
  --no-music          the scenario's own densities, no piece
  --bench-frames N    draw N frames as fast as possible, print frames per second, quit
  --kiosk             gallery kiosk: full screen, the painting only, a playlist played
                      forever, each painting saved when its piece ends (numbered on from
                      those in the folder, never over one); unreadable pieces are skipped,
                      and a playlist of none is tried again after 60 s; skips and saves
                      are logged on stderr
  --playlist FOLDER   kiosk: the music files of FOLDER, by name (default: the bundled
                      pieces; --music FILE plays just that one)
  --save-to FOLDER    kiosk: where the paintings go (default: $XDG_DATA_HOME/swarmpaint/kiosk,
                      else ~/.local/share/swarmpaint/kiosk)
  --windowed          kiosk in a window instead of the whole screen
  --live              analyse each piece as it plays, as live input would be (sound card
                      -> ring -> analysis thread), instead of reading it ahead; no seeking
)";

const char* const kScreenshotUsage = R"(Usage: swarmpaint screenshot [SCENARIO.json | MUSIC] --out ui.png [options]

Draws the whole window (canvas and panels) off-screen with OSMesa after a
number of simulated seconds; no display and no GPU needed.

Options:
  --out FILE          the PNG (required)
  --setup N|FILE      robots, L and w from the paper's setup N (1-13) or a setup file
  --seconds S         simulated seconds before the picture (default 10)
  --size WxH          window size in pixels (default 1280x800; 200-8192 a side)
  --music FILE        paint a piece of music (audio or MIDI): the picture after S seconds of it
                      (at most its length: the window stops painting where the music ends)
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
        // "--out --quiet": the next word is an option, not a file named
        // "--quiet" (a value of that form is still given as --out=--quiet).
        const std::string& next = m_args[m_i];
        if (next.size() > 2 && next.rfind("--", 0) == 0 && std::isalpha(static_cast<unsigned char>(next[2]))) {
            usageError(m_arg + ": needs a value, but the next argument is the option " + next +
                       " (write " + m_arg + "=VALUE for a value that starts with --)");
        }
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
        usageError("unknown option '" + m_arg + "' for " + m_command + " (see 'swarmpaint help " + m_command +
                   "'; a file whose name starts with '-' goes after --)");
    }

private:
    const std::vector<std::string>& m_args;
    std::string m_command;
    std::size_t m_i = 0;
    std::string m_arg, m_value;
    bool m_hasValue = false;
};

// A command's arguments, walked once: --help / -h prints `usage` and returns
// false (the command then exits 0); `take` handles the option `w` stands on
// and returns false for one it does not know, which is an error naming the
// command; everything else is positional, and so is everything after "--"
// (a file named -x.wav). An option given twice is an error: which of the two
// was meant cannot be told.
bool walkArguments(const std::vector<std::string>& args, const std::string& command, const char* usage,
                   std::vector<std::string>& positional, const std::function<bool(ArgWalker&)>& take) {
    ArgWalker w(args, command);
    bool onlyPositional = false;
    std::set<std::string> seen;
    while (w.next()) {
        const std::string& arg = w.arg();
        if (onlyPositional) {
            positional.push_back(arg);
            continue;
        }
        if (arg == "--") {
            onlyPositional = true;
            continue;
        }
        if (arg == "--help" || arg == "-h") {
            std::fputs(usage, stdout);
            return false;
        }
        // -o and -q are --out and --quiet.
        const std::string name = arg == "-o" ? "--out" : arg == "-q" ? "--quiet" : arg;
        if (w.isOption() && !seen.insert(name).second) {
            usageError(name + ": given twice (see 'swarmpaint help " + command + "')");
        }
        if (take(w)) continue;
        if (w.isOption()) w.unknown();
        positional.push_back(arg);
    }
    return true;
}

// The options simulate, render and gallery share; false when `w` holds another one.
bool takeScenarioOption(ArgWalker& w, ScenarioOverrides& o) {
    const std::string& arg = w.arg();
    if (arg == "--setup") {
        o.setup = w.value();
    } else if (arg == "--seconds") {
        const double s = parseDouble(arg, w.value());
        if (!(s > 0.0 && s <= sim::kMaxDurationSeconds)) usageError("--seconds: must be > 0 and at most 86400 (a day)");
        o.seconds = s;
    } else if (arg == "--L") {
        const double L = parseDouble(arg, w.value());
        if (L <= 0.0) usageError("--L: must be > 0 metres");
        o.L = L;
    } else if (arg == "--width") {
        const double width = parseDouble(arg, w.value());
        if (width < 0.0) usageError("--width: must be >= 0");
        o.trailWidth = width;
    } else if (arg == "--light") {
        o.light = true;
    } else if (arg == "--size") {
        o.widthPx = static_cast<int>(parseInteger(arg, w.value(), 16, 8192));
    } else if (arg == "--seed") {
        o.seed = parseInteger(arg, w.value(), 0, 9007199254740992LL);
    } else {
        return false;
    }
    return true;
}

int simulateCommand(const std::vector<std::string>& args) {
    SimulateOptions o;
    std::vector<std::string> positional;
    const bool go = walkArguments(args, "simulate", kSimulateUsage, positional, [&](ArgWalker& w) {
        const std::string& arg = w.arg();
        auto take = [&] { return w.value(); };
        if (takeScenarioOption(w, o.scenario)) {
        } else if (arg == "--out" || arg == "-o") {
            o.out = take();
        } else if (arg == "--trace") {
            o.trace = take();
        } else if (arg == "--trace-every") {
            o.traceEvery = static_cast<int>(parseInteger(arg, take(), 1, 1000000));
        } else if (arg == "--quiet" || arg == "-q") {
            o.quiet = true;
        } else {
            return false;
        }
        return true;
    });
    if (!go) return kExitOk;
    o.scenarioPath = ArgWalker::single(positional, "simulate", "SCENARIO.json");
    return runSimulate(o);
}

int analyzeCommand(const std::vector<std::string>& args) {
    AnalyzeOptions o;
    std::vector<std::string> positional;
    const bool go = walkArguments(args, "analyze", kAnalyzeUsage, positional, [&](ArgWalker& w) {
        const std::string& arg = w.arg();
        auto take = [&] { return w.value(); };
        if (arg == "--lab") {
            o.lab = take();
        } else if (arg == "--json") {
            o.json = take();
        } else if (arg == "--online") {
            o.online = true;
        } else if (arg == "--stream") {
            o.stream = true;
        } else if (arg == "--lag") {
            const double lag = parseDouble(arg, take());
            if (lag < 0.0 || lag > 10.0) usageError("--lag: must be between 0 and 10 seconds");
            o.lagSeconds = lag;
        } else if (arg == "--quiet" || arg == "-q") {
            o.quiet = true;
        } else {
            return false;
        }
        return true;
    });
    if (!go) return kExitOk;
    if (o.online && o.stream) usageError("--online and --stream: the streaming analyser decodes causally already; give one");
    if (o.lagSeconds && !o.online && !o.stream) {
        usageError("--lag: sets the delay of --online or --stream; the offline decoder hears the whole piece");
    }
    o.path = ArgWalker::single(positional, "analyze", "FILE");
    return runAnalyze(o);
}

// A music painting's robots start on a line unless --random-layout: there
// the seed changes nothing in the picture (only its metadata), say so.
void warnSeedWithoutRandomLayout(const MusicPaintOptions& o) {
    if (o.scenario.seed && !o.randomLayout) {
        warn("--seed: the robots start on a line, which no seed changes; add --random-layout to scatter them");
    }
}

// The options render and gallery share; false when `w` holds another one.
bool takePaintOption(ArgWalker& w, MusicPaintOptions& o) {
    const std::string& arg = w.arg();
    if (takeScenarioOption(w, o.scenario)) {
    } else if (arg == "--paint-rate") {
        const double rate = parseDouble(arg, w.value());
        if (rate < 0.0 || rate > 100.0) usageError("--paint-rate: must be between 0 and 100 per second");
        o.paintRate = rate;
    } else if (arg == "--random-layout") {
        o.randomLayout = true;
    } else if (arg == "--mapping") {
        o.mappingFile = w.value();
    } else if (arg == "--via-audio") {
        o.viaAudio = true;
    } else if (arg == "--online") {
        o.online = true;
    } else if (arg == "--quiet" || arg == "-q") {
        o.quiet = true;
    } else {
        return false;
    }
    return true;
}

int renderCommand(const std::vector<std::string>& args) {
    RenderOptions o;
    std::vector<std::string> positional;
    const bool go = walkArguments(args, "render", kRenderUsage, positional, [&](ArgWalker& w) {
        const std::string& arg = w.arg();
        if (takePaintOption(w, o.paint)) {
        } else if (arg == "--out" || arg == "-o") {
            o.out = w.value();
        } else if (arg == "--trace") {
            o.trace = w.value();
        } else if (arg == "--trace-every") {
            o.traceEvery = static_cast<int>(parseInteger(arg, w.value(), 1, 1000000));
        } else if (arg == "--video") {
            o.video = w.value();
        } else if (arg == "--video-seconds") {
            o.videoSeconds = parseDouble(arg, w.value());
            if (o.videoSeconds <= 0.0 || o.videoSeconds > 3600.0) usageError("--video-seconds: must be in (0, 3600]");
        } else if (arg == "--fps") {
            o.videoFps = parseDouble(arg, w.value());
            if (o.videoFps < 1.0 || o.videoFps > 120.0) usageError("--fps: must be between 1 and 120");
        } else {
            return false;
        }
        return true;
    });
    if (!go) return kExitOk;
    o.paint.musicPath = ArgWalker::single(positional, "render", "MUSIC file");
    warnSeedWithoutRandomLayout(o.paint);
    return runRender(o);
}

// "1,4,5" or "1-13" or a mix: setup numbers in the given order, no repeats.
std::vector<int> parseSetupList(const std::string& text) {
    std::vector<int> out;
    std::size_t i = 0;
    while (i <= text.size()) {
        const std::size_t comma = std::min(text.find(',', i), text.size());
        const std::string item = text.substr(i, comma - i);
        const std::size_t dash = item.find('-');
        const long long a = parseInteger("--setups", dash == std::string::npos ? item : item.substr(0, dash), 1, 13);
        const long long b = dash == std::string::npos ? a : parseInteger("--setups", item.substr(dash + 1), 1, 13);
        if (b < a) usageError("--setups: a range must go up, got '" + item + "'");
        for (long long n = a; n <= b; ++n) {
            if (std::find(out.begin(), out.end(), n) != out.end()) usageError("--setups: setup " + std::to_string(n) + " twice");
            out.push_back(static_cast<int>(n));
        }
        i = comma + 1;
    }
    return out;
}

int galleryCommand(const std::vector<std::string>& args) {
    GalleryOptions o;
    std::vector<std::string> positional;
    const bool go = walkArguments(args, "gallery", kGalleryUsage, positional, [&](ArgWalker& w) {
        const std::string& arg = w.arg();
        if (arg == "--setup" || arg == "--size") {
            usageError(arg + ": gallery paints several setups; use --setups LIST and --tile PIXELS");
        } else if (takePaintOption(w, o.paint)) {
        } else if (arg == "--out" || arg == "-o") {
            o.out = w.value();
        } else if (arg == "--setups") {
            o.setups = parseSetupList(w.value());
        } else if (arg == "--tile") {
            o.tilePx = static_cast<int>(parseInteger(arg, w.value(), 64, 2048));
        } else if (arg == "--columns") {
            o.columns = static_cast<int>(parseInteger(arg, w.value(), 1, 13));
        } else {
            return false;
        }
        return true;
    });
    if (!go) return kExitOk;
    o.paint.musicPath = ArgWalker::single(positional, "gallery", "MUSIC file");
    warnSeedWithoutRandomLayout(o.paint);
    return runGallery(o);
}

int synthCommand(const std::vector<std::string>& args) {
    SynthCommandOptions o;
    std::vector<std::string> positional;
    std::optional<std::string> out;
    const bool go = walkArguments(args, "synth", kSynthUsage, positional, [&](ArgWalker& w) {
        const std::string& arg = w.arg();
        if (arg == "--out" || arg == "-o") {
            out = w.value();
        } else if (arg == "--quiet" || arg == "-q") {
            o.quiet = true;
        } else {
            return false;
        }
        return true;
    });
    if (!go) return kExitOk;
    o.midiPath = ArgWalker::single(positional, "synth", "MIDI file");
    if (!out) usageError("synth: --out FILE.wav is required");
    o.out = *out;
    return runSynth(o);
}

int wheelCommand(const std::vector<std::string>& args) {
    WheelOptions o;
    std::optional<std::string> out;
    std::vector<std::string> positional;
    const bool go = walkArguments(args, "wheel", kWheelUsage, positional, [&](ArgWalker& w) {
        const std::string& arg = w.arg();
        if (arg == "--out" || arg == "-o") {
            out = w.value();
        } else if (arg == "--key") {
            o.key = w.value();
        } else if (arg == "--size") {
            o.sizePx = static_cast<int>(parseInteger(arg, w.value(), 200, 4096));
        } else if (arg == "--mapping") {
            o.mappingFile = w.value();
        } else {
            return false;
        }
        return true;
    });
    if (!go) return kExitOk;
    if (!positional.empty()) usageError("wheel: takes no file argument (got '" + positional[0] + "'); use --out FILE.png");
    if (!out) usageError("wheel: --out FILE.png is required");
    o.out = *out;
    return runWheel(o);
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
    return ArgWalker::single(positional, command, "SCENARIO.json or MUSIC file");
}

// gui and screenshot take one file: a scenario (.json) or a piece of music.
void sortFileArgument(const std::optional<std::string>& file, std::optional<std::string>& scenario,
                      std::optional<std::string>& music, const std::string& command) {
    if (!file) return;
    if (isScenarioFile(*file)) {
        scenario = file;
    } else if (music) {
        usageError(command + ": '" + *file + "' is not a scenario (.json) and --music is given too");
    } else {
        music = file;
    }
}

int guiCommand(const std::vector<std::string>& args) {
    GuiOptions o;
    std::vector<std::string> positional;
    const bool go = walkArguments(args, "gui", kGuiUsage, positional, [&](ArgWalker& w) {
        const std::string& arg = w.arg();
        if (arg == "--setup") {
            o.setup = w.value();
        } else if (arg == "--config") {
            o.config = w.value();
        } else if (arg == "--music") {
            o.music = w.value();
        } else if (arg == "--no-music") {
            o.noMusic = true;
        } else if (arg == "--kiosk") {
            o.kiosk = true;
        } else if (arg == "--playlist") {
            o.playlist = w.value();
        } else if (arg == "--save-to") {
            o.saveTo = w.value();
        } else if (arg == "--windowed") {
            o.windowed = true;
        } else if (arg == "--live") {
            o.live = true;
        } else if (arg == "--bench-frames") {
            o.benchFrames = static_cast<int>(parseInteger(arg, w.value(), 1, 1000000));
        } else {
            return false;
        }
        return true;
    });
    if (!go) return kExitOk;
    sortFileArgument(optionalSingle(positional, "gui"), o.scenarioPath, o.music, "gui");
    if (o.noMusic && o.music) usageError("gui: --music and --no-music together");
    if (!o.kiosk && (o.playlist || o.saveTo || o.windowed)) usageError("gui: --playlist, --save-to and --windowed go with --kiosk");
    if (o.kiosk && o.noMusic) usageError("gui: a kiosk plays music; --no-music does not go with --kiosk");
    if (o.kiosk && o.playlist && o.music) usageError("gui: --kiosk takes --playlist FOLDER or --music FILE, not both");
    return runGui(o);
}

int screenshotCommand(const std::vector<std::string>& args) {
    ScreenshotOptions o;
    std::vector<std::string> positional;
    const bool go = walkArguments(args, "screenshot", kScreenshotUsage, positional, [&](ArgWalker& w) {
        const std::string& arg = w.arg();
        if (arg == "--out" || arg == "-o") {
            o.out = w.value();
        } else if (arg == "--setup") {
            o.setup = w.value();
        } else if (arg == "--seconds") {
            const double s = parseDouble(arg, w.value());
            if (s < 0.0 || s > 86400.0) usageError("--seconds: must be between 0 and 86400");
            o.seconds = s;
        } else if (arg == "--size") {
            std::tie(o.width, o.height) = parseSize(arg, w.value());
        } else if (arg == "--music") {
            o.music = w.value();
        } else if (arg == "--bench-frames") {
            o.benchFrames = static_cast<int>(parseInteger(arg, w.value(), 1, 1000000));
        } else {
            return false;
        }
        return true;
    });
    if (!go) return kExitOk;
    if (o.out.empty()) usageError("screenshot: --out FILE is required (see 'swarmpaint help screenshot')");
    sortFileArgument(optionalSingle(positional, "screenshot"), o.scenarioPath, o.music, "screenshot");
    return runScreenshot(o);
}

const char* const kSetupsUsage = "Usage: swarmpaint setups\n\nLists the paper's Table I setups.\n";

int setupsCommand(const std::vector<std::string>& args) {
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
        std::fputs(kSetupsUsage, stdout);
        return kExitOk;
    }
    if (!args.empty()) usageError("setups: takes no arguments");
    return runListSetups();
}

struct CommandEntry {
    const char* name;
    const char* usage;
    int (*run)(const std::vector<std::string>& args);
};

const CommandEntry kCommands[] = {
    {"simulate", kSimulateUsage, simulateCommand}, {"analyze", kAnalyzeUsage, analyzeCommand},
    {"gui", kGuiUsage, guiCommand},                {"screenshot", kScreenshotUsage, screenshotCommand},
    {"render", kRenderUsage, renderCommand},       {"gallery", kGalleryUsage, galleryCommand},
    {"synth", kSynthUsage, synthCommand},          {"wheel", kWheelUsage, wheelCommand},
    {"setups", kSetupsUsage, setupsCommand},
};

const CommandEntry* findCommand(const std::string& name) {
    for (const CommandEntry& c : kCommands) {
        if (name == c.name) return &c;
    }
    return nullptr;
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
        if (rest.empty()) {
            std::fputs(kUsage, stdout);
        } else if (const CommandEntry* c = findCommand(rest[0])) {
            std::fputs(c->usage, stdout);
        } else {
            usageError("help: no command '" + rest[0] + "'");
        }
        return kExitOk;
    }
    if (const CommandEntry* c = findCommand(cmd == "analyse" ? "analyze" : cmd)) return c->run(rest);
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
    removeTemporariesOnSignals();   // Ctrl-C during a render leaves no .tmp- files
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
    return runCli(args);
}

}  // namespace swarmpaint::app
