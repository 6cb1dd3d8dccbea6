#include "swarmpaint/mapping/music_painter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmpaint::mapping {
namespace {

// Cross-fade shares below this are dropped (they no longer show).
constexpr double kNegligibleShare = 0.02;
// At most this many Gaussians per pigment survive a run of quick changes:
// bounds the controller's cost; the weakest go first.
constexpr std::size_t kMaxTerms = 12;

double smoothstep(double s) {
    s = std::clamp(s, 0.0, 1.0);
    return s * s * (3.0 - 2.0 * s);
}

bool sameMeaning(const music::AnalysedSegment& a, const music::AnalysedSegment& b) {
    return a.chord == b.chord && a.function == b.function;
}

}  // namespace

MusicPainter::MusicPainter(MappingSettings settings, Palette palette, Rect canvas)
    : m_settings(settings), m_palette(std::move(palette)), m_canvas(canvas) {
    validate(m_settings, "mapping settings");
    m_fromTerms.reserve(kMaxTerms);
    m_toTerms.reserve(kMaxTerms);
    m_scratch.reserve(2 * kMaxTerms);
    reset();
}

void MusicPainter::setMusic(const music::Analysis& analysis) {
    m_events.clear();
    m_tempo = analysis.tempoCurve;
    m_globalTempo = analysis.tempoBpm;
    for (const auto& s : analysis.segments) appendSegment(s);
    reset();
}

void MusicPainter::appendSegment(const music::AnalysedSegment& segment) {
    if (segment.chord.isNoChord() || segment.function == music::HarmonicFunction::None) return;
    if (segment.end - segment.start < m_settings.minChordSeconds) return;
    // A repeat of the chord being painted (after an N or a dropped flicker)
    // is no change.
    if (!m_events.empty() && sameMeaning(m_events.back(), segment)) {
        m_events.back().end = std::max(m_events.back().end, segment.end);
        return;
    }
    m_events.push_back(segment);
}

void MusicPainter::setTempo(double timeSeconds, double bpm) {
    if (!m_tempo.empty() && timeSeconds < m_tempo.back().first) return;
    m_tempo.emplace_back(timeSeconds, bpm);
}

void MusicPainter::holdCentre(const Vec2& centre, bool untilChordChange) {
    m_held = centre;
    m_holdUntilChange = untilChordChange;
}

void MusicPainter::releaseCentre() {
    if (!m_held) return;
    // Glide back from where the user left the densities; the colours go on
    // with their own cross-fade.
    m_from = *m_held;
    m_glideStart = m_time;
    m_held.reset();
}

void MusicPainter::reset() {
    m_next = 0;
    m_time = 0.0;
    m_changeTime = m_glideStart = 0.0;
    const Vec2 middle = 0.5 * (m_canvas.min + m_canvas.max);
    m_from = m_to = middle;
    m_fromTerms.clear();
    m_toTerms.clear();
    m_state = PainterState{};
    m_state.centre = middle;
}

double MusicPainter::progress(double time, double since) const {
    if (m_settings.transitionSeconds <= 0.0) return 1.0;
    return smoothstep((time - since) / m_settings.transitionSeconds);
}

Vec2 MusicPainter::centreAt(double time) const {
    if (m_held) return *m_held;
    return m_from + progress(time, m_glideStart) * (m_to - m_from);
}

