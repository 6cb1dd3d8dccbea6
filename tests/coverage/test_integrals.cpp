// Tests of the exact Gaussian-over-polygon integrals, Owen's T and the convex
// polygon helpers. References are computed here, independently of the code
// under test: closed forms where they exist (rectangles factor into erf
// products), otherwise 1-D adaptive quadrature in long double.

#include "swarmpaint/coverage/integrals.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

namespace swarmpaint::coverage {
namespace {

using LD = long double;
constexpr LD kPiL = 3.141592653589793238462643383279502884L;
constexpr LD kInvSqrt2L = 0.707106781186547524400844362104849039L;

// Reference normal CDF pieces in long double.
LD phiPdfL(LD z) { return std::exp(-0.5L * z * z) / std::sqrt(2.0L * kPiL); }
// Phi(b) - Phi(a) without cancellation in the tails.
LD cdfDiffL(LD a, LD b) {
    if (a >= 0) {
        return 0.5L * (std::erfc(a * kInvSqrt2L) - std::erfc(b * kInvSqrt2L));
    }
    if (b <= 0) {
        return 0.5L * (std::erfc(-b * kInvSqrt2L) - std::erfc(-a * kInvSqrt2L));
    }
    return 0.5L * (std::erf(b * kInvSqrt2L) - std::erf(a * kInvSqrt2L));
}

// Exact moments of a Gaussian over a rectangle: the integrand factors,
//   M = K Px Py,  Px = Phi(bx) - Phi(ax),
//   ∫ qx phi = K (mx Px + sx (pdf(ax) - pdf(bx))) Py   (and likewise for y).
struct RefMoments {
    LD mass = 0;
    LD mx = 0;
    LD my = 0;
};
RefMoments rectangleReference(const Rect& r, const Gaussian& g) {
    const LD ax = (LD(r.min.x()) - g.mean.x()) / g.sigma.x();
    const LD bx = (LD(r.max.x()) - g.mean.x()) / g.sigma.x();
    const LD ay = (LD(r.min.y()) - g.mean.y()) / g.sigma.y();
    const LD by = (LD(r.max.y()) - g.mean.y()) / g.sigma.y();
    const LD px = cdfDiffL(ax, bx);
    const LD py = cdfDiffL(ay, by);
    RefMoments out;
    out.mass = g.weight * px * py;
    out.mx = g.weight * (g.mean.x() * px + g.sigma.x() * (phiPdfL(ax) - phiPdfL(bx))) * py;
    out.my = g.weight * (g.mean.y() * py + g.sigma.y() * (phiPdfL(ay) - phiPdfL(by))) * px;
    return out;
}

// Gauss–Legendre nodes and weights on [-1, 1] in long double (Newton on P_n).
struct GaussRule {
    std::vector<LD> x;
    std::vector<LD> w;
};
const GaussRule& gaussRule20() {
    static const GaussRule rule = [] {
        GaussRule r;
        const int n = 20;
        for (int i = 1; i <= n; ++i) {
            LD x = std::cos(kPiL * (i - 0.25L) / (n + 0.5L));
            LD dp = 0;
            for (int it = 0; it < 100; ++it) {
                LD p0 = 1;
                LD p1 = x;
                for (int k = 2; k <= n; ++k) {
                    const LD p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n * (x * p1 - p0) / (x * x - 1);
                const LD dx = p1 / dp;
                x -= dx;
                if (std::abs(dx) < 1e-20L) {
                    break;
                }
            }
            r.x.push_back(x);
            r.w.push_back(2 / ((1 - x * x) * dp * dp));
        }
        return r;
    }();
    return rule;
}

// Adaptive Gauss–Legendre (20 nodes, bisection until the two halves agree
// with the whole to 1e-17 of `scale`) of a 3-vector valued function.
using Triple = std::array<LD, 3>;
Triple gauss20(const std::function<Triple(LD)>& f, LD a, LD b) {
    const GaussRule& r = gaussRule20();
    Triple s{0, 0, 0};
    const LD mid = 0.5L * (a + b);
    const LD half = 0.5L * (b - a);
    for (std::size_t i = 0; i < r.x.size(); ++i) {
        const Triple v = f(mid + half * r.x[i]);
        for (int k = 0; k < 3; ++k) {
            s[k] += r.w[i] * v[k] * half;
        }
    }
    return s;
}
Triple adaptiveGauss(const std::function<Triple(LD)>& f, LD a, LD b, const Triple& whole, const Triple& scale,
                     int depth) {
    const LD m = 0.5L * (a + b);
    const Triple left = gauss20(f, a, m);
    const Triple right = gauss20(f, m, b);
    bool done = depth <= 0;
    if (!done) {
        done = true;
        for (int k = 0; k < 3; ++k) {
            done = done && std::abs(left[k] + right[k] - whole[k]) <= 1e-17L * scale[k];
        }
    }
    if (done) {
        return Triple{left[0] + right[0], left[1] + right[1], left[2] + right[2]};
    }
    const Triple l = adaptiveGauss(f, a, m, left, scale, depth - 1);
    const Triple rr = adaptiveGauss(f, m, b, right, scale, depth - 1);
    return Triple{l[0] + rr[0], l[1] + rr[1], l[2] + rr[2]};
}

// Owen's T from its definition, (1/2 pi) ∫_0^a exp(-h^2 (1+x^2)/2) / (1+x^2) dx,
// by adaptive Gauss–Legendre in long double (64 starting panels).
LD owensTReference(LD h, LD a) {
    auto f = [h](LD x) { return Triple{std::exp(-0.5L * h * h * (1 + x * x)) / (1 + x * x), 0, 0}; };
    const int panels = 64;
    std::vector<Triple> parts;
    LD coarse = 0;
    for (int i = 0; i < panels; ++i) {
        parts.push_back(gauss20(f, a * i / panels, a * (i + 1) / panels));
        coarse += std::abs(parts.back()[0]);
    }
    const Triple scale{coarse, 1, 1};
    LD sum = 0;
    for (int i = 0; i < panels; ++i) {
        sum += adaptiveGauss(f, a * i / panels, a * (i + 1) / panels, parts[i], scale, 30)[0];
    }
    return sum / (2 * kPiL);
}

// Reference moments over a convex polygon: slice it into vertical strips
// between the vertices' x coordinates (trapezoids); across a strip the
// y-integral is closed form, the x-integral is adaptive Gauss–Legendre in
// long double (each strip's integrand is analytic).
RefMoments polygonReference(const Polygon& poly, const Gaussian& g) {
    std::vector<LD> xs;
    for (const Vec2& p : poly) {
        xs.push_back(p.x());
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    const std::size_t n = poly.size();
    const LD mx = g.mean.x();
    const LD my = g.mean.y();
    const LD sx = g.sigma.x();
    const LD sy = g.sigma.y();
    RefMoments out;
    for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
        const LD a = xs[k];
        const LD b = xs[k + 1];
        // The two edges bounding the strip below and above (convex polygon):
        // y = y0 + slope (x - x0) on each, taken at the strip's middle.
        const LD xm = 0.5L * (a + b);
        LD loY0 = std::numeric_limits<LD>::infinity();
        LD hiY0 = -loY0;
        LD loSlope = 0;
        LD hiSlope = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2& p = poly[i];
            const Vec2& q = poly[(i + 1) % n];
            const LD x0 = std::min<LD>(p.x(), q.x());
            const LD x1 = std::max<LD>(p.x(), q.x());
            if (!(x0 <= a && x1 >= b) || x0 == x1) {
                continue;
            }
            const LD slope = (LD(q.y()) - p.y()) / (LD(q.x()) - p.x());
            const LD y = p.y() + slope * (xm - p.x());
            if (y < loY0) {
                loY0 = y;
                loSlope = slope;
            }
            if (y > hiY0) {
                hiY0 = y;
                hiSlope = slope;
            }
        }
        // Column integrals at x: mass, x-moment and y-moment per unit x.
        auto column = [&](LD x) -> Triple {
            const LD lo = loY0 + loSlope * (x - xm);
            const LD hi = hiY0 + hiSlope * (x - xm);
            if (!(hi > lo)) {
                return Triple{0, 0, 0};
            }
            const LD zx = (x - mx) / sx;
            const LD za = (lo - my) / sy;
            const LD zb = (hi - my) / sy;
            const LD px = phiPdfL(zx) / sx;
            const LD py = cdfDiffL(za, zb);
            return Triple{px * py, x * px * py, px * (my * py + sy * (phiPdfL(za) - phiPdfL(zb)))};
        };
        // Scales for the stopping test: a coarse pass over 64 panels.
        Triple coarse{0, 0, 0};
        const int panels = 64;
        std::vector<Triple> parts;
        for (int i = 0; i < panels; ++i) {
            const Triple t = gauss20(column, a + (b - a) * i / panels, a + (b - a) * (i + 1) / panels);
            parts.push_back(t);
            for (int c = 0; c < 3; ++c) {
                coarse[c] += std::abs(t[c]);
            }
        }
        const LD size = std::max(std::abs(b - a), std::abs(hiY0 - loY0)) + std::abs(mx) + std::abs(my);
        const Triple scale{coarse[0], coarse[1] + coarse[0] * size, coarse[2] + coarse[0] * size};
        for (int i = 0; i < panels; ++i) {
            const Triple t = adaptiveGauss(column, a + (b - a) * i / panels, a + (b - a) * (i + 1) / panels,
                                           parts[i], scale, 30);
            out.mass += t[0];
            out.mx += t[1];
            out.my += t[2];
        }
    }
    out.mass *= g.weight;
    out.mx *= g.weight;
    out.my *= g.weight;
    return out;
}

double relErr(double got, LD want) {
    if (want == 0) {
        return std::abs(got);
    }
    return static_cast<double>(std::abs((LD(got) - want) / want));
}

// Error of a first moment, relative to |reference| + mass * cellSize so that
// components that are (nearly) zero are judged against the cell's scale.
double momentErr(double got, LD want, LD mass, LD cellSize) {
    const LD scale = std::abs(want) + mass * cellSize;
    if (scale == 0) {
        return std::abs(got);
    }
    return static_cast<double>(std::abs((LD(got) - want) / scale));
}

struct ErrorLog {
    const char* name;
    double worst = 0.0;
    ~ErrorLog() { std::printf("[          ] %s: largest relative error %.3g\n", name, worst); }
    void add(double e) { worst = std::max(worst, e); }
};

Gaussian makeGaussian(double mx, double my, double sx, double sy, double k = 1.0) {
    Gaussian g;
    g.mean = Vec2(mx, my);
    g.sigma = Vec2(sx, sy);
    g.weight = k;
    return g;
}

Polygon regularPolygon(int sides, const Vec2& centre, double radius, double phase) {
    Polygon p;
    for (int i = 0; i < sides; ++i) {
        const double t = phase + 2.0 * std::numbers::pi * i / sides;
        p.emplace_back(centre.x() + radius * std::cos(t), centre.y() + radius * std::sin(t));
    }
    return p;
}

// ---------------------------------------------------------------- Owen's T

TEST(OwensT, ZeroSlopeIsZero) {
    for (double h : {0.0, 0.3, 1.0, 5.0, 12.0, 50.0}) {
        EXPECT_EQ(owensT(h, 0.0), 0.0) << h;
    }
}

TEST(OwensT, ZeroHeightIsArcTangent) {
    // T(0, a) = atan(a) / (2 pi), abs tolerance 1e-16.
    for (double a : {-50.0, -3.0, -1.0, -0.2, 1e-9, 0.5, 1.0, 2.0, 7.0, 1e6}) {
        EXPECT_NEAR(owensT(0.0, a), std::atan(a) / (2.0 * std::numbers::pi), 1e-16) << a;
    }
}

TEST(OwensT, UnitSlopeClosedForm) {
    // T(h, 1) = Phi(h) (1 - Phi(h)) / 2: abs 1e-15, and relative 1e-12 in the tail.
    ErrorLog log{"OwensT T(h,1)"};
    for (double h = 0.0; h <= 30.0; h += 0.25) {
        const LD q = 0.5L * std::erfc(LD(h) * kInvSqrt2L);
        const LD want = 0.5L * (1 - q) * q;
        const double got = owensT(h, 1.0);
        EXPECT_NEAR(got, static_cast<double>(want), 1e-15) << h;
        EXPECT_LE(relErr(got, want), 1e-12) << h;
        log.add(relErr(got, want));
    }
}

TEST(OwensT, InfiniteSlopeLimit) {
    // T(h, inf) = (1 - Phi(|h|)) / 2, relative 1e-13.
    for (double h : {0.0, 0.1, 1.0, 2.5, 6.0, 12.0, 25.0}) {
        const LD want = 0.25L * std::erfc(LD(h) * kInvSqrt2L);
        EXPECT_LE(relErr(owensT(h, std::numeric_limits<double>::infinity()), want), 1e-13) << h;
        EXPECT_LE(relErr(owensT(h, 1e300), want), 1e-13) << h;
        EXPECT_LE(relErr(owensT(-h, -1e300), -want), 1e-13) << h;
    }
}

TEST(OwensT, Symmetry) {
    // Even in h, odd in a: exactly.
    for (double h : {0.0, 0.4, 1.7, 6.0}) {
        for (double a : {0.3, 1.0, 2.5, 40.0}) {
            const double t = owensT(h, a);
            EXPECT_EQ(owensT(-h, a), t);
            EXPECT_EQ(owensT(h, -a), -t);
            EXPECT_EQ(owensT(-h, -a), -t);
        }
    }
}

TEST(OwensT, MatchesQuadratureReference) {
    // Grid h in [0, 12], a in [-5, 5] against adaptive Gauss–Legendre in long double:
    // absolute error < 1e-15, and relative < 1e-12 where |T| > 1e-250.
    ErrorLog log{"OwensT grid"};
    double worstAbs = 0.0;
    for (int i = 0; i <= 24; ++i) {
        const double h = 0.5 * i + (i % 2 == 0 ? 0.0 : 0.03);
        for (int j = -20; j <= 20; ++j) {
            const double a = 0.25 * j + (j % 3 == 0 ? 0.0 : 0.01);
            const LD want = owensTReference(h, a);
            const double got = owensT(h, a);
            const double absErr = static_cast<double>(std::abs(LD(got) - want));
            EXPECT_LT(absErr, 1e-15) << "h=" << h << " a=" << a;
            worstAbs = std::max(worstAbs, absErr);
            if (std::abs(want) > 1e-250L) {
                EXPECT_LE(relErr(got, want), 1e-12) << "h=" << h << " a=" << a;
                log.add(relErr(got, want));
            }
        }
    }
    std::printf("[          ] OwensT grid: largest absolute error %.3g\n", worstAbs);
}

TEST(NormalCdf, MatchesErfcBothTails) {
    for (double x : {-37.0, -20.0, -5.0, -1.0, 0.0, 0.5, 3.0, 8.0}) {
        const LD want = 0.5L * std::erfc(-LD(x) * kInvSqrt2L);
        // erfc's own conditioning: relative sensitivity ~ x^2 times the input's rounding.
        EXPECT_LE(relErr(normalCdf(x), want), 2e-16 * (4.0 + x * x)) << x;
    }
    EXPECT_EQ(normalCdf(0.0), 0.5);
}

// ------------------------------------------------------------- rectangles

struct RectCase {
    const char* what;
    Rect rect;
    Gaussian g;
};

void checkRectangle(const RectCase& c, ErrorLog& log, double tol) {
    const CellMoments got = integrate(rectanglePolygon(c.rect), c.g);
    const RefMoments want = rectangleReference(c.rect, c.g);
    const LD size = std::max(c.rect.width(), c.rect.height());
    ASSERT_TRUE(std::isfinite(got.mass)) << c.what;
    const double em = relErr(got.mass, want.mass);
    const double ex = momentErr(got.firstMoment.x(), want.mx, want.mass, size);
    const double ey = momentErr(got.firstMoment.y(), want.my, want.mass, size);
    EXPECT_LE(em, tol) << c.what << " mass " << got.mass << " vs " << static_cast<double>(want.mass);
    EXPECT_LE(ex, tol) << c.what << " x moment";
    EXPECT_LE(ey, tol) << c.what << " y moment";
    log.add(std::max({em, ex, ey}));
}

TEST(IntegrateRectangle, MatchesErfProducts) {
    // Relative error 1e-9 required (the method aims at ~1e-10 and below).
    ErrorLog log{"rectangles"};
    const Rect unit{Vec2(0.0, 0.0), Vec2(1.0, 1.0)};
    const Rect offsetRect{Vec2(2.0, -1.0), Vec2(3.5, 0.25)};
    const std::vector<RectCase> cases = {
        {"inside", unit, makeGaussian(0.4, 0.7, 0.3, 0.3)},
        {"inside weighted", unit, makeGaussian(0.55, 0.45, 0.2, 0.25, 3.7)},
        {"anisotropic", unit, makeGaussian(0.3, 0.6, 0.05, 0.8)},
        {"anisotropic outside", unit, makeGaussian(1.3, 0.6, 0.1, 2.0)},
        {"outside near", unit, makeGaussian(-0.2, 0.5, 0.3, 0.3)},
        {"outside corner", unit, makeGaussian(-0.3, 1.4, 0.2, 0.3)},
        {"outside 5 sigma", unit, makeGaussian(-0.5, 0.5, 0.1, 0.1)},
        {"outside 20 sigma", unit, makeGaussian(-2.0, 0.3, 0.1, 0.1)},
        {"outside 30 sigma diagonal", unit, makeGaussian(-2.0, -2.0, 0.1, 0.1)},
        {"on edge", unit, makeGaussian(1.0, 0.3, 0.2, 0.2)},
        {"on bottom edge", unit, makeGaussian(0.5, 0.0, 0.4, 0.1)},
        {"at vertex", unit, makeGaussian(1.0, 1.0, 0.3, 0.3)},
        {"at origin vertex", unit, makeGaussian(0.0, 0.0, 0.7, 0.2)},
        {"sigma tiny inside", unit, makeGaussian(0.3, 0.6, 1e-3, 1e-3)},
        {"sigma tiny near edge", unit, makeGaussian(0.999, 0.5, 1e-3, 1e-3)},
        {"sigma tiny on edge", unit, makeGaussian(0.5, 1.0, 1e-3, 1e-3)},
        {"sigma tiny at vertex", unit, makeGaussian(0.0, 1.0, 1e-3, 1e-3)},
        {"sigma tiny outside", unit, makeGaussian(1.004, 0.5, 1e-3, 1e-3)},
        {"sigma huge", unit, makeGaussian(0.3, 0.6, 1e3, 1e3)},
        {"sigma huge outside", unit, makeGaussian(-500.0, 800.0, 1e3, 1e3)},
        {"sigma huge anisotropic", unit, makeGaussian(2.0, -3.0, 1e3, 50.0)},
        {"offset inside", offsetRect, makeGaussian(2.6, -0.4, 0.5, 0.35)},
        {"offset far", offsetRect, makeGaussian(-1.0, 3.0, 0.4, 0.6)},
    };
    for (const RectCase& c : cases) {
        checkRectangle(c, log, 1e-9);
    }
}

TEST(IntegrateRectangle, RandomCases) {
    // Pseudo-random rectangles and Gaussians (fixed LCG): relative 1e-9.
    ErrorLog log{"random rectangles"};
    std::uint64_t state = 12345;
    auto uniform = [&state]() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) * 0x1.0p-53;
    };
    for (int i = 0; i < 300; ++i) {
        const double x0 = -2.0 + 4.0 * uniform();
        const double y0 = -2.0 + 4.0 * uniform();
        const Rect r{Vec2(x0, y0), Vec2(x0 + 0.05 + 2.0 * uniform(), y0 + 0.05 + 2.0 * uniform())};
        const double sx = std::pow(10.0, -1.5 + 2.0 * uniform());
        const double sy = std::pow(10.0, -1.5 + 2.0 * uniform());
        const RectCase c{"random", r, makeGaussian(-2.5 + 5.0 * uniform(), -2.5 + 5.0 * uniform(), sx, sy, 2.0)};
        const RefMoments want = rectangleReference(c.rect, c.g);
        if (want.mass < 1e-280L) {
            continue;  // underflow territory: checked separately
        }
        checkRectangle(c, log, 1e-9);
    }
}

