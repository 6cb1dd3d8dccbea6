#include "swarmpaint/coverage/integrals.hpp"

#include "swarmpaint/core/assert.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <vector>

// Derivation
// ==========
// Standardise one Gaussian: z = ((qx - mx)/sx, (qy - my)/sy) (dimensionless).
// Then phi(q) dq = K N(z) dz with N(z) = exp(-|z|^2/2) / (2 pi) the standard
// bivariate normal pdf, and the cell maps to a convex polygon P' with the same
// (counter-clockwise) orientation because sx, sy > 0. Hence
//     M          = K m(P'),                  m(P') = ∫_P' N dz,
//     ∫ q phi dq = K (mu m(P') + s ∘ f(P')),  f(P') = ∫_P' z N dz.
//
// Edge frame. For an edge A -> B of P' let d = (B - A)/|B - A| (unit
// direction), hs = A x d (signed distance of the edge's line from the origin,
// > 0 when the origin lies on the inner, left side) and u = z.d the signed
// arclength along the line, measured from the foot of the perpendicular F:
// z = hs n + u d with n = (d_y, -d_x) the outward normal, |z|^2 = hs^2 + u^2.
// The edge runs over u in [uA, uB], uB = uA + |B - A|.
//
// Mass, polar decomposition. m(P') = sum over edges of the signed integral of
// N over the triangle (O, A, B). With phi the angle from F (tan phi = u/hs),
// polar coordinates give
//     tri(O,A,B) = 1/(2 pi) ∫ (1 - exp(-hs^2/(2 cos^2 phi))) dphi
//                = dphi/(2 pi) - [T(h, tan phiB) - T(h, tan phiA)]        (1)
// (T = Owen's T, h = |hs|). Substituting u = hs tan phi, both pieces become
// integrals along the edge:
//     dT  = hs/(2 pi) ∫_uA^uB exp(-(hs^2+u^2)/2) / (hs^2+u^2) du           (2)
//     tri = hs/(2 pi) ∫_uA^uB (1 - exp(-(hs^2+u^2)/2)) / (hs^2+u^2) du     (3)
//     dphi = atan(uB/hs) - atan(uA/hs) = atan2(hs (uB-uA), hs^2 + uA uB).
// The dphi/(2 pi) terms of (1) sum over the polygon to its winding number
// about the origin, exactly 1 inside and 0 outside, so
//     m = wind - sum_e dT_e,                                               (4)
// which has no round-off left from the angles: far cells get tiny masses with
// full relative accuracy (each dT_e is a positive integral computed to ~1e-15
// relative error, see below).
//
// Where an edge passes close to the origin (|z| < kNearRadius on part of it,
// hs possibly ~ 0) the integrand of (2) has poles at u = ±i hs and is a near
// delta; there the integrand of (3) is entire and smooth, so on that part we
// integrate (3) instead. If any edge has such a near part the winding shortcut
// is not used: every part contributes its own triangle value, the far parts as
// dphi/(2 pi) - dT (atan2 per far part) and the near parts by (3). Edges with
// hs == 0 exactly (origin on the edge's line) contribute exactly 0 to the mass.
// The origin near the boundary means the mass is not tiny, so the atan2 terms'
// absolute round-off (~1e-16) is harmless there; a cell much smaller than
// sigma is all near parts, where (3) has no cancellation against 1 either.
//
// Quadrature. Gauss–Legendre on panels, in u:
//  * near parts (3): panels of length <= kNearPanel, 10 nodes (6 or 8 on
//    panels shorter than 0.4 or 1.2); the integrand (1 - e^{-w/2})/w,
//    w = hs^2 + u^2 <= 9, is entire and slowly varying (and even, so a near
//    part is not split at the foot u = 0).
//  * far parts (2): 16 nodes per panel (8 or 10 on easy panels); a panel
//    starting at u = p ends before u^2/2 grows by kFarStep (the exponential drops by at most e^{-10} across
//    it) and before p + kPoleRatio |p + i hs| (keeps the poles ±i hs far from
//    the panel). The integrand is cut where hs^2 + u^2 exceeds the polygon's
//    squared distance from the origin by 2 kTailExponent: beyond, it is below
//    e^{-37} ≈ 8.5e-17 of the largest integrand on the boundary.
//  Measured against long-double references: absolute error < 1e-16 per edge,
//  relative error of (2) < 2e-14 (the floor is the conditioning of exp(-u^2/2)
//  at u ~ 12), typically 10-20 integrand evaluations per edge; about 0.6-0.8 us
//  per 6-edge cell and Gaussian (1.1 us for a cell of 6 sigma around the mean).
//
// First moments, Green's theorem. z_x N = -dN/dz_x and z_y N = -dN/dz_y, so
//     f_x = ∫∫ z_x N dA = -∮ N dz_y,   f_y = ∫∫ z_y N dA = ∮ N dz_x.
// Along an edge N = exp(-hs^2/2) exp(-u^2/2) / (2 pi) and dz = d du, so each
// edge adds E (-d_y, d_x) with
//     E = exp(-hs^2/2) / sqrt(2 pi) (Phi(uB) - Phi(uA)),                   (5)
// the difference of normal CDFs taken from erfc in the tails so that small
// values keep their relative accuracy. For a cell much smaller than sigma the
// edge terms nearly cancel (N is almost constant on the cell): the centroid's
// error relative to the cell size is then ~1e-16 / (cell size in sigmas)^2,
// e.g. 2e-10 at sigma = 1e3 cells (the mass stays accurate to ~1e-13).
//
// Degenerate input (fewer than 3 distinct vertices, zero area up to
// round-off, clockwise) gives zero moments. The mass is clamped to [0, 1].

