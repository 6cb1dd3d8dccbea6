#include "frames.hpp"

#include "swarmpaint/core/assert.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace swarmpaint::app {
namespace {

cv::Mat asMat(canvas::Image8& image) { return cv::Mat(image.height, image.width, CV_8UC3, image.rgb.data()); }

}  // namespace

canvas::Image8 paintingWithRobots(const sim::Simulation& sim) {
    canvas::Image8 image = sim.canvas().toImage();
    cv::Mat mat = asMat(image);   // RGB order: colours below are given as (R, G, B)
    const auto& spec = sim.canvas().spec();
    const double pxPerMetre = spec.widthPx / sim.scenario().canvas.width();
    const int radius = std::max(2, static_cast<int>(std::lround(sim.scenario().robotRadius * pxPerMetre)));
    const auto& poses = sim.poses();
    const auto& coverage = sim.coverage();
    const int shift = 4;   // sub-pixel precision for OpenCV's drawing: 1/16 px
    const double scale = 1 << shift;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const Vec2 p = sim.canvas().toPixels(poses[i].position);
        Cmy alpha{0.0, 0.0, 0.0};
        if (i < coverage.size()) alpha = coverage[i].alpha;
        // The robot's paint as a colour: each pigment takes away its complement.
        const cv::Scalar fill(255.0 * (1.0 - alpha[0]), 255.0 * (1.0 - alpha[1]), 255.0 * (1.0 - alpha[2]));
        const cv::Point centre(static_cast<int>(std::lround(p.x() * scale)), static_cast<int>(std::lround(p.y() * scale)));
        cv::circle(mat, centre, radius << shift, fill, cv::FILLED, cv::LINE_AA, shift);
        cv::circle(mat, centre, radius << shift, cv::Scalar(30, 30, 30), std::max(1, radius / 5), cv::LINE_AA, shift);
        // Heading: pixel y grows downwards, the simulation's y upwards.
        const double h = poses[i].heading;
        const cv::Point tip(centre.x + static_cast<int>(std::lround(std::cos(h) * radius * scale)),
                            centre.y - static_cast<int>(std::lround(std::sin(h) * radius * scale)));
        cv::line(mat, centre, tip, cv::Scalar(30, 30, 30), std::max(1, radius / 5), cv::LINE_AA, shift);
    }
    return image;
}

namespace {

// Writes `text` at `origin` in at most `maxWidth` pixels: at `scale`, or
// smaller down to a legible floor, and beyond that without its last words,
// so that labels of small tiles do not run into their neighbours.
void putFittedText(cv::Mat& mat, std::string text, cv::Point origin, int maxWidth, double scale, int thickness,
                   const cv::Scalar& ink) {
    constexpr double kSmallest = 0.3;   // Hershey scale: about 7 px capitals
    const auto width = [&](const std::string& t, double s) {
        int baseline = 0;
        return cv::getTextSize(t, cv::FONT_HERSHEY_SIMPLEX, s, thickness, &baseline).width;
    };
    const int full = width(text, scale);
    if (full > maxWidth && full > 0) scale = std::min(scale, std::max(kSmallest, scale * maxWidth / full));
    bool cut = false;
    while (text.size() > 1 && width(text, scale) > maxWidth) {
        // The last word, or the last letter of a single long one.
        const auto space = text.find_last_of(' ');
        text.erase(space == std::string::npos || space == 0 ? text.size() - 1 : space);
        while (!text.empty() && (text.back() == ':' || text.back() == ',')) text.pop_back();
        cut = true;
    }
    // A bracket left open by the cut ("piece.mid  (D") goes with what it opened.
    const auto open = text.rfind('(');
    if (cut && open != std::string::npos && open > 0 && text.find(')', open) == std::string::npos) {
        text.erase(open);
        while (!text.empty() && text.back() == ' ') text.pop_back();
    }
    cv::putText(mat, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, ink, thickness, cv::LINE_AA);
}

}  // namespace