// ------------------------------------------------------ general polygons

void checkPolygon(const char* what, const Polygon& poly, const Gaussian& g, ErrorLog& log, double tol) {
    const CellMoments got = integrate(poly, g);
    const RefMoments want = polygonReference(poly, g);
    double size = 0.0;
    for (const Vec2& p : poly) {
        for (const Vec2& q : poly) {
            size = std::max(size, (p - q).norm());
        }
    }
    const double em = relErr(got.mass, want.mass);
    const double ex = momentErr(got.firstMoment.x(), want.mx, want.mass, size);
    const double ey = momentErr(got.firstMoment.y(), want.my, want.mass, size);
    EXPECT_LE(em, tol) << what << " mass " << got.mass << " vs " << static_cast<double>(want.mass);
    EXPECT_LE(ex, tol) << what << " x moment";
    EXPECT_LE(ey, tol) << what << " y moment";
    log.add(std::max({em, ex, ey}));
}

TEST(IntegratePolygon, TriangleAndHexagonMatchSlicedReference) {
    ErrorLog log{"triangle/hexagon"};
    const Polygon triangle{Vec2(0.0, 0.0), Vec2(1.2, 0.1), Vec2(0.4, 0.9)};
    const Polygon hexagon = regularPolygon(6, Vec2(0.3, -0.2), 0.8, 0.2);
    const std::vector<Gaussian> gs = {
        makeGaussian(0.5, 0.3, 0.3, 0.3),      makeGaussian(0.1, 0.05, 0.08, 0.2),
        makeGaussian(-0.4, 1.0, 0.25, 0.3),    makeGaussian(0.6, 0.5, 0.02, 0.02),
        makeGaussian(2.0, -1.0, 0.3, 0.2, 4.0), makeGaussian(0.3, -0.2, 30.0, 20.0),
        makeGaussian(1.2, 0.1, 0.1, 0.1),      makeGaussian(0.8, 0.5, 0.05, 0.4),
    };
    for (const Gaussian& g : gs) {
        checkPolygon("triangle", triangle, g, log, 1e-9);
        checkPolygon("hexagon", hexagon, g, log, 1e-9);
    }
}

