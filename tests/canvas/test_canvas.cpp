// Tests of the time-based paint model (see canvas.hpp): a pixel gets
// dose * f with f the share of the step the brush spent over it.
#include "swarmpaint/canvas/canvas.hpp"

#include "swarmpaint/core/error.hpp"
#include "testing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace swarmpaint::canvas {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr Cmy kCyan{1.0, 0.0, 0.0};
constexpr Cmy kMagenta{0.0, 1.0, 0.0};
constexpr Cmy kYellow{0.0, 0.0, 1.0};

// An n x n pixel canvas over the unit square: 1 m = n px.
Canvas square(int n, Mode mode = Mode::Paint) {
    CanvasSpec spec;
    spec.widthPx = n;
    spec.heightPx = n;
    spec.area = Rect{Vec2(0.0, 0.0), Vec2(1.0, 1.0)};
    spec.mode = mode;
    return Canvas(spec);
}

// Metres from continuous pixel coordinates (y down): the inverse of toPixels().
Vec2 at(const Canvas& c, double px, double py) {
    const double n = c.pixelsPerMetre();
    return {c.spec().area.min.x() + px / n, c.spec().area.max.y() - py / n};
}

// A stroke given in pixel coordinates with the width in pixels.
void strokePx(Canvas& c, const Vec2& a, const Vec2& b, const Cmy& colour, double widthPx, double dose, int brush = 0) {
    c.stroke(brush, at(c, a.x(), a.y()), at(c, b.x(), b.y()), colour, widthPx / c.pixelsPerMetre(), dose);
}

// Draws a -> b (pixels) in `steps` equal steps of `dose` each, brush k for step k.
void strokeInSteps(Canvas& c, const Vec2& a, const Vec2& b, int steps, const Cmy& colour, double widthPx, double dose) {
    for (int i = 0; i < steps; ++i) {
        const Vec2 p = a + (b - a) * (static_cast<double>(i) / steps);
        const Vec2 q = a + (b - a) * (static_cast<double>(i + 1) / steps);
        strokePx(c, p, q, colour, widthPx, dose, i);
    }
}

// Optical density of a paint-mode pixel, recovered from the reflectance exp(-D).
std::array<double, 3> density(const Canvas& c, int x, int y) {
    const auto v = c.linearRgb(x, y);
    return {-std::log(double{v[0]}), -std::log(double{v[1]}), -std::log(double{v[2]})};
}

// Exposure of a light-mode pixel, recovered from the tone map 1 - exp(-E).
std::array<double, 3> exposure(const Canvas& c, int x, int y) {
    const auto v = c.linearRgb(x, y);
    return {-std::log1p(-double{v[0]}), -std::log1p(-double{v[1]}), -std::log1p(-double{v[2]})};
}

// All of density() (paint) or exposure() (light), row by row.
std::vector<double> amounts(const Canvas& c) {
    std::vector<double> out;
    for (int y = 0; y < c.spec().heightPx; ++y) {
        for (int x = 0; x < c.spec().widthPx; ++x) {
            const auto v = c.spec().mode == Mode::Paint ? density(c, x, y) : exposure(c, x, y);
            out.insert(out.end(), v.begin(), v.end());
        }
    }
    return out;
}

std::vector<float> snapshot(const Canvas& c) {
    std::vector<float> out;
    for (int y = 0; y < c.spec().heightPx; ++y) {
        for (int x = 0; x < c.spec().widthPx; ++x) {
            const auto v = c.linearRgb(x, y);
            out.insert(out.end(), v.begin(), v.end());
        }
    }
    return out;
}

template <typename T>
double maxDifference(const std::vector<T>& a, const std::vector<T>& b) {
    EXPECT_EQ(a.size(), b.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        worst = std::max(worst, std::abs(static_cast<double>(a[i]) - static_cast<double>(b[i])));
    }
    return worst;
}

// The contract's f for the pixel centred at q and the segment a -> b
// (pixels), written out independently of the implementation.
double expectedF(const Vec2& q, const Vec2& a, const Vec2& b, double r) {
    const double scale = r < 0.75 ? r / 0.75 : 1.0;
    r = std::max(r, 0.75);
    const double len = (b - a).norm();
    if (len < 1e-3) return scale * std::clamp(r - (q - b).norm() + 0.5, 0.0, 1.0);
    const Vec2 u = (b - a) / len;
    const double t = (q - a).dot(u);
    const double d2 = (q - a).squaredNorm() - t * t;
    if (d2 >= r * r) return 0.0;
    const double h = std::sqrt(r * r - d2);
    return scale * (std::clamp(t + h, 0.0, len) - std::clamp(t - h, 0.0, len)) / len;
}

Vec2 centre(int x, int y) { return {x + 0.5, y + 0.5}; }

// A robot that comes to `goal`, then jitters back and forth around it for a
// while with a shrinking swing, as a controller does near its goal; pixels,
// one position per time step of equal length.
std::vector<Vec2> lingeringPath(const Vec2& start, const Vec2& goal, int arriveSteps, int jitterSteps, double swingPx) {
    std::vector<Vec2> path;
    for (int i = 0; i <= arriveSteps; ++i) {
        path.push_back(start + (goal - start) * (static_cast<double>(i) / arriveSteps));
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double heading = 0.4;
    for (int i = 1; i <= jitterSteps; ++i) {
        heading += 0.3 * u(rng);
        const double swing = swingPx * (1.0 - 0.8 * i / jitterSteps) * (i % 2 == 0 ? 1.0 : -1.0);
        path.push_back(goal + swing * Vec2(std::cos(heading), std::sin(heading)) + 0.3 * Vec2(u(rng), u(rng)));
    }
    return path;
}

// ------------------------------------------------------------ start and output

TEST(Canvas, PaintModeStartsWhite) {
    Canvas c = square(32);
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 32; ++x) {
            const auto v = c.linearRgb(x, y);
            ASSERT_EQ(v[0], 1.0f);
            ASSERT_EQ(v[1], 1.0f);
            ASSERT_EQ(v[2], 1.0f);
        }
    }
    const Image8 img = c.toImage();
    ASSERT_EQ(img.width, 32);
    ASSERT_EQ(img.height, 32);
    EXPECT_TRUE(std::all_of(img.rgb.begin(), img.rgb.end(), [](std::uint8_t b) { return b == 255; }));
}

