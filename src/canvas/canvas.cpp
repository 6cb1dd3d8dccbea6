#include "swarmpaint/canvas/canvas.hpp"

#include "swarmpaint/core/assert.hpp"
#include "swarmpaint/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace swarmpaint::canvas {

namespace {

constexpr double kMaxPixels = 268435456.0;   // 2^28
constexpr double kMinRadiusPx = 0.75;        // thinner brushes are drawn at this radius, fainter
constexpr double kMaxRadiusPx = 1e6;
constexpr double kStillPx = 1e-3;            // shorter segments: the brush stands still
constexpr double kMaxGain = 1e30;            // keeps dose * alpha finite in float
constexpr int kChunk = 256;                  // pixels per float run along a row (bounds rounding)

// Where one stroke paints: the buffer, the amount per channel for f = 1
// (dose * alpha or dose * LED colour, times the thin-brush scale) and the
// bounds of the pixels it changed.
struct Target {
    float* buffer = nullptr;             // 3 floats per pixel, row-major
    int width = 0;
    int height = 0;
    std::array<float, 3> gain{};
    PixelRect changed{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), 0, 0};

    float* row(int y) const { return buffer + 3 * static_cast<std::size_t>(y) * static_cast<std::size_t>(width); }
    void mark(int x0, int x1, int y) {
        changed.x0 = std::min(changed.x0, x0);
        changed.x1 = std::max(changed.x1, x1);
        changed.y0 = std::min(changed.y0, y);
        changed.y1 = std::max(changed.y1, y + 1);
    }
};

// floor(v) and ceil(v) clamped to [0, n] (no libm calls: they are per row).
int floorWithin(double v, int n) {
    if (!(v > 0.0)) return 0;
    if (v >= n) return n;
    return static_cast<int>(v);
}
int ceilWithin(double v, int n) {
    if (!(v > 0.0)) return 0;
    if (v >= n) return n;
    const int i = static_cast<int>(v);
    return static_cast<double>(i) < v ? i + 1 : i;
}

// [first, end): the indices i in [0, n) whose centre i + 0.5 lies in [lo, hi].
void centresWithin(double lo, double hi, int n, int& first, int& end) {
    first = ceilWithin(lo - 0.5, n);
    end = std::max(first, floorWithin(hi + 0.5, n));
}

// Adds amount[ch] to the pixels [x0, x1) of a row (four at a time: the
// compiler turns a block into three 4-float vector adds).
void addConstant(float* row, int x0, int x1, const std::array<float, 3>& amount) {
    const float a0 = amount[0], a1 = amount[1], a2 = amount[2];
    float* p = row + 3 * static_cast<std::size_t>(x0);
    int x = x0;
    for (; x + 4 <= x1; x += 4, p += 12) {
        p[0] += a0, p[1] += a1, p[2] += a2, p[3] += a0, p[4] += a1, p[5] += a2;
        p[6] += a0, p[7] += a1, p[8] += a2, p[9] += a0, p[10] += a1, p[11] += a2;
    }
    for (; x < x1; ++x, p += 3) {
        p[0] += a0;
        p[1] += a1;
        p[2] += a2;
    }
}

// ------------------------------------------------------------ standing still

// The anti-aliased disc f = scale * clamp(r - dist + 0.5, 0, 1) around (cx, cy).
void paintDisc(Target& target, double cx, double cy, double r) {
    const double outer = r + 0.5;            // f = 0 from here on
    const double inner = r - 0.5;            // f = 1 up to here
    int y0 = 0, y1 = 0;
    centresWithin(cy - outer, cy + outer, target.height, y0, y1);
    for (int y = y0; y < y1; ++y) {
        const double dy = y + 0.5 - cy;
        const double outer2 = outer * outer - dy * dy;
        if (!(outer2 > 0.0)) continue;
        const double ho = std::sqrt(outer2);
        int xs = 0, xe = 0;
        centresWithin(cx - ho, cx + ho, target.width, xs, xe);
        int is = xe, ie = xe;                // pixels with f = 1
        if (inner > 0.0 && dy * dy < inner * inner) {
            const double hi = std::sqrt(inner * inner - dy * dy);
            centresWithin(cx - hi, cx + hi, target.width, is, ie);
            is = std::clamp(is, xs, xe);
            ie = std::clamp(ie, is, xe);
        }
        float* const row = target.row(y);
        int first = xe, last = xs - 1;
        auto rim = [&](int from, int to) {
            for (int x = from; x < to; ++x) {
                const double dx = x + 0.5 - cx;
                const double f = std::min(1.0, outer - std::sqrt(dx * dx + dy * dy));
                if (!(f > 0.0)) continue;
                const auto ff = static_cast<float>(f);
                float* const px = row + 3 * static_cast<std::size_t>(x);
                for (std::size_t ch = 0; ch < 3; ++ch) px[ch] += ff * target.gain[ch];
                first = std::min(first, x);
                last = std::max(last, x);
            }
        };
        rim(xs, is);
        addConstant(row, is, ie, target.gain);
        if (is < ie) {
            first = std::min(first, is);
            last = std::max(last, ie - 1);
        }
        rim(ie, xe);
        if (first <= last) target.mark(first, last + 1, y);
    }
}