// Distance of the computed centroid from the reference's, relative to the
// cell's size (the accuracy the control law needs).
double centroidErr(const CellMoments& got, const RefMoments& want, double size) {
    const LD cx = want.mx / want.mass;
    const LD cy = want.my / want.mass;
    const Vec2 c = got.centroid(Vec2(std::numeric_limits<double>::max(), 0.0));
    return static_cast<double>(std::hypot(LD(c.x()) - cx, LD(c.y()) - cy) / size);
}

double diameter(const Polygon& poly) {
    double size = 0.0;
    for (const Vec2& p : poly) {
        for (const Vec2& q : poly) {
            size = std::max(size, (p - q).norm());
        }
    }
    return size;
}

// Mass, first moments and centroid of one case against the sliced reference.
void checkCentroid(const char* what, const Polygon& poly, const Gaussian& g, ErrorLog& log, double tol) {
    const CellMoments got = integrate(poly, g);
    const RefMoments want = polygonReference(poly, g);
    const double size = diameter(poly);
    const double em = relErr(got.mass, want.mass);
    const double ex = momentErr(got.firstMoment.x(), want.mx, want.mass, size);
    const double ey = momentErr(got.firstMoment.y(), want.my, want.mass, size);
    const double ec = centroidErr(got, want, size);
    EXPECT_LE(em, tol) << what << " mass " << got.mass << " vs " << static_cast<double>(want.mass) << " sigma "
                       << g.sigma.transpose() << " mean " << g.mean.transpose();
    EXPECT_LE(std::max(ex, ey), tol) << what << " moments, sigma " << g.sigma.transpose();
    EXPECT_LE(ec, tol) << what << " centroid, sigma " << g.sigma.transpose() << " mean " << g.mean.transpose();
    log.add(std::max({em, ex, ey, ec}));
}