void MusicPainter::begin(const music::AnalysedSegment& event) {
    const double t = event.start;
    // Freeze what shows at the change into the fading-out set.
    const double s = progress(t, m_changeTime);
    m_scratch.clear();
    for (const Term& term : m_fromTerms) m_scratch.push_back({term.emotion, term.weight * (1.0 - s), term.slot});
    for (const Term& term : m_toTerms) m_scratch.push_back({term.emotion, term.weight * s, term.slot});
    std::erase_if(m_scratch, [](const Term& term) { return term.weight < kNegligibleShare; });
    std::sort(m_scratch.begin(), m_scratch.end(), [](const Term& a, const Term& b) { return a.weight > b.weight; });
    const auto emotions = emotionsOf(event.function);
    const std::size_t room = kMaxTerms - std::min(kMaxTerms, emotions.size());
    if (m_scratch.size() > room) m_scratch.resize(room);
    m_fromTerms.assign(m_scratch.begin(), m_scratch.end());

    m_from = centreAt(t);
    if (m_held && m_holdUntilChange) m_held.reset();
    const auto place = wheelPlace(event.chord);
    m_to = place ? m_settings.wheel.position(*place, m_canvas) : m_from;

    m_toTerms.clear();
    const double n = static_cast<double>(emotions.size());
    // Slots evenly spaced around the orbit; the offset by wheel angle keeps
    // consecutive chords from stacking the same colours at the same spots.
    const double offset = place ? place->angle() : 0.0;
    for (std::size_t i = 0; i < emotions.size(); ++i) {
        m_toTerms.push_back({emotions[i], 1.0, offset + 2.0 * std::numbers::pi * static_cast<double>(i) / n});
    }
    m_changeTime = m_glideStart = t;
    m_state.chord = event;
    m_state.emotions.assign(emotions.begin(), emotions.end());
}

void MusicPainter::update(double time) {
    if (time < m_time) reset();   // the user's hand stays where it is
    m_time = time;
    while (m_next < m_events.size() && m_events[m_next].start <= time) begin(m_events[m_next++]);
    m_state.time = time;
    m_state.centre = centreAt(time);
    m_state.transition = m_held ? 1.0 : progress(time, m_changeTime);
    m_state.tempoBpm = tempoAt(time);
    m_state.centreHeld = m_held.has_value();
}

void MusicPainter::densities(coverage::DensityField& out) const {
    for (auto& pigment : out) pigment.terms.clear();
    if (!m_state.chord) return;   // nothing painted before the first chord
    const double width = m_canvas.width();
    const double sigma = m_settings.sigma * width;
    const double orbit = m_settings.orbitRadius * width;
    const double turn = m_settings.orbitRadPerSecond * m_time;
    const double s = progress(m_time, m_changeTime);
    const Vec2 centre = centreAt(m_time);
    // Weights are peak heights, as the authors' unnormalised Gaussians (peak
    // 1): the total mass K of a normalised Gaussian with that peak is
    // weight * 2 pi sigma^2 (sigma in metres).
    const double massPerWeight = 2.0 * std::numbers::pi * sigma * sigma;
    auto add = [&](const Term& term, double share) {
        const double k = share * term.weight * m_settings.weightOf(intensityOf(term.emotion)) * massPerWeight;
        if (k <= 0.0) return;
        const double a = term.slot + turn;
        const Vec2 mean = centre + orbit * Vec2(std::cos(a), std::sin(a));
        const Cmy cmy = m_palette.cmy(term.emotion);
        for (int p = 0; p < kPigmentCount; ++p) {
            const double w = k * cmy[static_cast<std::size_t>(p)];
            // A pigment absent from the colour gets no term at all.
            if (w > 1e-4) out[static_cast<std::size_t>(p)].terms.push_back({mean, Vec2(sigma, sigma), w});
        }
    };
    for (const Term& term : m_fromTerms) add(term, 1.0 - s);
    for (const Term& term : m_toTerms) add(term, s);
}

double MusicPainter::tempoAt(double time) const {
    if (m_tempo.empty()) return m_globalTempo;
    if (time <= m_tempo.front().first) return m_tempo.front().second;
    if (time >= m_tempo.back().first) return m_tempo.back().second;
    const auto it = std::lower_bound(m_tempo.begin(), m_tempo.end(), time,
                                     [](const std::pair<double, double>& p, double t) { return p.first < t; });
    const auto& b = *it;
    const auto& a = *(it - 1);
    const double span = b.first - a.first;
    return span > 0.0 ? a.second + (b.second - a.second) * (time - a.first) / span : b.second;
}

double MusicPainter::effectiveL(double userL) const { return tempoToL(userL, m_state.tempoBpm, m_settings); }

}  // namespace swarmpaint::mapping
