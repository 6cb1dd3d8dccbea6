#include "swarmpaint/sim/simulation.hpp"

#include "swarmpaint/core/hash.hpp"
#include "swarmpaint/core/version.hpp"

#include <chrono>
#include <cstdio>

namespace swarmpaint::sim {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

std::vector<PigmentSet> equipmentOf(const Scenario& s) {
    std::vector<PigmentSet> e;
    for (const auto& r : s.robots) e.push_back(r.pigments);
    return e;
}

std::vector<robots::Pose> posesOf(const Scenario& s) {
    std::vector<robots::Pose> p;
    for (const auto& r : s.robots) p.push_back(r.pose);
    return p;
}

}  // namespace

Simulation::Simulation(const Scenario& scenario)
    : m_scenario(scenario), m_controller(coverage::ControllerDef{scenario.gain}, equipmentOf(scenario)) {
    validate(m_scenario);
    robots::SwarmWorldDef wd;
    wd.arena = m_scenario.canvas;
    wd.robotRadius = m_scenario.robotRadius;
    wd.collisions = m_scenario.collisions;
    const auto initial = posesOf(m_scenario);
    m_world = std::make_unique<robots::SwarmWorld>(wd, initial);
    canvas::CanvasSpec cs;
    cs.widthPx = m_scenario.canvasWidthPx;
    cs.heightPx = m_scenario.canvasHeightPx();
    cs.area = m_scenario.canvas;
    cs.mode = m_scenario.mode;
    m_canvas = std::make_unique<canvas::Canvas>(cs);
    const std::size_t n = m_scenario.robots.size();
    m_positions.resize(n);
    m_commands.resize(n);
    m_before = m_world->poses();
    m_field = m_scenario.densitiesAt(0.0);
}

Simulation::~Simulation() = default;

void Simulation::setL(double metres) {
    if (metres > 0.0) m_scenario.L = metres;
}

void Simulation::setTrailWidth(double paperUnits) {
    if (paperUnits >= 0.0) m_scenario.trailWidth = paperUnits;
}

void Simulation::setDensities(const coverage::DensityField& field) {
    // Element-wise copy keeps the vectors' storage once warm (no allocation
    // per step when the number of Gaussians stays the same).
    for (std::size_t p = 0; p < field.size(); ++p) m_field[p].terms.assign(field[p].terms.begin(), field[p].terms.end());
    m_external = true;
}

void Simulation::clearCanvas() { m_canvas->clear(); }

void Simulation::step() {
    const auto t0 = Clock::now();
    const double t = time();
    if (!m_external) m_scenario.densitiesAt(t, m_field);
    m_before = m_world->poses();
    for (std::size_t i = 0; i < m_before.size(); ++i) m_positions[i] = m_before[i].position;
    m_controller.compute(m_positions, m_field, m_scenario.canvas, m_coverage);
    const auto t1 = Clock::now();

    for (std::size_t i = 0; i < m_before.size(); ++i) {
        m_commands[i] = robots::toUnicycle(m_coverage[i].control, m_before[i].heading, m_scenario.L, m_scenario.limits);
    }
    const auto t2 = Clock::now();

    m_world->step(m_commands, m_scenario.dt);
    const auto t3 = Clock::now();

    const double width = m_scenario.strokeWidthMetres();
    const auto& after = m_world->poses();
    // Paint is laid in proportion to the time spent under the brush: a dose
    // of paintRate * dt per step, spread along the step's segment.
    const double dose = m_scenario.paintRate * m_scenario.dt;
    if (width > 0.0 && dose > 0.0) {
        for (std::size_t i = 0; i < after.size(); ++i) {
            m_canvas->stroke(static_cast<int>(i), m_before[i].position, after[i].position, m_coverage[i].alpha, width,
                             dose);
        }
    }
    const auto t4 = Clock::now();
    m_profile = {seconds(t0, t1), seconds(t1, t2), seconds(t2, t3), seconds(t3, t4)};
    ++m_step;
}

void Simulation::runUntil(double secondsToReach) {
    while (time() < secondsToReach - 1e-9 * m_scenario.dt) step();
}

std::uint64_t Simulation::stateDigest() const {
    Fnv1a h;
    for (const auto& p : poses()) {
        h.value(p.position.x());
        h.value(p.position.y());
        h.value(p.heading);
    }
    const auto& spec = m_canvas->spec();
    for (int y = 0; y < spec.heightPx; ++y) {
        for (int x = 0; x < spec.widthPx; ++x) h.value(m_canvas->linearRgb(x, y));
    }
    return h.digest();
}

canvas::PngText runMetadata(const Simulation& sim) {
    const Scenario& s = sim.scenario();
    auto num = [](double x) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.9g", x);
        return std::string(buf);
    };
    std::string robots;
    for (const auto& r : s.robots) robots += (robots.empty() ? "" : " ") + r.pigments.letters();
    canvas::PngText text = {
        {"Software", std::string("swarmpaint ") + versionString()},
        {"Title", s.name},
        {"swarmpaint:scenario", s.sourceFile},
        {"swarmpaint:setup", s.setupNumber ? std::to_string(*s.setupNumber) : "custom"},
        {"swarmpaint:robots", robots},
        {"swarmpaint:L_m", num(s.L)},
        {"swarmpaint:trail_width", num(s.trailWidth)},
        {"swarmpaint:dt_s", num(s.dt)},
        {"swarmpaint:seed", std::to_string(s.seed)},
        {"swarmpaint:time_s", num(sim.time())},
        {"swarmpaint:mode", s.mode == canvas::Mode::Light ? "light" : "paint"},
        {"swarmpaint:canvas_m", num(s.canvas.width()) + " x " + num(s.canvas.height())},
    };
    if (!s.description.empty()) text.emplace_back("Description", s.description);
    return text;
}

}  // namespace swarmpaint::sim
