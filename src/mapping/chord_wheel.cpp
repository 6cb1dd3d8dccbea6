#include "swarmpaint/mapping/chord_wheel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmpaint::mapping {
namespace {

using Q = music::ChordQuality;

// Position of a pitch class on the circle of fifths: 7 semitones per step,
// and 7 * 7 = 49 = 1 (mod 12), so the inverse map is also "times 7".
int fifthsStep(int pitchClass) { return (pitchClass * 7) % 12; }

}  // namespace

double WheelPlace::angle() const { return std::numbers::pi / 2.0 - step * (std::numbers::pi / 6.0); }

std::optional<WheelPlace> wheelPlace(const music::Chord& chord) {
    if (chord.isNoChord() || chord.root < 0) return std::nullopt;
    const int r = chord.root;
    switch (chord.quality) {
        case Q::Maj:
        case Q::Dom7:
        case Q::Maj7:
        case Q::Maj6:
        case Q::Sus2:
        case Q::Sus4: return WheelPlace{WheelRing::Major, fifthsStep(r)};
        // The relative major is three semitones up.
        case Q::Min:
        case Q::Min7:
        case Q::Min6: return WheelPlace{WheelRing::Minor, fifthsStep((r + 3) % 12)};
        // The leading-tone chord of the key a semitone up.
        case Q::Dim:
        case Q::Hdim7:
        case Q::Dim7: return WheelPlace{WheelRing::Other, fifthsStep((r + 1) % 12)};
        case Q::Aug: return WheelPlace{WheelRing::Other, fifthsStep(r)};
        case Q::None: break;
    }
    return std::nullopt;
}

double WheelGeometry::radiusMetres(WheelRing ring, const Rect& area) const {
    const double half = 0.5 * std::min(area.width(), area.height());
    switch (ring) {
        case WheelRing::Major: return majorRadius * half;
        case WheelRing::Minor: return minorRadius * half;
        case WheelRing::Other: return otherRadius * half;
    }
    return 0.0;
}

Vec2 WheelGeometry::position(const WheelPlace& place, const Rect& area) const {
    const Vec2 centre = 0.5 * (area.min + area.max);
    const double r = radiusMetres(place.ring, area);
    const double a = place.angle();
    return centre + r * Vec2(std::cos(a), std::sin(a));
}

}  // namespace swarmpaint::mapping
