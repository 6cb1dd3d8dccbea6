#pragma once
// A scenario: everything a headless run needs before music exists: the
// canvas, the robots and their pigments, the colour densities (optionally
// moving through timed keyframes), the motion parameter L, the trail width w
// and the fixed time step. Read from JSON (docs/scenarios.md lists the fields).
//
// Units: metres, seconds, radians. Two quantities keep the paper's units:
//  - L is a length in metres (the look-ahead of the unicycle conversion;
//    the paper's values 1, 3, 5 on the authors' 20 m × 20 m arena);
//  - the trail width w is in "paper units", 1/300 of the canvas width, so the
//    paper's w = 10, 15, 20 are strokes 3.3 %, 5 %, 6.7 % of the canvas wide
//    whatever its size in metres or pixels (strokeWidthMetres()).

#include "swarmpaint/canvas/canvas.hpp"
#include "swarmpaint/core/types.hpp"
#include "swarmpaint/coverage/density.hpp"
#include "swarmpaint/robots/unicycle.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace swarmpaint::sim {

// The trail width unit: the canvas width divided by this.
inline constexpr double kTrailWidthUnitsPerCanvasWidth = 300.0;

struct RobotSpec {
    robots::Pose pose;
    PigmentSet pigments;
};

struct DensityKeyframe {
    double time = 0.0;                 // seconds from the start
    coverage::Gaussian gaussian;
};

// One Gaussian of one pigment; with several keyframes it moves, linearly
// interpolated between them and held before the first and after the last.
struct DensitySpec {
    Pigment pigment = Pigment::Cyan;
    std::vector<DensityKeyframe> keyframes;     // at least one, times increasing

    coverage::Gaussian at(double time) const;
};

// A robot equipment preset: the paper's Table I rows.
struct RobotSetup {
    int number = 0;                    // 1..13 for the paper's setups, 0 for a custom file
    std::string name;
    std::vector<PigmentSet> equipment; // one per robot
    double L = 1.0;                    // metres
    double trailWidth = 15.0;          // paper units
};

enum class Layout { Line, Random };

struct Scenario {
    std::string name = "scenario";
    std::string description;
    std::string sourceFile;            // where it was read from, for messages and PNG metadata

    Rect canvas{Vec2::Zero(), Vec2(20.0, 20.0)};   // metres, origin at the lower-left corner
    int canvasWidthPx = 1024;          // the painting's width in pixels; height follows the aspect
    canvas::Mode mode = canvas::Mode::Paint;

    std::vector<RobotSpec> robots;
    std::optional<int> setupNumber;    // when the robots came from a preset
    Layout layout = Layout::Line;      // how preset robots are placed

    std::vector<DensitySpec> densities;

    double L = 1.0;                    // metres, > 0
    double trailWidth = 15.0;          // paper units, >= 0
    double paintRate = 0.6;            // optical density laid per second under the brush, 1/s, >= 0
    double dt = 0.01;                  // fixed step, seconds, > 0
    double duration = 30.0;            // seconds simulated by default
    std::uint64_t seed = 1;            // for Layout::Random
    double gain = 1.0;                 // k of the control law
    robots::UnicycleLimits limits;
    double robotRadius = 0.3;          // metres
    bool collisions = true;

    double strokeWidthMetres() const { return trailWidth * canvas.width() / kTrailWidthUnitsPerCanvasWidth; }
    int canvasHeightPx() const;
    // The densities at a time, per pigment.
    coverage::DensityField densitiesAt(double time) const;
    // The same into `out`, reusing its storage (no allocation once warm).
    void densitiesAt(double time, coverage::DensityField& out) const;
};

// Reads a scenario; throws InputError naming the file and field for bad input.
Scenario loadScenario(const std::string& path);
// The longest run a scenario (duration_s) or --seconds asks for: a day of
// painting (a kiosk paints piece after piece), in seconds.
inline constexpr double kMaxDurationSeconds = 86400.0;

Scenario parseScenario(const std::string& jsonText, const std::string& displayName);

// The paper's setups by number (1..13), from assets/setups, or a setup file.
RobotSetup loadSetup(int number);
RobotSetup loadSetupFile(const std::string& path);
// The --setup option's value: "9" or a path (a number outside 1..13 is
// refused as --setup's, not looked for as a file).
RobotSetup loadSetupArgument(const std::string& numberOrPath);

// Replaces the scenario's robots with the setup's, placed by `scenario.layout`
// (Line: the authors' start, evenly spaced on the horizontal centre line,
// facing up; Random: uniform in the canvas, seeded), and takes its L and w.
void applySetup(Scenario& scenario, const RobotSetup& setup);

// Checks cross-field constraints (robots inside the canvas, canvas larger
// than a robot, …); loadScenario calls it.
void validate(const Scenario& scenario);

}  // namespace swarmpaint::sim
