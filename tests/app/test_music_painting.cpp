// A piece's character shows in its painting: a generated minor-key
// progression comes out mostly blue / purple, a major one yellow / green
// (issue 4's check, through the whole chain: MIDI -> analysis -> functions ->
// emotions -> Plutchik colours -> densities -> swarm -> paint).
#include "swarmpaint/app/music_run.hpp"
#include "swarmpaint/mapping/palette.hpp"
#include "swarmpaint/music/analyzer.hpp"
#include "swarmpaint/music/midi_file.hpp"
#include "swarmpaint/sim/assets.hpp"
#include "swarmpaint/sim/scenario.hpp"

#include "testing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace swarmpaint::app {
namespace {

// Block chords with the bass an octave below, 2 s each (60 BPM), repeated.
music::MidiFile progression(const std::vector<std::vector<int>>& chords, double seconds) {
    music::MidiFile m;
    m.tempos.push_back({0.0, 0, 1000000.0});
    double t = 0.0;
    for (std::size_t k = 0; t < seconds; ++k) {
        const auto& c = chords[k % chords.size()];
        m.notes.push_back({t, t + 1.95, c[0] - 12, 80, 0, 0});
        for (int p : c) m.notes.push_back({t, t + 1.95, p, 70, 0, 0});
        t += 2.0;
    }
    m.duration = t;
    return m;
}

struct HueShares {
    double bluePurple = 0.0;     // hue 190..330 degrees
    double yellowGreen = 0.0;    // hue 40..170 degrees
    double painted = 0.0;        // share of pixels with visible colour
};

// Shares of the painted colour (each pixel weighted by its saturation x
// darkness, so faint haze counts little) in two hue bands.
HueShares hueShares(const canvas::Image8& image) {
    double total = 0.0, blue = 0.0, yellow = 0.0;
    std::size_t painted = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const auto* p = image.pixel(x, y);
            const mapping::Hsv hsv = mapping::toHsv({p[0] / 255.0, p[1] / 255.0, p[2] / 255.0});
            const double w = hsv.saturation;
            if (w < 0.08) continue;
            ++painted;
            total += w;
            if (hsv.hue >= 190.0 && hsv.hue <= 330.0) blue += w;
            if (hsv.hue >= 40.0 && hsv.hue <= 170.0) yellow += w;
        }
    }
    HueShares s;
    if (total > 0.0) {
        s.bluePurple = blue / total;
        s.yellowGreen = yellow / total;
    }
    s.painted = static_cast<double>(painted) / (static_cast<double>(image.width) * image.height);
    return s;
}

HueShares paint(const music::MidiFile& midi, int setup) {
    const music::Analysis analysis = music::analyseMidi(midi);
    sim::Scenario s;
    s.canvasWidthPx = 160;
    sim::applySetup(s, sim::loadSetup(setup));
    s.duration = analysis.duration;
    mapping::MusicPainter painter(mapping::MappingSettings{},
                                  bundledPalette(), s.canvas);
    painter.setMusic(analysis);
    MusicRun run(s, painter);
    run.runUntil(s.duration);
    return hueShares(run.simulation().canvas().toImage());
}

// i V7 i i iv i V7 i in A minor (minor tonic: grief, sadness, anger;
// seventh: rage, grief, disgust; iv is natural minor: vigilance,
// aggressiveness), against I IV I V in C major (major tonic: serenity,
// acceptance, trust; subdominant: joy, admiration, serenity; dominant: joy,
// ecstasy, amazement). Table II paints the natural-minor chords orange and red,
// so a minor piece is blue / purple where the tonic rules.
const std::vector<std::vector<int>> kMinor = {{57, 60, 64}, {56, 62, 64, 68}, {57, 60, 64}, {57, 60, 64},
                                              {62, 65, 69}, {57, 60, 64}, {56, 62, 64, 68}, {57, 60, 64}};
const std::vector<std::vector<int>> kMajor = {{60, 64, 67}, {65, 69, 72}, {60, 64, 67}, {67, 71, 74}};

TEST(MusicPainting, MinorPaintsBluePurpleAndMajorYellowGreen) {
    for (const int setup : {3, 9}) {
        SCOPED_TRACE("setup " + std::to_string(setup));
        const HueShares minor = paint(progression(kMinor, 40.0), setup);
        const HueShares major = paint(progression(kMajor, 40.0), setup);
        std::printf("setup %d: minor blue/purple %.2f yellow/green %.2f painted %.2f | major blue/purple %.2f "
                    "yellow/green %.2f painted %.2f\n",
                    setup, minor.bluePurple, minor.yellowGreen, minor.painted, major.bluePurple, major.yellowGreen,
                    major.painted);
        EXPECT_GT(minor.painted, 0.1);
        EXPECT_GT(major.painted, 0.1);
        EXPECT_GT(minor.bluePurple, 0.5);
        EXPECT_GT(major.yellowGreen, 0.5);
        EXPECT_GT(minor.bluePurple, 2.0 * major.bluePurple);
        EXPECT_GT(major.yellowGreen, 2.0 * minor.yellowGreen);
    }
}

}  // namespace
}  // namespace swarmpaint::app
