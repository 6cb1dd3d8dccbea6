#pragma once
// The artist's window, in parts that run without a display:
//   UiState     what the panels show and edit (plain data, one struct per panel)
//   Command     what a panel asks of the simulation (applied between frames)
//   GuiSession  the simulation behind the window: the fixed-step accumulator,
//               the commands, the held density centre (no ImGui, no GL)
//   HeadlessUi  the whole window drawn with injected input, into an OSMesa
//               buffer (screenshots, golden tests) or into nothing (panel tests)
// The GLFW window (runGui) and `swarmpaint screenshot` are thin loops over
// these. ImGui is not thread-safe: everything here runs on the UI thread.

#include "swarmpaint/app/kiosk.hpp"
#include "swarmpaint/mapping/music_painter.hpp"
#include "swarmpaint/mapping/palette.hpp"
#include "swarmpaint/render/overlay_options.hpp"
#include "swarmpaint/sim/scenario.hpp"
#include "swarmpaint/sim/simulation.hpp"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarmpaint::app {

// How long a click on the canvas holds the density centre.
enum class HoldMode {
    UntilReleased,    // the densities follow the scenario again when the button goes up
    UntilNextChord,   // held after release, until the next chord change (GuiSession::onChordChange)
                      // or "Let go"; without music, until "Let go"
};

// [Painting panel] live parameters.
struct PaintingState {
    double L = 1.0;                 // metres, the unicycle look-ahead (turn rate scale 1/L)
    double trailWidth = 15.0;       // paper units (1/300 of the canvas width)
    canvas::Mode mode = canvas::Mode::Paint;
    bool paused = false;
    double speed = 1.0;             // simulated seconds per wall-clock second
    std::string savePath = "painting.png";
};

// [Swarm panel] the robots being edited; applied with Command::ApplySwarm.
struct SwarmState {
    int setup = 0;                            // 1..13 when the swarm is a preset unchanged, else 0
    std::vector<PigmentSet> equipment;        // one per robot, never empty sets
};

// [Overlays panel] what is drawn over the painting and how clicks hold.
struct ViewState {
    render::OverlayOptions overlays;
    HoldMode hold = HoldMode::UntilReleased;
};

// [Music panel] the piece and what the mapping paints of it now: GuiApp
// fills it once a frame from its AudioPlayer and the session's MusicPainter,
// panel_music.cpp draws it. (A live analysis thread would publish into the
// same fields.)
struct EmotionSwatch {
    std::string name;               // Plutchik emotion
    double weight = 0.0;            // 0..1, how far the cross-fade to this chord has come
    mapping::Srgb colour{};         // its palette colour (the pigment mix is its CMY complement)
};
struct MusicUiState {
    bool available = false;         // a piece paints (its chord, key, ... are set)
    std::string chord;              // Harte label, "C:maj"
    std::string key;                // "A:min"
    std::string function;           // "tonic", "dominant", ...
    double tempoBpm = 0.0;
    double positionSeconds = 0.0;
    double durationSeconds = 0.0;
    std::vector<EmotionSwatch> emotions;
    struct Segment {
        double start = 0.0, end = 0.0;   // s
        std::string chord;               // Harte label
        mapping::Srgb colour{};          // the palette colour of its function's first emotion
    };
    std::vector<Segment> timeline;  // the piece's chords, for the timeline
    std::optional<music::Chord> currentChord;   // for the chord wheel
    std::string title;              // the piece's file name
    std::string loadStage;          // "reading", "analysing", ... while loading
    double loadProgress = 0.0;      // 0..1 of that stage

    // Playback (GuiApp copies its AudioPlayer's state here every frame).
    std::string audioPath;          // the text field
    bool loaded = false;            // a file is open
    bool loading = false;           // a file is being read and analysed (on a worker thread)
    bool playing = false;
    std::string playerNotice;       // e.g. "no sound device: the music plays silently"
    double volume = 0.8;            // output gain, 0..1
};

// [Scenario panel] which scenario is open, and the ones opened before.
struct ScenarioState {
    std::string path;                         // the text field
    std::vector<std::string> recent;          // most recent first, at most kMaxRecent
    std::vector<std::string> dropped;         // files dropped on the window, opened next frame
};
inline constexpr std::size_t kMaxRecent = 8;
// Puts `path` first in `recent`, without repeats, at most kMaxRecent long.
void rememberRecent(std::vector<std::string>& recent, const std::string& path);

struct UiState {
    ScenarioState scenario;
    PaintingState painting;
    SwarmState swarm;
    ViewState view;
    MusicUiState music;
    std::string message;            // the last notice (saved file, error), shown in the status panel
    bool resetLayout = false;       // put the windows back where they start, this frame
};

