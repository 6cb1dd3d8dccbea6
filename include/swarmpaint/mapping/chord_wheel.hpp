#pragma once
// The chord wheel: where a chord sits on the canvas. Three concentric rings
// around the canvas centre, each ordered by the circle of fifths:
//   inner  ring: major-type chords (maj, 7, maj7, maj6, sus2, sus4) by root;
//   middle ring: minor chords (min, min7, min6) beside their relative major
//                (A:min at C's angle);
//   outer  ring: diminished, half-diminished and augmented chords; a dim /
//                hdim7 / dim7 chord beside the major key whose leading-tone
//                chord it is (B:dim at C's angle), aug by its root.
// Step k on the circle of fifths (C = 0, G = 1, D = 2, ... F = 11) sits at the
// angle pi/2 - k * 2 pi / 12 radians (counter-clockwise from +x, y up): C at
// the top, the sharp keys clockwise, the flat keys counter-clockwise, as the
// circle is usually drawn. Chords a fifth apart are neighbours; a tritone
// apart, opposite. (The authors' simulator passed 0, 30, 60 ... degrees to a
// function expecting radians, which scattered the chords.)

#include "swarmpaint/core/types.hpp"
#include "swarmpaint/music/chord.hpp"

#include <optional>

namespace swarmpaint::mapping {

enum class WheelRing { Major = 0, Minor = 1, Other = 2 };

struct WheelPlace {
    WheelRing ring = WheelRing::Major;
    int step = 0;            // 0..11 on the circle of fifths, C = 0, G = 1, ...
    double angle() const;    // radians, pi/2 - step * pi/6
};

// The place of a chord; nullopt for N (no chord: no place).
std::optional<WheelPlace> wheelPlace(const music::Chord& chord);

// The position of a place on the canvas (metres), for a wheel centred in
// `area` with ring radii given as fractions of half the canvas's shorter side.
struct WheelGeometry {
    // (the authors: 3, 6, 9 on a 20-wide arena = 0.3, 0.6, 0.9; the outer
    // ring is kept inside so its Gaussians stay on the canvas)
    double majorRadius = 0.3;   // of min(width, height) / 2
    double minorRadius = 0.55;
    double otherRadius = 0.8;

    Vec2 position(const WheelPlace& place, const Rect& area) const;
    double radiusMetres(WheelRing ring, const Rect& area) const;
};

}  // namespace swarmpaint::mapping
