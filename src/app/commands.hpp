#pragma once
// The commands behind the command line. Each takes parsed options and
// returns an exit code; bad input surfaces as swarmpaint::InputError.

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace swarmpaint::sim {
struct RobotSetup;
struct Scenario;
}  // namespace swarmpaint::sim

namespace swarmpaint::app {

// What simulate, render and gallery may change in the scenario they paint.
struct ScenarioOverrides {
    std::optional<std::string> setup;       // number or file
    std::optional<double> seconds;
    bool light = false;
    std::optional<int> widthPx;
    std::optional<long long> seed;
    std::optional<double> L;                // with music: the user's L, which tempo scales
    std::optional<double> trailWidth;
};

// Applies the overrides and `setup` (the robots; nullptr: keep the
// scenario's) in the order that matters: seed and size before the setup (a
// random layout uses the seed), L and w after it (a setup brings its own).
void applyOverrides(sim::Scenario& scenario, const ScenarioOverrides& overrides, const sim::RobotSetup* setup);

struct SimulateOptions {
    std::string scenarioPath;
    ScenarioOverrides scenario;
    std::optional<std::string> out;
    std::optional<std::string> trace;
    int traceEvery = 1;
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
    bool stream = false;                  // the streaming analyser, block by block, as for live input
    std::optional<double> lagSeconds;
    bool quiet = false;
};

int runAnalyze(const AnalyzeOptions& options);

// True when the file starts with a MIDI header (MThd) or is named as MIDI
// (.mid, .midi, .smf, .kar, any case) without the header of an audio format
// (RIFF, FORM, fLaC, OggS, ID3, an MP3 frame sync, an MP4 ftyp box): it is
// then read as MIDI.
bool looksLikeMidi(const std::string& path);

// Fails (InputError naming `path`) when the folder `path` would be written
// into does not exist: checked before a long job, never after it.
void requireFolderOf(const std::string& path);

// The extension of `path`, lower case (".png" for "X.PNG"; "" for none).
std::string lowerExtension(const std::string& path);

// "<name>.png" in the current folder, from the last part of `name` only
// (`fallback` when that is empty or hidden): a file's or scenario's name
// never chooses where the default output goes.
std::string defaultPngName(const std::string& name, const std::string& fallback);

// A file a command reads or writes, and what names it in messages ("--out",
// "the music").
struct NamedPath {
    std::string what;
    std::string path;
    // For an output, the format it is written in (".png", ".wav"): a name
    // with another extension is refused rather than holding a PNG called
    // .jpg. A name with no extension (/dev/null, "painting") is taken.
    std::string extension = {};
};

// Before a long job, every output: not an empty name, in a folder that
// exists, not itself a folder, and not the same file as an input or another
// output (a render whose --out is its own music would destroy it; --out and
// --trace on one path would lose one). Devices and pipes (/dev/null) may be
// named more than once. Throws InputError naming the output.
void checkOutputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

// Where a command's reports ("wrote ...", a summary) go: stdout, or stderr
// once checkOutputs has seen an output that is stdout itself (--out
// /dev/stdout | ...), so that the data stays clean.
std::FILE* reportStream();

// "swarmpaint: warning: TEXT" on stderr, one line; nothing for an empty text.
void warn(const std::string& text);

}  // namespace swarmpaint::app

namespace swarmpaint::app {

// Shared by render and gallery: the music and how to paint it.
struct MusicPaintOptions {
    std::string musicPath;
    ScenarioOverrides scenario;             // setup default kDefaultSetup, seconds default the whole piece
    bool randomLayout = false;
    std::optional<double> paintRate;        // optical density per second under the brush
    std::optional<std::string> mappingFile;
    bool online = false;
    bool viaAudio = false;
    bool quiet = false;
};

// The setup a music painting uses unless told otherwise: the paper's setup 9
// (6 robots with mixed pigments: purer colours than robots that all carry
// C, M and Y, whose strokes mix everything into browns and greens).
inline constexpr int kDefaultSetup = 9;

struct RenderOptions {
    MusicPaintOptions paint;
    std::optional<std::string> out;
    std::optional<std::string> trace;
    int traceEvery = 1;
    std::optional<std::string> video;
    double videoSeconds = 20.0;             // length of the time-lapse, s
    double videoFps = 30.0;
};

struct GalleryOptions {
    MusicPaintOptions paint;
    std::string out = "gallery.png";
    std::vector<int> setups;                // empty: all 13
    int tilePx = 320;
    int columns = 0;                        // 0: about square
};

struct SynthCommandOptions {
    std::string midiPath;
    std::string out;
    bool quiet = false;
};

struct WheelOptions {
    std::string out;
    std::string key = "C major";
    std::optional<std::string> mappingFile;
    int sizePx = 800;
};

int runRender(const RenderOptions& options);
int runWheel(const WheelOptions& options);
int runGallery(const GalleryOptions& options);
int runSynth(const SynthCommandOptions& options);

}  // namespace swarmpaint::app

namespace swarmpaint::app {

// swarmpaint gui / screenshot (gui_commands.cpp).
struct GuiOptions {
    std::optional<std::string> scenarioPath;   // default: the bundled demo
    std::optional<std::string> setup;          // number or file
    std::optional<std::string> config;         // settings file instead of the XDG one
    std::optional<std::string> music;          // a piece to paint from the start
    bool noMusic = false;                      // --no-music: the scenario's densities, no bundled piece
    std::optional<int> benchFrames;            // draw this many frames, print the rate, quit
    bool kiosk = false;                        // the gallery kiosk (kiosk.hpp)
    std::optional<std::string> playlist;       // kiosk: a folder of music (default: the bundled pieces)
    std::optional<std::string> saveTo;         // kiosk: where paintings go (default: defaultKioskDir())
    bool windowed = false;                     // kiosk: a window instead of the whole screen
    bool live = false;                         // analyse pieces as they play (not read ahead)
};

struct ScreenshotOptions {
    std::optional<std::string> scenarioPath;
    std::optional<std::string> setup;
    double seconds = 10.0;                     // simulated before the picture
    int width = 1280;                          // window pixels
    int height = 800;
    std::string out;
    std::optional<std::string> music;          // paint this piece (the picture after S seconds of it)
    std::optional<int> benchFrames;            // then draw this many running frames and print the rate
};

int runGui(const GuiOptions& options);
int runScreenshot(const ScreenshotOptions& options);

}  // namespace swarmpaint::app