// A request from a panel, applied by GuiSession::apply between frames.
struct Command {
    enum class Kind {
        SetL,           // value: metres
        SetTrailWidth,  // value: paper units
        SetMode,        // mode; restarts the painting (the canvas's mode is fixed at creation)
        SetPaused,      // flag
        SetSpeed,       // value
        StepOnce,       // one fixed step while paused
        Clear,          // back to blank paper (or black)
        Save,           // text: PNG path
        ApplySetup,     // number: 1..13; restarts with the preset's robots, L and w
        ApplySwarm,     // equipment; restarts with these robots
        PressCentre,    // point (metres): hold the density centre here
        MoveCentre,     // point (metres)
        ReleaseCentre,  // the mouse button went up
        LetGoCentre,    // the densities follow the scenario again
        OpenScenario,   // text: a scenario file; restarts with it (a bad file gives a notice, nothing changes)
        OpenAudio,      // text: an audio file to play; from then on the music's clock drives the painting
        PlayPause,      // the music
        SeekMusic,      // value: seconds (the painting never rewinds: it carries on from where it is)
        RestartMusic,   // back to 0 s and play
        SetVolume,      // value: output gain 0..1
    };
    Kind kind = Kind::SetPaused;
    double value = 0.0;
    int number = 0;
    bool flag = false;
    canvas::Mode mode = canvas::Mode::Paint;
    Vec2 point = Vec2::Zero();
    std::string text{};
    std::vector<PigmentSet> equipment{};
};

// Moves the field rigidly so its mass centre sits at `centre` (in place: the
// session does it every step while a centre is held).
void centreAt(coverage::DensityField& field, const Vec2& centre);
// The same on a copy.
coverage::DensityField centredAt(const coverage::DensityField& field, const Vec2& centre);

// `path`, or when a file is there already the first of "stem-2.ext",
// "stem-3.ext", ... that is not: the Save PNG button never writes over an
// earlier painting.
std::string unusedPath(const std::string& path);

class GuiSession {
public:
    // `scenario` as loaded (its setup already applied); throws InputError if invalid.
    explicit GuiSession(sim::Scenario scenario);

    const sim::Simulation& sim() const { return *m_sim; }
    const sim::Scenario& scenario() const { return m_scenario; }
    void setHoldMode(HoldMode mode) { m_hold = mode; }

    // Applies one command; returns a notice for the status line (may be empty).
    // Never throws for bad user input (an unwritable path gives a notice).
    std::string apply(const Command& command);

    // The fixed-step accumulator: adds wallSeconds * speed of simulated time
    // and steps while a whole step fits, at most maxStepsPerAdvance steps
    // (the rest is dropped, so a slow frame slows the painting instead of
    // freezing the window). Returns the steps taken. Paused: no steps.
    int advance(double wallSeconds);
    // The same with simulated seconds (no speed factor): the music's clock.
    int advanceBy(double simulatedSeconds);
    // Music: from now on the mapping's painter gives the densities and L
    // (the tempo scales the user's L), on the music's clock. Starts a new
    // painting at music time 0.
    void setMusic(mapping::MusicPainter painter);
    const mapping::MusicPainter* painter() const { return m_painter ? &*m_painter : nullptr; }
    // Live analysis appends segments and tempo to the painter as they are decided.
    mapping::MusicPainter* painter() { return m_painter ? &*m_painter : nullptr; }
    // Steps up to `musicSeconds` of music (the player's position): a seek
    // back steps nothing and the painter replays from there; a jump forward
    // paints at most maxStepsPerAdvance() steps of it, ending at the new time.
    int advanceMusic(double musicSeconds);
    // The music time the painter is at (s).
    // base + steps * dt, the same expression as Simulation::time(): a piece
    // played through without seeks paints what MusicRun (`swarmpaint render`) paints.
    double musicTime() const { return m_musicBase + static_cast<double>(m_musicSteps) * m_scenario.dt; }
    // L as the user set it (metres); with music the tempo scales it.
    double userL() const { return m_userL; }
    // Steps until sim().time() >= seconds (screenshots).
    void runUntil(double seconds);
    bool paused() const { return m_paused; }
    double speed() const { return m_speed; }

    // The held density centre (metres), if any.
    std::optional<Vec2> heldCentre() const { return m_centre; }
    // HOOK for a live chord event without the painter: a chord change lets go
    // of a centre held UntilNextChord. (With music the painter does it itself.)
    void onChordChange();