TEST(IntegratePolygon, RandomCellsMatchSlicedReference) {
    // Random convex cells (a square clipped by random half-planes, 3-10
    // vertices) against random anisotropic Gaussians: the mean inside, within
    // 3 sigma, or 3-30 sigma away; cells of 0.05-0.5 sigma (as in a swarm of a
    // thousand robots), of 0.1-30 sigma, and small ones of 0.001-0.03 sigma
    // (smaller ones are beyond the reference's accuracy; see TinyCells...).
    // Mass, moments and centroid (relative to the cell size) within 1e-9.
    // Fixed LCG.
    ErrorLog log{"random cells"};
    std::uint64_t state = 2024;
    auto uniform = [&state]() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) * 0x1.0p-53;
    };
    int checked = 0;
    for (int i = 0; i < 150; ++i) {
        Polygon cell = rectanglePolygon(Rect{Vec2(-1.0, -1.0), Vec2(1.0, 1.0)});
        Polygon scratch;
        const int cuts = 1 + static_cast<int>(7.0 * uniform());
        for (int k = 0; k < cuts; ++k) {
            const double a = 2.0 * std::numbers::pi * uniform();
            clipHalfPlane(cell, Vec2(std::cos(a), std::sin(a)), 0.2 + 0.8 * uniform(), scratch);
        }
        if (cell.size() < 3) {
            continue;
        }
        const double size = diameter(cell);
        // Cell size over sigma, by regime.
        const int regime = i % 3;
        const double ratio = regime == 0   ? std::pow(10.0, -1.3 + 1.0 * uniform())   // 0.05-0.5
                             : regime == 1 ? std::pow(10.0, -1.0 + 2.5 * uniform())   // 0.1-30
                                           : std::pow(10.0, -3.0 + 1.5 * uniform());  // 0.001-0.03
        const double s = size / ratio;
        const double sx = s * std::pow(10.0, 0.5 * (uniform() - 0.5));
        const double sy = s * std::pow(10.0, 0.5 * (uniform() - 0.5));
        // Mean: inside, or offset from a vertex by 0-3 or 3-30 sigma.
        Vec2 mean = geometricCentroid(cell);
        const int where = (i / 3) % 3;
        if (where > 0) {
            const double distance = where == 1 ? 3.0 * uniform() : 3.0 + 27.0 * uniform();
            const double a = 2.0 * std::numbers::pi * uniform();
            const Vec2& v = cell[static_cast<std::size_t>(uniform() * static_cast<double>(cell.size())) % cell.size()];
            mean = v + distance * Vec2(sx * std::cos(a), sy * std::sin(a));
        } else {
            mean += 0.3 * size * Vec2(uniform() - 0.5, uniform() - 0.5);
        }
        const Gaussian g = makeGaussian(mean.x(), mean.y(), sx, sy, 0.5 + uniform());
        if (polygonReference(cell, g).mass < 1e-280L) {
            continue;  // underflow territory
        }
        checkCentroid("random cell", cell, g, log, 1e-9);
        ++checked;
    }
    EXPECT_GE(checked, 140);
}