TEST(Canvas, LightModeStartsBlack) {
    Canvas c = square(32, Mode::Light);
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 32; ++x) {
            const auto v = c.linearRgb(x, y);
            ASSERT_EQ(v[0], 0.0f);
            ASSERT_EQ(v[1], 0.0f);
            ASSERT_EQ(v[2], 0.0f);
        }
    }
    const Image8 img = c.toImage();
    EXPECT_TRUE(std::all_of(img.rgb.begin(), img.rgb.end(), [](std::uint8_t b) { return b == 0; }));
}

// Reflectance exp(-D) through toImage(): a dot of D = ln 2 shows as linear 0.5.
TEST(Canvas, ToImageUsesSrgbOfExpMinusDensity) {
    Canvas c = square(16);
    strokePx(c, Vec2(8.5, 8.5), Vec2(8.5, 8.5), Cmy{1, 1, 1}, 8.0, std::log(2.0));
    EXPECT_NEAR(c.linearRgb(8, 8)[0], 0.5, 1e-6);
    const Image8 img = c.toImage();
    EXPECT_EQ(img.pixel(8, 8)[0], 188);           // sRGB of linear 0.5
    EXPECT_EQ(img.pixel(8, 8)[1], 188);
    EXPECT_EQ(img.pixel(8, 8)[2], 188);
    EXPECT_EQ(img.pixel(0, 0)[2], 255);
}

// ------------------------------------------------------------ standing still

// A standing brush paints the anti-aliased disc f = clamp(r - dist + 0.5, 0, 1)
// at `to`: D = dose * alpha * f (within 1e-5), exactly 0 from r + 0.5 on.
TEST(Canvas, StandingBrushPaintsAntiAliasedDisc) {
    Canvas c = square(64);
    const double r = 10.0;
    const double dose = 0.8;
    const Vec2 p(31.3, 30.8);
    strokePx(c, p, p, Cmy{1.0, 0.5, 0.0}, 2.0 * r, dose);

    int rim = 0;
    double ink = 0.0;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const auto d = density(c, x, y);
            const double dist = (centre(x, y) - p).norm();
            const double f = std::clamp(r - dist + 0.5, 0.0, 1.0);
            ASSERT_NEAR(d[0], dose * f, 1e-5) << x << "," << y << " at distance " << dist;
            ASSERT_NEAR(d[1], 0.5 * dose * f, 1e-5) << x << "," << y;
            ASSERT_EQ(c.linearRgb(x, y)[2], 1.0f) << "no yellow: " << x << "," << y;
            if (dist >= r + 0.5) {
                ASSERT_EQ(c.linearRgb(x, y)[0], 1.0f) << "outside the disc: " << x << "," << y;
            }
            if (dist <= r - 0.5) {
                ASSERT_NEAR(d[0], dose, 1e-6) << "inside the disc: " << x << "," << y;
            }
            if (std::abs(dist - r) < 0.4) {
                EXPECT_GT(d[0], 0.0);
                EXPECT_LT(d[0], dose);
                ++rim;
            }
            ink += d[0];
        }
    }
    EXPECT_EQ(c.linearRgb(31, 30)[0], static_cast<float>(std::exp(-dose)));
    EXPECT_GT(rim, 40);                                          // the anti-aliased rim exists
    EXPECT_NEAR(ink, dose * kPi * r * r, 0.01 * dose * kPi * r * r);
    // Shorter than 1e-3 px counts as standing still: the same disc at `to`.
    Canvas creep = square(64);
    strokePx(creep, p - Vec2(0.0009, 0.0), p, Cmy{1.0, 0.5, 0.0}, 2.0 * r, dose);
    EXPECT_EQ(snapshot(creep), snapshot(c));
}

// Standing still for k steps builds up k times the density (within 1e-5 * k).
TEST(Canvas, StandingStillBuildsUp) {
    Canvas c = square(48);
    const Vec2 p(20.0, 22.4);
    const double dose = 0.05;
    for (int k = 1; k <= 40; ++k) {
        strokePx(c, p, p, kMagenta, 12.0, dose, k % 3);          // any brush index
        ASSERT_NEAR(density(c, 19, 22)[1], k * dose, 1e-5 * k) << k << " steps";
        const double fRim = std::clamp(6.0 - (centre(25, 25) - p).norm() + 0.5, 0.0, 1.0);
        ASSERT_GT(fRim, 0.1);
        ASSERT_LT(fRim, 0.9);
        ASSERT_NEAR(density(c, 25, 25)[1], k * dose * fRim, 1e-5 * k) << k << " steps";
    }
}

// ------------------------------------------------------------ moving

// One long straight pass: every pixel gets dose * f (within 1e-5), and across
// the middle of the stroke the profile is dose * 2 sqrt(r^2 - d^2) / len
// (within 1e-4), zero from r on.
TEST(Canvas, StraightPassHasTheAnalyticProfile) {
    Canvas c = square(96);
    const Vec2 a(12.3, 30.1), b(80.7, 61.9);
    const double r = 7.0;
    const double dose = 3.0;
    const double len = (b - a).norm();
    strokePx(c, a, b, kYellow, 2.0 * r, dose);
    const Vec2 u = (b - a) / len;
    int middle = 0;
    for (int y = 0; y < 96; ++y) {
        for (int x = 0; x < 96; ++x) {
            const Vec2 q = centre(x, y);
            const double d = density(c, x, y)[2];
            ASSERT_NEAR(d, dose * expectedF(q, a, b, r), 1e-5) << x << "," << y;
            ASSERT_EQ(c.linearRgb(x, y)[0], 1.0f);
            const double t = (q - a).dot(u);
            const double across = std::abs(u.x() * (q - a).y() - u.y() * (q - a).x());
            if (t > r && t < len - r) {
                const double profile = across < r ? 2.0 * std::sqrt(r * r - across * across) / len : 0.0;
                ASSERT_NEAR(d, dose * profile, 1e-4) << x << "," << y << " at " << across << " px from the line";
                if (across >= r) {
                    ASSERT_EQ(c.linearRgb(x, y)[2], 1.0f);
                }
                ++middle;
            }
        }
    }
    EXPECT_GT(middle, 500);
    // The ink laid is dose * pi r^2 (each pixel under the brush for its share of the step).
    double ink = 0.0;
    for (int y = 0; y < 96; ++y) {
        for (int x = 0; x < 96; ++x) ink += density(c, x, y)[2];
    }
    EXPECT_NEAR(ink, dose * kPi * r * r, 0.01 * dose * kPi * r * r);
}

