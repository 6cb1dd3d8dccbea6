#include "swarmpaint/coverage/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace swarmpaint::coverage {

namespace {

// z-component of the cross product a x b.
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Largest coordinate extent of the polygon's bounding box, metres (0 when empty).
double polygonScale(const Polygon& poly) {
    if (poly.empty()) {
        return 0.0;
    }
    Vec2 lo = poly.front();
    Vec2 hi = poly.front();
    for (const Vec2& p : poly) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return std::max(hi.x() - lo.x(), hi.y() - lo.y());
}

}  // namespace

double area(const Polygon& poly) {
    const std::size_t n = poly.size();
    if (n < 3) {
        return 0.0;
    }
    // Shoelace formula about the first vertex (keeps precision for polygons
    // far from the origin): A = 1/2 sum_i (p_i - p_0) x (p_{i+1} - p_0).
    const Vec2& o = poly.front();
    double twice = 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        twice += cross(poly[i] - o, poly[i + 1] - o);
    }
    return 0.5 * twice;
}

Vec2 geometricCentroid(const Polygon& poly) {
    const std::size_t n = poly.size();
    if (n == 0) {
        return Vec2::Zero();
    }
    // Fan of triangles (p_0, p_i, p_{i+1}): C = sum_i A_i (p_0 + p_i + p_{i+1}) / 3 / sum_i A_i,
    // computed relative to p_0.
    const Vec2& o = poly.front();
    double twiceArea = 0.0;
    Vec2 weighted = Vec2::Zero();
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const Vec2 a = poly[i] - o;
        const Vec2 b = poly[i + 1] - o;
        const double t = cross(a, b);  // twice the signed triangle area, m^2
        twiceArea += t;
        weighted += t * (a + b);
    }
    // Degenerate (zero-area, up to round-off of the cross products) input: the vertex mean.
    const double scale = polygonScale(poly);
    if (n < 3 || !(std::abs(twiceArea) > 1e-13 * scale * scale)) {
        Vec2 mean = Vec2::Zero();
        for (const Vec2& p : poly) {
            mean += p;
        }
        return mean / static_cast<double>(n);
    }
    return o + weighted / (3.0 * twiceArea);
}

Polygon rectanglePolygon(const Rect& r) {
    return Polygon{r.min, Vec2(r.max.x(), r.min.y()), r.max, Vec2(r.min.x(), r.max.y())};
}

void clipHalfPlane(Polygon& poly, const Vec2& n, double offset, Polygon& scratch) {
    const std::size_t count = poly.size();
    if (count == 0) {
        return;
    }
    // Signed distances times |n| of the vertices to the line n.q = offset
    // (metres times |n|); a vertex within `tol` of the line counts as on it.
    const double scale = polygonScale(poly);
    const double tol = 1e-12 * scale * n.norm();
    bool anyInside = false;   // strictly inside
    bool anyOutside = false;  // strictly outside
    for (const Vec2& p : poly) {
        const double d = n.dot(p) - offset;
        anyInside = anyInside || d < -tol;
        anyOutside = anyOutside || d > tol;
    }
    if (!anyOutside) {
        return;  // nothing to cut (a vertex may touch the line)
    }
    if (!anyInside) {
        poly.clear();  // fully clipped, or only a point or a segment on the line remains
        return;
    }

    // Sutherland–Hodgman against one line: walk the edges P -> Q, keep the
    // vertices inside (d <= 0) and add the crossing point where the edge goes
    // strictly from one side to the other,
    //     X = P + t (Q - P),  t = dP / (dP - dQ)  in (0, 1).
    // A convex polygon crosses the line at most twice, so the output has at
    // most count + 1 vertices.
    scratch.clear();
    scratch.reserve(count + 1);
    auto signedDistance = [&](const Vec2& p) {
        const double d = n.dot(p) - offset;
        return std::abs(d) <= tol ? 0.0 : d;
    };
    double dP = signedDistance(poly[count - 1]);
    const Vec2* prev = &poly[count - 1];
    for (std::size_t i = 0; i < count; ++i) {
        const Vec2& q = poly[i];
        const double dQ = signedDistance(q);
        if ((dP < 0.0 && dQ > 0.0) || (dP > 0.0 && dQ < 0.0)) {
            const double t = dP / (dP - dQ);
            scratch.push_back(*prev + t * (q - *prev));
        }
        if (dQ <= 0.0) {
            scratch.push_back(q);
        }
        prev = &q;
        dP = dQ;
    }

    // Drop near-duplicate consecutive vertices (including last vs first):
    // closer than 1e-12 of the polygon's scale in both coordinates.
    const double dupTol = 1e-12 * scale;
    auto same = [dupTol](const Vec2& a, const Vec2& b) {
        return std::abs(a.x() - b.x()) <= dupTol && std::abs(a.y() - b.y()) <= dupTol;
    };
    std::size_t kept = 0;
    for (std::size_t i = 0; i < scratch.size(); ++i) {
        if (kept == 0 || !same(scratch[i], scratch[kept - 1])) {
            scratch[kept++] = scratch[i];
        }
    }
    while (kept > 1 && same(scratch[kept - 1], scratch[0])) {
        --kept;
    }
    scratch.resize(kept);
    if (scratch.size() < 3) {
        scratch.clear();
    }
    std::swap(poly, scratch);
}

}  // namespace swarmpaint::coverage
