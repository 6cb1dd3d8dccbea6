// Canvas deposit on a 1024² canvas: 12 robots, each a short segment per step
// (4 m/s x 10 ms on a 20 m canvas = 2 px), w = 15 paper units (51 px).
#include "swarmpaint/canvas/canvas.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace swarmpaint;

void BM_CanvasDeposit(benchmark::State& state) {
    canvas::CanvasSpec spec;
    spec.widthPx = spec.heightPx = 1024;
    spec.area = Rect{Vec2(0, 0), Vec2(20, 20)};
    spec.mode = state.range(0) == 0 ? canvas::Mode::Paint : canvas::Mode::Light;
    canvas::Canvas c(spec);
    const double width = 15.0 * 20.0 / 300.0;   // metres
    std::vector<Vec2> pos;
    for (int i = 0; i < 12; ++i) pos.emplace_back(3.0 + i * 1.2, 10.0);
    double t = 0.0;
    for (auto _ : state) {
        for (int i = 0; i < 12; ++i) {
            const Vec2 from = pos[static_cast<std::size_t>(i)];
            const Vec2 to = from + 0.04 * Vec2(std::cos(t + i), std::sin(0.7 * t + i));
            c.stroke(i, from, to, Cmy{0.3, 0.5, 0.2}, width, 0.12);
            pos[static_cast<std::size_t>(i)] = to;
        }
        t += 0.01;
    }
    state.SetItemsProcessed(state.iterations() * 12);   // segments
}
BENCHMARK(BM_CanvasDeposit)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_CanvasToImage(benchmark::State& state) {
    canvas::CanvasSpec spec;
    spec.widthPx = spec.heightPx = 1024;
    spec.area = Rect{Vec2(0, 0), Vec2(20, 20)};
    canvas::Canvas c(spec);
    for (auto _ : state) benchmark::DoNotOptimize(c.toImage());
}
BENCHMARK(BM_CanvasToImage)->Unit(benchmark::kMillisecond);

}  // namespace
