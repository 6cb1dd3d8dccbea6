#include "commands.hpp"

#include "swarmpaint/app/progress.hpp"
#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/file.hpp"
#include "swarmpaint/sim/scenario.hpp"
#include "swarmpaint/sim/simulation.hpp"
#include "swarmpaint/sim/trace.hpp"

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <unistd.h>

namespace swarmpaint::app {

void applyOverrides(sim::Scenario& s, const ScenarioOverrides& o, const sim::RobotSetup* setup) {
    if (o.seed) s.seed = static_cast<std::uint64_t>(*o.seed);
    if (o.widthPx) s.canvasWidthPx = *o.widthPx;
    if (o.light) s.mode = canvas::Mode::Light;
    if (setup) sim::applySetup(s, *setup);
    if (o.L) s.L = *o.L;
    if (o.trailWidth) s.trailWidth = *o.trailWidth;
    if (o.seconds) s.duration = *o.seconds;
}

int runSimulate(const SimulateOptions& o) {
    sim::Scenario scenario = sim::loadScenario(o.scenarioPath);
    // Options override the file.
    const auto setup = o.scenario.setup ? std::optional(sim::loadSetupArgument(*o.scenario.setup)) : std::nullopt;
    applyOverrides(scenario, o.scenario, setup ? &*setup : nullptr);
    sim::validate(scenario);

    const std::string out = o.out ? *o.out : defaultPngName(scenario.name, "scenario");
    // Fail on an unwritable output before spending minutes painting.
    std::vector<NamedPath> outputs{{"--out", out, ".png"}};
    if (o.trace) outputs.push_back({"--trace", *o.trace});
    checkOutputs({{"the scenario", o.scenarioPath}}, outputs);

    sim::Simulation simulation(scenario);
    std::unique_ptr<sim::TraceWriter> trace;
    if (o.trace) trace = std::make_unique<sim::TraceWriter>(*o.trace);

    const auto start = std::chrono::steady_clock::now();
    ProgressBar bar("painting", scenario.duration, !o.quiet);
    const auto steps = static_cast<long long>(std::ceil(scenario.duration / scenario.dt - 1e-9));
    for (long long k = 0; k < steps; ++k) {
        simulation.step();
        if (trace && k % o.traceEvery == 0) trace->write(simulation);
        if ((k & 63) == 0) bar.update(simulation.time());
    }
    bar.finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    canvas::writePng(out, simulation.canvas().toImage(), sim::runMetadata(simulation));
    if (trace) trace->commit();
    const auto& spec = simulation.canvas().spec();
    std::fprintf(reportStream(), "wrote %s (%dx%d px, %zu %s, %.1f s simulated in %.2f s, %.0fx real time)\n",
                std::filesystem::absolute(out).c_str(), spec.widthPx, spec.heightPx, scenario.robots.size(),
                scenario.robots.size() == 1 ? "robot" : "robots",
                simulation.time(), wall, wall > 0.0 ? simulation.time() / wall : 0.0);
    if (o.trace) std::fprintf(reportStream(), "wrote %s\n", std::filesystem::absolute(*o.trace).c_str());
    return 0;
}

void warn(const std::string& text) {
    if (!text.empty()) std::fprintf(stderr, "swarmpaint: warning: %s\n", text.c_str());
}

std::string defaultPngName(const std::string& name, const std::string& fallback) {
    // The name's last part only: a scenario named "../x" or "/etc/x" must not
    // choose the folder.
    std::string stem = std::filesystem::path(name).filename().string();
    if (stem.empty() || stem == "." || stem == ".." || stem.front() == '.') stem = fallback;
    return stem + ".png";
}

void requireFolderOf(const std::string& path) {
    namespace fs = std::filesystem;
    const auto dir = fs::absolute(path).parent_path();
    std::error_code ec;
    if (fs::is_directory(dir, ec)) return;
    // "song.wav/x.png": say that song.wav is a file, not that a folder is missing.
    for (fs::path up = dir; !up.empty() && up != up.root_path(); up = up.parent_path()) {
        if (fs::exists(fs::symlink_status(up, ec))) {
            if (!fs::is_directory(up, ec)) throw InputError(path, "", up.string() + " is a file, not a folder");
            break;
        }
    }
    throw InputError(path, "", "the folder " + dir.string() + " does not exist");
}

namespace {

bool sameFile(const std::string& a, const std::string& b) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
    const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec), cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
    return !ca.empty() && ca == cb;
}