namespace swarmpaint::coverage {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInvTwoPi = 0.5 / std::numbers::pi;
constexpr double kInvSqrtTwoPi = 0.5 * std::numbers::sqrt2 * std::numbers::inv_sqrtpi;
constexpr double kInvSqrt2 = 0.5 * std::numbers::sqrt2;

// Panel and truncation parameters (all in standardised units, see above).
constexpr double kNearRadius = 3.0;     // |z| below which an edge part is "near"
constexpr double kNearRadius2 = kNearRadius * kNearRadius;
constexpr double kNearPanel = 2.0;      // longest near panel
constexpr double kFarStep = 10.0;       // largest growth of u^2/2 across a far panel
constexpr double kPoleRatio = 1.5;      // far panel length / distance to the poles ±i hs
constexpr double kTailExponent = 37.0;  // e^{-37} ≈ 8.5e-17: relative cut of the tails
constexpr double kUnderflowR2 = 1490.0; // exp(-1490/2) is 0 in double precision
// A Gaussian farther than this (standardised) from the cell's bounding box
// gives exp(-38^2/2) ≈ e^{-722} < 1e-313: exactly 0 for our purposes.
constexpr double kCullDistance = 38.0;

// Gauss–Legendre rules on [-1, 1]: the positive nodes and their weights (the
// rules are symmetric). Computed by Newton iteration on P_n in long double.
struct GlNode {
    double x;
    double w;
};
constexpr std::array<GlNode, 8> kGauss16{{
    {0.09501250983763744, 0.1894506104550685},
    {0.28160355077925891, 0.18260341504492359},
    {0.45801677765722739, 0.16915651939500254},
    {0.61787624440264375, 0.14959598881657673},
    {0.75540440835500303, 0.12462897125553387},
    {0.86563120238783174, 0.095158511682492785},
    {0.94457502307323258, 0.062253523938647893},
    {0.98940093499164993, 0.027152459411754095},
}};
constexpr std::array<GlNode, 3> kGauss6{{
    {0.23861918608319691, 0.46791393457269105},
    {0.66120938646626451, 0.36076157304813861},
    {0.93246951420315203, 0.17132449237917034},
}};
constexpr std::array<GlNode, 4> kGauss8{{
    {0.1834346424956498, 0.36268378337836198},
    {0.52553240991632899, 0.31370664587788729},
    {0.79666647741362674, 0.22238103445337447},
    {0.96028985649753623, 0.10122853629037626},
}};
constexpr std::array<GlNode, 5> kGauss10{{
    {0.14887433898163121, 0.29552422471475287},
    {0.43339539412924719, 0.26926671930999636},
    {0.67940956829902441, 0.21908636251598204},
    {0.86506336668898451, 0.14945134915058059},
    {0.97390652851717172, 0.066671344308688138},
}};

// ∫_p^q exp(-(h2 + u^2)/2) / (h2 + u^2) du, the integrand of (2) without hs/(2 pi).
template <std::size_t N>
double farPanelRule(const std::array<GlNode, N>& rule, double h2, double p, double q) {
    const double mid = 0.5 * (p + q);
    const double half = 0.5 * (q - p);
    double sum = 0.0;
    for (const GlNode& g : rule) {
        const double u1 = mid - half * g.x;
        const double u2 = mid + half * g.x;
        const double w1 = h2 + u1 * u1;
        const double w2 = h2 + u2 * u2;
        sum += g.w * (std::exp(-0.5 * w1) / w1 + std::exp(-0.5 * w2) / w2);
    }
    return sum * half;
}

// The rule by the panel's difficulty: its length (the Gaussian's curvature),
// the growth of u^2/2 across it and its length over the distance to the poles (16 nodes up to kFarStep and
// kPoleRatio; fewer nodes on easy panels, checked against long-double
// references to keep the relative error of (2) at its 2e-14 floor).
double farPanel(double h2, double p, double q) {
    const double length = q - p;
    const double growth = 0.5 * length * (q + p);
    const double poleRatio = length / std::sqrt(h2 + p * p);
    if (length <= 0.5 && growth <= 1.5 && poleRatio <= 0.3) {
        return farPanelRule(kGauss8, h2, p, q);
    }
    if (length <= 1.0 && growth <= 4.0 && poleRatio <= 0.7) {
        return farPanelRule(kGauss10, h2, p, q);
    }
    return farPanelRule(kGauss16, h2, p, q);
}

// ∫_p^q (1 - exp(-(h2 + u^2)/2)) / (h2 + u^2) du, the integrand of (3) without hs/(2 pi).
// (1 - e^{-w/2})/w = -expm1(-w/2)/w keeps full precision as w -> 0 (limit 1/2);
// for w >= 2 plain exp loses nothing (1 - e^{-w/2} >= 0.63).
template <std::size_t N>
double nearPanelRule(const std::array<GlNode, N>& rule, double h2, double p, double q) {
    const double mid = 0.5 * (p + q);
    const double half = 0.5 * (q - p);
    auto f = [h2](double u) {
        const double w = h2 + u * u;
        return (w >= 2.0 ? 1.0 - std::exp(-0.5 * w) : -std::expm1(-0.5 * w)) / w;
    };
    double sum = 0.0;
    for (const GlNode& g : rule) {
        sum += g.w * (f(mid - half * g.x) + f(mid + half * g.x));
    }
    return sum * half;
}

// Fewer nodes suffice on short panels (checked against long-double
// references: absolute error < 2e-17 with these thresholds).
double nearPanel(double h2, double p, double q) {
    const double length = q - p;
    if (length <= 0.4) {
        return nearPanelRule(kGauss6, h2, p, q);
    }
    if (length <= 1.2) {
        return nearPanelRule(kGauss8, h2, p, q);
    }
    return nearPanelRule(kGauss10, h2, p, q);
}

// Sums over the parts of one edge, before the hs/(2 pi) factor.
struct EdgeSums {
    double nearIntegral = 0.0;  // ∫ of (3)'s integrand over the near parts
    double farIntegral = 0.0;   // ∫ of (2)'s integrand over the far parts
    double nearAngle = 0.0;     // dphi of the near parts, radians (when wanted)
    double farAngle = 0.0;      // dphi of the far parts, radians (when wanted)
};

// Adds the near part u in [p, q] (h2 + u^2 < R^2 on it) of an edge with
// signed distance hs (h2 = hs^2): the integrand of (3) is even and smooth
// across the foot u = 0, so the part is not split there.
void addNearRange(double hs, double h2, double p, double q, bool wantAngles, EdgeSums& sums) {
    // At most ceil(2 * 3 / kNearPanel) = 3 equal panels.
    const double length = q - p;
    const int panels = length > 2.0 * kNearPanel ? 3 : (length > kNearPanel ? 2 : 1);
    const double step = length / panels;
    double s = 0.0;
    for (int i = 0; i < panels; ++i) {
        s += nearPanel(h2, p + i * step, i + 1 == panels ? q : p + (i + 1) * step);
    }
    sums.nearIntegral += s;
    if (wantAngles) {
        sums.nearAngle += std::atan2(hs * length, h2 + p * q);
    }
}

// Adds the far part u in [p, q], 0 <= p < q, of an edge (h2 + u^2 >= R^2 on
// it). The integrand of (2) is even in u, so a part at negative u is passed
// mirrored. It is dropped where h2 + u^2 >= cut2.
void addFarRange(double hs, double h2, double p, double q, double cut2, bool wantAngles, EdgeSums& sums) {
    if (wantAngles) {
        // dphi = atan(q/hs) - atan(p/hs), in the form that keeps its sign and precision.
        sums.farAngle += std::atan2(hs * (q - p), h2 + p * q);
    }
    if (!(h2 + p * p < cut2)) {
        return;  // the whole part is negligible
    }
    const double end = std::min(q, std::sqrt(cut2 - h2));
    double t0 = p;
    double s = 0.0;
    while (t0 < end) {
        const double t1 = std::min({end, t0 + kPoleRatio * std::sqrt(h2 + t0 * t0),
                                    std::sqrt(t0 * t0 + 2.0 * kFarStep)});
        s += farPanel(h2, t0, t1);
        t0 = t1;
    }
    sums.farIntegral += s;
}

// An edge u in [uA, uB] (uA < uB): the near part |u| < uR = sqrt(R^2 - hs^2)
// by (3), the far parts on either side by (2). With hs^2 >= R^2 there is no
// near part and the edge splits at the foot u = 0.
void addEdge(double hs, double uA, double uB, double cut2, bool wantAngles, EdgeSums& sums) {
    const double h2 = hs * hs;
    const double uR = h2 < kNearRadius2 ? std::sqrt(kNearRadius2 - h2) : 0.0;
    if (uR > 0.0) {
        const double p = std::max(uA, -uR);
        const double q = std::min(uB, uR);
        if (q > p) {
            addNearRange(hs, h2, p, q, wantAngles, sums);
        }
    }
    if (uA < -uR) {
        addFarRange(hs, h2, std::max(uR, -uB), -uA, cut2, wantAngles, sums);
    }
    if (uB > uR) {
        addFarRange(hs, h2, std::max(uR, uA), uB, cut2, wantAngles, sums);
    }
}

// Owen's T for h > 0, 0 < a <= 1: T(h, a) = dT of (2) for the edge hs = h,
// u in [0, a h] (x = u/h in the definition of T), absolute error < 1e-16.
double owensTSmallA(double h, double a) {
    const double h2 = h * h;
    if (!(h2 < kUnderflowR2)) {
        return 0.0;  // T(h, a) <= exp(-h^2/2)/4 underflows
    }
    EdgeSums sums;
    // The integrand of (2) is largest at u = 0, so cut relative to h^2.
    const double cut2 = std::min(h2 + 2.0 * kTailExponent, kUnderflowR2);
    addEdge(h, 0.0, a * h, cut2, true, sums);
    // T = far dT + (dphi/(2 pi) - tri) over the near part.
    return kInvTwoPi * (h * sums.farIntegral + sums.nearAngle - h * sums.nearIntegral);
}

// Upper tail Q(x) = 1 - Phi(x) = erfc(x/sqrt 2)/2.
double upperTail(double x) { return 0.5 * std::erfc(x * kInvSqrt2); }

// Phi(b) - Phi(a) for a <= b, from whichever form has no cancellation:
// both in the upper tail Q(a) - Q(b), both in the lower tail Phi(b) - Phi(a)
// with Phi(x) = erfc(-x/sqrt 2)/2, else (erf(b/sqrt 2) - erf(a/sqrt 2))/2.
double normalCdfDifference(double a, double b) {
    if (a >= 0.0) {
        return 0.5 * (std::erfc(a * kInvSqrt2) - std::erfc(b * kInvSqrt2));
    }
    if (b <= 0.0) {
        return 0.5 * (std::erfc(-b * kInvSqrt2) - std::erfc(-a * kInvSqrt2));
    }
    return 0.5 * (std::erf(b * kInvSqrt2) - std::erf(a * kInvSqrt2));
}

// One edge of the standardised polygon, in the frame described above.
struct EdgeFrame {
    double hs;  // signed distance of the line from the origin (> 0: origin on the inner side)
    double uA;  // arclength coordinate of the start, measured from the foot
    double uB;  // of the end, uB > uA
    double dx;  // unit direction
    double dy;
};

// Fixed storage for the edges of cells with up to 64 vertices; larger cells
// (rare) fall back to a vector.
class EdgeBuffer {
public:
    explicit EdgeBuffer(std::size_t n) {
        if (n > m_local.size()) {
            m_heap.resize(n);
            m_data = m_heap.data();
        } else {
            m_data = m_local.data();
        }
    }
    EdgeFrame* data() { return m_data; }

private:
    std::array<EdgeFrame, 64> m_local;  // left uninitialised on purpose
    std::vector<EdgeFrame> m_heap;
    EdgeFrame* m_data = nullptr;
};

struct Box {
    Vec2 lo;
    Vec2 hi;
};

Box boundingBox(const Polygon& poly) {
    Box box{poly.front(), poly.front()};
    for (const Vec2& p : poly) {
        box.lo = box.lo.cwiseMin(p);
        box.hi = box.hi.cwiseMax(p);
    }
    return box;
}

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// Moments of one Gaussian over a convex ccw polygon with >= 3 vertices whose
// bounding box is `box`.
CellMoments integrateOne(const Polygon& cell, const Box& box, const Gaussian& g) {
    if (!(g.weight != 0.0)) {
        return {};
    }
    const double sx = g.sigma.x();
    const double sy = g.sigma.y();
    SP_ASSERT(sx > 0.0 && sy > 0.0, "Gaussian sigma must be positive");
    const double mx = g.mean.x();
    const double my = g.mean.y();

    // Cull: standardised distance from the mean to the bounding box.
    const double cx = std::max({box.lo.x() - mx, mx - box.hi.x(), 0.0}) / sx;
    const double cy = std::max({box.lo.y() - my, my - box.hi.y(), 0.0}) / sy;
    if (cx * cx + cy * cy > kCullDistance * kCullDistance) {
        return {};
    }

    // Pass 1: standardise the vertices and build the edge frames.
    const std::size_t n = cell.size();
    EdgeBuffer buffer(n);
    EdgeFrame* edges = buffer.data();
    std::size_t count = 0;
    bool anyNegative = false;  // origin strictly outside some edge's line
    bool anyZero = false;      // origin exactly on some edge's line
    bool anyNear = false;      // some edge has a part with |z| < kNearRadius
    double r0Squared = std::numeric_limits<double>::infinity();  // origin to boundary, squared
    double twiceArea = 0.0;    // of the standardised polygon, about its first vertex
    double extent = 0.0;       // largest |z - z0| coordinate, for the degeneracy test
    const double z0x = (cell[0].x() - mx) / sx;
    const double z0y = (cell[0].y() - my) / sy;
    double ax = (cell[n - 1].x() - mx) / sx;
    double ay = (cell[n - 1].y() - my) / sy;
    for (std::size_t i = 0; i < n; ++i) {
        const double bx = (cell[i].x() - mx) / sx;
        const double by = (cell[i].y() - my) / sy;
        const double ex = bx - ax;
        const double ey = by - ay;
        const double len2 = ex * ex + ey * ey;
        if (len2 != 0.0 || ex != 0.0 || ey != 0.0) {
            const double len = len2 > 1e-280 ? std::sqrt(len2) : std::hypot(ex, ey);
            EdgeFrame& e = edges[count++];
            e.dx = ex / len;
            e.dy = ey / len;
            // hs = A x d = (A x (B - A)) / |B - A|;  uA = A . d;  uB = uA + |B - A|.
            e.hs = cross(ax, ay, ex, ey) / len;
            e.uA = ax * e.dx + ay * e.dy;
            e.uB = e.uA + len;
            anyNegative = anyNegative || e.hs < 0.0;
            anyZero = anyZero || e.hs == 0.0;
            // Closest point of the edge to the origin: u = 0 if the foot is on it.
            const double pMin = (e.uA < 0.0 && e.uB > 0.0) ? 0.0 : std::min(std::abs(e.uA), std::abs(e.uB));
            const double r2 = e.hs * e.hs + pMin * pMin;
            r0Squared = std::min(r0Squared, r2);
            anyNear = anyNear || r2 < kNearRadius2;
            twiceArea += cross(ax - z0x, ay - z0y, bx - z0x, by - z0y);
            extent = std::max({extent, std::abs(bx - z0x), std::abs(by - z0y)});
        }
        ax = bx;
        ay = by;
    }
    // Degenerate (zero area up to round-off, fewer than 3 distinct vertices)
    // or clockwise: nothing.
    if (count < 3 || !(twiceArea > 1e-13 * extent * extent)) {
        return {};
    }

    // Pass 2: the mass, by (4) or by summing triangles (see the derivation).
    const bool wantAngles = anyNear || (anyZero && !anyNegative);
    const double cut2 = std::min(r0Squared + 2.0 * kTailExponent, kUnderflowR2);
    double nearSum = 0.0;   // sum hs * ∫(3)
    double farSum = 0.0;    // sum hs * ∫(2)
    double angleSum = 0.0;  // sum of the far parts' dphi, radians
    double fx = 0.0;        // first moments f = ∫ z N dz
    double fy = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
        const EdgeFrame& e = edges[i];
        const double h2 = e.hs * e.hs;
        const double pMin = (e.uA < 0.0 && e.uB > 0.0) ? 0.0 : std::min(std::abs(e.uA), std::abs(e.uB));
        if (!(h2 + pMin * pMin < cut2)) {
            // Both the mass and the moment integrands are below e^{-37} of the
            // largest on the boundary; only the angle is still needed.
            if (wantAngles && e.hs != 0.0) {
                angleSum += std::atan2(e.hs * (e.uB - e.uA), h2 + e.uA * e.uB);
            }
            continue;
        }
        if (e.hs != 0.0) {
            EdgeSums sums;
            addEdge(e.hs, e.uA, e.uB, cut2, wantAngles, sums);
            nearSum += e.hs * sums.nearIntegral;
            farSum += e.hs * sums.farIntegral;
            angleSum += sums.farAngle;
        }
        // (5): E = exp(-hs^2/2) / sqrt(2 pi) (Phi(uB) - Phi(uA)); f += E (-d_y, d_x).
        const double edgeMoment = std::exp(-0.5 * h2) * kInvSqrtTwoPi * normalCdfDifference(e.uA, e.uB);
        fx -= e.dy * edgeMoment;
        fy += e.dx * edgeMoment;
    }

