#include "swarmpaint/sim/scenario.hpp"

#include "json_reader.hpp"
#include "swarmpaint/core/error.hpp"
#include "swarmpaint/sim/assets.hpp"
#include "swarmpaint/sim/random.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>

namespace swarmpaint::sim {
namespace {

constexpr double kMaxDt = 0.1;          // seconds; coarser steps make the trails polygonal
constexpr double kMinDt = 1e-4;         // seconds; finer steps draw nothing finer (a trail moves ~0.1 mm a step) and a run never ends
constexpr double kMaxWeight = 1e6;      // a density's K; larger overflows the coverage sums and says nothing more
constexpr double kMaxDuration = kMaxDurationSeconds;
constexpr int kMinPixels = 16;
constexpr int kMaxPixels = 8192;

std::string indexed(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string fmt(double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

coverage::Gaussian readGaussian(ObjectReader& r, const std::string& file) {
    coverage::Gaussian g;
    const auto mean = readPair(r.require("mean"), file, r.fieldPath("mean"));
    const auto sigma = readPair(r.require("sigma"), file, r.fieldPath("sigma"));
    g.mean = Vec2(mean[0], mean[1]);
    g.sigma = Vec2(sigma[0], sigma[1]);
    for (int k = 0; k < 2; ++k) {
        if (sigma[static_cast<std::size_t>(k)] <= 0.0) {
            throw InputError(file, r.fieldPath("sigma") + "[" + std::to_string(k) + "]",
                             "must be > 0 metres, got " + fmt(sigma[static_cast<std::size_t>(k)]));
        }
    }
    g.weight = r.number("K", 1.0);
    if (!(g.weight >= 0.0 && g.weight <= kMaxWeight)) r.fail("K", "must be >= 0 and <= 1000000, got " + fmt(g.weight));
    return g;
}

void readDensities(const Json& list, const std::string& file, Scenario& s) {
    if (!list.is_array()) throw InputError(file, "densities", "expected an array of densities");
    if (list.empty()) throw InputError(file, "densities", "at least one density is needed (nothing to paint)");
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string path = indexed("densities", i);
        ObjectReader r(list[i], file, path);
        const std::string letters = r.string("pigment", "");
        if (letters.empty()) r.fail("pigment", r.has("pigment") ? "must not be empty" : "missing required field");
        const auto pigments = PigmentSet::parse(letters);
        if (!pigments) r.fail("pigment", "expected pigment letters from C, M, Y, got \"" + letters + "\"");

        std::vector<DensityKeyframe> keys;
        if (const Json* kf = r.find("keyframes")) {
            for (const char* field : {"mean", "sigma", "K"}) {
                if (r.has(field)) r.fail(field, "give either keyframes or mean/sigma/K, not both");
            }
            if (!kf->is_array() || kf->empty()) r.fail("keyframes", "expected a non-empty array of keyframes");
            for (std::size_t k = 0; k < kf->size(); ++k) {
                ObjectReader kr((*kf)[k], file, indexed(r.fieldPath("keyframes"), k));
                DensityKeyframe key;
                key.time = kr.requireNumber("t");
                if (key.time < 0.0) kr.fail("t", "must be >= 0 seconds");
                if (!keys.empty() && key.time <= keys.back().time) kr.fail("t", "keyframe times must increase");
                key.gaussian = readGaussian(kr, file);
                kr.finish();
                keys.push_back(key);
            }
        } else {
            keys.push_back({0.0, readGaussian(r, file)});
        }
        r.finish();
        for (int j = 0; j < kPigmentCount; ++j) {
            if (pigments->has(j)) s.densities.push_back({static_cast<Pigment>(j), keys});
        }
    }
}

void readRobots(const Json& list, const std::string& file, Scenario& s) {
    if (!list.is_array()) throw InputError(file, "robots", "expected an array of robots");
    if (list.empty()) throw InputError(file, "robots", "at least one robot is needed (N = 0)");
    for (std::size_t i = 0; i < list.size(); ++i) {
        ObjectReader r(list[i], file, indexed("robots", i));
        RobotSpec spec;
        spec.pose.position = Vec2(r.requireNumber("x"), r.requireNumber("y"));
        spec.pose.heading = r.number("theta", std::numbers::pi / 2);
        const std::string letters = r.string("pigments", "");
        if (!r.has("pigments")) r.fail("pigments", "missing required field");
        const auto pigments = PigmentSet::parse(letters);
        if (!pigments) r.fail("pigments", "expected one to three of the letters C, M, Y, got \"" + letters + "\"");
        spec.pigments = *pigments;
        r.finish();
        s.robots.push_back(spec);
    }
}

RobotSetup parseSetup(const Json& j, const std::string& file) {
    ObjectReader r(j, file, "");
    RobotSetup setup;
    if (const Json* n = r.find("setup")) setup.number = static_cast<int>(readInteger(*n, file, "setup", 0, 999));
    setup.name = r.string("name", setup.number > 0 ? "Setup " + std::to_string(setup.number) : "custom setup");
    r.string("source", "");
    const Json& robots = r.require("robots");
    if (!robots.is_array() || robots.empty()) r.fail("robots", "expected a non-empty array of pigment strings like \"CM\"");
    for (std::size_t i = 0; i < robots.size(); ++i) {
        const std::string path = indexed("robots", i);
        if (!robots[i].is_string()) throw InputError(file, path, "expected pigment letters like \"CMY\"");
        const auto p = PigmentSet::parse(robots[i].get<std::string>());
        if (!p) throw InputError(file, path, "expected one to three of the letters C, M, Y, got " + robots[i].dump());
        setup.equipment.push_back(*p);
    }
    setup.L = r.requireNumber("L");
    if (setup.L <= 0.0) r.fail("L", "must be > 0 metres, got " + fmt(setup.L));
    setup.trailWidth = r.requireNumber("trail_width");
    if (setup.trailWidth < 0.0) r.fail("trail_width", "must be >= 0, got " + fmt(setup.trailWidth));
    r.finish();
    return setup;
}

}  // namespace

coverage::Gaussian DensitySpec::at(double time) const {
    if (keyframes.size() == 1 || time <= keyframes.front().time) return keyframes.front().gaussian;
    if (time >= keyframes.back().time) return keyframes.back().gaussian;
    const auto next = std::upper_bound(keyframes.begin(), keyframes.end(), time,
                                       [](double t, const DensityKeyframe& k) { return t < k.time; });
    const auto& b = *next;
    const auto& a = *(next - 1);
    const double s = (time - a.time) / (b.time - a.time);
    coverage::Gaussian g;
    g.mean = (1.0 - s) * a.gaussian.mean + s * b.gaussian.mean;
    g.sigma = (1.0 - s) * a.gaussian.sigma + s * b.gaussian.sigma;
    g.weight = (1.0 - s) * a.gaussian.weight + s * b.gaussian.weight;
    return g;
}

int Scenario::canvasHeightPx() const {
    return std::max(1, static_cast<int>(std::lround(canvasWidthPx * canvas.height() / canvas.width())));
}

coverage::DensityField Scenario::densitiesAt(double time) const {
    coverage::DensityField field;
    densitiesAt(time, field);
    return field;
}

void Scenario::densitiesAt(double time, coverage::DensityField& out) const {
    for (auto& d : out) d.terms.clear();
    for (const auto& d : densities) out[static_cast<std::size_t>(d.pigment)].terms.push_back(d.at(time));
}

Scenario parseScenario(const std::string& jsonText, const std::string& displayName) {
    const Json j = parseJson(jsonText, displayName);
    const std::string& file = displayName;
    ObjectReader r(j, file, "");
    Scenario s;
    s.sourceFile = displayName;
    s.name = r.string("name", s.name);
    s.description = r.string("description", "");

    {
        ObjectReader c(r.require("canvas"), file, "canvas");
        const double w = c.requireNumber("width_m");
        const double h = c.requireNumber("height_m");
        if (w <= 0.0) c.fail("width_m", "the canvas must have a positive size, got " + fmt(w));
        if (h <= 0.0) c.fail("height_m", "the canvas must have a positive size, got " + fmt(h));
        s.canvas = Rect{Vec2::Zero(), Vec2(w, h)};
        if (const Json* px = c.find("pixels")) {
            s.canvasWidthPx = static_cast<int>(readInteger(*px, file, "canvas.pixels", kMinPixels, kMaxPixels));
        }
        c.finish();
    }

    const std::string mode = r.string("mode", "paint");
    if (mode == "paint") s.mode = canvas::Mode::Paint;
    else if (mode == "light") s.mode = canvas::Mode::Light;
    else r.fail("mode", "expected \"paint\" or \"light\", got \"" + mode + "\"");

    const std::string layout = r.string("layout", "line");
    if (layout == "line") s.layout = Layout::Line;
    else if (layout == "random") s.layout = Layout::Random;
    else r.fail("layout", "expected \"line\" or \"random\", got \"" + layout + "\"");

    if (const Json* seed = r.find("seed")) {
        s.seed = static_cast<std::uint64_t>(readInteger(*seed, file, "seed", 0, 9007199254740992LL));
    }

    s.robotRadius = r.number("robot_radius", s.robotRadius);
    if (s.robotRadius <= 0.0) r.fail("robot_radius", "must be > 0 metres, got " + fmt(s.robotRadius));

    const Json* robots = r.find("robots");
    const Json* setup = r.find("setup");
    if (robots && setup) r.fail("setup", "give either robots or setup, not both");
    if (!robots && !setup) r.fail("robots", "missing: give robots (a list) or setup (a number 1-13 or a file)");
    std::optional<RobotSetup> preset;
    if (robots) {
        readRobots(*robots, file, s);
    } else if (setup->is_string()) {
        // A relative setup path is read from the scenario's own folder.
        std::filesystem::path p(setup->get<std::string>());
        if (p.is_relative()) p = std::filesystem::path(file).parent_path() / p;
        try {
            preset = loadSetupFile(p.string());
        } catch (const InputError& e) {
            r.fail("setup", e.what());   // the scenario and its field, then the setup file's own error
        }
    } else {
        preset = loadSetup(static_cast<int>(readInteger(*setup, file, "setup", 1, 13)));
    }

    readDensities(r.require("densities"), file, s);

    // A setup brings its own L and w; explicit fields in the scenario win.
    if (preset) applySetup(s, *preset);
    s.L = r.number("L", s.L);
    if (s.L <= 0.0) r.fail("L", "must be > 0 metres, got " + fmt(s.L));
    s.trailWidth = r.number("trail_width", s.trailWidth);
    if (s.trailWidth < 0.0) r.fail("trail_width", "must be >= 0, got " + fmt(s.trailWidth));
    s.paintRate = r.number("paint_rate", s.paintRate);
    if (s.paintRate < 0.0) r.fail("paint_rate", "must be >= 0 (optical density per second), got " + fmt(s.paintRate));
    s.dt = r.number("dt", s.dt);
    if (!(s.dt >= kMinDt && s.dt <= kMaxDt)) {
        r.fail("dt", "must be >= " + fmt(kMinDt) + " and <= " + fmt(kMaxDt) + " seconds, got " + fmt(s.dt));
    }
    s.duration = r.number("duration_s", s.duration);
    if (!(s.duration > 0.0 && s.duration <= kMaxDuration)) {
        r.fail("duration_s", "must be > 0 and <= " + fmt(kMaxDuration) + " seconds (a day), got " + fmt(s.duration));
    }
    s.gain = r.number("gain", s.gain);
    if (s.gain <= 0.0) r.fail("gain", "must be > 0, got " + fmt(s.gain));
    s.limits.maxSpeed = r.number("max_speed", s.limits.maxSpeed);
    if (s.limits.maxSpeed <= 0.0) r.fail("max_speed", "must be > 0 m/s, got " + fmt(s.limits.maxSpeed));
    s.limits.maxTurnRate = r.number("max_turn_rate", s.limits.maxTurnRate);
    if (s.limits.maxTurnRate <= 0.0) r.fail("max_turn_rate", "must be > 0 rad/s, got " + fmt(s.limits.maxTurnRate));
    s.collisions = r.boolean("collisions", s.collisions);
    r.finish();

    try {
        validate(s);
    } catch (const InputError& e) {
        throw InputError(file, "", e.what());
    }
    return s;
}

void validate(const Scenario& s) {
    if (s.robots.empty()) throw InputError("", "robots", "at least one robot is needed (N = 0)");
    if (!(s.duration > 0.0 && s.duration <= kMaxDuration)) {
        throw InputError("", "duration_s", "must be > 0 and <= " + fmt(kMaxDuration) + " seconds (a day), got " + fmt(s.duration));
    }
    const double minSide = std::min(s.canvas.width(), s.canvas.height());
    if (!(minSide > 4.0 * s.robotRadius)) {
        throw InputError("", "robot_radius", "the canvas must be more than four robot radii (" + fmt(4.0 * s.robotRadius) +
                                                  " m) on its shorter side, got " + fmt(s.canvas.width()) + " x " +
                                                  fmt(s.canvas.height()) + " m");
    }
    // The picture's height follows from its width in pixels and the canvas's shape.
    const double heightPx = s.canvasWidthPx * s.canvas.height() / s.canvas.width();
    if (!(heightPx >= 0.5 && heightPx <= kMaxPixels)) {
        throw InputError("", "canvas", "at " + std::to_string(s.canvasWidthPx) + " pixels across, a " + fmt(s.canvas.width()) +
                                           " x " + fmt(s.canvas.height()) + " m canvas would be " + (heightPx < 1e12 ? std::to_string(std::llround(heightPx)) : fmt(heightPx)) +
                                           " pixels high (1 to " + std::to_string(kMaxPixels) +
                                           "): give it a shape nearer a square, or another pixel width");
    }
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
        const auto& p = s.robots[i].pose;
        if (!s.canvas.contains(p.position)) {
            throw InputError("", indexed("robots", i),
                             "position (" + fmt(p.position.x()) + ", " + fmt(p.position.y()) +
                                 ") is outside the canvas [0, " + fmt(s.canvas.width()) + "] x [0, " +
                                 fmt(s.canvas.height()) + "]");
        }
        if (s.robots[i].pigments.empty()) throw InputError("", indexed("robots", i) + ".pigments", "carries no pigment");
    }
    if (s.strokeWidthMetres() > minSide) {
        // Named with its value, which may have come from an option (--width).
        throw InputError("", "trail_width", "a trail " + fmt(s.trailWidth) + " paper units wide (" + fmt(s.strokeWidthMetres()) +
                                                " m) is wider than the canvas's shorter side (" + fmt(minSide) + " m)");
    }
}

Scenario loadScenario(const std::string& path) { return parseScenario(readTextFile(path), path); }

RobotSetup loadSetupFile(const std::string& path) { return parseSetup(readJsonFile(path), path); }

RobotSetup loadSetup(int number) {
    if (number < 1 || number > 13) {
        throw InputError("", "setup", "the paper's setups are numbered 1 to 13, got " + std::to_string(number));
    }
    char name[32];
    std::snprintf(name, sizeof name, "setups/setup-%02d.json", number);
    return loadSetupFile(assetPath(name).string());
}

RobotSetup loadSetupArgument(const std::string& numberOrPath) {
    const bool numeric = !numberOrPath.empty() && numberOrPath.size() <= 3 &&
                         std::all_of(numberOrPath.begin(), numberOrPath.end(), [](char c) { return c >= '0' && c <= '9'; });
    const std::string numbered = "the paper's setups are numbered 1 to 13, got " + numberOrPath;
    if (numeric) {
        const int number = std::stoi(numberOrPath);
        if (number < 1 || number > 13) throw InputError("", "--setup", numbered);
        return loadSetup(number);
    }
    // Another number (3.5, -2, 1e3) is a setup number gone wrong, not a file name.
    char* end = nullptr;
    std::strtod(numberOrPath.c_str(), &end);
    std::error_code ec;
    if (!numberOrPath.empty() && end == numberOrPath.c_str() + numberOrPath.size() && !std::filesystem::exists(numberOrPath, ec)) {
        throw InputError("", "--setup", numbered);
    }
    return loadSetupFile(numberOrPath);
}

void applySetup(Scenario& s, const RobotSetup& setup) {
    s.robots.clear();
    s.setupNumber = setup.number > 0 ? std::optional<int>(setup.number) : std::nullopt;
    s.L = setup.L;
    s.trailWidth = setup.trailWidth;
    const std::size_t n = setup.equipment.size();
    SplitMix64 rng(s.seed);
    const double r = s.robotRadius;
    for (std::size_t i = 0; i < n; ++i) {
        RobotSpec spec;
        spec.pigments = setup.equipment[i];
        if (s.layout == Layout::Line) {
            // The authors' start: evenly spaced on one horizontal line, facing up.
            spec.pose.position = Vec2(s.canvas.min.x() + (static_cast<double>(i) + 0.5) * s.canvas.width() / static_cast<double>(n),
                                      s.canvas.min.y() + 0.5 * s.canvas.height());
            spec.pose.heading = std::numbers::pi / 2;
        } else {
            spec.pose.position = Vec2(s.canvas.min.x() + r + rng.uniform() * (s.canvas.width() - 2 * r),
                                      s.canvas.min.y() + r + rng.uniform() * (s.canvas.height() - 2 * r));
            spec.pose.heading = (2.0 * rng.uniform() - 1.0) * std::numbers::pi;
        }
        s.robots.push_back(spec);
    }
}

}  // namespace swarmpaint::sim