// A path split into pieces, each with a dose in proportion to its duration,
// paints the same as the whole: 1 segment of dose d vs 100 of d/100 and vs
// uneven pieces; within 1e-5 in D (paint) and E (light).
TEST(Canvas, SubdivisionInvariance) {
    for (const Mode mode : {Mode::Paint, Mode::Light}) {
        const char* name = mode == Mode::Paint ? "paint" : "light";
        const Vec2 a(21.0, 33.3), b(175.2, 141.7);             // pixels
        const Cmy colour{0.9, 0.4, 0.2};
        const double widthPx = 24.0;
        const double dose = 2.0;

        Canvas once = square(200, mode);
        strokePx(once, a, b, colour, widthPx, dose);
        const std::vector<double> reference = amounts(once);
        EXPECT_GT(*std::max_element(reference.begin(), reference.end()), 0.05) << name;

        Canvas hundred = square(200, mode);
        strokeInSteps(hundred, a, b, 100, colour, widthPx, dose / 100.0);
        EXPECT_LE(maxDifference(amounts(hundred), reference), 1e-5) << name << ", 100 pieces";

        // Uneven pieces, twenty of them 0.018 px long; zero-length ones take no time.
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> uniform(0.0, 1.0);
        std::vector<double> cuts{0.0, 1.0, 0.5, 0.5};
        for (int i = 0; i < 40; ++i) cuts.push_back(uniform(rng));
        for (int i = 1; i <= 20; ++i) cuts.push_back(0.3 + 1e-4 * i);
        std::sort(cuts.begin(), cuts.end());
        Canvas uneven = square(200, mode);
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
            const double share = cuts[i + 1] - cuts[i];
            strokePx(uneven, a + (b - a) * cuts[i], a + (b - a) * cuts[i + 1], colour, widthPx, dose * share);
        }
        EXPECT_LE(maxDifference(amounts(uneven), reference), 1e-5) << name << ", uneven pieces";
    }
}

// The same across the canvas edge: the parts outside are dropped, the rest
// still counts time over the whole segment.
TEST(Canvas, SubdivisionInvarianceAcrossTheEdge) {
    const Vec2 a(-70.0, 30.0), b(40.0, 45.0);
    Canvas once = square(100);
    strokePx(once, a, b, kMagenta, 10.0, 5.0);
    Canvas pieces = square(100);
    strokeInSteps(pieces, a, b, 77, kMagenta, 10.0, 5.0 / 77.0);
    EXPECT_LE(maxDifference(amounts(pieces), amounts(once)), 1e-5);
    for (int y = 0; y < 100; ++y) {
        for (int x = 0; x < 100; ++x) {
            ASSERT_NEAR(density(once, x, y)[1], 5.0 * expectedF(centre(x, y), a, b, 5.0), 1e-5) << x << "," << y;
        }
    }
}

// A curved path at constant speed drawn with steps of 8 px and of 0.8 px
// (dose in proportion to the step time) gives nearly the same picture. The
// chords cut inside the curve by up to 8^2 / (8 * 50) = 0.16 px, which only
// matters where the profile 2 sqrt(r^2 - d^2) is steep, near the rim (it
// rises from 0 to 0.4 r within 0.02 r of the edge): within 2.5 % of the peak
// density over the inner three quarters of the stroke, within 20 % on the
// rim, mean difference under 1 %, the same total ink within 0.3 %.
TEST(Canvas, CurvedPathIndependentOfStepSize) {
    const Vec2 centreOfTurn(80.0, 80.0);
    const double radius = 50.0;                                  // px
    const double r = 8.0;                                        // brush radius, px
    const double speed = 40.0;                                   // px per second
    const double flow = 2.0;                                     // optical density per second under the brush
    auto draw = [&](double stepPx) {
        Canvas c = square(160);
        const double arc = 1.5 * kPi * radius;
        const int steps = static_cast<int>(std::lround(arc / stepPx));
        const double dt = arc / steps / speed;
        auto point = [&](int i) -> Vec2 {
            const double phi = 1.5 * kPi * i / steps;
            return centreOfTurn + radius * Vec2(std::cos(phi), std::sin(phi));
        };
        for (int i = 0; i < steps; ++i) strokePx(c, point(i), point(i + 1), Cmy{0.2, 0.7, 0.5}, 2.0 * r, flow * dt);
        return amounts(c);
    };
    const std::vector<double> coarse = draw(8.0);
    const std::vector<double> fine = draw(0.8);
    const double peak = *std::max_element(fine.begin(), fine.end());
    // Mid-stroke a pixel is under the brush for 16 px / 40 px/s = 0.4 s: D = 0.7 * 2 * 0.4.
    EXPECT_NEAR(peak, 0.7 * flow * 2.0 * r / speed, 0.02 * peak);
    double worstInner = 0.0, worst = 0.0, sum = 0.0, inkCoarse = 0.0, inkFine = 0.0;
    std::size_t painted = 0;
    for (int y = 0; y < 160; ++y) {
        for (int x = 0; x < 160; ++x) {
            const Vec2 q = centre(x, y);
            const double offCurve = std::abs((q - centreOfTurn).norm() - radius);
            // Away from the open quarter, where the arc's ends are.
            const bool onArc = !(q.x() > centreOfTurn.x() + 1.0 && q.y() < centreOfTurn.y() - 1.0);
            for (std::size_t ch = 0; ch < 3; ++ch) {
                const std::size_t i = 3 * (static_cast<std::size_t>(y) * 160 + static_cast<std::size_t>(x)) + ch;
                const double diff = std::abs(fine[i] - coarse[i]);
                worst = std::max(worst, diff);
                if (onArc && offCurve < r - 2.0) worstInner = std::max(worstInner, diff);
                if (fine[i] > 0.0 || coarse[i] > 0.0) {
                    sum += diff;
                    ++painted;
                }
                inkCoarse += coarse[i];
                inkFine += fine[i];
            }
        }
    }
    EXPECT_LE(worstInner, 0.025 * peak);
    EXPECT_LE(worst, 0.2 * peak);
    EXPECT_LE(sum / static_cast<double>(painted), 0.01 * peak);
    EXPECT_NEAR(inkCoarse, inkFine, 3e-3 * inkFine);
}