// ------------------------------------------------------------ moving

// A segment clipped to the canvas, in pixels: the part that can reach pixel
// centres.
struct Segment {
    double ax = 0.0, ay = 0.0;           // clipped start
    double bx = 0.0, by = 0.0;           // clipped end
    double ux = 0.0, uy = 0.0;           // unit direction
    double invUx = 0.0, invUy = 0.0;     // 1 / ux, 1 / uy; 0 where |ux|, |uy| are negligible
    double len = 0.0;                    // clipped length
    double r = 0.0;                      // brush radius
};

// Where the row y = yc meets the capsule (the points within r of the
// segment) and its two end discs.
struct CapsuleRow {
    double lo = 0.0, hi = 0.0;           // the capsule: [lo, hi], empty when lo > hi
    double hA = -1.0, hB = -1.0;         // half chords of the end discs, < 0 when missed
};

// The capsule is convex: its row is the hull of where the row meets the two
// end discs and the band 0 <= t <= len, |s| <= r between them.
CapsuleRow capsuleRow(const Segment& seg, double yc) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    CapsuleRow out;
    out.lo = kInf;
    out.hi = -kInf;
    const double r2 = seg.r * seg.r;
    const double dyA = yc - seg.ay;
    const double dyB = yc - seg.by;
    if (dyA * dyA < r2) {
        out.hA = std::sqrt(r2 - dyA * dyA);
        out.lo = seg.ax - out.hA;
        out.hi = seg.ax + out.hA;
    }
    if (dyB * dyB < r2) {
        out.hB = std::sqrt(r2 - dyB * dyB);
        out.lo = std::min(out.lo, seg.bx - out.hB);
        out.hi = std::max(out.hi, seg.bx + out.hB);
    }
    // With dx = x - ax: t = dx*ux + dyA*uy in [0, len], s = dyA*ux - dx*uy in [-r, r].
    double bandLo = -kInf;
    double bandHi = kInf;
    bool band = true;
    auto limit = [&](double c, double invC, double vLo, double vHi) {   // vLo <= c * dx <= vHi
        if (invC == 0.0) {                                             // c * dx is negligible on any canvas
            band = band && vLo <= 0.0 && vHi >= 0.0;
            return;
        }
        double p = vLo * invC;
        double q = vHi * invC;
        if (c < 0.0) std::swap(p, q);
        bandLo = std::max(bandLo, p);
        bandHi = std::min(bandHi, q);
    };
    limit(seg.ux, seg.invUx, -dyA * seg.uy, seg.len - dyA * seg.uy);
    limit(seg.uy, seg.invUy, dyA * seg.ux - seg.r, dyA * seg.ux + seg.r);
    if (band && bandLo <= bandHi) {
        out.lo = std::min(out.lo, seg.ax + bandLo);
        out.hi = std::max(out.hi, seg.ax + bandHi);
    }
    return out;
}

// Time-within-r of the segment for pixels of one row, times len: the chord
// [t - h, t + h] of the brush disc around the pixel centre, clipped to the
// segment [0, len]:
//     min(t + h, len) - max(t - h, 0) = 2h - max(e + h, 0) - max(h - t, 0)
// with e = t - len measured from the end, so that both corrections are
// computed from small numbers near the ends they belong to. Negative means the
// chord misses the segment. Values at x = x0 + k are evaluated in float from
// double values at x0.
struct RowOverlap {
    float t0, e0, s0, ux, uy, r;

