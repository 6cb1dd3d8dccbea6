#include "swarmpaint/render/overlays.hpp"

#include <algorithm>
#include <cmath>

namespace swarmpaint::render {

ImVec2 CanvasPlacement::toScreen(const Vec2& m) const {
    const double u = (m.x() - area.min.x()) / area.width();
    const double v = (area.max.y() - m.y()) / area.height();
    return {min.x + static_cast<float>(u) * (max.x - min.x), min.y + static_cast<float>(v) * (max.y - min.y)};
}

Vec2 CanvasPlacement::toMetres(const ImVec2& s) const {
    const double u = (s.x - min.x) / std::max(1e-6f, max.x - min.x);
    const double v = (s.y - min.y) / std::max(1e-6f, max.y - min.y);
    return {area.min.x() + u * area.width(), area.max.y() - v * area.height()};
}

float CanvasPlacement::pixelsPerMetre() const { return (max.x - min.x) / static_cast<float>(area.width()); }

ImU32 pigmentColour(int pigment, int alpha) {
    // Process-ink colours, sRGB.
    switch (pigment) {
    case 0: return IM_COL32(0, 160, 227, alpha);
    case 1: return IM_COL32(229, 0, 126, alpha);
    default: return IM_COL32(245, 220, 0, alpha);
    }
}

ImU32 mixColour(const Cmy& a, canvas::Mode mode) {
    std::array<double, 3> rgb{};
    if (mode == canvas::Mode::Paint) {
        // Reflectance of a strong coat of the mix (optical density 2 per unit).
        for (int c = 0; c < 3; ++c) rgb[c] = std::exp(-2.0 * std::clamp(a[c], 0.0, 1.0));
    } else {
        // The LED: complementary colour, scaled so its brightest channel is full.
        double hi = 0.0;
        for (int c = 0; c < 3; ++c) hi = std::max(hi, rgb[c] = 1.0 - std::clamp(a[c], 0.0, 1.0));
        for (int c = 0; c < 3; ++c) rgb[c] = hi > 0.0 ? rgb[c] / hi : 0.0;
    }
    return IM_COL32(canvas::linearToSrgb8(rgb[0]), canvas::linearToSrgb8(rgb[1]), canvas::linearToSrgb8(rgb[2]), 255);
}

namespace {

// The robot's mix before its first step: equal shares of what it carries.
Cmy equalShares(const PigmentSet& set) {
    Cmy a{};
    const int n = set.count();
    for (int j = 0; j < kPigmentCount; ++j) a[j] = (n > 0 && set.has(j)) ? 1.0 / n : 0.0;
    return a;
}

}  // namespace

void drawOverlays(ImDrawList& list, const CanvasPlacement& placement, const sim::Simulation& sim,
                  const OverlayOptions& options) {
    const auto& coverage = sim.coverage();
    const auto& equipment = sim.equipment();
    const auto& controller = sim.controller();
    const bool haveCoverage = coverage.size() == equipment.size() && sim.stepIndex() > 0;

    if (haveCoverage) {
        for (int j = 0; j < kPigmentCount; ++j) {
            if (!options.voronoi[static_cast<std::size_t>(j)]) continue;
            const auto& partition = controller.partition(j);
            for (std::size_t c = 0; c < partition.size(); ++c) {
                const auto& cell = partition.cell(c);
                if (cell.size() < 3) continue;
                // The draw list's own path buffer: no allocation per cell and frame.
                list.PathClear();
                for (const auto& v : cell) list.PathLineTo(placement.toScreen(v));
                list.PathStroke(pigmentColour(j, 200), ImDrawFlags_Closed, 1.5f);
            }
        }
    }
    if (haveCoverage && options.centroids) {
        const auto& before = sim.posesBefore();
        for (std::size_t i = 0; i < coverage.size(); ++i) {
            for (int j = 0; j < kPigmentCount; ++j) {
                if (!equipment[i].has(j)) continue;
                const ImVec2 c = placement.toScreen(coverage[i].centroid[static_cast<std::size_t>(j)]);
                const ImVec2 r = placement.toScreen(before[i].position);
                list.AddLine(r, c, pigmentColour(j, 140), 1.0f);
                list.AddLine({c.x - 4, c.y - 4}, {c.x + 4, c.y + 4}, pigmentColour(j), 2.0f);
                list.AddLine({c.x - 4, c.y + 4}, {c.x + 4, c.y - 4}, pigmentColour(j), 2.0f);
            }
        }
    }
    if (options.robots) {
        const auto& poses = sim.poses();
        const float radius = std::max(4.0f, static_cast<float>(sim.scenario().robotRadius) * placement.pixelsPerMetre());
        for (std::size_t i = 0; i < poses.size(); ++i) {
            const Cmy a = haveCoverage ? coverage[i].alpha : equalShares(equipment[i]);
            const ImVec2 p = placement.toScreen(poses[i].position);
            // Screen y points down: the heading's sine flips.
            const ImVec2 tip{p.x + 1.6f * radius * static_cast<float>(std::cos(poses[i].heading)),
                             p.y - 1.6f * radius * static_cast<float>(std::sin(poses[i].heading))};
            list.AddCircleFilled(p, radius, mixColour(a, sim.scenario().mode), 20);
            list.AddCircle(p, radius, IM_COL32(20, 20, 20, 255), 20, 1.5f);
            list.AddLine(p, tip, IM_COL32(20, 20, 20, 255), 2.0f);
        }
    }
}

std::vector<std::uint8_t> heatmapImage(const coverage::DensityField& field, const Rect& area, int size) {
    size = std::clamp(size, 4, 512);
    const auto n = static_cast<std::size_t>(size);
    std::array<std::vector<double>, kPigmentCount> values;
    std::array<double, kPigmentCount> peak{};
    for (int j = 0; j < kPigmentCount; ++j) {
        auto& v = values[static_cast<std::size_t>(j)];
        v.assign(n * n, 0.0);
        const auto& density = field[static_cast<std::size_t>(j)];
        if (density.empty()) continue;
        for (std::size_t y = 0; y < n; ++y) {
            for (std::size_t x = 0; x < n; ++x) {
                // Sample centres; row 0 is the top (largest y in metres).
                const Vec2 q(area.min.x() + (double(x) + 0.5) / double(n) * area.width(),
                             area.max.y() - (double(y) + 0.5) / double(n) * area.height());
                const double d = density(q);
                v[y * n + x] = d;
                peak[static_cast<std::size_t>(j)] = std::max(peak[static_cast<std::size_t>(j)], d);
            }
        }
    }
    std::vector<std::uint8_t> rgba(n * n * 4, 0);
    for (std::size_t i = 0; i < n * n; ++i) {
        double r = 0, g = 0, b = 0, total = 0, top = 0;
        for (int j = 0; j < kPigmentCount; ++j) {
            const auto jj = static_cast<std::size_t>(j);
            if (peak[jj] <= 0.0) continue;
            const double weight = values[jj][i] / peak[jj];
            const ImU32 c = pigmentColour(j);
            r += weight * double((c >> IM_COL32_R_SHIFT) & 0xFF);
            g += weight * double((c >> IM_COL32_G_SHIFT) & 0xFF);
            b += weight * double((c >> IM_COL32_B_SHIFT) & 0xFF);
            total += weight;
            top = std::max(top, weight);
        }
        if (total <= 0.0) continue;
        rgba[4 * i + 0] = static_cast<std::uint8_t>(r / total);
        rgba[4 * i + 1] = static_cast<std::uint8_t>(g / total);
        rgba[4 * i + 2] = static_cast<std::uint8_t>(b / total);
        rgba[4 * i + 3] = static_cast<std::uint8_t>(std::lround(top * 0.6 * 255.0));
    }
    return rgba;
}

}  // namespace swarmpaint::render
