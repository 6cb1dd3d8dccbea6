#pragma once
// Which overlays are drawn over the painting (render::drawOverlays). Plain
// data with no ImGui in it, so the app's UI state can hold it.

#include "swarmpaint/core/types.hpp"

#include <array>

namespace swarmpaint::render {

struct OverlayOptions {
    bool robots = true;                          // discs with heading
    std::array<bool, kPigmentCount> voronoi{};   // cells of each pigment's partition
    bool centroids = false;                      // C_i^j with a line from the robot
    bool heatmap = false;                        // the colour densities (drawn by the caller's texture)
};

}  // namespace swarmpaint::render