    RowOverlap(const Segment& seg, double yc, int x0) {
        const double dxA = x0 + 0.5 - seg.ax;
        const double dyA = yc - seg.ay;
        t0 = static_cast<float>(dxA * seg.ux + dyA * seg.uy);
        e0 = static_cast<float>((x0 + 0.5 - seg.bx) * seg.ux + (yc - seg.by) * seg.uy);
        s0 = static_cast<float>(dyA * seg.ux - dxA * seg.uy);
        ux = static_cast<float>(seg.ux);
        uy = static_cast<float>(seg.uy);
        r = static_cast<float>(seg.r);
    }
    float operator()(float k) const {
        const float s = s0 - k * uy;
        const float h = std::sqrt(std::max((r - s) * (r + s), 0.0f));
        const float t = t0 + k * ux;
        const float e = e0 + k * ux;
        return 2.0f * h - std::max(e + h, 0.0f) - std::max(h - t, 0.0f);
    }
};

// Adds max(overlap, 0) * amount to the pixels [x0, x1) of a row; widens
// [first, last] to the pixels that got something.
void addOverlaps(const Segment& seg, double yc, float* row, int x0, int x1, const std::array<float, 3>& amount,
                 int& first, int& last) {
    for (int c0 = x0; c0 < x1; c0 += kChunk) {
        const int c1 = std::min(x1, c0 + kChunk);
        const RowOverlap overlap(seg, yc, c0);
        for (int x = c0; x < c1; ++x) {
            const float f = overlap(static_cast<float>(x - c0));
            if (!(f > 0.0f)) continue;
            float* const px = row + 3 * static_cast<std::size_t>(x);
            px[0] += f * amount[0];
            px[1] += f * amount[1];
            px[2] += f * amount[2];
            first = std::min(first, x);
            last = std::max(last, x);
        }
    }
}

// f = overlap / wholeLength; `amount` is the gain divided by the whole length.
void paintSegment(Target& target, const Segment& seg, const std::array<float, 3>& amount) {
    int y0 = 0, y1 = 0;
    centresWithin(std::min(seg.ay, seg.by) - seg.r, std::max(seg.ay, seg.by) + seg.r, target.height, y0, y1);
    // Within r of both ends the chord covers the whole segment: f is constant.
    std::array<float, 3> full{};
    for (std::size_t ch = 0; ch < 3; ++ch) full[ch] = static_cast<float>(seg.len) * amount[ch];
    for (int y = y0; y < y1; ++y) {
        const double yc = y + 0.5;
        const CapsuleRow span = capsuleRow(seg, yc);
        if (!(span.lo <= span.hi)) continue;
        int xs = 0, xe = 0;
        centresWithin(span.lo, span.hi, target.width, xs, xe);
        if (xs >= xe) continue;
        int ls = xe, le = xe;                // the lens within r of both ends
        if (span.hA >= 0.0 && span.hB >= 0.0) {
            const double lensLo = std::max(seg.ax - span.hA, seg.bx - span.hB);
            const double lensHi = std::min(seg.ax + span.hA, seg.bx + span.hB);
            if (lensLo <= lensHi) {
                centresWithin(lensLo, lensHi, target.width, ls, le);
                ls = std::clamp(ls, xs, xe);
                le = std::clamp(le, ls, xe);
                if (ls == le) ls = le = xe;
            }
        }
        float* const row = target.row(y);
        int first = xe, last = xs - 1;       // the pixels that got paint, for the dirty rectangle
        addOverlaps(seg, yc, row, xs, ls, amount, first, last);
        if (ls < le) {
            addConstant(row, ls, le, full);
            first = std::min(first, ls);
            last = std::max(last, le - 1);
        }
        addOverlaps(seg, yc, row, le, xe, amount, first, last);
        if (first <= last) target.mark(first, last + 1, y);
    }
}

// Clips the segment a -> b to the box [x0, x1] x [y0, y1] (Liang-Barsky);
// t0, t1: the kept part as fractions of a -> b.
bool clipSegment(const Vec2& a, const Vec2& b, double x0, double y0, double x1, double y1, double& t0, double& t1) {
    const Vec2 d = b - a;
    t0 = 0.0;
    t1 = 1.0;
    const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
    const double q[4] = {a.x() - x0, x1 - a.x(), a.y() - y0, y1 - a.y()};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0) return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0.0) {
            t0 = std::max(t0, t);
        } else {
            t1 = std::min(t1, t);
        }
        if (t0 > t1) return false;
    }
    return true;
}