TEST(IntegratePolygon, TinyCellsKeepTheirCentroid) {
    // Hexagons of 1e-4 and 1e-6 sigma (near the origin of the plane, so that
    // their coordinates resolve them), at and away from the mean. Green's
    // theorem sums would lose ~1e-16/(area in sigma^2) of the centroid's
    // accuracy relative to the cell; it must stay within 1e-9. Reference:
    // with c the cell's centroid, J its central second moments / area, and
    // (standardised) z_c, the expansion of the Gaussian about c gives
    //   centroid = c + J grad log phi(c),  grad log phi = -(z_c,x/sx, z_c,y/sy),
    //   mass = K N(z_c) A_s (1 + tr((z_c z_c^T - I) J_s)/2),
    // (A_s, J_s standardised) with relative errors ~ (|z_c| d)^2 |z_c| d
    // (odd central moments of a hexagon vanish): below 1e-11 here.
    ErrorLog log{"tiny cells"};
    for (double scale : {1e-4, 1e-6}) {
        const Polygon hexagon = regularPolygon(6, Vec2(1e-3, -2e-3), 0.5 * scale, 0.4);
        // Area, centroid and central second moments by the triangle fan, in long double.
        LD area = 0;
        LD cx = 0;
        LD cy = 0;
        LD ixx = 0;
        LD iyy = 0;
        LD ixy = 0;
        const LD x0 = hexagon[0].x();
        const LD y0 = hexagon[0].y();
        for (std::size_t i = 1; i + 1 < hexagon.size(); ++i) {
            const LD ax = hexagon[i].x() - x0;
            const LD ay = hexagon[i].y() - y0;
            const LD bx = hexagon[i + 1].x() - x0;
            const LD by = hexagon[i + 1].y() - y0;
            const LD a = (ax * by - ay * bx) / 2;
            area += a;
            cx += a * (ax + bx) / 3;
            cy += a * (ay + by) / 3;
            ixx += a * (ax * ax + ax * bx + bx * bx) / 6;
            iyy += a * (ay * ay + ay * by + by * by) / 6;
            ixy += a * (2 * ax * ay + ax * by + bx * ay + 2 * bx * by) / 12;
        }
        cx /= area;
        cy /= area;
        ixx = ixx / area - cx * cx;
        iyy = iyy / area - cy * cy;
        ixy = ixy / area - cx * cy;
        for (double distance : {0.0, 0.4, 2.0, 5.0, 12.0}) {
            for (double angle : {0.3, 2.0}) {
                const double sx = 1.0;
                const double sy = 0.6;
                const double k = 1.7;
                const Gaussian g = makeGaussian(1e-3 - distance * sx * std::cos(angle),
                                                -2e-3 - distance * sy * std::sin(angle), sx, sy, k);
                const LD zx = (x0 + cx - g.mean.x()) / sx;
                const LD zy = (y0 + cy - g.mean.y()) / sy;
                const LD wantX = x0 + cx - (ixx * zx / sx + ixy * zy / sy);
                const LD wantY = y0 + cy - (ixy * zx / sx + iyy * zy / sy);
                // tr((z z^T - I) J_s) with J_s = J scaled by 1/(s s^T).
                const LD trace = (zx * zx - 1) * ixx / (sx * sx) + 2 * zx * zy * ixy / (sx * sy) +
                                 (zy * zy - 1) * iyy / (sy * sy);
                const LD wantMass = k * std::exp(-(zx * zx + zy * zy) / 2) / (2 * kPiL) * area / (sx * sy) *
                                    (1 + trace / 2);
                const CellMoments got = integrate(hexagon, g);
                const Vec2 c = got.centroid(Vec2::Zero());
                const double ec = static_cast<double>(std::hypot(LD(c.x()) - wantX, LD(c.y()) - wantY) / scale);
                const double em = relErr(got.mass, wantMass);
                EXPECT_LE(ec, 1e-9) << "scale " << scale << " distance " << distance;
                EXPECT_LE(em, 1e-9) << "scale " << scale << " distance " << distance;
                log.add(std::max(ec, em));
            }
        }
    }
}