bool g_reportToStderr = false;

}  // namespace

std::FILE* reportStream() { return g_reportToStderr ? stderr : stdout; }

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

void checkOutputs(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
    std::vector<std::string> targets;   // of the outputs checked so far
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const NamedPath& out = outputs[i];
        if (out.path.empty()) throw InputError("", out.what, "is an empty file name");
        if (isStandardOutput(out.path)) g_reportToStderr = true;
        requireFolderOf(out.path);
        std::error_code ec;
        if (std::filesystem::is_directory(out.path, ec)) throw InputError(out.path, "", "is a folder; " + out.what + " names a file");
        const OutputPlace place = resolveOutput(out.path);
        targets.push_back(place.direct ? std::string() : place.target);
        // Writable now, not found out after minutes of painting (a read-only
        // folder or disk; as root only a read-only mount says no).
        const std::string where = place.direct ? place.target : std::filesystem::absolute(place.target).parent_path().string();
        if (::access(where.c_str(), W_OK) != 0) {
            const int error = errno;
            throw InputError(out.path, "", (place.direct ? "cannot write it: " : "cannot write into the folder " + where + ": ") +
                                               std::strerror(error));
        }
        if (place.direct) continue;   // /dev/null and pipes: nothing is replaced
        for (const NamedPath& in : inputs) {
            if (sameFile(place.target, in.path)) {
                throw InputError(out.path, out.what, "is " + in.what + " as well; writing it would destroy it");
            }
        }
        for (std::size_t j = 0; j < i; ++j) {
            if (!targets[j].empty() && sameFile(place.target, targets[j])) {
                throw InputError(out.path, out.what, "is also " + outputs[j].what + "; give each output its own file");
            }
        }
        if (!out.extension.empty()) {
            const std::string ext = lowerExtension(out.path);
            // Only the extension of another format is refused: "painting-v1.2"
            // or "take.final" is a name, not a claim.
            static const std::set<std::string> kFormats = {
                ".png", ".jpg", ".jpeg", ".bmp", ".gif", ".tif", ".tiff", ".webp", ".ppm", ".pgm", ".svg", ".pdf", ".exr",
                ".wav", ".flac", ".ogg", ".oga", ".opus", ".mp3", ".aif", ".aiff", ".m4a", ".aac", ".wv", ".mid", ".midi",
                ".mp4", ".avi", ".mkv", ".mov", ".webm", ".csv", ".json", ".lab", ".txt"};
            const bool wave = out.extension == ".wav" && ext == ".wave";
            if (kFormats.count(ext) && ext != out.extension && !wave) {
                std::string format = out.extension.substr(1);
                for (char& c : format) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
                throw InputError(out.path, out.what, "is written as " + format + "; name it " + out.extension +
                                                         " (or leave the extension out)");
            }
        }
    }
}

int runListSetups() {
    std::printf("The paper's Table I setups (use --setup N):\n");
    std::printf("%5s %3s %5s %5s  %s\n", "setup", "N", "L", "w", "pigments per robot");
    for (int n = 1; n <= 13; ++n) {
        const sim::RobotSetup s = sim::loadSetup(n);
        std::string robots;
        for (const auto& e : s.equipment) robots += (robots.empty() ? "" : " ") + e.letters();
        std::printf("%5d %3zu %5g %5g  %s\n", n, s.equipment.size(), s.L, s.trailWidth, robots.c_str());
    }
    return 0;
}

}  // namespace swarmpaint::app
