#pragma once
// Pictures made from a running simulation, beyond the bare painting: the
// robots drawn on top (as in the paper's snapshots of the real robots), for
// time-lapse videos; labelled tiles for the setup gallery. CPU only.

#include "swarmpaint/canvas/image.hpp"
#include "swarmpaint/sim/simulation.hpp"

#include <string>
#include <vector>

namespace swarmpaint::app {

// The painting with every robot drawn as a disc of its real radius in its
// current paint colour (the alpha mix, subtractive), a dark rim and a line
// along its heading.
canvas::Image8 paintingWithRobots(const sim::Simulation& sim);

// Tiles side by side in rows of `columns`, each with its label in a strip
// underneath; all tiles must have the same size. White background.
canvas::Image8 contactSheet(const std::vector<canvas::Image8>& tiles, const std::vector<std::string>& labels,
                            int columns, const std::string& title);

}  // namespace swarmpaint::app