    double m = 0.0;
    if (wantAngles) {
        // Sum of triangles: far parts dphi/(2 pi) - dT, near parts by (3).
        m = kInvTwoPi * (angleSum + nearSum - farSum);
    } else {
        // (4) with the winding number of a convex polygon about an origin away
        // from its boundary: 1 when inside every edge's line, else 0.
        const double wind = anyNegative ? 0.0 : 1.0;
        m = wind - kInvTwoPi * farSum;
    }
    m = std::clamp(m, 0.0, 1.0);
    if (!(m > 0.0)) {
        return {};
    }

    // M = K m;  ∫ q phi dq = K (mu m + s ∘ f).
    CellMoments out;
    out.mass = g.weight * m;
    out.firstMoment = Vec2(g.weight * (mx * m + sx * fx), g.weight * (my * m + sy * fy));
    return out;
}

}  // namespace

double normalCdf(double x) {
    // Phi(x) = erfc(-x / sqrt 2) / 2: full relative accuracy in the lower tail,
    // and 1 - Phi = erfc(x / sqrt 2) / 2 is what callers should use for the upper one.
    return 0.5 * std::erfc(-x * kInvSqrt2);
}

double owensT(double h, double a) {
    if (std::isnan(h) || std::isnan(a)) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    // T is even in h and odd in a.
    h = std::abs(h);
    const double sign = a < 0.0 ? -1.0 : 1.0;
    a = std::abs(a);
    if (a == 0.0 || std::isinf(h)) {
        return 0.0;
    }
    if (h == 0.0) {
        // T(0, a) = atan(a) / (2 pi).
        return sign * kInvTwoPi * std::atan(a);
    }
    if (a <= 1.0) {
        return sign * owensTSmallA(h, a);
    }
    // |a| > 1, h > 0: T(h, a) + T(ah, 1/a) = Phi(h)/2 + Phi(ah)/2 - Phi(h) Phi(ah),
    // which with Q = 1 - Phi reads (Q(h) + Q(ah))/2 - Q(h) Q(ah): no cancellation
    // for large h. a = inf gives ah = inf, Q = 0, T(inf, 0) = 0: T(h, inf) = Q(h)/2.
    const double ah = a * h;
    const double qh = upperTail(h);
    const double qah = upperTail(ah);
    return sign * (0.5 * (qh + qah) - qh * qah - owensTSmallA(ah, 1.0 / a));
}

CellMoments integrate(const Polygon& cell, const Gaussian& g) {
    if (cell.size() < 3) {
        return {};
    }
    return integrateOne(cell, boundingBox(cell), g);
}

CellMoments integrate(const Polygon& cell, const PigmentDensity& density) {
    CellMoments total;
    if (cell.size() < 3 || density.terms.empty()) {
        return total;
    }
    const Box box = boundingBox(cell);
    for (const Gaussian& g : density.terms) {
        total += integrateOne(cell, box, g);
    }
    return total;
}

}  // namespace swarmpaint::coverage