// --------------------------------------------------------------- properties

TEST(IntegrateProperties, SplittingByALineAdds) {
    // Masses and moments of the two halves add up to the whole, 1e-12 relative.
    const Polygon hexagon = regularPolygon(6, Vec2(0.2, 0.1), 1.0, 0.3);
    const std::vector<Gaussian> gs = {makeGaussian(0.1, 0.2, 0.4, 0.3), makeGaussian(1.5, -0.4, 0.3, 0.6),
                                      makeGaussian(0.2, 0.1, 0.05, 0.05), makeGaussian(-3.0, 2.0, 0.5, 0.5)};
    const Vec2 normal(0.6, -0.8);
    for (double offset : {-0.5, 0.0, 0.13, 0.7}) {
        Polygon lower = hexagon;
        Polygon upper = hexagon;
        Polygon scratch;
        clipHalfPlane(lower, normal, offset, scratch);
        clipHalfPlane(upper, -normal, -offset, scratch);
        ASSERT_GE(lower.size(), 3u);
        ASSERT_GE(upper.size(), 3u);
        for (const Gaussian& g : gs) {
            const CellMoments whole = integrate(hexagon, g);
            CellMoments parts = integrate(lower, g);
            parts += integrate(upper, g);
            EXPECT_NEAR(parts.mass, whole.mass, 1e-12 * whole.mass) << offset;
            const double scale = whole.firstMoment.norm() + whole.mass;
            EXPECT_NEAR(parts.firstMoment.x(), whole.firstMoment.x(), 1e-12 * scale) << offset;
            EXPECT_NEAR(parts.firstMoment.y(), whole.firstMoment.y(), 1e-12 * scale) << offset;
        }
    }
}

TEST(IntegrateProperties, WholePlaneHasMassKAndCentroidMean) {
    const Polygon plane = rectanglePolygon(Rect{Vec2(-1e6, -1e6), Vec2(1e6, 1e6)});
    const Gaussian g = makeGaussian(3.0, -2.0, 0.7, 1.9, 2.5);
    const CellMoments m = integrate(plane, g);
    EXPECT_NEAR(m.mass, 2.5, 1e-14);
    const Vec2 c = m.centroid(Vec2::Zero());
    EXPECT_NEAR(c.x(), 3.0, 1e-12);
    EXPECT_NEAR(c.y(), -2.0, 1e-12);
    // A hexagon containing the Gaussian with a margin of 50 sigma: mass K exactly.
    const CellMoments h = integrate(regularPolygon(6, Vec2(3.0, -2.0), 120.0, 0.1), g);
    EXPECT_NEAR(h.mass, 2.5, 1e-14);
    EXPECT_NEAR(h.centroid(Vec2::Zero()).x(), 3.0, 1e-12);
}

TEST(IntegrateProperties, UniformLikeDensityGivesGeometricCentroid) {
    // sigma 1e4 times the cell: the centroid is the geometric one within 1e-6 of the cell size.
    const Polygon triangle{Vec2(0.0, 0.0), Vec2(1.2, 0.1), Vec2(0.4, 0.9)};
    const Polygon hexagon = regularPolygon(6, Vec2(0.3, -0.2), 0.8, 0.2);
    for (const Polygon* p : {&triangle, &hexagon}) {
        const Gaussian g = makeGaussian(0.5, 0.2, 1e4, 1e4);
        const CellMoments m = integrate(*p, g);
        const Vec2 c = m.centroid(Vec2(1e9, 1e9));
        const Vec2 geo = geometricCentroid(*p);
        EXPECT_NEAR(c.x(), geo.x(), 1e-6);
        EXPECT_NEAR(c.y(), geo.y(), 1e-6);
        // Mass = area * peak density to within the Gaussian's variation over the cell.
        const double peak = g(Vec2(0.5, 0.2));
        EXPECT_NEAR(m.mass, area(*p) * peak, 1e-6 * area(*p) * peak);
    }
}

TEST(IntegrateProperties, FarCellIsZeroWithoutNaN) {
    const Polygon cell = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)});
    for (double d : {37.0, 38.5, 45.0, 1e3, 1e12}) {
        const CellMoments m = integrate(cell, makeGaussian(-d * 0.1, 0.5, 0.1, 0.1));
        EXPECT_TRUE(std::isfinite(m.mass)) << d;
        EXPECT_TRUE(std::isfinite(m.firstMoment.x()) && std::isfinite(m.firstMoment.y())) << d;
        EXPECT_GE(m.mass, 0.0) << d;
        if (d > 38.5) {
            EXPECT_EQ(m.mass, 0.0) << d;
            EXPECT_EQ(m.firstMoment, Vec2::Zero()) << d;
        }
    }
    // Far but representable: relative accuracy holds (mass ~ 1e-205).
    const Gaussian g = makeGaussian(-3.0, 0.5, 0.1, 0.1);
    const CellMoments m = integrate(cell, g);
    const RefMoments want = rectangleReference(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)}, g);
    EXPECT_LE(relErr(m.mass, want.mass), 1e-9);
    EXPECT_LE(relErr(m.firstMoment.x(), want.mx), 1e-9);
}

