#pragma once
// From analysed music to colour densities over time: the paper's Fig. 2
// chain after the analyser. Each chord segment is read through its harmonic
// function (Table II) into emotions, each emotion into one Gaussian of its
// Plutchik colour at the chord's place on the wheel; its CMY components
// split it into the three pigment densities.
//
// On a chord change the densities glide to the new place and cross-fade to
// the new colours over settings.transitionSeconds; a change that comes before
// the last one has finished starts from wherever things are (no jumps). The
// emotion Gaussians of a chord turn slowly around its place. No chord (N)
// and segments shorter than settings.minChordSeconds keep what is there.
//
// Time only moves forward in update(); an earlier time replays the events
// from the start (cheap: a few per second of music), so seeking works.
// No allocation per step once warm; deterministic.

#include "swarmpaint/coverage/density.hpp"
#include "swarmpaint/mapping/palette.hpp"
#include "swarmpaint/mapping/settings.hpp"
#include "swarmpaint/music/analyzer.hpp"

#include <optional>
#include <vector>

namespace swarmpaint::mapping {

// What the painter shows at a time, for panels and traces.
struct PainterState {
    double time = 0.0;                              // s
    std::optional<music::AnalysedSegment> chord;    // the chord being painted (none before the first)
    std::vector<Emotion> emotions;                  // its emotions (Table II)
    Vec2 centre = Vec2::Zero();                     // where the densities are now, metres
    double transition = 1.0;                        // 0 at a chord change .. 1 when arrived
    double tempoBpm = 0.0;
    bool centreHeld = false;                        // the user holds the centre
};

class MusicPainter {
public:
    MusicPainter(MappingSettings settings, Palette palette, Rect canvas);

    // The music: segments in time order (offline: the whole analysis; live:
    // append as the analyser decides them). Replaces what was there.
    void setMusic(const music::Analysis& analysis);
    // Live input: one more segment (start >= the last one's) and the tempo now.
    void appendSegment(const music::AnalysedSegment& segment);
    void setTempo(double timeSeconds, double bpm);

    // The user's hand: densities centred at `centre` (metres) until released
    // (releaseCentre) or, with untilChordChange, until the next chord.
    void holdCentre(const Vec2& centre, bool untilChordChange);
    void releaseCentre();

    // Advances to `time` (seconds of music).
    void update(double time);
    // The densities at the last update() time, into `out` (storage reused).
    void densities(coverage::DensityField& out) const;
    // L for the tempo at the last update() time, scaled from the user's L.
    double effectiveL(double userL) const;
    double tempoAt(double time) const;

    const PainterState& state() const { return m_state; }
    const MappingSettings& settings() const { return m_settings; }
    const Palette& palette() const { return m_palette; }
    const Rect& canvas() const { return m_canvas; }
    // The segments accepted as chord events (N and short ones dropped).
    const std::vector<music::AnalysedSegment>& events() const { return m_events; }

private:
    struct Term {
        Emotion emotion;
        double weight;      // 0..1, cross-fade share
        double slot;        // angle on the orbit at time 0, rad
    };
    void reset();
    void begin(const music::AnalysedSegment& event);
    // 0..1 through a transition that began at `since` (smoothstep).
    double progress(double time, double since) const;
    Vec2 centreAt(double time) const;

    MappingSettings m_settings;
    Palette m_palette;
    Rect m_canvas;

    std::vector<music::AnalysedSegment> m_events;
    std::vector<std::pair<double, double>> m_tempo;   // (s, bpm), time order
    double m_globalTempo = 0.0;

    // Playback state.
    std::size_t m_next = 0;             // the next event to begin
    double m_time = 0.0;
    double m_changeTime = 0.0;          // when the colours' cross-fade began (the last chord change), s
    double m_glideStart = 0.0;          // when the centre's glide began (that change, or letting go), s
    Vec2 m_from = Vec2::Zero();
    Vec2 m_to = Vec2::Zero();
    std::vector<Term> m_fromTerms;      // fading out
    std::vector<Term> m_toTerms;        // fading in
    std::vector<Term> m_scratch;
    std::optional<Vec2> m_held;
    bool m_holdUntilChange = false;
    PainterState m_state;
};

}  // namespace swarmpaint::mapping
