#pragma once
// Pictures made from a running simulation, beyond the bare painting: the
// robots drawn on top (as in the paper's snapshots of the real robots), for
// time-lapse videos; labelled tiles for the setup gallery. CPU only.

#include "swarmpaint/canvas/image.hpp"
#include "swarmpaint/mapping/palette.hpp"
#include "swarmpaint/mapping/settings.hpp"
#include "swarmpaint/music/chord.hpp"
#include "swarmpaint/sim/simulation.hpp"

#include <span>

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

namespace swarmpaint::app {

// The chord wheel on a canvas of `sizePx` square: the three rings, every
// chord's place (majors by root, minors beside their relative major,
// diminished by the key they lead to), each chord drawn in the mix of its
// emotions' colours when read in `key`, and its Harte name.
canvas::Image8 chordWheelPicture(const mapping::MappingSettings& settings, const mapping::Palette& palette,
                                 const music::Key& key, int sizePx);

// The mix of an emotion list's colours, as the paint would mix them (mean CMY).
mapping::Srgb mixColour(std::span<const mapping::Emotion> emotions, const mapping::Palette& palette);

}  // namespace swarmpaint::app