TEST(IntegrateProperties, DegeneratePolygonsGiveZero) {
    const Gaussian g = makeGaussian(0.5, 0.5, 0.4, 0.4);
    const std::vector<Polygon> degenerate = {
        {},
        {Vec2(0.5, 0.5)},
        {Vec2(0.0, 0.0), Vec2(1.0, 1.0)},
        {Vec2(0.0, 0.0), Vec2(1.0, 1.0), Vec2(2.0, 2.0)},                      // collinear
        {Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(1.0, 0.0), Vec2(0.0, 0.0)},      // zero height
        {Vec2(0.2, 0.3), Vec2(0.2, 0.3), Vec2(0.2, 0.3)},                      // one point
    };
    for (const Polygon& p : degenerate) {
        const CellMoments m = integrate(p, g);
        EXPECT_EQ(m.mass, 0.0) << p.size();
        EXPECT_EQ(m.firstMoment, Vec2::Zero()) << p.size();
    }
    EXPECT_EQ(area(degenerate[3]), 0.0);
}

TEST(IntegrateProperties, RepeatedVerticesDoNotMatter) {
    const Polygon clean{Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(1.0, 1.0), Vec2(0.0, 1.0)};
    const Polygon repeated{Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(1.0, 0.0), Vec2(1.0, 1.0), Vec2(0.0, 1.0),
                           Vec2(0.0, 0.0)};
    const Gaussian g = makeGaussian(0.3, 0.8, 0.4, 0.2);
    const CellMoments a = integrate(clean, g);
    const CellMoments b = integrate(repeated, g);
    EXPECT_NEAR(a.mass, b.mass, 1e-15);
    EXPECT_NEAR(a.firstMoment.x(), b.firstMoment.x(), 1e-15);
    EXPECT_NEAR(a.firstMoment.y(), b.firstMoment.y(), 1e-15);
}

TEST(IntegrateProperties, ManyVertices) {
    // 100 vertices: a near-circle against its reference.
    ErrorLog log{"100-gon"};
    const Polygon circle = regularPolygon(100, Vec2(0.1, 0.2), 1.0, 0.0);
    checkPolygon("100-gon", circle, makeGaussian(0.4, 0.1, 0.5, 0.3), log, 1e-9);
}

// ----------------------------------------------------------------- density

TEST(Density, GaussianValue) {
    const Gaussian g = makeGaussian(1.0, 2.0, 0.5, 0.25, 3.0);
    const double zx = (1.3 - 1.0) / 0.5;
    const double zy = (1.9 - 2.0) / 0.25;
    const double want = 3.0 / (2.0 * std::numbers::pi * 0.5 * 0.25) * std::exp(-0.5 * (zx * zx + zy * zy));
    EXPECT_NEAR(g(Vec2(1.3, 1.9)), want, 1e-14 * want);
    EXPECT_NEAR(g(Vec2(1.0, 2.0)), 3.0 / (2.0 * std::numbers::pi * 0.125), 1e-14);
}

TEST(Density, SeveralGaussiansSum) {
    PigmentDensity d;
    d.terms = {makeGaussian(0.2, 0.3, 0.2, 0.3, 1.0), makeGaussian(0.8, 0.6, 0.1, 0.1, 0.5),
               makeGaussian(0.5, 0.5, 5.0, 2.0, 2.0), makeGaussian(500.0, 0.0, 0.1, 0.1, 9.0)};
    const Polygon cell = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)});
    CellMoments expected;
    double value = 0.0;
    const Vec2 q(0.4, 0.45);
    for (const Gaussian& g : d.terms) {
        expected += integrate(cell, g);
        value += g(q);
    }
    const CellMoments got = integrate(cell, d);
    EXPECT_NEAR(got.mass, expected.mass, 1e-15 * expected.mass);
    EXPECT_NEAR(got.firstMoment.x(), expected.firstMoment.x(), 1e-15);
    EXPECT_NEAR(got.firstMoment.y(), expected.firstMoment.y(), 1e-15);
    EXPECT_NEAR(d(q), value, 1e-15 * value);
    // And against the closed forms of the individual rectangles.
    LD refMass = 0;
    for (const Gaussian& g : d.terms) {
        refMass += rectangleReference(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)}, g).mass;
    }
    EXPECT_LE(relErr(got.mass, refMass), 1e-12);
    EXPECT_EQ(integrate(cell, PigmentDensity{}).mass, 0.0);
}

TEST(Density, NegligibleGaussiansOnlyAreSkipped) {
    // A Gaussian whose mass on the cell is below 1e-12 of the others' may be
    // left out (its bound is ~1e-15 of theirs here); one with a small but not
    // negligible mass (4e-4 of the others') must be in, whatever the order.
    const Polygon cell = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)});
    const Gaussian main = makeGaussian(0.5, 0.5, 0.3, 0.3, 1.0);
    const Gaussian negligible = makeGaussian(-2.5, 0.5, 0.3, 0.3, 1.0);
    const Gaussian small = makeGaussian(-1.0, 0.5, 0.3, 0.3, 1.0);
    CellMoments expected = integrate(cell, main);
    expected += integrate(cell, negligible);
    expected += integrate(cell, small);
    ASSERT_GT(integrate(cell, small).mass, 1e-4 * expected.mass);
    ASSERT_LT(integrate(cell, negligible).mass, 1e-13 * expected.mass);
    const std::vector<std::vector<Gaussian>> orders = {
        {main, negligible, small}, {negligible, small, main}, {small, main, negligible}};
    for (const auto& terms : orders) {
        PigmentDensity d;
        d.terms = terms;
        const CellMoments got = integrate(cell, d);
        EXPECT_NEAR(got.mass, expected.mass, 1e-12 * expected.mass);
        EXPECT_NEAR(got.firstMoment.x(), expected.firstMoment.x(), 1e-12 * expected.mass);
        EXPECT_NEAR(got.firstMoment.y(), expected.firstMoment.y(), 1e-12 * expected.mass);
    }
}