canvas::Image8 contactSheet(const std::vector<canvas::Image8>& tiles, const std::vector<std::string>& labels,
                            int columns, const std::string& title) {
    SP_ASSERT(!tiles.empty() && tiles.size() == labels.size() && columns > 0, "contact sheet needs labelled tiles");
    const int tw = tiles[0].width;
    const int th = tiles[0].height;
    const int gap = std::max(8, tw / 32);
    const double fontScale = std::max(0.4, tw / 640.0);
    const int strip = static_cast<int>(std::lround(34 * fontScale));
    const int titleStrip = title.empty() ? 0 : static_cast<int>(std::lround(48 * fontScale));
    const int count = static_cast<int>(tiles.size());
    const int cols = std::min(columns, count);
    const int rows = (count + cols - 1) / cols;
    canvas::Image8 sheet;
    sheet.width = gap + cols * (tw + gap);
    sheet.height = titleStrip + gap + rows * (th + strip + gap);
    sheet.rgb.assign(static_cast<std::size_t>(sheet.width) * sheet.height * 3, 255);
    cv::Mat mat = asMat(sheet);
    const cv::Scalar ink(40, 40, 40);
    if (!title.empty()) {
        putFittedText(mat, title, cv::Point(gap, titleStrip - static_cast<int>(14 * fontScale)), sheet.width - 2 * gap,
                      1.1 * fontScale, std::max(1, static_cast<int>(2 * fontScale)), ink);
    }
    for (int k = 0; k < count; ++k) {
        const auto& tile = tiles[static_cast<std::size_t>(k)];
        SP_ASSERT(tile.width == tw && tile.height == th, "contact sheet tiles differ in size");
        const int x = gap + (k % cols) * (tw + gap);
        const int y = titleStrip + gap + (k / cols) * (th + strip + gap);
        canvas::Image8 copy = tile;
        asMat(copy).copyTo(mat(cv::Rect(x, y, tw, th)));
        cv::rectangle(mat, cv::Rect(x - 1, y - 1, tw + 2, th + 2), cv::Scalar(180, 180, 180), 1);
        putFittedText(mat, labels[static_cast<std::size_t>(k)], cv::Point(x, y + th + strip - static_cast<int>(10 * fontScale)),
                      tw + gap / 2, 0.7 * fontScale, std::max(1, static_cast<int>(1.5 * fontScale)), ink);
    }
    return sheet;
}

}  // namespace swarmpaint::app

namespace swarmpaint::app {

mapping::Srgb mixColour(std::span<const mapping::Emotion> emotions, const mapping::Palette& palette) {
    if (emotions.empty()) return {1.0, 1.0, 1.0};
    Cmy sum{0.0, 0.0, 0.0};
    for (const auto e : emotions) {
        const Cmy c = palette.cmy(e);
        for (std::size_t p = 0; p < 3; ++p) sum[p] += c[p] / static_cast<double>(emotions.size());
    }
    return {1.0 - sum[0], 1.0 - sum[1], 1.0 - sum[2]};
}

canvas::Image8 chordWheelPicture(const mapping::MappingSettings& settings, const mapping::Palette& palette,
                                 const music::Key& key, int sizePx) {
    canvas::Image8 image;
    image.width = image.height = sizePx;
    image.rgb.assign(static_cast<std::size_t>(sizePx) * sizePx * 3, 255);
    cv::Mat mat = asMat(image);
    const Rect area{Vec2::Zero(), Vec2(20.0, 20.0)};
    const double scale = sizePx / area.width();
    auto px = [&](const Vec2& m) { return cv::Point2d(m.x() * scale, (area.height() - m.y()) * scale); };
    const cv::Point2d centre = px(Vec2(10.0, 10.0));
    const cv::Scalar grey(200, 200, 200), ink(40, 40, 40);
    for (const auto ring : {mapping::WheelRing::Major, mapping::WheelRing::Minor, mapping::WheelRing::Other}) {
        const int r = static_cast<int>(std::lround(settings.wheel.radiusMetres(ring, area) * scale));
        cv::circle(mat, centre, r, grey, 1, cv::LINE_AA);
    }
    cv::rectangle(mat, cv::Rect(0, 0, sizePx, sizePx), grey, 2);
    const double font = sizePx / 1900.0;
    const int dot = std::max(6, sizePx / 27);
    using Q = music::ChordQuality;
    // The chords drawn: on each ring the 12 of one quality (aug shares the
    // outer ring with dim, so it is left out of the picture).
    for (const Q quality : {Q::Maj, Q::Min, Q::Dim}) {
        for (int root = 0; root < 12; ++root) {
            const music::Chord chord{root, quality, -1};
            const auto place = mapping::wheelPlace(chord);
            const Vec2 m = settings.wheel.position(*place, area);
            const auto function = music::classify(chord, key);
            const mapping::Srgb c = mixColour(mapping::emotionsOf(function), palette);
            const cv::Point2d p = px(m);
            cv::circle(mat, p, dot, cv::Scalar(255 * c.r, 255 * c.g, 255 * c.b), cv::FILLED, cv::LINE_AA);
            cv::circle(mat, p, dot, ink, 1, cv::LINE_AA);
            // Short names inside the dots: C, Am, Bdim (Harte: C:maj, A:min, B:dim).
            std::string name(music::pitchClassName(root));
            if (quality == Q::Min) name += "m";
            if (quality == Q::Dim) name += "dim";
            int baseline = 0;
            const cv::Size text = cv::getTextSize(name, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline);
            const double luma = 0.3 * c.r + 0.59 * c.g + 0.11 * c.b;
            cv::putText(mat, name, cv::Point(static_cast<int>(p.x - text.width / 2.0), static_cast<int>(p.y + text.height / 2.0)),
                        cv::FONT_HERSHEY_SIMPLEX, font, luma > 0.5 ? ink : cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
        }
    }
    const std::string title = "chord wheel, colours read in " + music::toString(key);
    cv::putText(mat, title, cv::Point(sizePx / 40, sizePx - sizePx / 40), cv::FONT_HERSHEY_SIMPLEX, 1.4 * font, ink, 1,
                cv::LINE_AA);
    return image;
}

}  // namespace swarmpaint::app
