#include "swarmpaint/music/chord_decoder.hpp"

#include "swarmpaint/core/assert.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>

namespace swarmpaint::music {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

bool isSymmetric(ChordQuality q) { return q == ChordQuality::Aug || q == ChordQuality::Dim7; }

// Intervals that may stand in the bass: the chord's tones, in order.
std::vector<int> bassIntervals(ChordQuality q, bool inversions) {
    std::vector<int> out{0};
    if (!inversions || isSymmetric(q) || q == ChordQuality::Sus2 || q == ChordQuality::Sus4) return out;
    const PitchClassMask mask = qualityIntervals(q);
    for (int i = 1; i < 12; ++i) {
        if (mask & (1u << i)) out.push_back(i);
    }
    return out;
}

double qualityPrior(ChordQuality q, const ChordModelConfig& c) {
    switch (q) {
        case ChordQuality::Maj: return 0.0;
        case ChordQuality::Min: return c.minPrior;
        case ChordQuality::Dom7:
        case ChordQuality::Maj7:
        case ChordQuality::Min7: return c.seventhPrior;
        default: return c.otherPrior;
    }
}

// Chroma scaled to sum 1 (all zero stays zero).
std::array<double, 12> toDistribution(const std::array<float, 12>& v) {
    std::array<double, 12> out{};
    double sum = 0.0;
    for (int i = 0; i < 12; ++i) sum += std::max(0.0, static_cast<double>(v[static_cast<std::size_t>(i)]));
    if (sum <= 0.0) return out;
    for (int i = 0; i < 12; ++i) out[static_cast<std::size_t>(i)] = std::max(0.0, static_cast<double>(v[static_cast<std::size_t>(i)])) / sum;
    return out;
}

double logSumExp(std::span<const double> v) {
    const double m = *std::max_element(v.begin(), v.end());
    double s = 0.0;
    for (double x : v) s += std::exp(x - m);
    return m + std::log(s);
}

}  // namespace

ChordModel::ChordModel(const ChordModelConfig& config) : m_config(config) {
    SP_ASSERT(config.toneFloor > 0.0 && config.toneFloor < 1.0, "toneFloor in (0, 1)");
    SP_ASSERT(config.bassFloor > 0.0 && config.bassFloor < 1.0, "bassFloor in (0, 1)");
    SP_ASSERT(config.meanChordSeconds > config.frameSeconds, "chords last longer than a frame");
    std::vector<double> prior;
    m_chords.push_back(Chord{});   // N
    prior.push_back(config.otherPrior);
    for (ChordQuality q : config.qualities) {
        for (int root = 0; root < 12; ++root) {
            for (int bass : bassIntervals(q, config.inversions)) {
                m_chords.push_back(makeChord(root, q, bass));
                prior.push_back(qualityPrior(q, config) + (bass != 0 ? config.inversionPrior : 0.0));
            }
        }
    }
    SP_ASSERT(m_chords.size() < 65535, "state index fits 16 bits");
    m_logTone.resize(m_chords.size());
    m_logBass.resize(m_chords.size());
    for (std::size_t s = 0; s < m_chords.size(); ++s) {
        const Chord& c = m_chords[s];
        const PitchClassMask tones = c.isNoChord() ? PitchClassMask{0xFFF} : c.pitchClasses();
        const int n = std::popcount(static_cast<unsigned>(tones));
        const int bass = c.bassPitchClass();
        for (int i = 0; i < 12; ++i) {
            const bool in = tones & (1u << i);
            const double q = c.isNoChord() ? 1.0 / 12.0
                             : in          ? (1.0 - config.toneFloor) / n
                                           : config.toneFloor / (12 - n);
            const double r = c.isNoChord() ? 1.0 / 12.0
                             : i == bass   ? 1.0 - config.bassFloor
                                           : config.bassFloor / 11.0;
            m_logTone[s][static_cast<std::size_t>(i)] = static_cast<float>(std::log(q));
            m_logBass[s][static_cast<std::size_t>(i)] = static_cast<float>(std::log(r));
        }
    }
    // Switching: leave with probability 1/(frames per chord), enter a state in
    // proportion to exp(prior).
    const double leave = config.frameSeconds / config.meanChordSeconds;
    m_logStay = std::log1p(-leave);
    std::vector<double> weights(prior.size());
    for (std::size_t s = 0; s < prior.size(); ++s) weights[s] = prior[s];
    const double norm = logSumExp(weights);
    m_logEnter.resize(prior.size());
    for (std::size_t s = 0; s < prior.size(); ++s) m_logEnter[s] = std::log(leave) + prior[s] - norm;
}