// Slower is darker: the same straight path in twice as many steps of the
// same dose (half the speed) doubles the density, within 1e-5.
TEST(Canvas, LingeringBuildsUpPassingIsLight) {
    Canvas fast = square(64);
    Canvas slow = square(64);
    const Vec2 a(8.0, 32.0), b(56.0, 40.0);
    strokeInSteps(fast, a, b, 10, kCyan, 10.0, 0.1);
    strokeInSteps(slow, a, b, 20, kCyan, 10.0, 0.1);
    const std::vector<double> f = amounts(fast);
    const std::vector<double> s = amounts(slow);
    for (std::size_t i = 0; i < f.size(); ++i) ASSERT_NEAR(s[i], 2.0 * f[i], 1e-5) << i;
    // The fast robot's ten steps of 0.1 make one pass of dose 1.
    EXPECT_NEAR(density(fast, 32, 36)[0], 1.0 * expectedF(centre(32, 36), a, b, 5.0), 1e-5);
    EXPECT_GT(density(fast, 32, 36)[0], 0.2);
}

// No gaps at any speed: one segment 10 w long leaves every centreline pixel
// painted with dose * f (within 1e-5); a fast path turning at every step
// leaves no pixel on its centreline with less than 0.8 of the mid-stroke
// density, joints included.
TEST(Canvas, NoGapsAtAnySpeed) {
    {
        Canvas c = square(128);
        const double w = 8.0;
        const Vec2 a(20.0, 64.5), b(20.0 + 10.0 * w, 64.5);    // on a row of pixel centres
        strokePx(c, a, b, kCyan, w, 2.0);
        for (int x = 20; x < 100; ++x) {
            const double expected = 2.0 * expectedF(centre(x, 64), a, b, 0.5 * w);
            ASSERT_GT(expected, 0.0);
            ASSERT_NEAR(density(c, x, 64)[0], expected, 1e-5) << x;
            if (x >= 24 && x < 96) {
                ASSERT_NEAR(density(c, x, 64)[0], 2.0 * w / (10.0 * w), 1e-5) << x;
            }
        }
        EXPECT_EQ(c.linearRgb(64, 64 - 4)[0], 1.0f);             // 4 px = r from the line: nothing
        EXPECT_EQ(c.linearRgb(15, 64)[0], 1.0f);
    }
    Canvas c = square(256);
    const double r = 5.0;                                        // px
    const double step = 3.0 * 2.0 * r;                           // px per step: 3 widths
    std::vector<Vec2> path{Vec2(128.0, 128.0)};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> turn(-1.2, 1.2);
    double heading = 0.3;
    while (path.size() < 61) {
        heading += turn(rng);
        const Vec2 next = path.back() + step * Vec2(std::cos(heading), std::sin(heading));
        if (next.x() < 20 || next.x() > 236 || next.y() < 20 || next.y() > 236) {
            heading += kPi;
            continue;
        }
        path.push_back(next);
    }
    const double dose = 0.6;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) strokePx(c, path[i], path[i + 1], kCyan, 2.0 * r, dose);
    const double mid = dose * 2.0 * r / step;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        for (double t = 0.0; t <= 1.0; t += 0.01) {
            // The path's two ends have only one side: half of the density there.
            if ((i == 0 && t * step < r + 1.0) || (i + 2 == path.size() && (1.0 - t) * step < r + 1.0)) continue;
            const Vec2 p = path[i] + t * (path[i + 1] - path[i]);
            const int x = static_cast<int>(p.x());
            const int y = static_cast<int>(p.y());
            ASSERT_GE(density(c, x, y)[0], 0.8 * mid) << "gap at " << x << "," << y;
        }
    }
}

// A brush 0.5 px wide is drawn at r = 0.75 px, scaled by 0.25 / 0.75: a
// continuous faint line. On a row of centres: D = dose * 2 * 0.75 / len / 3.
// Slanted: every column it crosses gets paint, and the column totals stay
// within 30 % of the mean (the sampling of the narrow profile varies).
TEST(Canvas, ThinBrushIsContinuous) {
    Canvas c = square(64);
    const Vec2 a(5.0, 32.5), b(60.0, 32.5);
    const double dose = 55.0;                                     // = len: D = f * len
    strokePx(c, a, b, kCyan, 0.5, dose);
    for (int x = 6; x < 59; ++x) {
        ASSERT_NEAR(density(c, x, 32)[0], 2.0 * 0.75 / 3.0, 1e-5) << x;
        ASSERT_EQ(c.linearRgb(x, 31)[0], 1.0f) << x;              // 1 px off the line: beyond 0.75
        ASSERT_EQ(c.linearRgb(x, 33)[0], 1.0f) << x;
    }

    Canvas slanted = square(64);
    const Vec2 s0(4.2, 10.3), s1(60.1, 41.9);
    strokePx(slanted, s0, s1, kCyan, 0.5, 1.0);
    std::vector<double> columns;
    for (int x = 6; x < 58; ++x) {
        double total = 0.0;
        for (int y = 0; y < 64; ++y) total += density(slanted, x, y)[0];
        columns.push_back(total);
        const double yLine = s0.y() + (x + 0.5 - s0.x()) * (s1.y() - s0.y()) / (s1.x() - s0.x());
        ASSERT_GT(density(slanted, x, static_cast<int>(yLine))[0], 0.0) << "break at column " << x;
    }
    double mean = 0.0;
    for (const double v : columns) mean += v;
    mean /= static_cast<double>(columns.size());
    for (const double v : columns) {
        EXPECT_GT(v, 0.7 * mean);
        EXPECT_LT(v, 1.3 * mean);
    }
    // Per unit of length the line holds dose * pi * 0.75 * 0.25 / len.
    EXPECT_NEAR(mean, kPi * 0.75 * 0.25 / (s1 - s0).norm() * (s1 - s0).norm() / (s1.x() - s0.x()), 0.05 * mean);

    // Width or dose zero, negative or not finite: nothing.
    Canvas none = square(64);
    none.takeDirty();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const double width : {0.0, -0.1, nan, inf}) {
        none.stroke(0, at(none, 5, 10), at(none, 60, 10), kCyan, width, 1.0);
    }
    for (const double d : {0.0, -1.0, nan, inf}) none.stroke(0, at(none, 5, 10), at(none, 60, 10), kCyan, 0.1, d);
    EXPECT_TRUE(none.takeDirty().empty());
    EXPECT_EQ(snapshot(none), snapshot(square(64)));
}

