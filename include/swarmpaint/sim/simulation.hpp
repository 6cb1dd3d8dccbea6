#pragma once
// The fixed-step simulation: densities -> coverage -> unicycle commands ->
// physics -> strokes on the canvas. No threads, no clocks: the same scenario
// gives the same robots and the same pixels, bit for bit.
//
// One step at time t (= stepIndex * dt):
//   1. densities(t)                         (scenario keyframes; later: music)
//   2. coverage at the current positions    (masses, centroids, alpha, u)
//   3. unicycle commands from u, heading, L  (saturated)
//   4. physics world advances dt            (collisions, walls)
//   5. each robot strokes from its old to its new position in its alpha mix

#include "swarmpaint/canvas/canvas.hpp"
#include "swarmpaint/coverage/controller.hpp"
#include "swarmpaint/robots/swarm_world.hpp"
#include "swarmpaint/sim/scenario.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace swarmpaint::sim {

// Time spent in each phase of the last step, seconds (Box2D's profile idea).
struct StepProfile {
    double coverage = 0.0;
    double control = 0.0;
    double physics = 0.0;
    double paint = 0.0;
};

class Simulation {
public:
    explicit Simulation(const Scenario& scenario);
    ~Simulation();

    const Scenario& scenario() const { return m_scenario; }
    long long stepIndex() const { return m_step; }
    double time() const { return static_cast<double>(m_step) * m_scenario.dt; }

    // Advances one fixed step of scenario().dt seconds.
    void step();
    // Steps until time() >= seconds (whole steps).
    void runUntil(double seconds);

    // The robots now.
    const std::vector<robots::Pose>& poses() const { return m_world->poses(); }
    const std::vector<PigmentSet>& equipment() const { return m_controller.equipment(); }
    // The last step's coverage, at the poses before it moved (posesBefore()).
    const std::vector<coverage::RobotCoverage>& coverage() const { return m_coverage; }
    const std::vector<robots::Pose>& posesBefore() const { return m_before; }
    const std::vector<robots::UnicycleCommand>& commands() const { return m_commands; }
    const coverage::CoverageController& controller() const { return m_controller; }
    const coverage::DensityField& densities() const { return m_field; }
    const canvas::Canvas& canvas() const { return *m_canvas; }
    const StepProfile& profile() const { return m_profile; }

    // Live parameters (the GUI's sliders): take effect from the next step.
    void setL(double metres);
    void setTrailWidth(double paperUnits);
    // Replaces the scenario's keyframed densities from the next step on: the
    // music painter (or the GUI) computes the field itself and hands it over
    // before each step. Once called, the keyframes are no longer read.
    void setDensities(const coverage::DensityField& field);
    bool externalDensities() const { return m_external; }
    // Back to blank paper (or black in light mode); the robots keep going.
    void clearCanvas();
    // The canvas's changed pixels since the last call, per robot (its brush);
    // true when all of it changed (new or cleared). See Canvas::takeDirty.
    bool takeCanvasDirty(std::vector<canvas::PixelRect>& perRobot) { return m_canvas->takeDirty(perRobot); }

    // FNV-1a over poses (bit patterns) and the canvas buffer: equal digests,
    // equal runs.
    std::uint64_t stateDigest() const;

private:
    Scenario m_scenario;
    coverage::CoverageController m_controller;
    std::unique_ptr<robots::SwarmWorld> m_world;
    std::unique_ptr<canvas::Canvas> m_canvas;
    coverage::DensityField m_field;
    std::vector<Vec2> m_positions;
    std::vector<coverage::RobotCoverage> m_coverage;
    std::vector<robots::Pose> m_before;
    std::vector<robots::UnicycleCommand> m_commands;
    StepProfile m_profile;
    long long m_step = 0;
    bool m_external = false;
};

// PNG text chunks describing a run (scenario, setup, L, w, dt, seed, time).
canvas::PngText runMetadata(const Simulation& sim);

}  // namespace swarmpaint::sim