void ChordModel::emissions(const ChromaFrame& frame, std::span<double> out) const {
    SP_ASSERT(out.size() == m_chords.size(), "one score per state");
    const auto t = toDistribution(frame.treble);
    const auto b = toDistribution(frame.bass);
    // Quiet frames: the chroma is noise, N should win. A smooth log-odds term
    // of the energy relative to the silence level.
    const double e = static_cast<double>(frame.energy);
    const double quiet = e <= 0.0 ? 1.0 : 1.0 / (1.0 + std::pow(e / m_config.silenceEnergy, 2.0));
    for (std::size_t s = 0; s < m_chords.size(); ++s) {
        double treble = 0.0, bass = 0.0;
        for (std::size_t i = 0; i < 12; ++i) {
            treble += t[i] * static_cast<double>(m_logTone[s][i]);
            bass += b[i] * static_cast<double>(m_logBass[s][i]);
        }
        double score = m_config.trebleWeight * treble + m_config.bassWeight * bass;
        if (s == kNoChord) score += 20.0 * quiet;
        out[s] = score;
    }
}

namespace {

// One Viterbi step: next[s] = emit[s] + max(score[s] + stay, best + enter[s]).
// Writes the predecessor of each state into back.
void viterbiStep(const ChordModel& model, std::span<const double> score, std::span<const double> emit,
                 std::span<double> next, std::span<std::uint16_t> back) {
    const std::size_t n = score.size();
    std::size_t best = 0;
    for (std::size_t s = 1; s < n; ++s) {
        if (score[s] > score[best]) best = s;
    }
    for (std::size_t s = 0; s < n; ++s) {
        const double stay = score[s] + model.logStay();
        const double move = score[best] + model.logEnter(s);
        if (stay >= move) {
            next[s] = emit[s] + stay;
            back[s] = static_cast<std::uint16_t>(s);
        } else {
            next[s] = emit[s] + move;
            back[s] = static_cast<std::uint16_t>(best);
        }
    }
}

// Confidence of a state in a frame: its emission posterior under flat priors.
double framePosterior(std::span<const double> emit, std::size_t state) {
    return std::exp(emit[state] - logSumExp(emit));
}

// Emissions are recomputed rather than stored: a 20-minute piece has ~26,000
// frames of ~430 states.
std::vector<double> pathConfidence(const ChordModel& model, std::span<const ChromaFrame> frames,
                                   std::span<const std::size_t> path) {
    std::vector<double> confidence(frames.size());
    std::vector<double> emit(model.stateCount());
    for (std::size_t k = 0; k < frames.size(); ++k) {
        model.emissions(frames[k], emit);
        confidence[k] = framePosterior(emit, path[k]);
    }
    return confidence;
}

std::vector<ChordSegment> toSegments(const ChordModel& model, std::span<const ChromaFrame> frames,
                                     std::span<const std::size_t> path, std::span<const double> confidence) {
    std::vector<ChordSegment> out;
    if (frames.empty()) return out;
    const double half = 0.5 * model.config().frameSeconds;
    std::size_t start = 0;
    for (std::size_t i = 1; i <= path.size(); ++i) {
        if (i < path.size() && path[i] == path[start]) continue;
        ChordSegment seg;
        seg.start = std::max(0.0, frames[start].time - half);
        seg.end = frames[i - 1].time + half;
        seg.chord = model.chord(path[start]);
        double c = 0.0;
        for (std::size_t k = start; k < i; ++k) c += confidence[k];
        seg.confidence = c / static_cast<double>(i - start);
        out.push_back(seg);
        start = i;
    }
    return out;
}

}  // namespace

