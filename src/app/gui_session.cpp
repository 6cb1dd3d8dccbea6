#include "swarmpaint/app/gui.hpp"
#include "swarmpaint/app/music_run.hpp"

#include "swarmpaint/canvas/image.hpp"
#include "swarmpaint/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace swarmpaint::app {

std::string unusedPath(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (path.empty() || !fs::exists(path, ec)) return path;
    const fs::path p(path);
    for (int n = 2; n < 100000; ++n) {
        fs::path candidate = p.parent_path() / (p.stem().string() + "-" + std::to_string(n) + p.extension().string());
        if (!fs::exists(candidate, ec)) return candidate.string();
    }
    return path;
}

void centreAt(coverage::DensityField& field, const Vec2& centre) {
    const auto now = coverage::massCentre(field);
    if (!now) return;
    const Vec2 shift = centre - *now;
    for (auto& density : field) {
        for (auto& g : density.terms) g.mean += shift;
    }
}

coverage::DensityField centredAt(const coverage::DensityField& field, const Vec2& centre) {
    coverage::DensityField out = field;
    centreAt(out, centre);
    return out;
}

void rememberRecent(std::vector<std::string>& recent, const std::string& path) {
    recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
    recent.insert(recent.begin(), path);
    if (recent.size() > kMaxRecent) recent.resize(kMaxRecent);
}

GuiSession::GuiSession(sim::Scenario scenario) : m_base(scenario), m_scenario(std::move(scenario)) {
    sim::validate(m_scenario);
    m_userL = m_scenario.L;
    rebuild();
}

void GuiSession::setMusic(mapping::MusicPainter painter) {
    m_painter = std::move(painter);
    m_centre.reset();
    m_pressed = false;
    m_scenario.L = m_userL;
    rebuild();
}

int GuiSession::advanceMusic(double musicSeconds) {
    if (!m_painter) return advance(0.0);
    const double dt = m_scenario.dt;
    auto jumpTo = [&](double t) {
        m_musicBase = t;
        m_musicSteps = 0;
        m_accumulator = 0.0;
    };
    if (!(musicSeconds >= musicTime())) {
        // A seek back: the painter replays its events from the new time on.
        jumpTo(std::max(0.0, musicSeconds));
        return 0;
    }
    // A seek forward (or a long stall): paint the last stretch only.
    if (musicSeconds - musicTime() > m_maxSteps * dt) jumpTo(musicSeconds - m_maxSteps * dt);
    if (m_paused) {
        // The robots wait; the music (and so the painter) goes on.
        jumpTo(musicSeconds);
        return 0;
    }
    return advanceBy(musicSeconds - musicTime() - m_accumulator);
}

void GuiSession::rebuild() {
    m_sim = std::make_unique<sim::Simulation>(m_scenario);
    m_accumulator = 0.0;
    m_musicBase = 0.0;
    m_musicSteps = 0;
    ++m_generation;
}