// A robot that lingers near its goal, jittering back and forth, leaves a
// smooth blob: going outwards from the goal the density never rises by more
// than 1 % of the peak (no rings where the brush's rim turns back), and it is
// far darker than where the robot only passed.
TEST(Canvas, JitterLeavesASmoothBlob) {
    const Vec2 goal(80.0, 64.0);
    const double r = 15.0;
    const int arrive = 35;
    const std::vector<Vec2> path = lingeringPath(Vec2(10.0, 64.0), goal, arrive, 400, 4.0);
    Canvas c = square(128);
    Canvas blob = square(128);                                   // the jitter alone
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        strokePx(c, path[i], path[i + 1], kMagenta, 2.0 * r, 0.01);
        if (i >= arrive) strokePx(blob, path[i], path[i + 1], kMagenta, 2.0 * r, 0.01);
    }
    const double peak = density(c, 80, 64)[1];
    EXPECT_GT(peak, 3.0);
    EXPECT_LT(density(c, 30, 64)[1], 0.05 * peak);                // passing: 15 steps' worth
    // Each pixel against the pixel 1.5 px nearer the goal in the same direction
    // (its centre 0.8 to 2.2 px nearer).
    int checked = 0;
    for (int y = 0; y < 128; ++y) {
        for (int x = 0; x < 128; ++x) {
            const Vec2 q = centre(x, y);
            const double rho = (q - goal).norm();
            if (rho < 3.0 || rho > r + 8.0) continue;
            const Vec2 inner = goal + (rho - 1.5) / rho * (q - goal);
            const int xi = static_cast<int>(inner.x());
            const int yi = static_cast<int>(inner.y());
            ASSERT_LT((centre(xi, yi) - goal).norm(), rho - 0.7);
            ASSERT_LE(density(blob, x, y)[1], density(blob, xi, yi)[1] + 0.01 * peak)
                << "ring at " << x << "," << y << ", " << rho << " px from the goal";
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000);
}

// ------------------------------------------------------------ colour

// Subtractive mixing: cyan then yellow gives green (R and B absorbed, G
// kept exactly); densities add, so the order does not matter.
TEST(Canvas, SubtractiveMixing) {
    Canvas c = square(64);
    const Vec2 p(40.0, 20.0);
    strokePx(c, p, p, kCyan, 12.0, 4.0);
    strokePx(c, p, p, kYellow, 12.0, 4.0, 1);
    const auto green = c.linearRgb(40, 20);
    EXPECT_NEAR(green[0], std::exp(-4.0), 1e-7);
    EXPECT_EQ(green[1], 1.0f);
    EXPECT_NEAR(green[2], std::exp(-4.0), 1e-7);
    const Image8 img = c.toImage();
    EXPECT_LE(img.pixel(40, 20)[0], 60);
    EXPECT_EQ(img.pixel(40, 20)[1], 255);
    EXPECT_LE(img.pixel(40, 20)[2], 60);

    // Crossing strokes: the crossing holds the sum of both.
    Canvas x1 = square(64), x2 = square(64);
    strokePx(x1, Vec2(2, 30), Vec2(62, 30), kCyan, 10.0, 6.0);
    strokePx(x1, Vec2(30, 2), Vec2(30, 62), kYellow, 10.0, 6.0, 1);
    strokePx(x2, Vec2(30, 2), Vec2(30, 62), kYellow, 10.0, 6.0, 1);
    strokePx(x2, Vec2(2, 30), Vec2(62, 30), kCyan, 10.0, 6.0);
    EXPECT_EQ(snapshot(x1), snapshot(x2));
    const double mid = 6.0 * 2.0 * 5.0 / 60.0 * 2.0 * std::sqrt(25.0 - 0.25) / 10.0;   // centre pixel is 0.5 px off
    EXPECT_NEAR(density(x1, 29, 29)[0], mid, 1e-5);
    EXPECT_NEAR(density(x1, 29, 29)[2], mid, 1e-5);
    EXPECT_EQ(x1.linearRgb(29, 29)[1], 1.0f);
    EXPECT_EQ(x1.linearRgb(10, 29)[2], 1.0f);                   // cyan only away from the crossing

    // Partial pigment: D = dose * alpha per channel.
    Canvas m = square(32);
    strokePx(m, Vec2(16, 16), Vec2(16, 16), Cmy{0.0, 0.8, 0.3}, 8.0, 0.5);
    EXPECT_EQ(m.linearRgb(16, 16)[0], 1.0f);
    EXPECT_NEAR(m.linearRgb(16, 16)[1], std::exp(-0.4), 1e-7);
    EXPECT_NEAR(m.linearRgb(16, 16)[2], std::exp(-0.15), 1e-7);
    EXPECT_EQ(m.toImage().pixel(16, 16)[1], linearToSrgb8(std::exp(-0.4)));
    // Out-of-range pigment is clamped to [0, 1].
    strokePx(m, Vec2(5, 5), Vec2(5, 5), Cmy{2.0, -1.0, std::numeric_limits<double>::quiet_NaN()}, 4.0, 1.0);
    EXPECT_NEAR(density(m, 5, 5)[0], 1.0, 1e-6);
    EXPECT_EQ(m.linearRgb(5, 5)[1], 1.0f);
    EXPECT_EQ(m.linearRgb(5, 5)[2], 1.0f);
    // A dose far over 1 is not clamped: nearly black.
    strokePx(m, Vec2(25, 25), Vec2(25, 25), kMagenta, 4.0, 50.0);
    EXPECT_NEAR(density(m, 25, 25)[1], 50.0, 1e-4);
}