// ---------------------------------------------------------------- polygons

TEST(Polygon, AreaCentroidRectangle) {
    const Polygon r = rectanglePolygon(Rect{Vec2(1.0, 2.0), Vec2(4.0, 3.0)});
    ASSERT_EQ(r.size(), 4u);
    EXPECT_EQ(r[0], Vec2(1.0, 2.0));  // counter-clockwise from min
    EXPECT_EQ(r[1], Vec2(4.0, 2.0));
    EXPECT_EQ(r[2], Vec2(4.0, 3.0));
    EXPECT_EQ(r[3], Vec2(1.0, 3.0));
    EXPECT_DOUBLE_EQ(area(r), 3.0);
    EXPECT_NEAR(geometricCentroid(r).x(), 2.5, 1e-15);
    EXPECT_NEAR(geometricCentroid(r).y(), 2.5, 1e-15);
    const Polygon tri{Vec2(0.0, 0.0), Vec2(3.0, 0.0), Vec2(0.0, 3.0)};
    EXPECT_DOUBLE_EQ(area(tri), 4.5);
    EXPECT_NEAR(geometricCentroid(tri).x(), 1.0, 1e-15);
    EXPECT_NEAR(geometricCentroid(tri).y(), 1.0, 1e-15);
    // Degenerate: the vertex mean.
    const Polygon seg{Vec2(0.0, 0.0), Vec2(2.0, 2.0)};
    EXPECT_EQ(geometricCentroid(seg), Vec2(1.0, 1.0));
    EXPECT_EQ(area(seg), 0.0);
}

TEST(ClipHalfPlane, NoClipKeepsPolygon) {
    Polygon p = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)});
    const Polygon before = p;
    Polygon scratch;
    clipHalfPlane(p, Vec2(1.0, 0.0), 2.0, scratch);
    EXPECT_EQ(p, before);
    // The line touching an edge from outside keeps everything too.
    clipHalfPlane(p, Vec2(1.0, 0.0), 1.0, scratch);
    EXPECT_EQ(p, before);
}

TEST(ClipHalfPlane, FullClipIsEmpty) {
    Polygon p = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)});
    Polygon scratch;
    clipHalfPlane(p, Vec2(1.0, 0.0), -0.5, scratch);
    EXPECT_TRUE(p.empty());
    // Keeping only the line through an edge (the far side): empty.
    Polygon q = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)});
    clipHalfPlane(q, Vec2(-1.0, 0.0), -1.0, scratch);
    EXPECT_TRUE(q.empty());
    // Touching a single vertex: empty.
    Polygon t = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)});
    clipHalfPlane(t, Vec2(1.0, 1.0), 0.0, scratch);
    EXPECT_TRUE(t.empty());
}

TEST(ClipHalfPlane, GenericCut) {
    Polygon p = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(2.0, 1.0)});
    Polygon scratch;
    clipHalfPlane(p, Vec2(1.0, 0.0), 0.5, scratch);  // keep x <= 0.5
    ASSERT_EQ(p.size(), 4u);
    EXPECT_NEAR(area(p), 0.5, 1e-15);
    EXPECT_GT(area(p), 0.0);  // still counter-clockwise
    for (const Vec2& v : p) {
        EXPECT_LE(v.x(), 0.5 + 1e-15);
    }
    // Cutting a corner adds a vertex.
    Polygon r = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)});
    clipHalfPlane(r, Vec2(1.0, 1.0), 1.5, scratch);
    EXPECT_EQ(r.size(), 5u);
    EXPECT_NEAR(area(r), 1.0 - 0.125, 1e-15);
}

TEST(ClipHalfPlane, ThroughVerticesHasNoDuplicates) {
    Polygon p = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)});
    Polygon scratch;
    clipHalfPlane(p, Vec2(1.0, 1.0), 1.0, scratch);  // the diagonal x + y <= 1
    ASSERT_EQ(p.size(), 3u);
    EXPECT_NEAR(area(p), 0.5, 1e-15);
    // Through one vertex and the middle of the opposite edge, with the line
    // off the vertex by round-off only: no near-duplicate vertex.
    Polygon q = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)});
    const Vec2 n(1.0, -0.5);
    clipHalfPlane(q, n, n.dot(Vec2(1.0, 1.0)) + 1e-17, scratch);
    EXPECT_EQ(q.size(), 4u);
    for (std::size_t i = 0; i < q.size(); ++i) {
        EXPECT_GT((q[i] - q[(i + 1) % q.size()]).norm(), 1e-9);
    }
    EXPECT_NEAR(area(q), 0.75, 1e-15);
}

TEST(ClipHalfPlane, AlongAnEdgeKeepsPolygon) {
    Polygon p = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)});
    const Polygon before = p;
    Polygon scratch;
    clipHalfPlane(p, Vec2(0.0, 1.0), 1.0, scratch);  // y <= 1: the top edge lies on the line
    EXPECT_EQ(p, before);
    clipHalfPlane(p, Vec2(0.0, -1.0), 1e-18, scratch);  // -y <= tiny: the bottom edge, round-off off
    ASSERT_EQ(p.size(), 4u);
    EXPECT_NEAR(area(p), 1.0, 1e-15);
}

TEST(ClipHalfPlane, DoesNotAllocateWithEnoughCapacity) {
    Polygon p = rectanglePolygon(Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)});
    p.reserve(16);
    Polygon scratch;
    scratch.reserve(16);
    const Vec2* bufferA = p.data();
    const Vec2* bufferB = scratch.data();
    clipHalfPlane(p, Vec2(1.0, 1.0), 1.5, scratch);
    clipHalfPlane(p, Vec2(-1.0, 0.2), 0.0, scratch);
    // The two buffers were swapped around, never replaced.
    EXPECT_TRUE((p.data() == bufferA && scratch.data() == bufferB) ||
                (p.data() == bufferB && scratch.data() == bufferA));
    EXPECT_EQ(p.capacity(), 16u);
    EXPECT_EQ(scratch.capacity(), 16u);
}

}  // namespace
}  // namespace swarmpaint::coverage