// LED colour of a pigment mix: 1 - alpha with half the white removed, then
// normalised so the brightest channel is 1 (see canvas.hpp).
std::array<double, 3> ledColour(const Cmy& alpha) {
    std::array<double, 3> rgb{};
    for (std::size_t i = 0; i < 3; ++i) rgb[i] = 1.0 - alpha[i];
    const double hiC = std::max({rgb[0], rgb[1], rgb[2]});
    const double loC = std::min({rgb[0], rgb[1], rgb[2]});
    const double white = 0.5 * loC;
    if (hiC - white <= 1e-12) return {0.0, 0.0, 0.0};
    for (double& v : rgb) v = (v - white) / (hiC - white);
    return rgb;
}

double clamp01(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }   // NaN -> 0

}  // namespace

Canvas::Canvas(const CanvasSpec& spec) : m_spec(spec) {
    const double w = spec.area.width();
    const double h = spec.area.height();
    if (spec.widthPx < 1 || spec.heightPx < 1) {
        throw InputError("", "canvas", "size must be at least 1 x 1 pixels, got " +
                                           std::to_string(spec.widthPx) + " x " +
                                           std::to_string(spec.heightPx));
    }
    if (static_cast<double>(spec.widthPx) * static_cast<double>(spec.heightPx) > kMaxPixels) {
        throw InputError("", "canvas", "size " + std::to_string(spec.widthPx) + " x " +
                                           std::to_string(spec.heightPx) +
                                           " is over the limit of 2^28 pixels");
    }
    if (!std::isfinite(w) || !std::isfinite(h) || !(w > 0.0) || !(h > 0.0) ||
        !std::isfinite(spec.area.min.x()) || !std::isfinite(spec.area.min.y())) {
        throw InputError("", "canvas", "the painted area must have a finite, positive size, got " +
                                           std::to_string(w) + " x " + std::to_string(h) + " m");
    }
    const double expectedHeight = std::round(spec.widthPx * h / w);
    if (std::abs(spec.heightPx - expectedHeight) > 1.0) {
        throw InputError("", "canvas",
                         "size " + std::to_string(spec.widthPx) + " x " + std::to_string(spec.heightPx) +
                             " px does not match the aspect of the area (" + std::to_string(w) + " x " +
                             std::to_string(h) + " m): expected a height of " +
                             std::to_string(static_cast<long long>(expectedHeight)) + " px");
    }
    m_pxPerM = spec.widthPx / w;
    m_buffer.resize(3 * static_cast<std::size_t>(spec.widthPx) * static_cast<std::size_t>(spec.heightPx));
    clear();
}

namespace {

// The bounds of both (an empty one adds nothing).
void unite(PixelRect& into, const PixelRect& rect) {
    if (rect.empty()) return;
    if (into.empty()) {
        into = rect;
        return;
    }
    into.x0 = std::min(into.x0, rect.x0);
    into.y0 = std::min(into.y0, rect.y0);
    into.x1 = std::max(into.x1, rect.x1);
    into.y1 = std::max(into.y1, rect.y1);
}

}  // namespace

void Canvas::addDirty(int brush, const PixelRect& rect) {
    if (rect.empty()) return;
    const auto i = static_cast<std::size_t>(brush);
    if (i >= m_dirty.size()) m_dirty.resize(i + 1);
    unite(m_dirty[i], rect);
}

void Canvas::clear() {
    std::fill(m_buffer.begin(), m_buffer.end(), 0.0f);
    m_allDirty = true;
}

void Canvas::liftBrush(int brush) { SP_ASSERT(brush >= 0, "brush index must not be negative"); }

Vec2 Canvas::toPixels(const Vec2& metres) const {
    return {(metres.x() - m_spec.area.min.x()) * m_pxPerM, (m_spec.area.max.y() - metres.y()) * m_pxPerM};
}

