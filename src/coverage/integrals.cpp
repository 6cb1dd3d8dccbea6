#include "swarmpaint/coverage/integrals.hpp"

#include "swarmpaint/core/assert.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>

// Derivation
// ==========
// Standardise one Gaussian: z = ((qx - mx)/sx, (qy - my)/sy) (dimensionless).
// Then phi(q) dq = K N(z) dz with N(z) = exp(-|z|^2/2) / (2 pi) the standard
// bivariate normal pdf, and the cell maps to a convex polygon P' with the same
// (counter-clockwise) orientation because sx, sy > 0. Hence
//     M          = K m(P'),                  m(P') = ∫_P' N dz,
//     ∫ q phi dq = K (mu m(P') + s ∘ f(P')),  f(P') = ∫_P' z N dz.
// All lengths below are standardised (in sigmas); w = |z|^2.
//
// Edge frame. For an edge A -> B of P' let d = (B - A)/|B - A| (unit
// direction), hs = A x d (signed distance of the edge's line from the origin,
// > 0 when the origin lies on the inner, left side) and u = z.d the signed
// arclength along the line, measured from the foot of the perpendicular:
// z = hs n + u d with n = (d_y, -d_x) the outward normal, w = hs^2 + u^2.
// The edge runs over u in [uA, uB], uB = uA + |B - A|.
//
// Mass, polar decomposition. m(P') = sum over edges of the signed integral of
// N over the triangle (O, A, B). With phi the angle from the foot (tan phi =
// u/hs), polar coordinates give
//     tri(O,A,B) = 1/(2 pi) ∫ (1 - exp(-hs^2/(2 cos^2 phi))) dphi
//                = dphi/(2 pi) - [T(h, tan phiB) - T(h, tan phiA)]        (1)
// (T = Owen's T, h = |hs|). Substituting u = hs tan phi, both pieces become
// integrals along the edge:
//     dT  = hs/(2 pi) ∫_uA^uB exp(-w/2) / w du                             (2)
//     tri = hs/(2 pi) ∫_uA^uB (1 - exp(-w/2)) / w du                       (3)
//     dphi = atan(uB/hs) - atan(uA/hs) = atan2(hs (uB-uA), hs^2 + uA uB).
// The dphi/(2 pi) terms of (1) sum over the polygon to its winding number
// about the origin, exactly 1 inside and 0 outside, so
//     m = wind - sum_e dT_e.                                               (4)
// The integrand of (2) has poles at u = ±i hs; that of (3) is entire (1/2 at
// w = 0) but tends to 1/w instead of decaying. A cell takes one of two forms,
// by r0, the distance from the origin to its boundary:
//  * r0 >= kWindingRadius: (4), every edge by (2). The poles are at least r0
//    from every point of the edges, no angle is needed, far cells get tiny
//    masses with their relative accuracy (each dT is a small integral
//    computed to a relative tolerance), and wind is the sign test "origin
//    inside every edge's line" (0 without a test when the cell's bounding
//    box is already kWindingRadius from the mean; r0 is then not needed).
//  * r0 < kWindingRadius: the sum of the triangles, where |z| < kNearRadius
//    ("near part") by (3), the rest of an edge ("far part", only on edges
//    reaching beyond kNearRadius) as dphi/(2 pi) - dT with dT by (2), one
//    atan2 per far part. Edges through the origin (hs = 0) contribute 0, so
//    the origin may lie on the boundary; a cell smaller than sigma near the
//    mean has no cancellation against a winding number.
// With kWindingRadius = 1.5 the cancellation between the terms costs at most
// a factor ~ 3/(cell size in sigmas) of relative accuracy in either form.
//
// First moments, Green's theorem. z_x N = -dN/dz_x and z_y N = -dN/dz_y, so
//     f_x = ∫∫ z_x N dA = -∮ N dz_y,   f_y = ∫∫ z_y N dA = ∮ N dz_x.
// Along an edge dz = d du, so each edge adds (-d_y, d_x) ∫ N du, and
// ∫ N du = 1/(2 pi) ∫ exp(-w/2) du is integrated at the same nodes as the
// mass: one exp per node serves both. For a cell much smaller than sigma the
// edge terms nearly cancel (N is almost constant on the cell), which costs
// ~1e-16/(cell area in sigma^2) of accuracy relative to the cell size; cells
// below kTinyArea are therefore integrated directly ("Tiny cells" below).
//
// Quadrature: Gauss–Legendre panels. A panel is a segment z = M + x H,
// x in [-1, 1] (M its midpoint, H half of it, both 2-vectors), so
// hs du = (M x H) dx and d du = H dx: a panel needs no frame and no square
// root, and a typical Voronoi edge is one panel. Its rule (n nodes,
// 1 <= n <= 24, computed at compile time) comes from a model of the
// Gauss–Legendre error of its integrands (RuleTables, built once from the
// exact errors of the model functions):
//  * the Gaussian exp(-w/2) along the panel is exp(-(c + l x)^2/2) up to a
//    constant (c the midpoint's and l the half-length's arclength, so
//    l c = M.H and l^2 = |H|^2); its error is taken as the larger of the
//    errors of exp(a x), a = l |c| (the exponential trend), and of
//    exp(-l^2 x^2/2) (the curvature), both on [-1, 1];
//  * the pole pair of (2) at distance |M| from the midpoint: the error of
//    1/((x - x0)^2 + y0^2) over the worst direction, |(x0, y0)| = |M|/l;
//  * the integrand of (3) behaves as the curvature term alone.
//  The rule is the smallest n meeting all of these; against long-double
//  references over ~2e5 random panels its errors stayed within ~4 times the
//  tolerance, which the levels below allow for.
// Tolerances (relative to the panel's own integrals) are decimal levels: the
// cell's is 10^-kBaseLevel times min(1, area in sigma^2), which keeps what
// survives the cancellations above at ~1e-10 and below (measured against the
// long-double references of the tests: mass and centroid/size within ~1e-10
// over random cells, mostly ~1e-12). A panel whose largest exp(-w/2) is
// e^{-D} of the cell's largest (D = (w_min - r0^2)/2) may have e^{D} times
// that tolerance for (2) and the moment (not for (3), which does not decay);
// where r0 is not computed (winding form from the box) an upper bound, the
// smallest |z| over the vertices, stands for it, and a cell whose box spans
// less than a decade of exp(-w/2) is not relaxed at all. Panels are limited
// to l <= 2, l |c| <= 16 and, for (2), l <= |M|/2 (the rules then have at
// most 24 nodes). Parts of (2) beyond the cut, where w exceeds
// r0^2 + 2 kTailExponent, are dropped (below e^{-37} ≈ 8.5e-17 of the largest
// integrand on the boundary). Owen's T is the integral (2) over one edge and
// uses the same panels at the strictest level.
//
// Evaluation. The nodes of many panels are queued (NodeBatch) and evaluated
// together, so that the exps of different panels overlap in the processor;
// rules of up to kShortRule nodes are queued without a branch on their size.
// exp(-w/2) comes from an inline table-driven exp (expNegative, two at a
// time for the symmetric node pairs; within ~2 ulp); the integrand of (3)
// from the series of (1 - e^{-x})/x for w < kSeriesBelow, where 1 - exp
// would cancel. Nothing is allocated.
//
// Tiny cells (area below kTinyArea sigma^2): the fan of triangles from the
// first vertex, each by a collapsed product Gauss rule, in coordinates
// relative to that vertex (integrateTiny). N > 0 there, so nothing cancels
// and the centroid keeps its accuracy relative to the cell however small the
// cell is.
//
// Degenerate input (fewer than 3 distinct vertices, zero area up to
// round-off, clockwise) gives zero moments. The mass is clamped to [0, 1].
//
// Several Gaussians on one cell (the PigmentDensity overload): the mass of a
// Gaussian over the cell is at most B = K exp(-d^2/2) min(1, a/(2 pi)) (d the
// standardised distance from its mean to the cell's bounding box, a the cell's
// standardised area: N <= exp(-d^2/2)/(2 pi) on the cell, and the mass outside
// the disc of radius d is exp(-d^2/2)). The Gaussians are taken by decreasing
// B, and the rest are skipped once the sum of their bounds is below
// kSkipRelative of the mass already summed: the sum then keeps its relative
// accuracy.

