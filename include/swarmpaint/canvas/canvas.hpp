#pragma once
// The CPU pigment buffer the robots paint on.
//
// The paint model is time-based, like an airbrush or a long-exposure photo of
// a moving LED: while a brush is over a pixel it lays paint (or light) at a
// constant rate, so a pixel's total is the rate times the time it spent under
// the brush. Paint builds up where robots linger; a robot passing fast leaves
// a lighter stroke. Brushes have no memory: the picture depends only on where
// the brushes were and for how long, not on how their paths are cut into
// segments (up to float rounding).
//
// The buffer holds, per pixel and channel, an additive dimensionless amount:
// - Paint mode: optical density D (0 = white paper). Cyan, magenta and yellow
//   pigment absorb red, green and blue: the linear-RGB reflectance is
//   R = exp(-D_C), G = exp(-D_M), B = exp(-D_Y).
// - Light mode: exposure E (0 = black) of R, G and B, shown tone-mapped as
//   1 - exp(-E) per channel (E = 1 shows as 0.632 linear).
//
// stroke(brush, from, to, alpha, w, dose) is one time step of a brush, a disc
// of radius r = w/2 whose centre moves from -> to at constant speed. `dose`
// (dimensionless: optical density, in light mode exposure, per fraction of
// the step's time; >= 0, no upper limit) is what the brush lays on a pixel it
// covers for the whole step; the caller passes dose = flowRate * dt, with
// flowRate the density laid per second under the brush. A pixel gets
// dose * f, with f in [0, 1] the fraction of the step its centre spent
// within r of the brush centre:
//     f = (length of the part of from->to within distance r of the pixel
//          centre) / (length of from->to),
//     paint: D_C += dose*f*alpha_C,  D_M += dose*f*alpha_M,  D_Y += dose*f*alpha_Y,
//     light: E += dose*f*led(alpha)  (per channel, led() below).
// A path split into pieces, each with a dose in proportion to its duration,
// therefore paints the same as the whole path. Across a long straight stroke
// of length L, at distance d from its line, f = 2*sqrt(r^2 - d^2) / L: a soft
// elliptical profile that is its own anti-aliasing (steep only at its edge:
// half a pixel inside, it is already 0.2 of its peak for r = 25 px).
// A step shorter than the brush has hard sides (f = 1 within r of both ends);
// the softness comes from the sum of many steps.
//
// Details of this implementation (the numbers the tests check), in pixels
// (x right, y down, pixel centres at +0.5):
// - f of the pixel centred at q, with a, b the segment's ends, L = |b - a|,
//   u = (b - a) / L, t = (q - a).u and d2 = |q - a|^2 - t^2: f = 0 when
//   d2 >= r^2, else with h = sqrt(r^2 - d2)
//       f = (clamp(t + h, 0, L) - clamp(t - h, 0, L)) / L.
// - A segment shorter than 1e-3 px (a brush standing still) paints the
//   anti-aliased disc at `to`: f = clamp(r - dist + 0.5, 0, 1), dist the
//   distance from the pixel centre to `to`.
// - Thin brushes: when r < 0.75 px, f is computed with r = 0.75 px and scaled
//   by r / 0.75, so a hairline fades instead of breaking up. Radii over
//   10^6 px are taken as 10^6 px, and dose * alpha over 10^30 as 10^30.
// - LED colour (light mode): start from 1 - alpha per channel (R, G, B from
//   C, M, Y), subtract half of the smallest channel (half of the white in it)
//   and rescale so the largest channel is 1: (0, 1, 1) stays cyan,
//   (0.5, 1, 1) becomes (1/3, 1, 1), greys become white. LEDs always shine at
//   full brightness (the dose sets the amount); alpha = (1, 1, 1) gives no light.
// - Parts of a segment outside the canvas are dropped; f stays relative to
//   the whole segment's length. Only pixels whose centres can be within r of
//   the segment are visited.
// - Segments with a non-finite coordinate, width or dose paint nothing, and
//   so do width <= 0 and dose <= 0. Colour components are clamped to [0, 1].
//   A negative brush index is a programming error (SP_ASSERT).

#include "swarmpaint/canvas/image.hpp"
#include "swarmpaint/core/types.hpp"

#include <array>
#include <vector>

namespace swarmpaint::canvas {

enum class Mode { Paint, Light };

struct CanvasSpec {
    int widthPx = 1024;                  // pixels
    int heightPx = 1024;                 // pixels
    Rect area;                           // the painted region in metres; maps onto the pixels
    Mode mode = Mode::Paint;
};

// A rectangle of pixels [x0, x1) × [y0, y1); empty when x0 >= x1 or y0 >= y1.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x0 >= x1 || y0 >= y1; }
};

class Canvas {
public:
    // Throws InputError for a size < 1 pixel, more than 2^28 pixels, an area of
    // zero, negative or non-finite size, or a height that does not match the
    // area's aspect: heightPx must be round(widthPx * area.height / area.width)
    // within 1 pixel. pixelsPerMetre() = widthPx / area.width(), used for x and y.
    explicit Canvas(const CanvasSpec& spec);

    const CanvasSpec& spec() const { return m_spec; }
    double pixelsPerMetre() const { return m_pxPerM; }

    // One time step of brush `brush` (>= 0, one per robot) moving from -> to
    // (metres) at constant speed, as described above. `colour` is the pigment
    // mix alpha (C, M, Y in [0, 1]), `widthM` the brush width w in metres,
    // `dose` the optical density (paint) or exposure (light) laid on a pixel
    // covered for the whole step (flowRate * dt; >= 0, no upper limit).
    // A zero-length segment is a brush standing still: a disc of dose * alpha.
    // Painting does not depend on `brush`; only the dirty rectangles are kept per brush.
    void stroke(int brush, const Vec2& from, const Vec2& to, const Cmy& colour, double widthM,
                double dose);

    // Ends the current stroke of `brush`. A no-op: brushes have no memory, so
    // successive segments never depend on each other.
    void liftBrush(int brush);

    // Back to white paper (paint) or black (light).
    void clear();

    // Linear-RGB value of a pixel (row 0 at the top), each channel in [0, 1]:
    // the reflectance exp(-D) (paint) or the tone-mapped exposure 1 - exp(-E) (light).
    std::array<float, 3> linearRgb(int x, int y) const;

    // The picture as 8-bit sRGB of linearRgb().
    Image8 toImage() const;

    // Pixels changed since the last call to takeDirty() (for texture uploads).
    // A new or cleared canvas is dirty all over.
    PixelRect takeDirty();
    // The same per brush: perBrush[i] is the bounds of the pixels brush i
    // changed (empty if none; sized to the highest brush that painted).
    // Returns true when the canvas is dirty all over (new or cleared). Either
    // form of takeDirty() takes what both report.
    bool takeDirty(std::vector<PixelRect>& perBrush);

    // Metres -> pixel coordinates (continuous; pixel centres at +0.5; y down).
    Vec2 toPixels(const Vec2& metres) const;

private:
    void addDirty(int brush, const PixelRect& rect);

    CanvasSpec m_spec;
    double m_pxPerM = 1.0;
    std::vector<float> m_buffer;         // 3 floats per pixel, row-major: density D (paint) or exposure E (light)
    std::vector<PixelRect> m_dirty;      // per brush, since the last takeDirty()
    bool m_allDirty = true;              // new or cleared since the last takeDirty()
};

}  // namespace swarmpaint::canvas
