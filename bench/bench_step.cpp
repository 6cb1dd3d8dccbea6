// One control step: Voronoi per pigment + cell integrals + control law +
// unicycle conversion + Box2D, at N = 6, 12, 100, 1000 robots carrying all
// three pigments, 3 Gaussians per pigment. And a whole simulation step with
// painting on a 1024² canvas.
#include "swarmpaint/coverage/controller.hpp"
#include "swarmpaint/robots/swarm_world.hpp"
#include "swarmpaint/sim/random.hpp"
#include "swarmpaint/sim/scenario.hpp"
#include "swarmpaint/sim/simulation.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace swarmpaint;

const Rect kCanvas{Vec2(0, 0), Vec2(20, 20)};

coverage::DensityField benchField() {
    coverage::DensityField f;
    const double means[9][2] = {{5, 5}, {14, 6}, {10, 15}, {6, 12}, {15, 15}, {11, 4},
                                {3, 16}, {17, 9}, {9, 9}};
    for (int j = 0; j < 3; ++j) {
        for (int g = 0; g < 3; ++g) {
            const auto* m = means[3 * j + g];
            f[static_cast<std::size_t>(j)].terms.push_back(
                coverage::Gaussian{Vec2(m[0], m[1]), Vec2(2.0 + g, 2.5), 50.0});
        }
    }
    return f;
}

void BM_ControlStep(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    sim::SplitMix64 rng(11);
    std::vector<robots::Pose> poses;
    for (std::size_t i = 0; i < n; ++i) {
        poses.push_back({Vec2(0.5 + 19.0 * rng.uniform(), 0.5 + 19.0 * rng.uniform()), 6.28 * rng.uniform()});
    }
    const double radius = std::min(0.3, 0.25 * 20.0 / std::sqrt(static_cast<double>(n)));
    robots::SwarmWorld world({kCanvas, radius, true, 8, 3}, poses);
    coverage::CoverageController controller({1.0}, std::vector<PigmentSet>(n, PigmentSet(7)));
    const coverage::DensityField field = benchField();
    const robots::UnicycleLimits limits;
    std::vector<Vec2> positions(n);
    std::vector<coverage::RobotCoverage> cov;
    std::vector<robots::UnicycleCommand> cmds(n);
    for (auto _ : state) {
        const auto& p = world.poses();
        for (std::size_t i = 0; i < n; ++i) positions[i] = p[i].position;
        controller.compute(positions, field, kCanvas, cov);
        for (std::size_t i = 0; i < n; ++i) cmds[i] = robots::toUnicycle(cov[i].control, p[i].heading, 1.0, limits);
        world.step(cmds, 0.01);
        benchmark::DoNotOptimize(cov.data());
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ControlStep)->Arg(6)->Arg(12)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// The coverage part alone (no physics), to see where time goes.
void BM_CoverageOnly(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    sim::SplitMix64 rng(11);
    std::vector<Vec2> positions;
    for (std::size_t i = 0; i < n; ++i) positions.emplace_back(0.5 + 19.0 * rng.uniform(), 0.5 + 19.0 * rng.uniform());
    coverage::CoverageController controller({1.0}, std::vector<PigmentSet>(n, PigmentSet(7)));
    const coverage::DensityField field = benchField();
    std::vector<coverage::RobotCoverage> cov;
    for (auto _ : state) {
        controller.compute(positions, field, kCanvas, cov);
        benchmark::DoNotOptimize(cov.data());
    }
}
BENCHMARK(BM_CoverageOnly)->Arg(12)->Arg(1000)->Unit(benchmark::kMicrosecond);

// A whole simulation step of the paper's Setup 3 (N = 12), painting on 1024².
void BM_SimulationStepSetup3(benchmark::State& state) {
    sim::Scenario s;
    s.canvas = kCanvas;
    s.canvasWidthPx = 1024;
    for (int j = 0; j < 3; ++j) {
        for (const auto& g : benchField()[static_cast<std::size_t>(j)].terms) {
            s.densities.push_back({static_cast<Pigment>(j), {{0.0, g}}});
        }
    }
    sim::applySetup(s, sim::loadSetup(3));
    sim::Simulation simulation(s);
    for (auto _ : state) simulation.step();
    state.counters["sim_s_per_wall_s"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * s.dt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulationStepSetup3)->Unit(benchmark::kMicrosecond);

}  // namespace

namespace {
// The partition alone: three bounded Voronoi diagrams over the same robots.
void BM_VoronoiOnly(benchmark::State& state) {
    using namespace swarmpaint;
    const auto n = static_cast<std::size_t>(state.range(0));
    sim::SplitMix64 rng(11);
    std::vector<Vec2> positions;
    for (std::size_t i = 0; i < n; ++i) positions.emplace_back(0.5 + 19.0 * rng.uniform(), 0.5 + 19.0 * rng.uniform());
    coverage::BoundedVoronoi v;
    for (auto _ : state) {
        for (int j = 0; j < 3; ++j) v.compute(positions, Rect{Vec2(0, 0), Vec2(20, 20)});
        benchmark::DoNotOptimize(&v);
    }
}
BENCHMARK(BM_VoronoiOnly)->Arg(12)->Arg(1000)->Unit(benchmark::kMicrosecond);
}  // namespace