void Canvas::stroke(int brush, const Vec2& from, const Vec2& to, const Cmy& colour, double widthM,
                    double dose) {
    SP_ASSERT(brush >= 0, "brush index must not be negative");
    if (!(widthM > 0.0) || !std::isfinite(widthM) || !(dose > 0.0) || !std::isfinite(dose)) return;
    const Vec2 a = toPixels(from);
    const Vec2 b = toPixels(to);
    if (!a.allFinite() || !b.allFinite()) return;
    const double radius = 0.5 * widthM * m_pxPerM;
    if (!(radius > 0.0)) return;
    const double r = std::clamp(radius, kMinRadiusPx, kMaxRadiusPx);
    const double scale = std::min(1.0, radius / kMinRadiusPx);

    Target target;
    target.buffer = m_buffer.data();
    target.width = m_spec.widthPx;
    target.height = m_spec.heightPx;
    std::array<double, 3> perChannel{};
    if (m_spec.mode == Mode::Paint) {
        for (std::size_t i = 0; i < 3; ++i) perChannel[i] = clamp01(colour[i]);
    } else {
        perChannel = ledColour(Cmy{clamp01(colour[0]), clamp01(colour[1]), clamp01(colour[2])});
    }
    bool any = false;
    for (std::size_t i = 0; i < 3; ++i) {
        target.gain[i] = static_cast<float>(std::min(dose * scale * perChannel[i], kMaxGain));
        any = any || target.gain[i] > 0.0f;
    }
    if (!any) return;

    const double length = (b - a).norm();
    if (!std::isfinite(length)) return;      // beyond any canvas: f would be ~0 everywhere
    if (length < kStillPx) {
        paintDisc(target, b.x(), b.y(), r);
    } else {
        // Segment points farther than r from every pixel centre change nothing.
        const double reach = r + 1.0;
        double t0 = 0.0, t1 = 1.0;
        if (!clipSegment(a, b, 0.5 - reach, 0.5 - reach, m_spec.widthPx - 0.5 + reach,
                         m_spec.heightPx - 0.5 + reach, t0, t1)) {
            return;
        }
        const Vec2 d = b - a;
        Segment seg;
        seg.ax = a.x() + t0 * d.x();
        seg.ay = a.y() + t0 * d.y();
        seg.bx = a.x() + t1 * d.x();
        seg.by = a.y() + t1 * d.y();
        seg.ux = d.x() / length;
        seg.uy = d.y() / length;
        seg.invUx = std::abs(seg.ux) < 1e-12 ? 0.0 : 1.0 / seg.ux;
        seg.invUy = std::abs(seg.uy) < 1e-12 ? 0.0 : 1.0 / seg.uy;
        seg.len = (t1 - t0) * length;
        seg.r = r;
        std::array<float, 3> amount{};
        for (std::size_t i = 0; i < 3; ++i) amount[i] = static_cast<float>(double{target.gain[i]} / length);
        paintSegment(target, seg, amount);
    }
    addDirty(brush, target.changed);
}

std::array<float, 3> Canvas::linearRgb(int x, int y) const {
    SP_ASSERT(x >= 0 && x < m_spec.widthPx && y >= 0 && y < m_spec.heightPx, "pixel outside the canvas");
    const float* px = m_buffer.data() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(m_spec.widthPx) +
                                             static_cast<std::size_t>(x));
    if (m_spec.mode == Mode::Paint) return {std::exp(-px[0]), std::exp(-px[1]), std::exp(-px[2])};
    return {1.0f - std::exp(-px[0]), 1.0f - std::exp(-px[1]), 1.0f - std::exp(-px[2])};
}

Image8 Canvas::toImage() const {
    Image8 image;
    image.width = m_spec.widthPx;
    image.height = m_spec.heightPx;
    image.rgb.resize(m_buffer.size());
    if (m_spec.mode == Mode::Paint) {
        for (std::size_t i = 0; i < m_buffer.size(); ++i) {
            image.rgb[i] = linearToSrgb8(static_cast<double>(std::exp(-m_buffer[i])));
        }
    } else {
        for (std::size_t i = 0; i < m_buffer.size(); ++i) {
            image.rgb[i] = linearToSrgb8(static_cast<double>(1.0f - std::exp(-m_buffer[i])));
        }
    }
    return image;
}

PixelRect Canvas::takeDirty() {
    PixelRect out;
    if (m_allDirty) {
        out = PixelRect{0, 0, m_spec.widthPx, m_spec.heightPx};
    } else {
        for (const auto& d : m_dirty) unite(out, d);
    }
    m_allDirty = false;
    std::fill(m_dirty.begin(), m_dirty.end(), PixelRect{});
    return out;
}

bool Canvas::takeDirty(std::vector<PixelRect>& perBrush) {
    perBrush.assign(m_dirty.begin(), m_dirty.end());
    std::fill(m_dirty.begin(), m_dirty.end(), PixelRect{});
    const bool all = m_allDirty;
    m_allDirty = false;
    return all;
}

}  // namespace swarmpaint::canvas
