// `swarmpaint render`'s painting loop: music painter + simulation, the
// paper's Setup 3 (N = 12) on a 1024 x 1024 canvas, over a generated piece
// with a chord change every second (the densities glide and cross-fade much
// of the time). Reports simulated seconds per wall second (issue 4: >= 30).
#include "swarmpaint/app/music_run.hpp"
#include "swarmpaint/mapping/palette.hpp"
#include "swarmpaint/music/analyzer.hpp"
#include "swarmpaint/music/midi_file.hpp"
#include "swarmpaint/sim/assets.hpp"

#include <benchmark/benchmark.h>

#include <memory>

namespace {

using namespace swarmpaint;

music::MidiFile benchPiece() {
    // I vi IV V7 in C, one chord a second, for 120 s.
    const std::vector<std::vector<int>> chords = {{48, 60, 64, 67}, {45, 57, 60, 64}, {41, 57, 60, 65}, {43, 59, 62, 65}};
    music::MidiFile m;
    m.tempos.push_back({0.0, 0, 500000.0});
    for (int k = 0; k < 120; ++k) {
        for (int p : chords[static_cast<std::size_t>(k) % 4]) m.notes.push_back({1.0 * k, 1.0 * k + 0.95, p, 80, 0, 0});
    }
    m.duration = 120.0;
    return m;
}

void BM_RenderStepSetup3(benchmark::State& state) {
    const music::Analysis analysis = music::analyseMidi(benchPiece());
    sim::Scenario s;
    s.canvasWidthPx = 1024;
    sim::applySetup(s, sim::loadSetup(3));
    mapping::MusicPainter painter(mapping::MappingSettings{},
                                  app::bundledPalette(), s.canvas);
    painter.setMusic(analysis);
    auto run = std::make_unique<app::MusicRun>(s, painter);
    run->runUntil(2.0);   // past the first chord: every Gaussian present
    long long steps = 0;
    for (auto _ : state) {
        // Loop over the piece, so long runs keep changing chords.
        if (run->time() >= 118.0) {
            state.PauseTiming();
            run = std::make_unique<app::MusicRun>(s, painter);
            run->runUntil(2.0);
            state.ResumeTiming();
        }
        run->step();
        ++steps;
    }
    state.counters["sim_s_per_wall_s"] =
        benchmark::Counter(static_cast<double>(steps) * s.dt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderStepSetup3)->Unit(benchmark::kMicrosecond);

}  // namespace