// Light mode: exposures add and show tone-mapped as 1 - exp(-E); the LED
// colour of a pigment is ledColour() (saturated 1 - alpha).
TEST(Canvas, LightModeAddsExposure) {
    Canvas c = square(64, Mode::Light);
    const double e1 = 1.0 - std::exp(-1.0);
    strokePx(c, Vec2(10, 10), Vec2(10, 10), Cmy{0, 0, 0}, 8.0, 1.0);              // white LED standing
    for (std::size_t ch = 0; ch < 3; ++ch) EXPECT_NEAR(c.linearRgb(10, 10)[ch], e1, 1e-6);
    strokePx(c, Vec2(10, 10), Vec2(10, 10), Cmy{0, 0, 0}, 8.0, 0.5, 3);
    EXPECT_NEAR(c.linearRgb(10, 10)[0], 1.0 - std::exp(-1.5), 1e-6);
    EXPECT_EQ(c.toImage().pixel(10, 10)[0], linearToSrgb8(1.0 - std::exp(-1.5)));
    // A long exposure saturates towards white, never past it.
    for (int i = 0; i < 100; ++i) strokePx(c, Vec2(10, 10), Vec2(10, 10), Cmy{0, 0, 0}, 8.0, 1.0);
    EXPECT_GT(c.linearRgb(10, 10)[1], 0.999f);
    EXPECT_LE(c.linearRgb(10, 10)[1], 1.0f);

    // A moving cyan LED: E = dose * f * (0, 1, 1).
    const Vec2 a(10, 30.5), b(50, 30.5);
    strokePx(c, a, b, kCyan, 8.0, 2.0, 1);
    EXPECT_EQ(c.linearRgb(30, 30)[0], 0.0f);
    EXPECT_NEAR(exposure(c, 30, 30)[1], 2.0 * 8.0 / 40.0, 1e-5);
    EXPECT_NEAR(exposure(c, 30, 32)[2], 2.0 * expectedF(centre(30, 32), a, b, 4.0), 1e-5);
    // Half-strength cyan: 1 - alpha = (0.5, 1, 1) saturated to (1/3, 1, 1).
    strokePx(c, Vec2(30, 50), Vec2(30, 50), Cmy{0.5, 0, 0}, 8.0, 1.0, 2);
    EXPECT_NEAR(c.linearRgb(30, 50)[0], 1.0 - std::exp(-1.0 / 3.0), 1e-6);
    EXPECT_NEAR(c.linearRgb(30, 50)[1], e1, 1e-6);
    // Black pigment gives no light and changes nothing.
    c.takeDirty();
    strokePx(c, Vec2(50, 50), Vec2(50, 50), Cmy{1, 1, 1}, 8.0, 1.0);
    EXPECT_TRUE(c.takeDirty().empty());
    EXPECT_EQ(c.linearRgb(50, 50)[1], 0.0f);
    // Untouched stays black.
    EXPECT_EQ(c.linearRgb(30, 40)[1], 0.0f);
}

// ------------------------------------------------------------ edges, dirty, specs

TEST(Canvas, StrokesOutsideTheCanvas) {
    Canvas c = square(64);
    c.takeDirty();
    // Entirely outside, including the reach of the brush.
    c.stroke(0, Vec2(2.0, 0.5), Vec2(3.0, 0.5), kCyan, 0.1, 1.0);
    c.stroke(1, Vec2(-1e12, -1e12), Vec2(-1e12, 1e12), kCyan, 0.1, 1.0);
    strokePx(c, Vec2(10, 63.5 + 5.01), Vec2(50, 63.5 + 5.2), kCyan, 10.0, 1.0);   // r = 5 below the last centres
    strokePx(c, Vec2(-5.0, 30), Vec2(-5.0, 30), kCyan, 10.0, 1.0);                  // dot: f = 0 from r + 0.5 on
    EXPECT_TRUE(c.takeDirty().empty());
    EXPECT_EQ(snapshot(c), snapshot(square(64)));

    // Non-finite coordinates are dropped.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    c.stroke(3, Vec2(nan, 0.5), Vec2(0.5, 0.5), kCyan, 0.1, 1.0);
    c.stroke(3, Vec2(0.5, 0.5), Vec2(inf, 0.5), kCyan, 0.1, 1.0);
    c.stroke(3, Vec2(0.5, 0.5), Vec2(0.5, -inf), kCyan, 0.1, 1.0);
    c.stroke(3, Vec2(-1.5e306, 0.5), Vec2(1.5e306, 0.5), kCyan, 0.1, 1.0);            // the length overflows
    EXPECT_TRUE(c.takeDirty().empty());
    EXPECT_EQ(snapshot(c), snapshot(square(64)));

    // Partly outside: the inside part as the formula says, relative to the whole length.
    const Vec2 a(-30.0, 20.0), b(30.0, 40.0);
    strokePx(c, a, b, kCyan, 8.0, 4.0);
    int painted = 0;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const double expected = 4.0 * expectedF(centre(x, y), a, b, 4.0);
            ASSERT_NEAR(density(c, x, y)[0], expected, 1e-5) << x << "," << y;
            if (expected > 0.0) ++painted;
        }
    }
    EXPECT_GT(painted, 150);
    // A dot on the edge paints its inside half.
    strokePx(c, Vec2(64.0, 50.0), Vec2(64.0, 50.0), kYellow, 10.0, 1.0);
    EXPECT_NEAR(density(c, 62, 50)[2], 1.0, 1e-6);

    // From a billion pixels away: the brush was over the canvas for a
    // billionth of the step, so next to nothing.
    c.stroke(4, Vec2(-1e9, 0.5), at(c, 32.0, 32.0), kMagenta, 0.1, 1.0);
    for (int x = 0; x < 64; ++x) EXPECT_LT(density(c, x, 31)[1], 1e-6) << x;
    // Corner to beyond the opposite corner, huge coordinates, a huge dose.
    c.stroke(5, Vec2(-1e12, -1e12), Vec2(1e12, 1e12), kMagenta, 0.05, 1e12);
    const double expected = 1e12 * (2.0 * 1.6) / (std::sqrt(2.0) * 2e12 * 64.0);   // 2r of 2 * 1e12 * sqrt(2) m
    EXPECT_NEAR(density(c, 31, 32)[1], expected, 1e-3 * expected);
    EXPECT_EQ(c.linearRgb(5, 5)[1], 1.0f);
}

