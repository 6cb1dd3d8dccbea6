#pragma once
// Convex polygons: counter-clockwise vertex lists in metres, no repeated
// closing vertex. An empty list is the empty set.

#include "swarmpaint/core/types.hpp"

#include <vector>

namespace swarmpaint::coverage {

using Polygon = std::vector<Vec2>;

double area(const Polygon& poly);                 // m^2, >= 0 for counter-clockwise input
Vec2 geometricCentroid(const Polygon& poly);      // the vertex mean for degenerate (zero-area) input
Polygon rectanglePolygon(const Rect& r);

// Keeps the part of `poly` on the side of the line where n.(q - p) <= 0,
// i.e. the half-plane { q : n.q <= n.p }. Sutherland–Hodgman on a convex
// polygon; the result is convex and counter-clockwise (or empty).
// Vertices within 1e-12 of the polygon's scale from the line count as on it,
// near-duplicate consecutive output vertices (1e-12 of the scale) are dropped,
// and a result with no area (fully clipped, or only a point or a segment on
// the line left) is empty. The output is built in `scratch` and swapped into
// `poly` (scratch then holds the old buffer): no allocation when
// scratch.capacity() > poly.size().
void clipHalfPlane(Polygon& poly, const Vec2& n, double offset, Polygon& scratch);

}  // namespace swarmpaint::coverage