    // Canvas pixels painted since the last call, per robot and step batch;
    // `full` is set when the whole canvas must be re-read (new or cleared).
    std::vector<canvas::PixelRect> takeDirty(bool& full);

    // Steps taken per advance() at most (0.25 s of simulated time at dt = 0.01).
    int maxStepsPerAdvance() const { return m_maxSteps; }
    // Counts restarts (new swarm, setup or mode): the UI re-reads the swarm when it changes.
    int generation() const { return m_generation; }

private:
    void rebuild();
    void stepOnce();

    sim::Scenario m_base;           // as loaded; presets start from it
    sim::Scenario m_scenario;       // what the simulation was built from
    std::unique_ptr<sim::Simulation> m_sim;
    double m_accumulator = 0.0;     // simulated seconds not yet stepped
    double m_speed = 1.0;
    bool m_paused = false;
    int m_maxSteps = 25;
    std::optional<Vec2> m_centre;
    bool m_pressed = false;
    HoldMode m_hold = HoldMode::UntilReleased;
    coverage::DensityField m_field;  // scratch, reused per step
    std::vector<canvas::PixelRect> m_dirty;   // scratch for takeDirty: the canvas's, per robot
    int m_generation = 0;
    std::optional<mapping::MusicPainter> m_painter;
    double m_musicBase = 0.0;       // s, the music time of the last jump (start, seek)
    long long m_musicSteps = 0;     // steps painted since then
    double m_userL = 1.0;           // metres
};

// Panel logic without ImGui (panel_swarm.cpp), tested with no GPU.
// Resizes the edited swarm to n robots (1..kMaxRobots); new robots carry all three pigments.
inline constexpr int kMaxRobots = 40;
void resizeSwarm(SwarmState& swarm, int n);
// Toggles pigment j of robot i; refuses (returns false) to leave a robot with none.
bool togglePigment(SwarmState& swarm, std::size_t robot, int pigment);
// The swarm as a simulation runs it, for the panel's "pending changes" test.
SwarmState swarmOf(const sim::Simulation& sim);

// Screen rectangles of named widgets from the last frame ("L", "w",
// "canvas", "pause", ...): where scripted tests click, through HeadlessUi.
// Window pixels from the top-left corner (ImGui's ImVec2 stays out of this header).
struct ScreenPoint {
    float x = 0.0f;
    float y = 0.0f;
};
struct WidgetRect {
    ScreenPoint min, max;
    ScreenPoint centre() const { return {(min.x + max.x) * 0.5f, (min.y + max.y) * 0.5f}; }
};
using WidgetRects = std::map<std::string, WidgetRect>;

struct FrameStats {
    double fps = 0.0;               // 0: not measured (screenshots show no figure, for stable goldens)
    double frameMs = 0.0;
};

// The input of one frame, injected instead of read from a window.
struct InjectedInput {
    ScreenPoint mouse{-1.0f, -1.0f};  // pixels from the top-left; negative: outside the window
    bool leftDown = false;
    float wheel = 0.0f;
};

class GuiApp;

class HeadlessUi {
public:
    // A width x height window around `scenario`. gpu: draw with OSMesa (GL
    // 3.3 core) so screenshot() works; without it, panels run with no GL at
    // all. Settings are not read (deterministic); layout is the default.
    HeadlessUi(sim::Scenario scenario, int width, int height, bool gpu);
    ~HeadlessUi();
    HeadlessUi(const HeadlessUi&) = delete;
    HeadlessUi& operator=(const HeadlessUi&) = delete;

    // One frame: the input, then wallSeconds of simulated time through the
    // accumulator, the panels, their commands, the drawing. ImGui sees a
    // fixed 1/60 s frame time.
    void frame(double wallSeconds, const InjectedInput& input = {}, const FrameStats& stats = {});
    // Reads and analyses a music file now (blocking, for screenshots and
    // tests) and paints it from music time 0, silently and paused (frames
    // then decide its time: seekMusic, or the Play button). Throws InputError.
    void openMusic(const std::string& path);
    // Moves the open piece's player to `seconds`, keeping play / pause.
    void seekMusic(double seconds);
    // Runs the window as a gallery kiosk (kiosk.hpp); paintings saved so far.
    void setKiosk(KioskOptions options);
    int kioskPaintings() const;
    // Pieces opened from now on are analysed as they play (gui --live).
    void setLive(bool on);
    // The last frame as sRGB (gpu only; throws std::logic_error without).
    canvas::Image8 screenshot() const;

    GuiSession& session();
    UiState& state();
    const WidgetRects& widgets() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace swarmpaint::app