TEST(Canvas, DirtyRectangle) {
    Canvas c = square(64);
    PixelRect all = c.takeDirty();
    EXPECT_EQ(all.x0, 0);
    EXPECT_EQ(all.y0, 0);
    EXPECT_EQ(all.x1, 64);
    EXPECT_EQ(all.y1, 64);
    EXPECT_TRUE(c.takeDirty().empty());

    auto changedBounds = [](const std::vector<float>& before, const std::vector<float>& after) {
        PixelRect r{64, 64, 0, 0};
        for (int y = 0; y < 64; ++y) {
            for (int x = 0; x < 64; ++x) {
                const std::size_t i = 3 * (static_cast<std::size_t>(y) * 64 + static_cast<std::size_t>(x));
                if (before[i] != after[i] || before[i + 1] != after[i + 1] || before[i + 2] != after[i + 2]) {
                    r.x0 = std::min(r.x0, x);
                    r.y0 = std::min(r.y0, y);
                    r.x1 = std::max(r.x1, x + 1);
                    r.y1 = std::max(r.y1, y + 1);
                }
            }
        }
        return r;
    };
    auto expectBounds = [](const PixelRect& got, const PixelRect& want) {
        EXPECT_EQ(got.x0, want.x0);
        EXPECT_EQ(got.y0, want.y0);
        EXPECT_EQ(got.x1, want.x1);
        EXPECT_EQ(got.y1, want.y1);
    };
    auto before = snapshot(c);
    strokePx(c, Vec2(20.0, 30.0), Vec2(26.0, 33.0), kMagenta, 6.0, 0.7);
    auto after = snapshot(c);
    PixelRect dirty = c.takeDirty();
    expectBounds(dirty, changedBounds(before, after));
    EXPECT_EQ(dirty.x0, 17);                      // pixel 16's centre is 3.5 px left of the start: beyond r
    EXPECT_TRUE(c.takeDirty().empty());

    // Two separate strokes and a dot: the union.
    before = after;
    strokePx(c, Vec2(5.0, 5.0), Vec2(5.0, 5.0), kYellow, 4.0, 1.0);
    strokePx(c, Vec2(60.0, 50.0), Vec2(61.0, 58.0), kYellow, 4.0, 1.0);
    after = snapshot(c);
    expectBounds(c.takeDirty(), changedBounds(before, after));

    // Nothing to paint (white pigment), liftBrush: still clean.
    strokePx(c, Vec2(30.0, 30.0), Vec2(40.0, 30.0), Cmy{0, 0, 0}, 6.0, 1.0);
    c.liftBrush(0);
    EXPECT_TRUE(c.takeDirty().empty());
    EXPECT_EQ(snapshot(c), after);

    c.clear();
    dirty = c.takeDirty();
    EXPECT_EQ(dirty.x1 - dirty.x0, 64);
    EXPECT_EQ(dirty.y1 - dirty.y0, 64);
}

// Brushes have no memory: the brush index, liftBrush() and the order of
// segments do not change the picture.
TEST(Canvas, BrushesHaveNoMemory) {
    Canvas a = square(64), b = square(64);
    const std::vector<Vec2> path{Vec2(10, 10), Vec2(30, 12), Vec2(10, 10), Vec2(30, 12), Vec2(50, 40), Vec2(50, 40)};
    for (std::size_t i = 0; i + 1 < path.size(); ++i) strokePx(a, path[i], path[i + 1], kCyan, 6.0, 0.3, 0);
    for (std::size_t i = path.size() - 1; i > 0; --i) {
        b.liftBrush(static_cast<int>(i));
        strokePx(b, path[i - 1], path[i], kCyan, 6.0, 0.3, static_cast<int>(i));
    }
    EXPECT_LE(maxDifference(amounts(a), amounts(b)), 1e-6);
    // Going back and forth over a segment paints it each time (time spent there): 3 passes.
    Canvas once = square(64);
    strokePx(once, path[0], path[1], kCyan, 6.0, 0.3);
    EXPECT_GT(density(once, 20, 11)[0], 0.05);
    EXPECT_NEAR(density(a, 20, 11)[0], 3.0 * density(once, 20, 11)[0], 1e-6);
}

TEST(Canvas, BadSpecsThrow) {
    auto make = [](int w, int h, Rect area) {
        CanvasSpec spec;
        spec.widthPx = w;
        spec.heightPx = h;
        spec.area = area;
        return Canvas(spec);
    };
    const Rect unit{Vec2(0, 0), Vec2(1, 1)};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_THROW(make(0, 0, unit), InputError);
    EXPECT_THROW(make(0, 1, unit), InputError);
    EXPECT_THROW(make(1, 0, unit), InputError);
    EXPECT_THROW(make(-5, -5, unit), InputError);
    EXPECT_THROW(make(100, 100, Rect{Vec2(0, 0), Vec2(0, 1)}), InputError);
    EXPECT_THROW(make(100, 100, Rect{Vec2(0, 0), Vec2(1, 0)}), InputError);
    EXPECT_THROW(make(100, 100, Rect{Vec2(1, 1), Vec2(0, 0)}), InputError);
    EXPECT_THROW(make(100, 100, Rect{Vec2(0, 0), Vec2(nan, 1)}), InputError);
    EXPECT_THROW(make(100, 100, Rect{Vec2(nan, 0), Vec2(1, 1)}), InputError);
    EXPECT_THROW(make(100, 100, Rect{Vec2(0, 0), Vec2(inf, inf)}), InputError);
    EXPECT_THROW(make(100, 50, unit), InputError);
    EXPECT_THROW(make(100000, 100000, unit), InputError);
    // 3 x 2 m at 1000 px wide: 666.7 -> 667 +- 1.
    const Rect wide{Vec2(0, 0), Vec2(3, 2)};
    EXPECT_NO_THROW(make(1000, 667, wide));
    EXPECT_NO_THROW(make(1000, 666, wide));
    EXPECT_NO_THROW(make(1000, 668, wide));
    EXPECT_THROW(make(1000, 669, wide), InputError);
    EXPECT_THROW(make(1000, 665, wide), InputError);
    EXPECT_NO_THROW(make(1, 1, unit));
    try {
        make(100, 50, unit);
        ADD_FAILURE() << "no exception";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("aspect"), std::string::npos) << e.what();
    }
}

