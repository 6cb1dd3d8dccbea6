#pragma once
// What is drawn over the painting: the robots (disc, heading, current colour
// mix), and optional overlays from the coverage data (Voronoi cells per
// pigment, centroids, a density heat map). Drawn into an ImGui draw list, so
// it needs no shader of its own; the heat map is a small texture.

#include "swarmpaint/coverage/density.hpp"
#include "swarmpaint/render/overlay_options.hpp"
#include "swarmpaint/render/rgba_texture.hpp"   // the heat map's texture
#include "swarmpaint/sim/simulation.hpp"

#include <imgui.h>

#include <array>
#include <cstdint>
#include <vector>

namespace swarmpaint::render {

// Where the canvas sits on the screen: screen pixels (y down) <-> metres (y up).
struct CanvasPlacement {
    ImVec2 min{0, 0};          // top-left corner on screen, pixels
    ImVec2 max{0, 0};          // bottom-right corner on screen, pixels
    Rect area;                 // the canvas in metres

    ImVec2 toScreen(const Vec2& metres) const;
    Vec2 toMetres(const ImVec2& screen) const;
    float pixelsPerMetre() const;
};


// The colour shown for a pigment (ink on paper), sRGB.
ImU32 pigmentColour(int pigment, int alpha = 255);
// The colour of a robot's current mix: the reflectance exp(-2 alpha) of
// paint (light mode: its LED colour), sRGB.
ImU32 mixColour(const Cmy& alpha, canvas::Mode mode);

// Draws the overlays chosen in `options` (all but the heat map) for `sim`'s
// last step.
void drawOverlays(ImDrawList& list, const CanvasPlacement& placement, const sim::Simulation& sim,
                  const OverlayOptions& options);

// The colour densities sampled on a grid over `area` as RGBA8 (row 0 at the
// top): each pigment's density over its own maximum gives its weight; the
// colour is the weighted mean of the pigment colours, the opacity the largest
// weight times 0.6. `size` samples a side (4..512).
std::vector<std::uint8_t> heatmapImage(const coverage::DensityField& field, const Rect& area, int size);

}  // namespace swarmpaint::render