std::vector<ChordSegment> decodeChords(const ChordModel& model, std::span<const ChromaFrame> frames) {
    const std::size_t n = model.stateCount();
    const std::size_t t = frames.size();
    if (t == 0) return {};
    std::vector<double> score(n), next(n), emit(n);
    std::vector<std::uint16_t> back(n * t);
    model.emissions(frames[0], emit);
    for (std::size_t s = 0; s < n; ++s) score[s] = emit[s] + model.logEnter(s);
    for (std::size_t k = 1; k < t; ++k) {
        model.emissions(frames[k], emit);
        viterbiStep(model, score, emit, next, std::span(back).subspan(k * n, n));
        std::swap(score, next);
    }
    std::vector<std::size_t> path(t);
    path[t - 1] = static_cast<std::size_t>(std::max_element(score.begin(), score.end()) - score.begin());
    for (std::size_t k = t - 1; k > 0; --k) path[k - 1] = back[k * n + path[k]];
    return toSegments(model, frames, path, pathConfidence(model, frames, path));
}

OnlineChordDecoder::OnlineChordDecoder(const ChordModel& model, int lagFrames)
    : m_model(model), m_lag(std::max(0, lagFrames)) {
    const std::size_t n = model.stateCount();
    m_score.assign(n, 0.0);
    m_next.assign(n, 0.0);
    m_emit.assign(n, 0.0);
    m_back.assign(static_cast<std::size_t>(m_lag) + 1, std::vector<std::uint16_t>(n, 0));
}

void OnlineChordDecoder::push(const ChromaFrame& frame, std::vector<std::pair<std::size_t, std::size_t>>& decided) {
    const std::size_t n = m_model.stateCount();
    m_model.emissions(frame, m_emit);
    const std::size_t ring = m_back.size();
    auto& back = m_back[m_frames % ring];
    if (m_frames == 0) {
        for (std::size_t s = 0; s < n; ++s) {
            m_score[s] = m_emit[s] + m_model.logEnter(s);
            back[s] = static_cast<std::uint16_t>(s);
        }
    } else {
        viterbiStep(m_model, m_score, m_emit, m_next, back);
        std::swap(m_score, m_next);
        // Keep scores bounded: only differences matter.
        const double top = *std::max_element(m_score.begin(), m_score.end());
        for (double& v : m_score) v -= top;
    }
    ++m_frames;
    // Decide frame m_frames - 1 - lag by tracing back from today's best state.
    if (m_frames > static_cast<std::size_t>(m_lag)) {
        std::size_t state = static_cast<std::size_t>(std::max_element(m_score.begin(), m_score.end()) - m_score.begin());
        const std::size_t target = m_frames - 1 - static_cast<std::size_t>(m_lag);
        for (std::size_t k = m_frames - 1; k > target; --k) state = m_back[k % ring][state];
        decided.emplace_back(target, state);
        m_decided = target + 1;
    }
}

void OnlineChordDecoder::finish(std::vector<std::pair<std::size_t, std::size_t>>& decided) {
    if (m_frames == 0) return;
    const std::size_t ring = m_back.size();
    std::size_t state = static_cast<std::size_t>(std::max_element(m_score.begin(), m_score.end()) - m_score.begin());
    std::vector<std::size_t> tail;
    for (std::size_t k = m_frames - 1;; --k) {
        if (k < m_decided) break;
        tail.push_back(state);
        if (k == 0) break;
        state = m_back[k % ring][state];
    }
    for (std::size_t i = tail.size(); i-- > 0;) decided.emplace_back(m_frames - 1 - i, tail[i]);
    m_decided = m_frames;
}

std::vector<ChordSegment> decodeChordsOnline(const ChordModel& model, std::span<const ChromaFrame> frames,
                                             int lagFrames) {
    OnlineChordDecoder decoder(model, lagFrames);
    std::vector<std::pair<std::size_t, std::size_t>> decided;
    for (const auto& f : frames) decoder.push(f, decided);
    decoder.finish(decided);
    std::vector<std::size_t> path(frames.size());
    for (const auto& [frame, state] : decided) path[frame] = state;
    return toSegments(model, frames, path, pathConfidence(model, frames, path));
}

}  // namespace swarmpaint::music