TEST(Canvas, MetresToPixels) {
    CanvasSpec spec;
    spec.widthPx = 400;
    spec.heightPx = 200;
    spec.area = Rect{Vec2(-1.0, 2.0), Vec2(3.0, 4.0)};
    Canvas c(spec);
    EXPECT_DOUBLE_EQ(c.pixelsPerMetre(), 100.0);
    const Vec2 topLeft = c.toPixels(Vec2(-1.0, 4.0));
    EXPECT_NEAR(topLeft.x(), 0.0, 1e-12);
    EXPECT_NEAR(topLeft.y(), 0.0, 1e-12);
    const Vec2 bottomRight = c.toPixels(Vec2(3.0, 2.0));
    EXPECT_NEAR(bottomRight.x(), 400.0, 1e-12);
    EXPECT_NEAR(bottomRight.y(), 200.0, 1e-12);
    const Vec2 p = c.toPixels(Vec2(0.0, 3.5));
    EXPECT_NEAR(p.x(), 100.0, 1e-12);
    EXPECT_NEAR(p.y(), 50.0, 1e-12);
    // A standing brush 2 px wide at (1.005, 2.495) m = pixel centre (200.5, 150.5).
    c.stroke(0, Vec2(1.005, 2.495), Vec2(1.005, 2.495), kCyan, 0.02, 1.0);
    EXPECT_NEAR(c.linearRgb(200, 150)[0], std::exp(-1.0), 1e-6);
    EXPECT_EQ(c.linearRgb(200, 152)[0], 1.0f);
    EXPECT_EQ(c.linearRgb(202, 150)[0], 1.0f);
    EXPECT_NEAR(c.linearRgb(201, 150)[0], std::exp(-0.5), 1e-6);   // 1 px away: f = 0.5
}

TEST(Canvas, ClearResets) {
    for (const Mode mode : {Mode::Paint, Mode::Light}) {
        Canvas c = square(32, mode);
        strokePx(c, Vec2(4, 4), Vec2(28, 28), kCyan, 6.0, 3.0);
        c.takeDirty();
        c.clear();
        EXPECT_EQ(snapshot(c), snapshot(square(32, mode)));
        const PixelRect dirty = c.takeDirty();
        EXPECT_EQ(dirty.x1 - dirty.x0, 32);
        EXPECT_EQ(dirty.y1 - dirty.y0, 32);
    }
}

// Crossing C, M, Y strokes at constant speed, a robot lingering and
// jittering near its goal, and the same stroke at 1x, 2x and 4x speed, in
// both modes; written for a look (not a golden).
TEST(Canvas, DemoPicture) {
    const auto dir = testing::scratchDir("canvas_demo");
    for (const Mode mode : {Mode::Paint, Mode::Light}) {
        CanvasSpec spec;
        spec.widthPx = 480;
        spec.heightPx = 320;
        spec.area = Rect{Vec2(0, 0), Vec2(1.5, 1.0)};
        spec.mode = mode;
        Canvas c(spec);
        const double dt = 0.01;                                  // s per step
        const double flow = 2.0;                                 // density per second under the brush
        const double width = 0.1;                                // m
        const std::array<Cmy, 3> colours{kCyan, kMagenta, kYellow};
        for (std::size_t k = 0; k < 3; ++k) {
            // Sine waves at 0.25 m/s: about 0.4 s under the brush, D = 0.8.
            auto curve = [&](double s) {
                return Vec2(0.1 + 0.9 * s, 0.6 + 0.22 * std::sin(2.0 * kPi * (s + static_cast<double>(k) / 3.0)));
            };
            std::vector<Vec2> pts{curve(0.0)};
            for (int i = 1; i <= 2000; ++i) pts.push_back(curve(i / 2000.0));
            double carried = 0.0;
            Vec2 last = pts.front();
            for (std::size_t i = 1; i < pts.size(); ++i) {   // resample to 0.25 m/s
                carried += (pts[i] - pts[i - 1]).norm();
                if (carried >= 0.25 * dt || i + 1 == pts.size()) {
                    c.stroke(static_cast<int>(k), last, pts[i], colours[k], width, flow * dt * carried / (0.25 * dt));
                    last = pts[i];
                    carried = 0.0;
                }
            }
        }
        // A robot arriving at (1.25, 0.6) m and jittering there for 1.5 s.
        const double ppm = c.pixelsPerMetre();
        const std::vector<Vec2> linger =
            lingeringPath(Vec2(1.25 * ppm, 0.95 * ppm), Vec2(1.25 * ppm, 0.6 * ppm), 35, 150, 6.0);   // px-sized units
        for (std::size_t i = 0; i + 1 < linger.size(); ++i) {
            c.stroke(3, linger[i] / ppm, linger[i + 1] / ppm, Cmy{0.2, 0.6, 0.9}, width, flow * dt);
        }
        // The same grey stroke at 0.25, 0.5 and 1 m/s (bottom to top): passing
        // faster leaves less.
        for (int s = 0; s < 3; ++s) {
            const double speed = 0.25 * (1 << s);
            const double y = 0.08 + 0.1 * s;
            for (double x = 0.1; x < 0.6; x += speed * dt) {
                c.stroke(4, Vec2(x, y), Vec2(x + speed * dt, y), Cmy{0.8, 0.8, 0.8}, 0.06, 2.0 * flow * dt);
            }
        }
        // A brush 0.5 px wide at 0.25 m/s; it is under a pixel for only a
        // few milliseconds, so it needs a strong flow to show.
        const Vec2 t0(0.75, 0.1), t1(1.4, 0.3);
        const int thinSteps = static_cast<int>((t1 - t0).norm() / (0.25 * dt));
        strokeInSteps(c, c.toPixels(t0), c.toPixels(t1), thinSteps, Cmy{1, 1, 0}, 0.5, 100.0 * dt);
        const Image8 img = c.toImage();
        const auto path = dir / (mode == Mode::Paint ? "paint.png" : "light.png");
        writePng(path.string(), img, {{"Title", "swarmpaint canvas demo"}});
        EXPECT_EQ(testing::compareImages(readPng(path.string()), img, 0).maxChannelDiff, 0);
    }
}

}  // namespace
}  // namespace swarmpaint::canvas