namespace swarmpaint::coverage {

namespace {

constexpr double kInvTwoPi = 0.5 / std::numbers::pi;
constexpr double kInvSqrt2 = 0.5 * std::numbers::sqrt2;
constexpr double kLog10E = std::numbers::log10e;

// Cell forms and truncation (standardised units, see above).
constexpr double kWindingRadius = 1.5;   // r0 from which a cell uses the winding form (4)
constexpr double kWindingRadius2 = kWindingRadius * kWindingRadius;
constexpr double kNearRadius = 6.0;      // |z| below which (3) is used in the triangle form
constexpr double kNearRadius2 = kNearRadius * kNearRadius;
constexpr double kTailExponent = 37.0;   // e^{-37} ≈ 8.5e-17: relative cut of the tails of (2)
constexpr double kUnderflowR2 = 1490.0;  // exp(-1490/2) is 0 in double precision
// A Gaussian farther than this (standardised) from the cell's bounding box
// gives exp(-38^2/2) ≈ e^{-722} < 1e-313: exactly 0 for our purposes.
constexpr double kCullDistance = 38.0;
// Cells of smaller standardised area are integrated directly (see "Tiny cells").
constexpr double kTinyArea = 1e-4;

// Panel limits: half-length l <= kMaxHalfLength, l |c| <= kMaxTrend and,
// for (2), l <= kMaxPoleRatio |M|.
constexpr double kMaxHalfLength = 2.0;
constexpr double kMaxTrend = 16.0;
constexpr double kMaxPoleRatio = 0.5;

// Tolerances as decimal levels L (relative tolerance 10^-L).
constexpr int kBaseLevel = 10;    // for cells of at least one sigma^2
constexpr int kLooseLevel = 4;    // loosest level a panel is given
constexpr int kStrictLevel = 16;  // double precision: nothing stricter is meaningful
constexpr double kSkipRelative = 1e-12;  // see "Several Gaussians" above

// ------------------------------------------------------------ Gauss–Legendre

constexpr int kMaxNodes = 24;
constexpr int kShortRule = 7;  // see queueNodes

struct GlNode {
    double x;   // node in (0, 1], or 0 for the centre of an odd rule
    double w;   // its weight
    double xx;  // x^2
};
struct GlNodeLong {
    long double x;
    long double w;
};
using RuleLong = std::array<GlNodeLong, (kMaxNodes + 1) / 2>;

// cos x for 0 <= x <= pi by its Taylor series, in long double (compile time).
constexpr long double cosSeries(long double x) {
    long double term = 1.0L;
    long double sum = 1.0L;
    for (int k = 1; k <= 30; ++k) {
        term *= -x * x / ((2 * k - 1) * (2 * k));
        sum += term;
    }
    return sum;
}

// The nonnegative nodes of the n-point Gauss–Legendre rule on [-1, 1] and
// their weights, largest node first: Newton's iteration on P_n (three-term
// recurrence) from x ≈ cos(pi (i + 3/4) / (n + 1/2)); w = 2 / ((1 - x^2) P_n'(x)^2).
constexpr RuleLong gaussLegendreLong(int n) {
    RuleLong rule{};
    for (int i = 0; i < (n + 1) / 2; ++i) {
        long double x = cosSeries(std::numbers::pi_v<long double> * (i + 0.75L) / (n + 0.5L));
        if (2 * i + 1 == n) {
            x = 0.0L;  // the centre node of an odd rule
        }
        long double derivative = 1.0L;
        for (int iteration = 0; iteration < 100; ++iteration) {
            long double p0 = 1.0L;
            long double p1 = x;
            for (int k = 2; k <= n; ++k) {
                const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            // P_n'(x) = n (x P_n - P_{n-1}) / (x^2 - 1).
            derivative = n == 1 ? 1.0L : n * (x * p1 - p0) / (x * x - 1.0L);
            const long double step = p1 / derivative;
            x -= step;
            if (!(step > 1e-21L || step < -1e-21L)) {
                break;
            }
        }
        rule[static_cast<std::size_t>(i)] = {x, 2.0L / ((1.0L - x * x) * derivative * derivative)};
    }
    return rule;
}

constexpr std::array<RuleLong, kMaxNodes + 1> makeAllRules() {
    std::array<RuleLong, kMaxNodes + 1> rules{};
    for (int n = 1; n <= kMaxNodes; ++n) {
        rules[static_cast<std::size_t>(n)] = gaussLegendreLong(n);
    }
    return rules;
}
constexpr std::array<RuleLong, kMaxNodes + 1> kRulesLong = makeAllRules();

// All rules in one array of doubles: rule n starts at kRuleStart[n] and has
// (n + 1)/2 entries.
constexpr std::array<std::size_t, kMaxNodes + 2> makeRuleStarts() {
    std::array<std::size_t, kMaxNodes + 2> start{};
    for (int n = 1; n <= kMaxNodes; ++n) {
        start[static_cast<std::size_t>(n + 1)] = start[static_cast<std::size_t>(n)] + static_cast<std::size_t>((n + 1) / 2);
    }
    return start;
}
constexpr std::array<std::size_t, kMaxNodes + 2> kRuleStart = makeRuleStarts();
// (Padded: queueNodes reads a few entries past a rule's end.)
constexpr std::size_t kNodeCount = kRuleStart[kMaxNodes + 1] + kShortRule;
constexpr std::array<GlNode, kNodeCount> makeNodes() {
    std::array<GlNode, kNodeCount> nodes{};
    for (int n = 1; n <= kMaxNodes; ++n) {
        for (int i = 0; i < (n + 1) / 2; ++i) {
            const GlNodeLong& g = kRulesLong[static_cast<std::size_t>(n)][static_cast<std::size_t>(i)];
            nodes[kRuleStart[static_cast<std::size_t>(n)] + static_cast<std::size_t>(i)] = {
                static_cast<double>(g.x), static_cast<double>(g.w), static_cast<double>(g.x * g.x)};
        }
    }
    return nodes;
}
constexpr std::array<GlNode, kNodeCount> kNodes = makeNodes();

// ------------------------------------------------------------ rule choice

// Binary exponent of v > 0 (floor(log2 v)), or very negative for v = 0.
int binaryExponent(double v) {
    const auto bits = std::bit_cast<std::uint64_t>(v);
    return static_cast<int>((bits >> 52) & 0x7ffu) - 1023;
}

// Smallest rule sizes by tolerance level and by the binary exponent of the
// squared panel parameters a^2, l^2 and (l/|M|)^2 (see the derivation): bin
// e holds [2^(e + kMinExponent), 2^(e + kMinExponent + 1)), smaller values
// share the first bin. kNoRule: no rule of at most kMaxNodes nodes (the
// panel limits avoid it).
constexpr int kNoRule = 99;
constexpr int kMinExponent = -40;
constexpr int kTrendBins = 50;  // a^2 < 2^10
constexpr int kCurveBins = 44;  // l^2 < 2^4
constexpr int kPoleBins = 40;   // (l/|M|)^2 < 1
struct RuleTables {
    std::array<std::array<std::uint8_t, kTrendBins>, kStrictLevel + 1> trend{};
    std::array<std::array<std::uint8_t, kCurveBins>, kStrictLevel + 1> curve{};
    std::array<std::array<std::uint8_t, kPoleBins>, kStrictLevel + 1> pole{};
};

// Relative error of the n-point rule for ∫_{-1}^{1} f, given the exact value.
template <class F>
long double ruleError(int n, const F& f, long double exact) {
    const RuleLong& rule = kRulesLong[static_cast<std::size_t>(n)];
    long double sum = 0.0L;
    for (int i = 0; i < (n + 1) / 2; ++i) {
        const GlNodeLong& g = rule[static_cast<std::size_t>(i)];
        sum += g.w * (2 * i + 1 == n ? f(0.0L) : f(-g.x) + f(g.x));
    }
    return std::abs(sum - exact) / exact;
}

// For each level, the smallest n whose error errors[n] is within 10^-level.
template <std::size_t Bins>
void fillColumn(std::array<std::array<std::uint8_t, Bins>, kStrictLevel + 1>& table, std::size_t bin,
                const std::array<long double, kMaxNodes + 1>& errors) {
    for (int level = 0; level <= kStrictLevel; ++level) {
        const long double tolerance = std::pow(10.0L, -level);
        int n = 1;
        while (n <= kMaxNodes && !(errors[static_cast<std::size_t>(n)] <= tolerance)) {
            ++n;
        }
        table[static_cast<std::size_t>(level)][bin] = static_cast<std::uint8_t>(n <= kMaxNodes ? n : kNoRule);
    }
}

RuleTables buildRuleTables() {
    RuleTables t;
    std::array<long double, kMaxNodes + 1> errors{};
    // Each bin is represented by its upper end (the errors grow with the parameter).
    auto upperEnd = [](std::size_t bin) { return std::sqrt(std::ldexp(1.0L, static_cast<int>(bin) + kMinExponent + 1)); };
    for (std::size_t bin = 0; bin < kTrendBins; ++bin) {
        // exp(a x): ∫ = 2 sinh(a) / a.
        const long double a = upperEnd(bin);
        for (int n = 1; n <= kMaxNodes; ++n) {
            errors[static_cast<std::size_t>(n)] =
                ruleError(n, [a](long double x) { return std::exp(a * x); }, 2.0L * std::sinh(a) / a);
        }
        fillColumn(t.trend, bin, errors);
    }
    for (std::size_t bin = 0; bin < kCurveBins; ++bin) {
        // exp(-l^2 x^2 / 2): ∫ = sqrt(2 pi) erf(l / sqrt 2) / l.
        const long double l = upperEnd(bin);
        const long double exact = std::sqrt(2.0L * std::numbers::pi_v<long double>) *
                                  std::erf(l * std::numbers::sqrt2_v<long double> / 2.0L) / l;
        for (int n = 1; n <= kMaxNodes; ++n) {
            errors[static_cast<std::size_t>(n)] =
                ruleError(n, [l](long double x) { return std::exp(-0.5L * l * l * x * x); }, exact);
        }
        fillColumn(t.curve, bin, errors);
    }
    for (std::size_t bin = 0; bin < kPoleBins; ++bin) {
        // 1/((x - x0)^2 + y0^2) with the pole at distance R = |M|/l from the
        // centre, worst of 17 directions: ∫ = atan2(2 y0, R^2 - 1) / y0.
        const long double r = 1.0L / upperEnd(bin);
        errors.fill(0.0L);
        for (int k = 0; k <= 16; ++k) {
            const long double angle = std::numbers::pi_v<long double> / 2.0L * k / 16.0L;
            const long double x0 = r * std::cos(angle);
            const long double y0 = std::max(r * std::sin(angle), 1e-30L);
            const long double exact = std::atan2(2.0L * y0, r * r - 1.0L) / y0;
            for (int n = 1; n <= kMaxNodes; ++n) {
                const long double e = ruleError(
                    n, [x0, y0](long double x) { return 1.0L / ((x - x0) * (x - x0) + y0 * y0); }, exact);
                errors[static_cast<std::size_t>(n)] = std::max(errors[static_cast<std::size_t>(n)], e);
            }
        }
        fillColumn(t.pole, bin, errors);
    }
    return t;
}

const RuleTables& ruleTables() {
    static const RuleTables tables = buildRuleTables();
    return tables;
}

// Bin of a squared parameter.
std::size_t binOf(double squared, int bins) {
    const int e = std::max(binaryExponent(squared), kMinExponent) - kMinExponent;
    return static_cast<std::size_t>(std::min(e, bins - 1));
}

// Bin of (l/|M|)^2 = l2/m2 without dividing: the binary exponent of a
// quotient is the difference of the exponents, less one when the dividend's
// mantissa is the smaller (normal positive l2, m2).
std::size_t poleBin(double l2, double m2) {
    constexpr std::uint64_t kMantissa = (std::uint64_t{1} << 52) - 1;
    const auto bl = std::bit_cast<std::uint64_t>(l2);
    const auto bm = std::bit_cast<std::uint64_t>(m2);
    const int e = binaryExponent(l2) - binaryExponent(m2) - ((bl & kMantissa) < (bm & kMantissa) ? 1 : 0);
    return static_cast<std::size_t>(std::clamp(e, kMinExponent, kMinExponent + kPoleBins - 1) - kMinExponent);
}

// ------------------------------------------------------------ exp

// exp(x) for -708 <= x <= 0, inline, within ~2 ulp: x = K ln2/256 + r with
// K = 256 k + j (0 <= j < 256) and |r| <= ln2/512, so that
// exp(x) = 2^k 2^{j/256} e^r; e^r - 1 = q by its Taylor polynomial to r^4
// (relative error below r^5/120 <= 4e-17), 2^{j/256} from a table, 2^k by
// inserting the exponent. Outside that range std::exp (subnormal results).
constexpr long double expSeries(long double x) {
    long double term = 1.0L;
    long double sum = 1.0L;
    for (int k = 1; k <= 40; ++k) {
        term *= x / k;
        sum += term;
    }
    return sum;
}
constexpr std::array<double, 256> makeExp2Table() {
    std::array<double, 256> table{};
    for (int j = 0; j < 256; ++j) {
        table[static_cast<std::size_t>(j)] = static_cast<double>(expSeries(std::numbers::ln2_v<long double> * j / 256.0L));
    }
    return table;
}
constexpr std::array<double, 256> kExp2Table = makeExp2Table();  // 2^{j/256}

constexpr double kExpScale = 256.0 / std::numbers::ln2;  // 256 / ln 2
// ln2/256 = kLn2Hi + kLn2Lo, kLn2Hi with 32 significant bits (K kLn2Hi is exact).
constexpr double kLn2Hi = 0x1.62e42feep-9;
constexpr double kLn2Lo = static_cast<double>((std::numbers::ln2_v<long double> - 0x1.62e42feep-1L) / 256.0L);
constexpr double kRoundShift = 0x1.8p52;  // x + 1.5 2^52 rounds x to an integer held in the low bits
// Taylor coefficients 1/3! and 1/4! (named constants: with -frounding-math an
// inline 1.0 / 6.0 would be divided at run time).
constexpr double kInv6 = 1.0 / 6.0;
constexpr double kInv24 = 1.0 / 24.0;

inline double expNegative(double x) {
    if (!(x >= -708.0)) {
        return std::exp(x);  // subnormal results (and NaN): rare
    }
    const double t = x * kExpScale + kRoundShift;
    const double kd = t - kRoundShift;  // K as a double
    const std::int64_t bigK = std::bit_cast<std::int64_t>(t) - std::bit_cast<std::int64_t>(kRoundShift);
    const double r = (x - kd * kLn2Hi) - kd * kLn2Lo;
    // q = e^r - 1 = r + r^2 (1/2 + r/6) + r^4/24, grouped for a short dependency chain.
    const double r2 = r * r;
    const double q = r + (r2 * (0.5 + r * kInv6) + (r2 * r2) * kInv24);
    // 2^k, k = floor(K/256) >= -1022 here, by inserting the exponent.
    const double scale = std::bit_cast<double>(((bigK >> 8) + 1023) << 52);
    const double table = kExp2Table[static_cast<std::size_t>(bigK & 255)];
    return (table + table * q) * scale;
}

// Two of them at once (GCC/Clang vector extensions: SSE2 on x86-64), both
// arguments in [-708, 0]. With the shift 1.5 2^52 + 2^19 the low bits of t
// hold K + 2^19 >= 0 (K >= -708 * 256/ln2 > -2^19), so that logical shifts
// give k + 2^11.
using Double2 = double __attribute__((vector_size(16)));
using Int2 = std::int64_t __attribute__((vector_size(16)));
using UInt2 = std::uint64_t __attribute__((vector_size(16)));
inline Double2 expNegative2(Double2 x) {
    constexpr double kBiasedShift = kRoundShift + 524288.0;
    const Double2 t = x * kExpScale + kBiasedShift;
    const Double2 kd = t - kBiasedShift;  // K
    const Int2 biased = std::bit_cast<Int2>(t) - std::bit_cast<std::int64_t>(kRoundShift);  // K + 2^19
    const Double2 r = (x - kd * kLn2Hi) - kd * kLn2Lo;
    const Double2 r2 = r * r;
    const Double2 q = r + (r2 * (0.5 + r * kInv6) + (r2 * r2) * kInv24);
    const UInt2 scaleBits = ((std::bit_cast<UInt2>(biased) >> 8) + (1023 - 2048)) << 52;
    const Double2 scale = std::bit_cast<Double2>(scaleBits);
    const Double2 table = {kExp2Table[static_cast<std::size_t>(biased[0] & 255)],
                           kExp2Table[static_cast<std::size_t>(biased[1] & 255)]};
    return (table + table * q) * scale;
}

// ------------------------------------------------------------ panels

enum class Kind { Far, Near };

// Nodes waiting to be evaluated, with their coefficients (the panel factors
// M x H and H of the derivation times the Gauss weight): the symmetric pairs
// M -/+ x H of the rules, which share their coefficients, and the centres of
// odd rules.
struct NodeBatch {
    static constexpr std::size_t kCapacity = 48;
    std::size_t pairs = 0;
    std::array<double, kCapacity> w1;  // |z|^2 at the pair's nodes
    std::array<double, kCapacity> w2;
    std::array<double, kCapacity> cm;  // coefficient of the mass integrand
    std::array<double, kCapacity> cx;  // of exp(-w/2) in 2 pi f_x
    std::array<double, kCapacity> cy;  // of exp(-w/2) in 2 pi f_y
    std::size_t singles = 0;
    std::array<double, kCapacity> w;   // the same for the centres
    std::array<double, kCapacity> sm;
    std::array<double, kCapacity> sx;
    std::array<double, kCapacity> sy;
};

// Sums over the panels of one cell, before the 1/(2 pi) factors, and the
// pending nodes.
struct CellSums {
    double near = 0.0;    // Σ (M x H) ∫ of (3)'s integrand: Σ 2 pi tri
    double far = 0.0;     // Σ (M x H) ∫ of (2)'s integrand: Σ 2 pi dT
    double angle = 0.0;   // Σ dphi of the far parts (triangle form), radians
    double fx = 0.0;      // Σ -H_y ∫ exp(-w/2): 2 pi f_x
    double fy = 0.0;      // Σ  H_x ∫ exp(-w/2): 2 pi f_y
    NodeBatch farNodes;   // pending nodes of (2) panels
    NodeBatch nearNodes;  // pending nodes of (3) panels
};

// The integrand of (3), g = (1 - e^{-w/2})/w, and e = e^{-w/2}, two at a
// time (nearIntegrand2 may return the sum g1 + g2 in g1 and 0 in g2). For w < kSeriesBelow, g = (1/2) Σ_k (-x)^k/(k+1)!, x = w/2 (terms to
// k = 12: error below 0.25^13/14! < 1e-18), and e = 1 - w g: full precision as
// w -> 0 (g -> 1/2), w = 0 included. Above, 1 - e loses at most 2 bits
// (e <= e^{-1/4}).
constexpr double kSeriesBelow = 0.5;
// 1/13!, 1/12!, ..., 1/1!.
constexpr std::array<double, 13> kInvFactorials = {
    1.0 / 6227020800.0, 1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0, 1.0 / 362880.0,
    1.0 / 40320.0,      1.0 / 5040.0,      1.0 / 720.0,      1.0 / 120.0,     1.0 / 24.0,
    1.0 / 6.0,          1.0 / 2.0,         1.0};
template <class T>
T nearSeries(T x) {
    // (1 - e^{-x})/x = 1 - x/2! + x^2/3! - ... + x^12/13!, by Horner.
    T sum = x * kInvFactorials[0];
    for (std::size_t k = 1; k < kInvFactorials.size(); ++k) {
        sum = kInvFactorials[k] - x * sum;
    }
    return sum;
}
inline double nearIntegrand(double w, double& e) {
    if (w < kSeriesBelow) {
        const double g = 0.5 * nearSeries(0.5 * w);
        e = 1.0 - w * g;
        return g;
    }
    e = expNegative(-0.5 * w);
    return (1.0 - e) / w;
}
inline void nearIntegrand2(double w1, double w2, double& g1, double& g2, double& e1, double& e2) {
    if (w1 >= kSeriesBelow && w2 >= kSeriesBelow) {
        const Double2 e = expNegative2(Double2{-0.5 * w1, -0.5 * w2});
        e1 = e[0];
        e2 = e[1];
        // g1 + g2 with one division (g1 itself is not needed).
        g1 = ((1.0 - e1) * w2 + (1.0 - e2) * w1) / (w1 * w2);
        g2 = 0.0;
    } else if (w1 < kSeriesBelow && w2 < kSeriesBelow) {
        const Double2 w = {w1, w2};
        const Double2 g = 0.5 * nearSeries(0.5 * w);
        const Double2 e = 1.0 - w * g;
        g1 = g[0];
        g2 = g[1];
        e1 = e[0];
        e2 = e[1];
    } else {
        g1 = nearIntegrand(w1, e1);
        g2 = nearIntegrand(w2, e2);
    }
}

// Evaluates the pending nodes of one kind and adds them to the sums.
void flush(Kind kind, CellSums& sums) {
    NodeBatch& b = kind == Kind::Far ? sums.farNodes : sums.nearNodes;
    double mass = 0.0;
    double fx = 0.0;
    double fy = 0.0;
    if (kind == Kind::Far) {
        for (std::size_t k = 0; k < b.pairs; ++k) {
            const double w1 = b.w1[k];
            const double w2 = b.w2[k];
            double e1 = 0.0;
            double e2 = 0.0;
            if (w1 <= 1416.0 && w2 <= 1416.0) {  // -w/2 >= -708 for expNegative2
                const Double2 e = expNegative2(Double2{-0.5 * w1, -0.5 * w2});
                e1 = e[0];
                e2 = e[1];
            } else {
                e1 = expNegative(-0.5 * w1);
                e2 = expNegative(-0.5 * w2);
            }
            // e1/w1 + e2/w2 with one division.
            mass += b.cm[k] * ((e1 * w2 + e2 * w1) / (w1 * w2));
            fx += b.cx[k] * (e1 + e2);
            fy += b.cy[k] * (e1 + e2);
        }
        for (std::size_t k = 0; k < b.singles; ++k) {
            const double w = b.w[k];
            const double e = expNegative(-0.5 * w);
            mass += b.sm[k] * (e / w);
            fx += b.sx[k] * e;
            fy += b.sy[k] * e;
        }
        sums.far += mass;
    } else {
        for (std::size_t k = 0; k < b.pairs; ++k) {
            double e1 = 0.0;
            double e2 = 0.0;
            double g1 = 0.0;
            double g2 = 0.0;
            nearIntegrand2(b.w1[k], b.w2[k], g1, g2, e1, e2);
            mass += b.cm[k] * (g1 + g2);
            fx += b.cx[k] * (e1 + e2);
            fy += b.cy[k] * (e1 + e2);
        }
        for (std::size_t k = 0; k < b.singles; ++k) {
            double e = 0.0;
            const double g = nearIntegrand(b.w[k], e);
            mass += b.sm[k] * g;
            fx += b.sx[k] * e;
            fy += b.sy[k] * e;
        }
        sums.near += mass;
    }
    sums.fx += fx;
    sums.fy += fy;
    b.pairs = 0;
    b.singles = 0;
}

// Queues the n nodes of the panel z = M + x H, x in [-1, 1] (always inlined:
// it is the inner step of the edge loop).
[[gnu::always_inline]] inline void queueNodes(Kind kind, int n, double mx, double my, double hx, double hy,
                                              CellSums& sums) {
    SP_ASSERT(n <= kMaxNodes, "integrals: panel outside the rule tables");
    NodeBatch& b = kind == Kind::Far ? sums.farNodes : sums.nearNodes;
    if (b.pairs + kMaxNodes / 2 > NodeBatch::kCapacity || b.singles == NodeBatch::kCapacity) {
        flush(kind, sums);
    }
    // hs du = (M x H) dx;  d du = H dx.
    const double cross = mx * hy - my * hx;
    // |M -/+ x H|^2 = (|M|^2 + x^2 |H|^2) -/+ 2 x M.H. (Its rounding error,
    // ~1e-16 |M|^2, stays ~1e-16 relative on far panels, where
    // |z| >= |M| - l >= |M|/2, and is harmless on near ones, where the
    // integrands are flat in w as w -> 0.)
    const double m2 = mx * mx + my * my;
    const double l2 = hx * hx + hy * hy;
    const double twoA = 2.0 * (mx * hx + my * hy);
    const GlNode* rule = &kNodes[kRuleStart[static_cast<std::size_t>(n)]];
    // Rules of up to kShortRule nodes are written with a fixed number of
    // pairs and always a centre, the unused ones beyond the counts being
    // overwritten later: no branch on n, which varies from panel to panel.
    const int pairs = n <= kShortRule ? kShortRule / 2 : n / 2;
    for (int i = 0; i < pairs; ++i) {
        const GlNode& g = rule[i];
        const std::size_t k = b.pairs + static_cast<std::size_t>(i);
        const double even = m2 + g.xx * l2;
        const double odd = g.x * twoA;
        b.w1[k] = even - odd;
        b.w2[k] = even + odd;
        b.cm[k] = g.w * cross;
        b.cx[k] = -g.w * hy;
        b.cy[k] = g.w * hx;
    }
    const double centre = rule[n / 2].w;
    b.w[b.singles] = m2;
    b.sm[b.singles] = centre * cross;
    b.sx[b.singles] = -centre * hy;
    b.sy[b.singles] = centre * hx;
    b.pairs += static_cast<std::size_t>(n / 2);
    b.singles += static_cast<std::size_t>(n % 2);
}

// Tolerance levels of one cell.
struct Levels {
    int cell;     // level of the cell, for (3)
    double wRef;  // reference for the relaxation: r0^2, or an upper bound of it
};

// Level of a panel whose smallest w is wMin: relaxed by the decades its
// largest exp(-w/2) lies below the cell's, e^{-(wMin - r0^2)/2}.
int relaxedLevel(const Levels& levels, double wMin) {
    const double decades = std::clamp(0.5 * kLog10E * (wMin - levels.wRef), 0.0, 16.0);
    return std::max(levels.cell - static_cast<int>(decades), kLooseLevel);
}

// Rule sizes for a panel z = M + x H at the given levels (see the derivation):
// a = M.H (l |c|), l2 = |H|^2, m2 = |M|^2.
int farRule(const RuleTables& t, std::size_t level, double a, double l2, double m2) {
    return std::max({t.trend[level][binOf(a * a, kTrendBins)], t.curve[level][binOf(l2, kCurveBins)],
                     t.pole[level][poleBin(l2, m2)]});
}
int nearRule(const RuleTables& t, std::size_t momentLevel, std::size_t cellLevel, double a, double l2) {
    const std::size_t curve = binOf(l2, kCurveBins);
    return std::max({t.trend[momentLevel][binOf(a * a, kTrendBins)], t.curve[momentLevel][curve],
                     t.curve[cellLevel][curve]});
}

// Queues the panel z = M + x H (wMin: smallest |z|^2 on it).
void addPanel(Kind kind, double mx, double my, double hx, double hy, double wMin, const Levels& levels,
              CellSums& sums) {
    const RuleTables& t = ruleTables();
    const auto relaxed = static_cast<std::size_t>(relaxedLevel(levels, wMin));
    const double a = mx * hx + my * hy;
    const double l2 = hx * hx + hy * hy;
    // (2) decays like the moment and shares its relaxation; (3) does not decay.
    const int n = kind == Kind::Far ? farRule(t, relaxed, a, l2, mx * mx + my * my)
                                    : nearRule(t, relaxed, static_cast<std::size_t>(levels.cell), a, l2);
    queueNodes(kind, n, mx, my, hx, hy, sums);
}

// An edge's line: z = hs n + u d, n = (d_y, -d_x).
struct EdgeLine {
    double hs;
    double dx;
    double dy;
    double zx(double u) const { return hs * dy + u * dx; }
    double zy(double u) const { return -hs * dx + u * dy; }
};

// Adds the part u in [p, q] of the line by panels of the given kind. Far
// parts must not contain the foot u = 0 in their interior; they are marched
// outwards from the end nearer the foot, and cut where w >= cut2.
void addPart(Kind kind, const EdgeLine& line, double p, double q, double cut2, const Levels& levels,
             CellSums& sums) {
    const double h2 = line.hs * line.hs;
    auto panel = [&](double a, double b, double wMin) {
        const double c = 0.5 * (a + b);
        const double half = 0.5 * (b - a);
        addPanel(kind, line.zx(c), line.zy(c), half * line.dx, half * line.dy, wMin, levels, sums);
    };
    if (kind == Kind::Near) {
        // Equal panels of half-length <= kMaxHalfLength (|u| <= kNearRadius
        // keeps l |c| <= kMaxTrend).
        const double length = q - p;
        const int panels = static_cast<int>(std::ceil(length / (2.0 * kMaxHalfLength)));
        const double step = length / panels;
        for (int i = 0; i < panels; ++i) {
            const double a = p + step * i;
            const double b = i + 1 == panels ? q : a + step;
            const double uMin = (a < 0.0 && b > 0.0) ? 0.0 : std::min(std::abs(a), std::abs(b));
            panel(a, b, h2 + uMin * uMin);
        }
        return;
    }
    // Far: marching up from p >= 0, or down from q <= 0.
    const bool up = p >= 0.0;
    double t0 = up ? p : -q;  // distance from the foot, growing
    const double tEnd = std::min(up ? q : -p, std::sqrt(std::max(cut2 - h2, 0.0)));
    while (t0 < tEnd) {
        // Half-length l <= kMaxHalfLength, l <= kMaxPoleRatio |M| (|M| >=
        // sqrt(h2 + t0^2)) and l (t0 + l) <= kMaxTrend.
        const double rho = std::sqrt(h2 + t0 * t0);
        const double lTrend = 0.5 * (std::sqrt(t0 * t0 + 4.0 * kMaxTrend) - t0);
        const double l = std::min({0.5 * (tEnd - t0), kMaxHalfLength, kMaxPoleRatio * rho, lTrend});
        const double t1 = std::min(t0 + 2.0 * l, tEnd);
        if (!(t1 > t0)) {
            break;  // (cannot happen: rho >= kWindingRadius on far parts)
        }
        if (up) {
            panel(t0, t1, h2 + t0 * t0);
        } else {
            panel(-t1, -t0, h2 + t0 * t0);
        }
        t0 = t1;
    }
}

// ------------------------------------------------------------ cells

// What the edges of one cell share.
struct CellContext {
    Levels levels;
    bool winding;  // the winding form (4), else the triangle form
    double cut2;   // far tails are cut where w >= cut2
};

// Adds the edge A -> A + E (standardised) by the general path: frame,
// parts, marching panels.
void addEdgeByParts(double ax, double ay, double ex, double ey, const CellContext& cell, CellSums& sums) {
    const double len = std::sqrt(ex * ex + ey * ey);
    const EdgeLine line{(ax * ey - ay * ex) / len, ex / len, ey / len};
    // uA = A.d, uB = uA + |E|.
    const double uA = (ax * ex + ay * ey) / len;
    const double uB = uA + len;
    const double h2 = line.hs * line.hs;
    // Near range |u| < uN (triangle form only), far parts outside it.
    double uN = 0.0;
    if (!cell.winding && h2 < kNearRadius2) {
        uN = std::sqrt(kNearRadius2 - h2);
        const double p = std::max(uA, -uN);
        const double q = std::min(uB, uN);
        if (q > p) {
            addPart(Kind::Near, line, p, q, cell.cut2, cell.levels, sums);
        }
    }
    auto farPart = [&](double p, double q) {
        if (!cell.winding) {
            // dphi = atan(q/hs) - atan(p/hs), in the form that keeps its sign and precision.
            sums.angle += std::atan2(line.hs * (q - p), h2 + p * q);
        }
        addPart(Kind::Far, line, p, q, cell.cut2, cell.levels, sums);
    };
    // (With uN = 0 these split the edge at the foot.)
    if (uA < -uN) {
        farPart(uA, std::min(uB, -uN));
    }
    if (uB > uN) {
        farPart(std::max(uA, uN), uB);
    }
}

// Smallest |A + t E|^2 over t in [0, 1]: t = clamp(-A.E / |E|^2, 0, 1).
double edgeMinSquared(double ax, double ay, double ex, double ey) {
    const double t = std::clamp(-(ax * ex + ay * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    const double fx = ax + t * ex;
    const double fy = ay + t * ey;
    return fx * fx + fy * fy;
}

// Adds all edges of a cell, standardised on the fly, in one pass. kRelax:
// whether panels are given relaxed levels (which needs each edge's smallest w).
template <bool kRelax>
void addEdges(const Polygon& cell, double mx, double my, double invSx, double invSy, const CellContext& context,
              CellSums& sums) {
    const RuleTables& t = ruleTables();
    const Levels& levels = context.levels;
    const auto cellLevel = static_cast<std::size_t>(levels.cell);
    const std::size_t n = cell.size();
    double ax = (cell[n - 1].x() - mx) * invSx;
    double ay = (cell[n - 1].y() - my) * invSy;
    for (std::size_t i = 0; i < n; ++i) {
        const double bx = (cell[i].x() - mx) * invSx;
        const double by = (cell[i].y() - my) * invSy;
        const double ex = bx - ax;
        const double ey = by - ay;
        // The edge as one panel: M = A + E/2, H = E/2.
        const double hx = 0.5 * ex;
        const double hy = 0.5 * ey;
        const double pmx = ax + hx;
        const double pmy = ay + hy;
        const double l2 = hx * hx + hy * hy;  // l^2
        const double a = pmx * hx + pmy * hy;  // M.H = l c
        const double wA = ax * ax + ay * ay;
        const double wB = bx * bx + by * by;
        const double qx = ax;
        const double qy = ay;
        ax = bx;
        ay = by;
        if (!(l2 > 0.0)) {
            continue;  // repeated vertex
        }
        const double wMin = kRelax ? edgeMinSquared(qx, qy, ex, ey) : 0.0;
        const bool fits = l2 <= kMaxHalfLength * kMaxHalfLength && std::abs(a) <= kMaxTrend;
        if (context.winding) {
            if (kRelax && !(wMin < context.cut2)) {
                continue;  // below e^{-37} of the largest integrand on the boundary
            }
            const double m2 = pmx * pmx + pmy * pmy;
            if (fits && l2 <= kMaxPoleRatio * kMaxPoleRatio * m2) {
                const std::size_t lv = kRelax ? static_cast<std::size_t>(relaxedLevel(levels, wMin)) : cellLevel;
                queueNodes(Kind::Far, farRule(t, lv, a, l2, m2), pmx, pmy, hx, hy, sums);
                continue;
            }
        } else if (fits && std::max(wA, wB) < kNearRadius2) {
            const std::size_t lv = kRelax ? static_cast<std::size_t>(relaxedLevel(levels, wMin)) : cellLevel;
            queueNodes(Kind::Near, nearRule(t, lv, cellLevel, a, l2), pmx, pmy, hx, hy, sums);
            continue;
        }
        addEdgeByParts(qx, qy, ex, ey, context, sums);
    }
}

// Tiny cells (standardised area below kTinyArea): the fan of triangles
// (z0, z_i, z_{i+1}) from the first vertex, each by a collapsed product
// Gauss rule, in coordinates q = z - z0 taken from the metric differences
// (no cancellation). N > 0, so the triangles add without cancelling and the
// centroid z0 + Q/m, Q = ∫ q N, keeps its accuracy relative to the cell
// however small it is; the edge sums would lose ~1e-16/(area in sigma^2).
// Triangle (0, A, B) in q: q = s (A + t (B - A)), dq = (A x B) s ds dt,
// s, t in [0, 1]; k-point rules in both, k from the tables for the trend
// |z0| d/2 and curvature d/2 of N across the cell (d its diameter bound),
// one more for the Jacobian s, at the strict level. Returns a NaN mass when
// that would take more than kMaxTinyRule nodes per direction.
constexpr int kMaxTinyRule = 12;
CellMoments integrateTiny(const Polygon& cell, double extent, const Gaussian& g) {
    const RuleTables& t = ruleTables();
    const double sx = g.sigma.x();
    const double sy = g.sigma.y();
    const Vec2& v0 = cell.front();
    const double z0x = (v0.x() - g.mean.x()) / sx;
    const double z0y = (v0.y() - g.mean.y()) / sy;
    const double d = 2.0 * std::numbers::sqrt2 * extent;  // >= the diameter
    const double trend = 0.5 * (std::sqrt(z0x * z0x + z0y * z0y) + d) * d;
    const double half = 0.5 * d;
    const auto level = static_cast<std::size_t>(kStrictLevel);
    const int k =
        std::max(t.trend[level][binOf(trend * trend, kTrendBins)], t.curve[level][binOf(half * half, kCurveBins)]) + 1;
    if (k > kMaxTinyRule) {
        // A long sliver: too many nodes; its edge sums do not cancel much.
        return {std::numeric_limits<double>::quiet_NaN(), Vec2::Zero()};
    }
    const GlNode* rule = &kNodes[kRuleStart[static_cast<std::size_t>(k)]];
    // The k nodes on [0, 1]: (1 ± x)/2 with weights w/2.
    std::array<double, kMaxNodes> node;
    std::array<double, kMaxNodes> weight;
    for (int i = 0; i < k / 2; ++i) {
        const GlNode& r = rule[i];
        node[static_cast<std::size_t>(2 * i)] = 0.5 * (1.0 - r.x);
        node[static_cast<std::size_t>(2 * i + 1)] = 0.5 * (1.0 + r.x);
        weight[static_cast<std::size_t>(2 * i)] = 0.5 * r.w;
        weight[static_cast<std::size_t>(2 * i + 1)] = 0.5 * r.w;
    }
    if (k % 2 == 1) {
        node[static_cast<std::size_t>(k - 1)] = 0.5;
        weight[static_cast<std::size_t>(k - 1)] = 0.5 * rule[k / 2].w;
    }
    double m = 0.0;   // Σ ∫ exp(-w/2)
    double qx = 0.0;  // Σ ∫ q exp(-w/2)
    double qy = 0.0;
    for (std::size_t i = 1; i + 1 < cell.size(); ++i) {
        const double ax = (cell[i].x() - v0.x()) / sx;
        const double ay = (cell[i].y() - v0.y()) / sy;
        const double bx = (cell[i + 1].x() - v0.x()) / sx;
        const double by = (cell[i + 1].y() - v0.y()) / sy;
        const double jacobian = ax * by - ay * bx;  // A x B
        double tm = 0.0;
        double tx = 0.0;
        double ty = 0.0;
        for (std::size_t is = 0; is < static_cast<std::size_t>(k); ++is) {
            const double s = node[is];
            for (std::size_t it = 0; it < static_cast<std::size_t>(k); ++it) {
                const double px = s * (ax + node[it] * (bx - ax));
                const double py = s * (ay + node[it] * (by - ay));
                const double zx = z0x + px;
                const double zy = z0y + py;
                // The weight includes the Jacobian's s.
                const double e = weight[is] * s * weight[it] * std::exp(-0.5 * (zx * zx + zy * zy));
                tm += e;
                tx += px * e;
                ty += py * e;
            }
        }
        m += jacobian * tm;
        qx += jacobian * tx;
        qy += jacobian * ty;
    }
    // m and Q times 1/(2 pi); mass K m, first moment K (m v0 + s ∘ Q).
    m = std::min(kInvTwoPi * m, 1.0);
    if (!(m > 0.0)) {
        return {};
    }
    CellMoments out;
    out.mass = g.weight * m;
    out.firstMoment = Vec2(g.weight * (m * v0.x() + sx * kInvTwoPi * qx), g.weight * (m * v0.y() + sy * kInvTwoPi * qy));
    return out;
}

struct Box {
    Vec2 lo;
    Vec2 hi;
};

// What the Gaussians integrated over one polygon share (metres).
struct Shape {
    Box box;
    double twiceArea = 0.0;  // about the first vertex
    double extentX = 0.0;    // largest |x - x0| over the vertices
    double extentY = 0.0;
};

Shape shapeOf(const Polygon& poly) {
    Shape s;
    const Vec2& v0 = poly.front();
    s.box = {v0, v0};
    for (std::size_t i = 1; i < poly.size(); ++i) {
        const Vec2& v = poly[i];
        s.box.lo = s.box.lo.cwiseMin(v);
        s.box.hi = s.box.hi.cwiseMax(v);
        const double qx = v.x() - v0.x();
        const double qy = v.y() - v0.y();
        s.extentX = std::max(s.extentX, std::abs(qx));
        s.extentY = std::max(s.extentY, std::abs(qy));
        if (i + 1 < poly.size()) {
            s.twiceArea += qx * (poly[i + 1].y() - v0.y()) - qy * (poly[i + 1].x() - v0.x());
        }
    }
    return s;
}

// Squared standardised distance from the Gaussian's mean to the box.
double boxDistanceSquared(const Box& box, const Gaussian& g) {
    const double cx = std::max({box.lo.x() - g.mean.x(), g.mean.x() - box.hi.x(), 0.0}) / g.sigma.x();
    const double cy = std::max({box.lo.y() - g.mean.y(), g.mean.y() - box.hi.y(), 0.0}) / g.sigma.y();
    return cx * cx + cy * cy;
}

// Squared standardised distance from the Gaussian's mean to the box's farthest corner.
double boxFarthestSquared(const Box& box, const Gaussian& g) {
    const double cx = std::max(box.hi.x() - g.mean.x(), g.mean.x() - box.lo.x()) / g.sigma.x();
    const double cy = std::max(box.hi.y() - g.mean.y(), g.mean.y() - box.lo.y()) / g.sigma.y();
    return cx * cx + cy * cy;
}

// Moments of one Gaussian over a convex ccw polygon with >= 3 vertices, its
// shape and the squared standardised distance boxD2 from the mean to its box.
CellMoments integrateOne(const Polygon& cell, const Shape& shape, double boxD2, const Gaussian& g) {
    if (!(g.weight != 0.0) || boxD2 > kCullDistance * kCullDistance) {
        return {};
    }
    const double sx = g.sigma.x();
    const double sy = g.sigma.y();
    SP_ASSERT(sx > 0.0 && sy > 0.0, "Gaussian sigma must be positive");
    const double mx = g.mean.x();
    const double my = g.mean.y();
    const double invSx = 1.0 / sx;
    const double invSy = 1.0 / sy;
    // Standardised area and extent. Degenerate (zero area up to round-off,
    // fewer than 3 distinct vertices) or clockwise: nothing.
    const double area = 0.5 * shape.twiceArea * invSx * invSy;
    const double extent = std::max(shape.extentX * invSx, shape.extentY * invSy);
    if (!(2.0 * area > 1e-13 * extent * extent)) {
        return {};
    }
    if (area < kTinyArea) {
        const CellMoments tiny = integrateTiny(cell, extent, g);
        if (!std::isnan(tiny.mass)) {
            return tiny;
        }
    }
    // Cell level: kBaseLevel + log10(1/min(1, area)), rounded up;
    // area >= 2^e with e = binaryExponent(area), so log10(1/area) <= -e log10(2).
    const int areaLevel = area < 1.0 ? static_cast<int>(std::ceil(-binaryExponent(area) * 0.30103)) : 0;
    const int level = std::min(kBaseLevel + areaLevel, kStrictLevel);
    // The winding form when the box is at least kWindingRadius from the mean
    // (origin outside: wind = 0). Otherwise r0 and the winding number come
    // from a first pass over the edges, and the triangle form is used for
    // r0 < kWindingRadius. Panels are relaxed relative to wRef: r0^2 when
    // known, else the smallest |z|^2 over the vertices (>= r0^2, so that the
    // relaxation and the cut err on the safe side); a cell spanning less than
    // a decade of exp(-w/2) (known from its box) is not relaxed nor cut.
    const bool relax = 0.5 * kLog10E * (boxFarthestSquared(shape.box, g) - boxD2) >= 1.0;
    bool winding = true;
    double wind = 0.0;
    double wRef = std::numeric_limits<double>::infinity();
    if (boxD2 < kWindingRadius2) {
        bool allInside = true;  // origin strictly inside every edge's line
        const std::size_t n = cell.size();
        double ax = (cell[n - 1].x() - mx) * invSx;
        double ay = (cell[n - 1].y() - my) * invSy;
        for (std::size_t i = 0; i < n; ++i) {
            const double bx = (cell[i].x() - mx) * invSx;
            const double by = (cell[i].y() - my) * invSy;
            const double ex = bx - ax;
            const double ey = by - ay;
            if (ex != 0.0 || ey != 0.0) {
                // A x E > 0: the origin on the inner side of the edge's line.
                allInside = allInside && ax * ey - ay * ex > 0.0;
                wRef = std::min(wRef, edgeMinSquared(ax, ay, ex, ey));
            }
            ax = bx;
            ay = by;
        }
        winding = wRef >= kWindingRadius2;
        wind = allInside ? 1.0 : 0.0;
    } else if (relax) {
        for (const Vec2& v : cell) {
            const double zx = (v.x() - mx) * invSx;
            const double zy = (v.y() - my) * invSy;
            wRef = std::min(wRef, zx * zx + zy * zy);
        }
    }
    const CellContext context{{level, relax ? wRef : std::numeric_limits<double>::infinity()}, winding,
                              std::min(wRef + 2.0 * kTailExponent, kUnderflowR2)};
    CellSums sums;
    if (relax) {
        addEdges<true>(cell, mx, my, invSx, invSy, context, sums);
    } else {
        addEdges<false>(cell, mx, my, invSx, invSy, context, sums);
    }
    flush(Kind::Far, sums);
    flush(Kind::Near, sums);

    // (4), or the sum of triangles: near parts by (3), far parts dphi/(2 pi) - dT.
    const double m = std::clamp(
        winding ? wind - kInvTwoPi * sums.far : kInvTwoPi * (sums.near + sums.angle - sums.far), 0.0, 1.0);
    if (!(m > 0.0)) {
        return {};
    }
    const double fx = kInvTwoPi * sums.fx;
    const double fy = kInvTwoPi * sums.fy;
    // M = K m;  ∫ q phi dq = K (mu m + s ∘ f).
    CellMoments out;
    out.mass = g.weight * m;
    out.firstMoment = Vec2(g.weight * (mx * m + sx * fx), g.weight * (my * m + sy * fy));
    return out;
}

// Owen's T for h > 0, 0 < a <= 1: T(h, a) = dT of (2) for the edge hs = h,
// u in [0, a h] (x = u/h in the definition of T), at the strictest level.
double owensTSmallA(double h, double a) {
    const double h2 = h * h;
    if (!(h2 < kUnderflowR2)) {
        return 0.0;  // T(h, a) <= exp(-h^2/2)/4 underflows
    }
    const Levels levels{kStrictLevel, h2};
    const EdgeLine line{h, 1.0, 0.0};
    CellSums sums;
    if (h >= kWindingRadius) {
        // The integrand of (2) is largest at u = 0: cut relative to h^2.
        addPart(Kind::Far, line, 0.0, a * h, std::min(h2 + 2.0 * kTailExponent, kUnderflowR2), levels, sums);
        flush(Kind::Far, sums);
        return kInvTwoPi * sums.far;
    }
    // Near the origin: T = dphi/(2 pi) - tri with tri by (3), dphi = atan(a);
    // |z| <= h sqrt(1 + a^2) < kNearRadius, and T >= e^{-h^2} atan(a)/(2 pi).
    addPart(Kind::Near, line, 0.0, a * h, 0.0, levels, sums);
    flush(Kind::Near, sums);
    return kInvTwoPi * (std::atan(a) - sums.near);
}

// Upper tail Q(x) = 1 - Phi(x) = erfc(x/sqrt 2)/2.
double upperTail(double x) { return 0.5 * std::erfc(x * kInvSqrt2); }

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
    const Shape shape = shapeOf(cell);
    return integrateOne(cell, shape, boxDistanceSquared(shape.box, g), g);
}

CellMoments integrate(const Polygon& cell, const PigmentDensity& density) {
    CellMoments total;
    const std::size_t count = density.terms.size();
    if (cell.size() < 3 || count == 0) {
        return total;
    }
    const Shape shape = shapeOf(cell);
    // More than kSorted Gaussians (rare) are taken in order without skipping.
    constexpr std::size_t kSorted = 16;
    if (count == 1 || count > kSorted) {
        for (const Gaussian& g : density.terms) {
            total += integrateOne(cell, shape, boxDistanceSquared(shape.box, g), g);
        }
        return total;
    }
    // Bounds B (see the derivation), sorted decreasing by insertion.
    std::array<double, kSorted> bound;
    std::array<double, kSorted> boxD2;
    std::array<std::size_t, kSorted> order;
    for (std::size_t i = 0; i < count; ++i) {
        const Gaussian& g = density.terms[i];
        boxD2[i] = boxDistanceSquared(shape.box, g);
        // B = K exp(-d^2/2) min(1, a/(2 pi)), a = area / (sx sy).
        const double a = 0.5 * std::abs(shape.twiceArea) / (g.sigma.x() * g.sigma.y());
        bound[i] = std::abs(g.weight) * expNegative(-0.5 * boxD2[i]) * std::min(1.0, kInvTwoPi * a);
        std::size_t k = i;
        for (; k > 0 && bound[order[k - 1]] < bound[i]; --k) {
            order[k] = order[k - 1];
        }
        order[k] = i;
    }
    // rest[k] = Σ of the bounds from the k-th in order on (summed from the smallest).
    std::array<double, kSorted + 1> rest;
    rest[count] = 0.0;
    for (std::size_t k = count; k-- > 0;) {
        rest[k] = rest[k + 1] + bound[order[k]];
    }
    for (std::size_t k = 0; k < count; ++k) {
        if (rest[k] < kSkipRelative * total.mass) {
            break;  // the remaining Gaussians cannot change the sum at this level
        }
        const std::size_t i = order[k];
        total += integrateOne(cell, shape, boxD2[i], density.terms[i]);
    }
    return total;
}

}  // namespace swarmpaint::coverage
