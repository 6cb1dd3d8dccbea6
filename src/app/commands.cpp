#include "commands.hpp"

#include "swarmpaint/app/progress.hpp"
#include "swarmpaint/core/error.hpp"
#include "swarmpaint/sim/scenario.hpp"
#include "swarmpaint/sim/simulation.hpp"
#include "swarmpaint/sim/trace.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace swarmpaint::app {

int runSimulate(const SimulateOptions& o) {
    sim::Scenario scenario = sim::loadScenario(o.scenarioPath);
    // Options override the file; the order matters: seed and size before the
    // setup (a random layout uses the seed), L and w after it (a setup brings its own).
    if (o.seed) scenario.seed = static_cast<std::uint64_t>(*o.seed);
    if (o.widthPx) scenario.canvasWidthPx = *o.widthPx;
    if (o.light) scenario.mode = canvas::Mode::Light;
    if (o.setup) sim::applySetup(scenario, sim::loadSetupArgument(*o.setup));
    if (o.L) scenario.L = *o.L;
    if (o.trailWidth) scenario.trailWidth = *o.trailWidth;
    if (o.seconds) scenario.duration = *o.seconds;
    sim::validate(scenario);

    const std::string out = o.out ? *o.out : scenario.name + ".png";
    // Fail on an unwritable output before spending minutes painting.
    requireFolderOf(out);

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
    std::printf("wrote %s (%dx%d px, %zu robots, %.1f s simulated in %.2f s, %.0fx real time)\n",
                std::filesystem::absolute(out).c_str(), spec.widthPx, spec.heightPx, scenario.robots.size(),
                simulation.time(), wall, wall > 0.0 ? simulation.time() / wall : 0.0);
    if (o.trace) std::printf("wrote %s\n", std::filesystem::absolute(*o.trace).c_str());
    return 0;
}

void requireFolderOf(const std::string& path) {
    const auto dir = std::filesystem::absolute(path).parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) throw InputError(path, "", "the folder " + dir.string() + " does not exist");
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
