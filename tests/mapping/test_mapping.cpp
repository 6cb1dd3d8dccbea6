// The music -> painting mapping: Table II, the palette, the chord wheel,
// tempo -> L and the densities' motion over time.
#include "swarmpaint/mapping/chord_wheel.hpp"
#include "swarmpaint/mapping/emotion.hpp"
#include "swarmpaint/mapping/music_painter.hpp"
#include "swarmpaint/mapping/palette.hpp"
#include "swarmpaint/mapping/settings.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/json_keys.hpp"

#include "testing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

namespace swarmpaint::mapping {
namespace {

using music::HarmonicFunction;

Palette bundledPalette() {
    return loadPalette((swarmpaint::testing::sourcePath("..") / "assets/palettes/plutchik.json").string());
}

std::vector<std::string> names(std::span<const Emotion> emotions) {
    std::vector<std::string> out;
    for (const Emotion e : emotions) out.emplace_back(emotionName(e));
    return out;
}

// ------------------------------------------------------------------ Table II

TEST(TableII, EveryRowAsThePaperWritesIt) {
    using V = std::vector<std::string>;
    const std::map<HarmonicFunction, V> table = {
        {HarmonicFunction::MajorTonic, V{"serenity", "acceptance", "trust"}},
        {HarmonicFunction::MinorTonic, V{"grief", "sadness", "anger"}},
        {HarmonicFunction::NaturalMinor, V{"vigilance", "aggressiveness"}},
        {HarmonicFunction::Dominant, V{"joy", "ecstasy", "amazement"}},
        {HarmonicFunction::Seventh, V{"rage", "grief", "disgust"}},
        {HarmonicFunction::SecondaryDominant, V{"surprise", "bittersweet"}},
        {HarmonicFunction::MajorSubdominant, V{"joy", "admiration", "serenity"}},
        {HarmonicFunction::MajorSubdominantSeventh, V{"pensiveness", "sadness", "yearning"}},
        {HarmonicFunction::AddedSixthMajor, V{"love", "trust", "acceptance"}},
        {HarmonicFunction::AddedSixthMinor, V{"grief", "sadness", "remorse"}},
        {HarmonicFunction::NeapolitanSixth, V{"grief", "sadness", "pensiveness"}},
        {HarmonicFunction::DiminishedSeventh, V{"fear", "despair", "terror"}},
        {HarmonicFunction::Augmented, V{"amazement", "surprise", "ecstasy"}},
        {HarmonicFunction::MinorSixth, V{"fear", "anxiety", "apprehension"}},
        {HarmonicFunction::None, V{}},
    };
    ASSERT_EQ(table.size(), music::kHarmonicFunctions.size());
    for (const auto f : music::kHarmonicFunctions) {
        EXPECT_EQ(names(emotionsOf(f)), table.at(f)) << music::functionId(f);
    }
}

TEST(Emotions, NamesRoundTripAndPetalsAreConsistent) {
    std::set<std::string> seen;
    for (const Emotion e : allEmotions()) {
        const std::string name(emotionName(e));
        EXPECT_TRUE(seen.insert(name).second) << name;
        EXPECT_EQ(parseEmotion(name), e);
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(kEmotionCount));
    EXPECT_FALSE(parseEmotion("happiness"));
    EXPECT_EQ(petalOf(Emotion::Grief), Petal::Sadness);
    EXPECT_EQ(intensityOf(Emotion::Grief), Intensity::Intense);
    EXPECT_EQ(intensityOf(Emotion::Pensiveness), Intensity::Mild);
    EXPECT_EQ(petalOf(Emotion::Vigilance), Petal::Anticipation);
    ASSERT_TRUE(dyadPetals(Emotion::Love));
    EXPECT_EQ((*dyadPetals(Emotion::Love))[1], Petal::Trust);
    EXPECT_FALSE(dyadPetals(Emotion::Joy));
}

// -------------------------------------------------------------------- palette

// The conventional hue of each petal (harmony.md), degrees, and how far an
// entry may stray from it.
double petalHue(Petal p) {
    switch (p) {
        case Petal::Joy: return 55;          // yellow
        case Petal::Trust: return 90;        // yellow-green
        case Petal::Fear: return 135;        // green
        case Petal::Surprise: return 190;    // cyan / light blue
        case Petal::Sadness: return 225;     // blue
        case Petal::Disgust: return 285;     // purple
        case Petal::Anger: return 0;         // red
        case Petal::Anticipation: return 30; // orange
    }
    return 0;
}
double hueDistance(double a, double b) {
    const double d = std::fabs(std::fmod(a - b + 540.0, 360.0) - 180.0);
    return d;
}

TEST(Palette, EveryPetalEmotionHasItsPetalsHueAndIntensityOrder) {
    const Palette palette = bundledPalette();
    for (const Emotion e : allEmotions()) {
        SCOPED_TRACE(std::string(emotionName(e)));
        EXPECT_FALSE(palette.entry(e).source.empty());
        if (isDyad(e)) continue;
        const Hsv hsv = toHsv(palette.srgb(e));
        EXPECT_LT(hueDistance(hsv.hue, petalHue(petalOf(e))), 15.0) << hsv.hue;
    }
    // Intense = most saturated and darkest, mild = palest.
    for (int petal = 0; petal < kPetalCount; ++petal) {
        const auto intense = toHsv(palette.srgb(static_cast<Emotion>(3 * petal)));
        const auto basic = toHsv(palette.srgb(static_cast<Emotion>(3 * petal + 1)));
        const auto mild = toHsv(palette.srgb(static_cast<Emotion>(3 * petal + 2)));
        EXPECT_GT(intense.saturation, basic.saturation);
        EXPECT_GT(basic.saturation, mild.saturation);
        EXPECT_LE(intense.value, basic.value);
    }
}

TEST(Palette, DyadsBlendTheirTwoPetalsInCmy) {
    const Palette palette = bundledPalette();
    for (const Emotion e : allEmotions()) {
        if (!isDyad(e)) continue;
        SCOPED_TRACE(std::string(emotionName(e)));
        const auto [a, b] = *dyadPetals(e);
        const Cmy ca = palette.cmy(static_cast<Emotion>(3 * static_cast<int>(a) + 1));
        const Cmy cb = palette.cmy(static_cast<Emotion>(3 * static_cast<int>(b) + 1));
        const Cmy c = palette.cmy(e);
        for (int p = 0; p < 3; ++p) {
            const auto i = static_cast<std::size_t>(p);
            EXPECT_NEAR(c[i], 0.5 * (ca[i] + cb[i]), 1.0 / 255.0 + 1e-9);
        }
    }
}

TEST(Palette, CmyIsTheComplementOfSrgb) {
    const Palette palette = bundledPalette();
    const Srgb rgb = palette.srgb(Emotion::Anger);
    const Cmy cmy = palette.cmy(Emotion::Anger);
    EXPECT_DOUBLE_EQ(cmy[0], 1.0 - rgb.r);
    EXPECT_DOUBLE_EQ(cmy[1], 1.0 - rgb.g);
    EXPECT_DOUBLE_EQ(cmy[2], 1.0 - rgb.b);
    // Anger is red: little cyan, much magenta and yellow.
    EXPECT_LT(cmy[0], 0.1);
    EXPECT_GT(cmy[1], 0.7);
    EXPECT_GT(cmy[2], 0.7);
}

TEST(Palette, BadFilesAreNamedClearly) {
    auto message = [](const std::string& text) {
        try {
            parsePalette(text, "p.json");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("{").find("p.json: not valid JSON"), std::string::npos);
    EXPECT_NE(message(R"({"emotions": []})").find("no colour for 'ecstasy'"), std::string::npos);
    EXPECT_NE(message(R"({"emotions": [{"emotion": "glee", "srgb": "#FFFFFF", "source": "x"}]})").find("unknown emotion 'glee'"),
              std::string::npos);
    EXPECT_NE(message(R"({"emotions": [{"emotion": "joy", "srgb": "#FFF", "source": "x"}]})").find("emotions[0].srgb"),
              std::string::npos);
    EXPECT_NE(message(R"({"emotions": [{"emotion": "joy", "srgb": "#FFFFFF"}]})").find("emotions[0].source"),
              std::string::npos);
    EXPECT_FALSE(parseHexColour("#12345G"));
    ASSERT_TRUE(parseHexColour("#FF8000"));
    EXPECT_NEAR(parseHexColour("#FF8000")->g, 128.0 / 255.0, 1e-12);
}

// ---------------------------------------------------------------- chord wheel

music::Chord chord(const char* harte) { return *music::parseHarte(harte); }
const Rect kCanvas{Vec2::Zero(), Vec2(20.0, 20.0)};

TEST(ChordWheel, AnglesAreRadiansOnTheCircleOfFifths) {
    const WheelGeometry g;
    // C at the top of the inner ring (radius majorRadius * 10 m), G 30 degrees clockwise.
    const double r = g.majorRadius * 10.0;
    EXPECT_DOUBLE_EQ(g.radiusMetres(WheelRing::Major, kCanvas), r);
    const Vec2 c = g.position(*wheelPlace(chord("C:maj")), kCanvas);
    EXPECT_NEAR(c.x(), 10.0, 1e-12);
    EXPECT_NEAR(c.y(), 10.0 + r, 1e-12);
    const Vec2 gp = g.position(*wheelPlace(chord("G:maj")), kCanvas);
    EXPECT_NEAR(gp.x(), 10.0 + r * std::sin(std::numbers::pi / 6), 1e-12);
    EXPECT_NEAR(gp.y(), 10.0 + r * std::cos(std::numbers::pi / 6), 1e-12);
    // F# opposite C; E (four fifths up) at 4 o'clock.
    const Vec2 fs = g.position(*wheelPlace(chord("F#:maj")), kCanvas);
    EXPECT_NEAR(fs.y(), 10.0 - r, 1e-12);
    const Vec2 e = g.position(*wheelPlace(chord("E:maj")), kCanvas);
    EXPECT_NEAR(e.x(), 10.0 + r * std::cos(std::numbers::pi / 6), 1e-12);
    EXPECT_NEAR(e.y(), 10.0 - r * std::sin(std::numbers::pi / 6), 1e-12);
    // The rings are ordered, and the outer one keeps its Gaussians on the canvas.
    EXPECT_LT(g.majorRadius, g.minorRadius);
    EXPECT_LT(g.minorRadius, g.otherRadius);
    const MappingSettings defaults;
    EXPECT_LE(g.radiusMetres(WheelRing::Other, kCanvas) + defaults.orbitRadius * 20.0, 10.0);
    EXPECT_FALSE(wheelPlace(chord("N")));
}

TEST(ChordWheel, NeighboursOnTheCircleAreNearAndTritonesFar) {
    const WheelGeometry g;
    auto at = [&](const char* h) { return g.position(*wheelPlace(chord(h)), kCanvas); };
    const char* majors[] = {"C:maj", "G:maj", "D:maj", "A:maj", "E:maj", "B:maj",
                            "F#:maj", "C#:maj", "G#:maj", "D#:maj", "A#:maj", "F:maj"};
    const double step = (at(majors[0]) - at(majors[1])).norm();
    for (int i = 0; i < 12; ++i) {
        // Every fifth is the same short distance; everything else is farther.
        EXPECT_NEAR((at(majors[i]) - at(majors[(i + 1) % 12])).norm(), step, 1e-9);
        for (int j = 2; j <= 6; ++j) EXPECT_GT((at(majors[i]) - at(majors[(i + j) % 12])).norm(), step + 1e-9);
    }
    // Relative minors sit beside their majors, on the next ring out, at the same angle.
    for (int i = 0; i < 12; ++i) {
        const music::Chord major = chord(majors[i]);
        const music::Chord minor{(major.root + 9) % 12, music::ChordQuality::Min, -1};
        const auto pm = *wheelPlace(major);
        const auto pn = *wheelPlace(minor);
        EXPECT_EQ(pn.ring, WheelRing::Minor);
        EXPECT_EQ(pn.step, pm.step);
    }
    // Sevenths and inversions stay with their triad; the leading-tone chord sits by its key.
    EXPECT_EQ(wheelPlace(chord("G:7"))->step, wheelPlace(chord("G:maj/3"))->step);
    EXPECT_EQ(wheelPlace(chord("B:dim7"))->step, wheelPlace(chord("C:maj"))->step);
    EXPECT_EQ(wheelPlace(chord("B:dim7"))->ring, WheelRing::Other);
    EXPECT_EQ(wheelPlace(chord("A:min7"))->ring, WheelRing::Minor);
    EXPECT_EQ(wheelPlace(chord("C:aug"))->ring, WheelRing::Other);
    // Closer by the circle: C-Am closer than C-F#.
    EXPECT_LT((at("C:maj") - at("A:min")).norm(), (at("C:maj") - at("F#:maj")).norm() + 1e-9);
}

// ------------------------------------------------------------------ tempo -> L

TEST(TempoToL, BoundsAndMiddle) {
    const MappingSettings s;
    EXPECT_DOUBLE_EQ(tempoToL(1.0, 200.0, s), 1.0);     // L_min
    EXPECT_DOUBLE_EQ(tempoToL(1.0, 400.0, s), 1.0);     // clamped at t_max
    EXPECT_DOUBLE_EQ(tempoToL(1.0, 1e-9, s), 10.0 - 9.0 * 1e-9 / 200.0);   // near L_max
    EXPECT_DOUBLE_EQ(tempoToL(3.0, 100.0, s), 3.0 * 5.5);                  // the user's L is the scale
    EXPECT_DOUBLE_EQ(tempoToL(1.0, 0.0, s), tempoToL(1.0, s.defaultTempoBpm, s));   // unknown tempo
    EXPECT_DOUBLE_EQ(tempoToL(1.0, std::nan(""), s), tempoToL(1.0, s.defaultTempoBpm, s));
    // Faster music, smaller L (tighter turns), monotonically.
    for (double bpm = 10; bpm < 200; bpm += 10) EXPECT_GT(tempoToL(1.0, bpm, s), tempoToL(1.0, bpm + 10, s));
}

TEST(Settings, FileOverridesDefaultsAndRejectsNonsense) {
    const MappingSettings s = parseMappingSettings(R"({"transition_s": 2.5, "wheel_minor_radius": 0.5})", "m.json");
    EXPECT_DOUBLE_EQ(s.transitionSeconds, 2.5);
    EXPECT_DOUBLE_EQ(s.wheel.minorRadius, 0.5);
    EXPECT_DOUBLE_EQ(s.sigma, MappingSettings{}.sigma);
    EXPECT_THROW(parseMappingSettings(R"({"sigmaa": 1})", "m.json"), InputError);
    EXPECT_THROW(parseMappingSettings(R"({"sigma": -1})", "m.json"), InputError);
    EXPECT_THROW(parseMappingSettings(R"({"sigma": "wide"})", "m.json"), InputError);
    // A key given twice: which one is meant? (The second won without a word.)
    try {
        parseMappingSettings(R"({"sigma": 1, "transition_s": 2, "sigma": 3})", "m.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "m.json: sigma: given twice in one object (which one is meant?)");
    }
    EXPECT_EQ(duplicateJsonKey(R"({"a": {"k": 1}, "b": {"k": 2}})"), "");   // one per object is fine
    EXPECT_EQ(duplicateJsonKey(R"([{"k": 1, "j": {"k": 2}, "k": 3}])"), "[0].k");
    EXPECT_EQ(duplicateJsonKey(R"({"d": [{"K": 1}, {"K": 2, "s": [1, 2], "K": 3}]})"), "d[1].K");
    EXPECT_EQ(duplicateJsonKey("not json"), "");
    try {
        parseMappingSettings(R"({"tempo_max_bpm": 0})", "m.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("m.json: tempo_max_bpm"), std::string::npos) << e.what();
    }
}

// ----------------------------------------------------------------- the painter

music::AnalysedSegment segment(double start, double end, const char* harte, const char* key) {
    music::AnalysedSegment s;
    s.start = start;
    s.end = end;
    s.chord = chord(harte);
    s.key = *music::parseKey(key);
    s.function = music::classify(s.chord, s.key);
    s.confidence = 1.0;
    return s;
}

music::Analysis progression() {
    music::Analysis a;
    a.duration = 12.0;
    a.tempoBpm = 90.0;
    a.segments = {segment(0.0, 0.1, "N", "C major"), segment(0.1, 4.0, "C:maj", "C major"),
                  segment(4.0, 4.1, "E:min", "C major"),   // a flicker: dropped
                  segment(4.1, 8.0, "G:7", "C major"), segment(8.0, 12.0, "A:min", "C major")};
    return a;
}

TEST(MusicPainter, DropsNoChordAndFlickerAndGlidesBetweenPlaces) {
    MappingSettings settings;
    settings.orbitRadPerSecond = 0.0;
    MusicPainter painter(settings, bundledPalette(), kCanvas);
    painter.setMusic(progression());
    ASSERT_EQ(painter.events().size(), 3u);
    EXPECT_EQ(music::toHarte(painter.events()[1].chord), "G:7");

    coverage::DensityField field;
    painter.update(0.05);
    painter.densities(field);
    for (const auto& p : field) EXPECT_TRUE(p.empty());   // nothing before the first chord

    const WheelGeometry& wheel = settings.wheel;
    const Vec2 cPlace = wheel.position(*wheelPlace(chord("C:maj")), kCanvas);
    const Vec2 gPlace = wheel.position(*wheelPlace(chord("G:7")), kCanvas);
    painter.update(3.0);
    EXPECT_LT((painter.state().centre - cPlace).norm(), 1e-12);
    EXPECT_EQ(painter.state().chord->function, HarmonicFunction::MajorTonic);
    EXPECT_EQ(names(painter.state().emotions), (std::vector<std::string>{"serenity", "acceptance", "trust"}));

    // During the transition the centre moves monotonically towards G, without jumps.
    double lastDistance = (cPlace - gPlace).norm();
    Vec2 last = cPlace;
    for (double t = 4.1; t <= 5.1 + 1e-9; t += 0.01) {
        painter.update(t);
        const Vec2 c = painter.state().centre;
        const double d = (c - gPlace).norm();
        EXPECT_LE(d, lastDistance + 1e-12);
        EXPECT_LT((c - last).norm(), 0.05 * (cPlace - gPlace).norm() + 1e-12) << t;
        lastDistance = d;
        last = c;
    }
    EXPECT_LT((painter.state().centre - gPlace).norm(), 1e-9);
    painter.densities(field);
    // Seventh: rage, grief, disgust -> all three pigments, centred on G.
    for (const auto& p : field) EXPECT_FALSE(p.empty());
    ASSERT_TRUE(coverage::massCentre(field));
    EXPECT_LT((*coverage::massCentre(field) - gPlace).norm(), 1.5);
}

TEST(MusicPainter, ColoursCrossFadeAndTheOrbitTurns) {
    MappingSettings settings;
    MusicPainter painter(settings, bundledPalette(), kCanvas);
    painter.setMusic(progression());
    coverage::DensityField a, b;
    // Half-way through C -> G7 both chords' Gaussians are present.
    painter.update(4.6);
    painter.densities(a);
    std::size_t terms = 0;
    for (const auto& p : a) terms += p.terms.size();
    painter.update(7.0);
    painter.densities(b);
    std::size_t settled = 0;
    for (const auto& p : b) settled += p.terms.size();
    EXPECT_GT(terms, settled);
    // The orbit turns at orbitRadPerSecond: after a quarter turn each mean has moved by ~ r * sqrt(2).
    painter.update(7.0 + std::numbers::pi / 2.0 / settings.orbitRadPerSecond);
    coverage::DensityField c;
    painter.densities(c);
    ASSERT_EQ(c[1].terms.size(), b[1].terms.size());
    const double r = settings.orbitRadius * kCanvas.width();
    EXPECT_NEAR((c[1].terms[0].mean - b[1].terms[0].mean).norm(), r * std::sqrt(2.0), 1e-9);
}

TEST(MusicPainter, TheUsersHandHoldsTheCentre) {
    MappingSettings settings;
    settings.orbitRadPerSecond = 0.0;
    MusicPainter painter(settings, bundledPalette(), kCanvas);
    painter.setMusic(progression());
    painter.update(2.0);
    const Vec2 hand(3.0, 4.0);
    painter.holdCentre(hand, /*untilChordChange=*/true);
    painter.update(3.0);
    EXPECT_TRUE(painter.state().centreHeld);
    EXPECT_LT((painter.state().centre - hand).norm(), 1e-12);
    // The next chord takes over, gliding from the hand's place.
    painter.update(4.2);
    EXPECT_FALSE(painter.state().centreHeld);
    EXPECT_LT((painter.state().centre - hand).norm(), 0.5);
    painter.update(6.0);
    const Vec2 gPlace = settings.wheel.position(*wheelPlace(chord("G:7")), kCanvas);
    EXPECT_LT((painter.state().centre - gPlace).norm(), 1e-9);
    // Held until released: survives chord changes.
    painter.holdCentre(hand, false);
    painter.update(9.0);
    EXPECT_LT((painter.state().centre - hand).norm(), 1e-12);
    painter.releaseCentre();
    painter.update(11.0);
    const Vec2 aPlace = settings.wheel.position(*wheelPlace(chord("A:min")), kCanvas);
    EXPECT_LT((painter.state().centre - aPlace).norm(), 1e-9);
}

TEST(MusicPainter, LettingGoMovesTheCentreNotTheColours) {
    // Held during the cross-fade into A:min (from 8 s), let go at 8.5 s: the
    // densities keep their colours and weights at that moment and only start
    // gliding from the hand (the colours must not fade in again from G7's).
    MusicPainter painter(MappingSettings{}, bundledPalette(), kCanvas);
    painter.setMusic(progression());
    painter.update(7.0);
    painter.holdCentre(Vec2(3.0, 4.0), false);
    painter.update(8.5);
    coverage::DensityField held, released;
    painter.densities(held);
    painter.releaseCentre();
    painter.update(8.5);
    painter.densities(released);
    for (std::size_t p = 0; p < held.size(); ++p) {
        ASSERT_EQ(held[p].terms.size(), released[p].terms.size());
        for (std::size_t k = 0; k < held[p].terms.size(); ++k) {
            EXPECT_EQ(held[p].terms[k].weight, released[p].terms[k].weight);
            EXPECT_LT((held[p].terms[k].mean - released[p].terms[k].mean).norm(), 1e-12);
        }
    }
}

TEST(MusicPainter, SeekingBackReplaysTheSameState) {
    MusicPainter painter(MappingSettings{}, bundledPalette(), kCanvas);
    painter.setMusic(progression());
    coverage::DensityField first, again;
    painter.update(4.5);
    painter.densities(first);
    painter.update(11.0);
    painter.update(4.5);
    painter.densities(again);
    for (int p = 0; p < 3; ++p) {
        const auto i = static_cast<std::size_t>(p);
        ASSERT_EQ(first[i].terms.size(), again[i].terms.size());
        for (std::size_t k = 0; k < first[i].terms.size(); ++k) {
            EXPECT_EQ(first[i].terms[k].mean, again[i].terms[k].mean);
            EXPECT_EQ(first[i].terms[k].weight, again[i].terms[k].weight);
        }
    }
}

TEST(MusicPainter, TempoCurveSetsL) {
    MusicPainter painter(MappingSettings{}, bundledPalette(), kCanvas);
    music::Analysis a = progression();
    a.tempoCurve = {{0.0, 60.0}, {10.0, 160.0}};
    painter.setMusic(a);
    painter.update(5.0);
    EXPECT_DOUBLE_EQ(painter.state().tempoBpm, 110.0);
    EXPECT_DOUBLE_EQ(painter.effectiveL(1.0), tempoToL(1.0, 110.0, MappingSettings{}));
    painter.update(11.0);
    EXPECT_DOUBLE_EQ(painter.state().tempoBpm, 160.0);
}

}  // namespace
}  // namespace swarmpaint::mapping