std::string GuiSession::apply(const Command& c) {
    using Kind = Command::Kind;
    // Live values the simulation holds; a restart keeps them unless a preset brings its own.
    auto keepLive = [&](sim::Scenario& s) {
        s.L = m_userL;
        s.trailWidth = m_sim->scenario().trailWidth;
        s.mode = m_scenario.mode;
    };
    switch (c.kind) {
    case Kind::SetL:
        if (!(c.value > 0.0) || !std::isfinite(c.value)) return "L must be > 0 metres";
        m_userL = c.value;
        // With music the tempo scales the user's L; either way it acts from the next step.
        m_sim->setL(m_painter ? m_painter->effectiveL(m_userL) : m_userL);
        return {};
    case Kind::SetTrailWidth:
        if (!(c.value >= 0.0) || !std::isfinite(c.value)) return "w must be >= 0";
        m_sim->setTrailWidth(c.value);
        return {};
    case Kind::SetMode: {
        sim::Scenario s = m_scenario;
        keepLive(s);
        s.mode = c.mode;
        m_scenario = s;
        rebuild();
        return c.mode == canvas::Mode::Light ? "light painting: a new canvas" : "paint: a new canvas";
    }
    case Kind::SetPaused:
        m_paused = c.flag;
        m_accumulator = 0.0;
        return {};
    case Kind::SetSpeed:
        if (c.value > 0.0 && std::isfinite(c.value)) m_speed = std::clamp(c.value, 0.05, 20.0);
        return {};
    case Kind::StepOnce:
        stepOnce();
        return {};
    case Kind::Clear:
        m_sim->clearCanvas();
        return "canvas cleared";
    case Kind::Save: {
        if (c.text.empty()) return "save: type a file name first";
        try {
            canvas::writePng(c.text, m_sim->canvas().toImage(), sim::runMetadata(*m_sim));
        } catch (const InputError& e) {
            return std::string("save failed: ") + e.what();
        } catch (const std::exception& e) {
            return std::string("save failed: ") + e.what();
        }
        return "saved " + std::filesystem::absolute(c.text).string();
    }
    case Kind::ApplySetup: {
        if (c.number < 1 || c.number > 13) return "setups are numbered 1 to 13";
        try {
            sim::Scenario s = m_base;
            s.mode = m_scenario.mode;
            sim::applySetup(s, sim::loadSetup(c.number));
            sim::validate(s);
            m_scenario = s;
            m_userL = s.L;
        } catch (const InputError& e) {
            return std::string("setup ") + std::to_string(c.number) + ": " + e.what();
        }
        rebuild();
        return "setup " + std::to_string(c.number) + ": a new swarm and canvas";
    }
    case Kind::ApplySwarm: {
        if (c.equipment.empty()) return "the swarm needs at least one robot";
        for (const auto& e : c.equipment) {
            if (e.empty()) return "every robot needs at least one pigment";
        }
        try {
            sim::Scenario s = m_base;
            keepLive(s);
            sim::RobotSetup custom;
            custom.name = "custom";
            custom.equipment = c.equipment;
            custom.L = s.L;
            custom.trailWidth = s.trailWidth;
            sim::applySetup(s, custom);
            sim::validate(s);
            m_scenario = s;
        } catch (const InputError& e) {
            return std::string("swarm: ") + e.what();
        }
        rebuild();
        return std::to_string(c.equipment.size()) + (c.equipment.size() == 1 ? " robot" : " robots") + ": a new swarm and canvas";
    }
    case Kind::PressCentre:
        m_pressed = true;
        m_centre = c.point;
        if (m_painter) m_painter->holdCentre(c.point, m_hold == HoldMode::UntilNextChord);
        return {};
    case Kind::MoveCentre:
        if (m_pressed) {
            m_centre = c.point;
            if (m_painter) m_painter->holdCentre(c.point, m_hold == HoldMode::UntilNextChord);
        }
        return {};
    case Kind::ReleaseCentre:
        m_pressed = false;
        if (m_hold == HoldMode::UntilReleased) {
            m_centre.reset();
            if (m_painter) m_painter->releaseCentre();
        }
        return {};
    case Kind::LetGoCentre:
        m_pressed = false;
        m_centre.reset();
        if (m_painter) m_painter->releaseCentre();
        return {};
    case Kind::OpenScenario: {
        if (c.text.empty()) return "open: type a scenario file name first";
        try {
            sim::Scenario s = sim::loadScenario(c.text);
            m_base = s;
            m_scenario = std::move(s);
            m_userL = m_scenario.L;
        } catch (const InputError& e) {
            return std::string("open failed: ") + e.what();
        } catch (const std::exception& e) {
            return std::string("open failed: ") + e.what();
        }
        m_centre.reset();
        m_pressed = false;
        rebuild();
        return "opened " + c.text;
    }
    case Kind::OpenAudio:
    case Kind::PlayPause:
    case Kind::SeekMusic:
    case Kind::RestartMusic:
    case Kind::SetVolume:
        // The music belongs to the window (GuiApp), not to the simulation.
        return {};
    }
    return {};
}

void GuiSession::onChordChange() {
    if (m_hold == HoldMode::UntilNextChord && !m_pressed) m_centre.reset();
}

void GuiSession::stepOnce() {
    // Once the user has placed a centre, the session hands the densities in
    // every step (the scenario's own, moved while a centre is held). Until
    // then the simulation reads its keyframes itself: a GUI run nobody
    // touches paints what `swarmpaint simulate` paints.
    if (m_painter) {
        // The music: the painter's densities and tempo-scaled L at the music's time.
        handMusicToSimulation(*m_painter, musicTime(), m_userL, *m_sim, m_field);
        ++m_musicSteps;
        // The painter lets go by itself at a chord change (HoldMode::UntilNextChord).
        if (!m_pressed && !m_painter->state().centreHeld) m_centre.reset();
    } else if (m_centre || m_sim->externalDensities()) {
        m_scenario.densitiesAt(m_sim->time(), m_field);
        if (m_centre) centreAt(m_field, *m_centre);
        m_sim->setDensities(m_field);
    }
    m_sim->step();
}

int GuiSession::advance(double wallSeconds) { return advanceBy(wallSeconds * m_speed); }

int GuiSession::advanceBy(double simulatedSeconds) {
    if (m_paused || !(simulatedSeconds > 0.0)) return 0;
    const double dt = m_scenario.dt;
    m_accumulator += simulatedSeconds;
    int steps = 0;
    // A small tolerance so 1/60 s frames at dt = 0.01 do not drift by rounding.
    while (m_accumulator + 1e-12 >= dt && steps < m_maxSteps) {
        stepOnce();
        m_accumulator -= dt;
        ++steps;
    }
    if (steps == m_maxSteps) m_accumulator = std::min(m_accumulator, dt);
    return steps;
}

void GuiSession::runUntil(double seconds) {
    while (m_sim->time() < seconds - 1e-9) stepOnce();
}

std::vector<canvas::PixelRect> GuiSession::takeDirty(bool& full) {
    // The canvas knows which pixels each robot's brush changed (a new or cleared one: all).
    full = m_sim->takeCanvasDirty(m_dirty);
    std::vector<canvas::PixelRect> out;
    const auto& spec = m_sim->canvas().spec();
    long long area = 0;
    for (const auto& d : m_dirty) {
        if (d.empty()) continue;
        area += static_cast<long long>(d.x1 - d.x0) * (d.y1 - d.y0);
        out.push_back(d);
    }
    // Long batches (a screenshot's run-up) cover most of the canvas: one full upload is cheaper.
    full = full || area > static_cast<long long>(spec.widthPx) * spec.heightPx / 2;
    if (full) out.clear();
    return out;
}

}  // namespace swarmpaint::app
