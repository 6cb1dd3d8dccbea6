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
        case ChordQuality::Dom7: return c.dominantSeventhPrior;
        case ChordQuality::Maj7:
        case ChordQuality::Min7: return c.seventhPrior;
        case ChordQuality::Dim7: return c.diminishedSeventhPrior;
        case ChordQuality::Dim:
        case ChordQuality::Hdim7: return c.diminishedPrior;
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
    SP_ASSERT(config.noChordFlatHigh > config.noChordFlatLow, "flatness range increasing");
    SP_ASSERT(config.extensionToneWeight > 0.0 && std::isfinite(config.extensionToneWeight), "extensionToneWeight > 0");
    // A root-motion bonus, not a penalty: the Viterbi step may let a move in
    // from the best state without it, which only agrees with the posterior
    // decoder's sum over every move when no move is worse than that.
    SP_ASSERT(config.fallingFifthBonus >= 0.0 && config.risingFifthBonus >= 0.0, "root-motion bonuses >= 0");
    std::vector<double> prior;
    m_chords.push_back(Chord{});   // N
    prior.push_back(config.otherPrior);
    for (ChordQuality q : config.qualities) {
        for (int root = 0; root < 12; ++root) {
            for (int bass : bassIntervals(q, config.inversions)) {
                m_chords.push_back(makeChord(root, q, bass));
                prior.push_back(qualityPrior(q, config) + (bass != 0 ? config.inversionPrior : 0.0) +
                                (bass == 7 ? config.sixFourPrior : 0.0));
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
        // Each tone's share of the chord's part of the profile.
        std::array<double, 12> weight{};
        double weights = 0.0;
        for (int i = 0; i < 12; ++i) {
            if (!(tones & (1u << i))) continue;
            const int interval = (i - c.root + 12) % 12;
            const bool triadTone = interval == 0 || interval == 3 || interval == 4 || (interval >= 6 && interval <= 8);
            weight[static_cast<std::size_t>(i)] =
                triadTone || c.isNoChord() || isSymmetric(c.quality) ? 1.0 : config.extensionToneWeight;
            weights += weight[static_cast<std::size_t>(i)];
        }
        for (int i = 0; i < 12; ++i) {
            const bool in = tones & (1u << i);
            const double q = c.isNoChord() ? 1.0 / 12.0
                             : in          ? (1.0 - config.toneFloor) * weight[static_cast<std::size_t>(i)] / weights
                                           : config.toneFloor / (12 - n);
            const double r = c.isNoChord() ? 1.0 / 12.0
                             : i == bass   ? 1.0 - config.bassFloor
                                           : config.bassFloor / 11.0;
            m_logTone[s][static_cast<std::size_t>(i)] = static_cast<float>(std::log(q));
            m_logBass[s][static_cast<std::size_t>(i)] = static_cast<float>(std::log(r));
        }
    }
    // Context: tones outside each key's scale. Key index: majors C..B, then minors.
    m_keyBias.assign(24 * m_chords.size(), 0.0f);
    for (int k = 0; k < 24; ++k) {
        const int tonic = k % 12;
        const bool minor = k >= 12;
        // Scale degrees in semitones above the tonic, as a mask.
        const unsigned degrees = minor ? 0b111110101101u    // 0 2 3 5 7 8 9 10 11
                                       : 0b101010110101u;   // 0 2 4 5 7 9 11
        for (std::size_t s = 0; s < m_chords.size(); ++s) {
            const Chord& c = m_chords[s];
            if (c.isNoChord()) continue;
            const PitchClassMask tones = c.pitchClasses();
            int outside = 0;
            for (int pc = 0; pc < 12; ++pc) {
                if ((tones & (1u << pc)) && !(degrees & (1u << ((pc - tonic + 12) % 12)))) ++outside;
            }
            const int degree = (c.root - tonic + 12) % 12;
            const bool tonicChord = degree == 0 && c.quality == (minor ? ChordQuality::Min : ChordQuality::Maj);
            const bool dominantChord = degree == 7 && (c.quality == ChordQuality::Maj || c.quality == ChordQuality::Dom7);
            const double bonus = tonicChord || dominantChord ? config.tonicDominantBonus : 0.0;
            m_keyBias[static_cast<std::size_t>(k) * m_chords.size() + s] = static_cast<float>(bonus - config.keyPenalty * outside);
        }
    }
    m_rootGroup.resize(m_chords.size());
    m_rootHeard.resize(m_chords.size());
    m_tones.resize(m_chords.size());
    for (std::size_t s = 0; s < m_chords.size(); ++s) {
        const Chord& c = m_chords[s];
        m_rootGroup[s] = static_cast<std::uint8_t>(c.isNoChord() ? 12 : c.root);
        m_rootHeard[s] = !c.isNoChord() && !isSymmetric(c.quality) && config.missingRootPenalty > 0.0;
        m_tones[s] = c.isNoChord() ? PitchClassMask{0} : c.pitchClasses();
    }
    m_motion[5] = config.fallingFifthBonus;
    m_motion[7] = config.risingFifthBonus;
    // Switching: leave with probability 1/(frames per chord), enter a state in
    // proportion to exp(prior).
    const double leave = config.frameSeconds / config.meanChordSeconds;
    m_logStay = std::log1p(-leave);
    std::vector<double> weights(prior.size());
    for (std::size_t s = 0; s < prior.size(); ++s) weights[s] = prior[s];
    const double norm = logSumExp(weights);
    m_framePrior.resize(prior.size());
    // N's evidence is its own (flat profile, quiet frames, noChordPenalty):
    // its entry prior is not charged per frame.
    for (std::size_t s = 0; s < prior.size(); ++s) m_framePrior[s] = s == kNoChord ? 0.0 : config.framePriorWeight * prior[s];
    m_logEnter.resize(prior.size());
    m_logPrior.resize(prior.size());
    for (std::size_t s = 0; s < prior.size(); ++s) {
        m_logPrior[s] = prior[s] - norm;
        m_logEnter[s] = std::log(leave) + m_logPrior[s];
    }
}

void ChordModel::emissions(const ChromaFrame& frame, std::span<double> out) const {
    SP_ASSERT(out.size() == m_chords.size(), "one score per state");
    const auto t = toDistribution(frame.treble);
    const auto b = toDistribution(frame.bass);
    // How much of the frame or span has a bass at all. Frames are
    // max-normalised, so a span's pooled bass peaks at the share of its frames
    // whose strongest bass note is that pitch class: a bass heard in one frame
    // of five (a note of the next chord leaking in) is weak evidence, not the
    // whole distribution that toDistribution makes of it.
    double bassPresence = 1.0;
    if (m_config.bassByPresence) {
        bassPresence = 0.0;
        for (float v : frame.bass) bassPresence = std::max(bassPresence, static_cast<double>(v));
        bassPresence = std::min(1.0, bassPresence);
    }
    // Quiet frames: the chroma is noise, N should win. A smooth log-odds term
    // of the energy relative to the silence level.
    const double e = static_cast<double>(frame.energy);
    const double quiet = e <= 0.0 ? 1.0 : 1.0 / (1.0 + std::pow(e / m_config.silenceEnergy, 2.0));
    // Shape of the treble chroma: mean / max (1/12 for one pitch class, 1 when flat).
    double tMax = 0.0, tMean = 0.0;
    for (std::size_t i = 0; i < 12; ++i) {
        tMax = std::max(tMax, t[i]);
        tMean += t[i] / 12.0;
    }
    const double flatness = tMax > 0.0 ? tMean / tMax : 1.0;
    const double shaped = std::clamp((m_config.noChordFlatHigh - flatness) / (m_config.noChordFlatHigh - m_config.noChordFlatLow), 0.0, 1.0);
    for (std::size_t s = 0; s < m_chords.size(); ++s) {
        double treble = 0.0, bass = 0.0;
        for (std::size_t i = 0; i < 12; ++i) {
            treble += t[i] * static_cast<double>(m_logTone[s][i]);
            bass += b[i] * static_cast<double>(m_logBass[s][i]);
        }
        double score = m_config.trebleWeight * treble + m_config.bassWeight * bassPresence * bass + m_framePrior[s];
        if (m_rootHeard[s]) {
            const PitchClassMask tones = m_tones[s];
            double sum = 0.0;
            int n = 0;
            for (std::size_t i = 0; i < 12; ++i) {
                if (tones & (1u << i)) {
                    sum += t[i];
                    ++n;
                }
            }
            if (sum > 0.0) {
                const double ratio = t[m_rootGroup[s]] * n / sum;
                score -= m_config.missingRootPenalty * std::max(0.0, 1.0 - ratio);
            }
        }
        if (s == kNoChord) score += 20.0 * quiet - m_config.noChordPenalty * shaped * (1.0 - quiet);
        out[s] = score;
    }
}

namespace {

// One Viterbi step: next[s] = emit[s] + max(score[s] + stay, best + enter[s]).
// Writes the predecessor of each state into back.
// logStay: log probability of keeping the chord over the step; logLeave: of
// changing it (then the new state follows the model's prior).
void viterbiStep(const ChordModel& model, double logStay, double logLeave, std::span<const double> score,
                 std::span<const double> emit, std::span<double> next, std::span<std::uint16_t> back) {
    const std::size_t n = score.size();
    std::size_t best = 0;
    for (std::size_t s = 1; s < n; ++s) {
        if (score[s] > score[best]) best = s;
    }
    // With a root-motion model: the best predecessor of each root group
    // (13: 12 roots and N), then the best move into each root.
    std::array<std::size_t, 13> moveFrom{};
    std::array<double, 13> moveScore{};
    const bool motion = model.hasRootMotion();
    if (motion) {
        std::array<std::size_t, 13> groupBest{};
        std::array<bool, 13> seen{};
        for (std::size_t s = 0; s < n; ++s) {
            const std::size_t g = model.rootGroup(s);
            if (!seen[g] || score[s] > score[groupBest[g]]) groupBest[g] = s;
            seen[g] = true;
        }
        for (std::size_t to = 0; to < 13; ++to) {
            moveFrom[to] = best;
            moveScore[to] = score[best];
            for (std::size_t g = 0; g < 12; ++g) {
                if (!seen[g] || to == 12) continue;
                const double v = score[groupBest[g]] + model.motionBonus(static_cast<int>((to + 12 - g) % 12));
                if (v > moveScore[to]) {
                    moveScore[to] = v;
                    moveFrom[to] = groupBest[g];
                }
            }
        }
    }
    for (std::size_t s = 0; s < n; ++s) {
        const double stay = score[s] + logStay;
        const std::size_t from = motion ? moveFrom[model.rootGroup(s)] : best;
        const double move = (motion ? moveScore[model.rootGroup(s)] : score[best]) + logLeave + model.logPrior(s);
        if (stay >= move) {
            next[s] = emit[s] + stay;
            back[s] = static_cast<std::uint16_t>(s);
        } else {
            next[s] = emit[s] + move;
            back[s] = static_cast<std::uint16_t>(from);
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
        viterbiStep(model, model.logStay(), std::log1p(-std::exp(model.logStay())), score, emit, next,
                    std::span(back).subspan(k * n, n));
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
        viterbiStep(m_model, m_model.logStay(), std::log1p(-std::exp(m_model.logStay())), m_score, m_emit, m_next,
                    back);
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

std::vector<ChromaSpan> poolChroma(std::span<const ChromaFrame> frames, std::span<const double> boundaries) {
    std::vector<ChromaSpan> out;
    if (boundaries.size() < 2) return out;
    std::size_t k = 0;
    while (k < frames.size() && frames[k].time < boundaries[0]) ++k;
    ChromaSpan cur;
    cur.start = boundaries[0];
    for (std::size_t b = 1; b < boundaries.size(); ++b) {
        for (; k < frames.size() && frames[k].time < boundaries[b]; ++k) {
            const ChromaFrame& f = frames[k];
            for (std::size_t i = 0; i < 12; ++i) {
                cur.chroma.treble[i] += f.treble[i];
                cur.chroma.bass[i] += f.bass[i];
            }
            cur.chroma.energy += f.energy;
            ++cur.frames;
        }
        // An empty span (boundaries closer than a hop) joins the next one.
        if (cur.frames == 0 && b + 1 < boundaries.size()) continue;
        cur.end = boundaries[b];
        if (cur.frames > 0) {
            const float inv = 1.0f / static_cast<float>(cur.frames);
            for (std::size_t i = 0; i < 12; ++i) {
                cur.chroma.treble[i] *= inv;
                cur.chroma.bass[i] *= inv;
            }
            cur.chroma.energy *= inv;
        }
        cur.chroma.time = 0.5 * (cur.start + cur.end);
        if (cur.frames > 0) {
            out.push_back(cur);
        } else if (!out.empty()) {
            out.back().end = cur.end;   // trailing empty span: extend the last one
        }
        cur = ChromaSpan{};
        cur.start = boundaries[b];
    }
    return out;
}

std::vector<double> spanBoundaries(std::span<const double> beats, double duration, int subdivisions,
                                   double maxSpanSeconds) {
    SP_ASSERT(subdivisions >= 1 && maxSpanSeconds > 0.0, "subdivisions >= 1, positive span");
    std::vector<double> out{0.0};
    // Cuts (out.back(), to] into equal parts of at most maxSpanSeconds.
    auto fill = [&](double to, int parts) {
        const double from = out.back();
        if (!(to > from)) return;
        const int n = std::max(parts, static_cast<int>(std::ceil((to - from) / maxSpanSeconds - 1e-9)));
        for (int i = 1; i <= n; ++i) out.push_back(from + (to - from) * i / n);
    };
    for (double b : beats) {
        if (!(b > out.back()) || b >= duration) continue;
        fill(b, out.size() == 1 ? 1 : subdivisions);
    }
    fill(duration, 1);
    return out;
}

namespace {

// Evidence of a span: the frame emission of its mean chroma, times its weight.
void spanEmissions(const ChordModel& model, const ChromaSpan& span, std::span<double> out) {
    model.emissions(span.chroma, out);
    if (span.key >= 0 && span.key < 24) {
        const auto bias = model.keyBias(span.key);
        for (std::size_t s = 0; s < out.size(); ++s) out[s] += static_cast<double>(bias[s]);
    }
    const double w = std::pow(static_cast<double>(std::max(1, span.frames)), model.config().spanEvidenceExponent);
    for (double& v : out) v *= w;
}

// Survival of a chord over a span of `seconds`, and its complement.
std::pair<double, double> spanTransition(const ChordModel& model, double seconds) {
    const double x = std::max(seconds, 1e-3) / model.config().meanChordSeconds;
    return {-x, std::log(-std::expm1(-x))};
}

}  // namespace

double toneSupport(const ChromaFrame& chroma, const Chord& chord) {
    if (chord.isNoChord()) return 1.0;
    const PitchClassMask tones = chord.pitchClasses();
    float strongest = 0.0f;
    for (int pc = 0; pc < 12; ++pc) {
        if (tones & (1u << pc)) strongest = std::max(strongest, chroma.treble[pc] + chroma.bass[pc]);
    }
    if (!(strongest > 0.0f)) return 0.0;
    double sum = 0.0;
    int count = 0;
    for (int pc = 0; pc < 12; ++pc) {
        if (!(tones & (1u << pc))) continue;
        sum += std::min(1.0, static_cast<double>(chroma.treble[pc] + chroma.bass[pc]) / (kSoundingShare * static_cast<double>(strongest)));
        ++count;
    }
    return count > 0 ? sum / count : 0.0;
}

namespace {

// Segments of equal states along `path`. A segment's confidence is the
// time-weighted mean of its spans' `spanConfidence`, or when that is empty
// of the chosen state's emission posterior under flat priors, each times
// the span's toneSupport of the chord.
std::vector<ChordSegment> spanSegments(const ChordModel& model, std::span<const ChromaSpan> spans,
                                       std::span<const std::size_t> path, std::span<const double> spanConfidence = {}) {
    std::vector<ChordSegment> out;
    std::vector<double> emit(model.stateCount());
    std::size_t start = 0;
    double conf = 0.0, weight = 0.0;
    for (std::size_t i = 0; i < spans.size(); ++i) {
        double c = 0.0;
        if (spanConfidence.empty()) {
            model.emissions(spans[i].chroma, emit);
            c = framePosterior(emit, path[i]);
        } else {
            c = spanConfidence[i];
        }
        c *= toneSupport(spans[i].chroma, model.chord(path[i]));
        const double d = spans[i].end - spans[i].start;
        conf += d * c;
        weight += d;
        if (i + 1 < spans.size() && path[i + 1] == path[start]) continue;
        ChordSegment seg;
        seg.start = spans[start].start;
        seg.end = spans[i].end;
        seg.chord = model.chord(path[start]);
        seg.confidence = weight > 0.0 ? std::clamp(conf / weight, 0.0, 1.0) : 0.0;
        out.push_back(seg);
        start = i + 1;
        conf = weight = 0.0;
    }
    return out;
}

}  // namespace

std::vector<ChordSegment> decodeChordSpans(const ChordModel& model, std::span<const ChromaSpan> spans) {
    const std::size_t n = model.stateCount();
    const std::size_t t = spans.size();
    if (t == 0) return {};
    std::vector<double> score(n), next(n), emit(n);
    std::vector<std::uint16_t> back(n * t);
    spanEmissions(model, spans[0], emit);
    for (std::size_t s = 0; s < n; ++s) score[s] = emit[s] + model.logPrior(s);
    for (std::size_t k = 1; k < t; ++k) {
        spanEmissions(model, spans[k], emit);
        const auto [stay, leave] = spanTransition(model, spans[k].end - spans[k].start);
        viterbiStep(model, stay, leave, score, emit, next, std::span(back).subspan(k * n, n));
        std::swap(score, next);
    }
    std::vector<std::size_t> path(t);
    path[t - 1] = static_cast<std::size_t>(std::max_element(score.begin(), score.end()) - score.begin());
    for (std::size_t k = t - 1; k > 0; --k) path[k - 1] = back[k * n + path[k]];
    return spanSegments(model, spans, path);
}

namespace {

// log(exp(a) + exp(b)).
double logAdd(double a, double b) {
    if (a == kNegInf) return b;
    if (b == kNegInf) return a;
    return a > b ? a + std::log1p(std::exp(b - a)) : b + std::log1p(std::exp(a - b));
}

// Root-motion bonus of a change between root groups (N, group 12, takes and gives none).
double groupMotion(const ChordModel& model, std::size_t from, std::size_t to) {
    return from < 12 && to < 12 ? model.motionBonus(static_cast<int>((to + 12 - from) % 12)) : 0.0;
}

// Triad class of a chord, what the majmin comparison sees: 0 maj, 1 min,
// 2 dim, 3 aug, 4 sus, 5 N.
std::size_t triadClass(const Chord& c) {
    if (c.isNoChord()) return 5;
    const PitchClassMask m = qualityIntervals(c.quality);
    const bool minorThird = m & (1u << 3), majorThird = m & (1u << 4), fifth = m & (1u << 7);
    if (majorThird && fifth) return 0;
    if (minorThird && fifth) return 1;
    if (minorThird && (m & (1u << 6))) return 2;
    if (majorThird && (m & (1u << 8))) return 3;
    return 4;
}

// Evidence of a span for the sum-product passes. Non-finite chroma (NaN,
// inf from a caller's bug) makes every state equally unlikely rather than
// poisoning the sums.
void spanEvidence(const ChordModel& model, const ChromaSpan& span, std::span<double> out) {
    spanEmissions(model, span, out);
    for (double& v : out) {
        if (!std::isfinite(v)) v = -1e30;
    }
}

// Shifts v so that its largest value is 0 (only differences matter).
void shiftToZero(std::span<double> v) {
    const double top = *std::max_element(v.begin(), v.end());
    for (double& x : v) x -= top;
}

// The root-motion sums of one step over root groups (13: 12 roots and N).
// into: out[to] = log sum over from of exp(group[from] + bonus(from -> to));
// otherwise out[from] = log sum over to of exp(group[to] + bonus(from -> to)).
std::array<double, 13> sumMoves(const ChordModel& model, const std::array<double, 13>& group, bool into) {
    std::array<double, 13> out{};
    for (std::size_t a = 0; a < 13; ++a) {
        out[a] = kNegInf;
        for (std::size_t b = 0; b < 13; ++b) {
            out[a] = logAdd(out[a], group[b] + (into ? groupMotion(model, b, a) : groupMotion(model, a, b)));
        }
    }
    return out;
}

// First span: alpha = evidence + entry prior.
void forwardStart(const ChordModel& model, std::span<const double> emit, std::span<double> alpha) {
    for (std::size_t s = 0; s < alpha.size(); ++s) alpha[s] = emit[s] + model.logPrior(s);
    shiftToZero(alpha);
}

// alpha of a span from the previous span's: every path into each state,
// staying or moving (moves summed per root group, as viterbiStep maximises
// over them). stay / leave: the span's spanTransition.
void forwardStep(const ChordModel& model, std::span<const double> prev, std::span<const double> emit, double stay,
                 double leave, std::span<double> alpha) {
    const std::size_t n = prev.size();
    std::array<double, 13> group{};
    group.fill(kNegInf);
    for (std::size_t s = 0; s < n; ++s) group[model.rootGroup(s)] = logAdd(group[model.rootGroup(s)], prev[s]);
    const auto moves = sumMoves(model, group, true);
    for (std::size_t s = 0; s < n; ++s) {
        alpha[s] = emit[s] + logAdd(prev[s] + stay, leave + model.logPrior(s) + moves[model.rootGroup(s)]);
    }
    shiftToZero(alpha);
}

// beta of a span from the next span's: emitNext, stay and leave are the next
// span's evidence and transition. `ahead` is scratch of the same size.
void backwardStep(const ChordModel& model, std::span<const double> next, std::span<const double> emitNext, double stay,
                  double leave, std::span<double> ahead, std::span<double> beta) {
    const std::size_t n = next.size();
    std::array<double, 13> group{};
    group.fill(kNegInf);
    for (std::size_t s = 0; s < n; ++s) {
        ahead[s] = emitNext[s] + next[s];
        group[model.rootGroup(s)] = logAdd(group[model.rootGroup(s)], model.logPrior(s) + ahead[s]);
    }
    const auto moves = sumMoves(model, group, false);
    for (std::size_t s = 0; s < n; ++s) beta[s] = logAdd(stay + ahead[s], leave + moves[model.rootGroup(s)]);
    shiftToZero(beta);
}

// Posterior = alpha x beta, normalised to sum 1, written into out.
void combine(std::span<const double> alpha, std::span<const double> beta, std::span<double> out) {
    for (std::size_t s = 0; s < out.size(); ++s) out[s] = alpha[s] + beta[s];
    const double z = logSumExp(out);
    for (double& v : out) v = std::exp(v - z);
}

// Each state's root group x 6 + triad class: what the decision sums over.
std::vector<std::size_t> triadGroups(const ChordModel& model) {
    std::vector<std::size_t> out(model.stateCount());
    for (std::size_t s = 0; s < out.size(); ++s) out[s] = model.rootGroup(s) * 6 + triadClass(model.chord(s));
    return out;
}

// The decision from one span's posterior: the root and triad with the
// largest summed posterior, then its quality, then its likeliest state.
// Returns the state; `chosen` gets the root and triad's posterior.
std::size_t decideFromPosterior(const ChordModel& model, std::span<const double> p, std::span<const std::size_t> triad,
                                double& chosen) {
    const std::size_t n = p.size();
    std::array<double, 13 * 6> byTriad{};
    for (std::size_t s = 0; s < n; ++s) byTriad[triad[s]] += p[s];
    const auto bestTriad = static_cast<std::size_t>(std::max_element(byTriad.begin(), byTriad.end()) - byTriad.begin());
    std::array<double, 16> byQuality{};
    for (std::size_t s = 0; s < n; ++s) {
        if (triad[s] == bestTriad) byQuality[static_cast<std::size_t>(model.chord(s).quality)] += p[s];
    }
    const auto bestQuality = static_cast<ChordQuality>(std::max_element(byQuality.begin(), byQuality.end()) - byQuality.begin());
    std::size_t best = n;
    for (std::size_t s = 0; s < n; ++s) {
        if (triad[s] == bestTriad && model.chord(s).quality == bestQuality && (best == n || p[s] > p[best])) best = s;
    }
    if (best == n) best = static_cast<std::size_t>(std::max_element(p.begin(), p.end()) - p.begin());   // not reached with finite posteriors
    chosen = byTriad[bestTriad];
    return best;
}

}  // namespace

std::vector<double> chordSpanPosteriors(const ChordModel& model, std::span<const ChromaSpan> spans) {
    const std::size_t n = model.stateCount();
    const std::size_t t = spans.size();
    std::vector<double> post(n * t);
    if (t == 0) return post;
    // Forward: post[k] holds log alpha of span k (the summed weight of every
    // path ending in each state there); then backward, turning it into the
    // posterior span by span.
    std::vector<double> emit(n), beta(n, 0.0), next(n), ahead(n), alpha(n);
    auto row = [&](std::size_t k) { return std::span<double>(post).subspan(k * n, n); };
    spanEvidence(model, spans[0], emit);
    forwardStart(model, emit, row(0));
    for (std::size_t k = 1; k < t; ++k) {
        spanEvidence(model, spans[k], emit);
        const auto [stay, leave] = spanTransition(model, spans[k].end - spans[k].start);
        forwardStep(model, row(k - 1), emit, stay, leave, row(k));
    }
    for (std::size_t k = t; k-- > 0;) {
        if (k + 1 < t) {
            spanEvidence(model, spans[k + 1], emit);
            const auto [stay, leave] = spanTransition(model, spans[k + 1].end - spans[k + 1].start);
            next.swap(beta);
            backwardStep(model, next, emit, stay, leave, ahead, beta);
        }
        std::copy(row(k).begin(), row(k).end(), alpha.begin());
        combine(alpha, beta, row(k));
    }
    return post;
}

std::vector<ChordSegment> decodeChordSpansPosterior(const ChordModel& model, std::span<const ChromaSpan> spans) {
    const std::size_t n = model.stateCount();
    const std::size_t t = spans.size();
    if (t == 0) return {};
    const std::vector<double> post = chordSpanPosteriors(model, spans);
    const std::vector<std::size_t> triad = triadGroups(model);
    std::vector<std::size_t> path(t);
    std::vector<double> chosen(t);   // posterior of the chosen root and triad
    for (std::size_t k = 0; k < t; ++k) {
        path[k] = decideFromPosterior(model, std::span<const double>(post).subspan(k * n, n), triad, chosen[k]);
    }
    return spanSegments(model, spans, path, chosen);
}

OnlineSpanDecoder::OnlineSpanDecoder(const ChordModel& model, double lagSeconds, bool posterior)
    : m_model(model), m_lag(std::max(0.0, lagSeconds)), m_posterior(posterior) {
    const std::size_t n = model.stateCount();
    // Every span holds at least one frame centre, so at most lag / frame + 2
    // spans wait for a decision at once.
    const auto ring = static_cast<std::size_t>(std::ceil(m_lag / model.config().frameSeconds)) + 3;
    m_ends.assign(ring, 0.0);
    m_trace.reserve(ring);
    if (m_posterior) {
        m_alpha.assign(ring, std::vector<double>(n, 0.0));
        m_evidence.assign(ring, std::vector<double>(n, 0.0));
        m_transition.assign(ring, {0.0, 0.0});
        m_triad = triadGroups(model);
        m_beta.assign(n, 0.0);
        m_nextBeta.assign(n, 0.0);
        m_ahead.assign(n, 0.0);
        m_post.assign(n, 0.0);
    } else {
        m_score.assign(n, 0.0);
        m_next.assign(n, 0.0);
        m_emit.assign(n, 0.0);
        m_back.assign(ring, std::vector<std::uint16_t>(n, 0));
    }
}

void OnlineSpanDecoder::push(const ChromaSpan& span, std::vector<std::pair<std::size_t, std::size_t>>& decided) {
    const std::size_t n = m_model.stateCount();
    const std::size_t ring = m_ends.size();
    // Ring full (spans shorter than a frame): decide the oldest now.
    if (m_spans - m_decided >= ring) decideUpTo(m_decided, decided);
    const std::size_t at = m_spans % ring;
    if (m_posterior) {
        spanEvidence(m_model, span, m_evidence[at]);
        if (m_spans == 0) {
            forwardStart(m_model, m_evidence[at], m_alpha[at]);
        } else {
            m_transition[at] = spanTransition(m_model, span.end - span.start);
            forwardStep(m_model, m_alpha[(m_spans - 1) % ring], m_evidence[at], m_transition[at].first,
                        m_transition[at].second, m_alpha[at]);
        }
    } else {
        spanEmissions(m_model, span, m_emit);
        auto& back = m_back[at];
        if (m_spans == 0) {
            for (std::size_t s = 0; s < n; ++s) {
                m_score[s] = m_emit[s] + m_model.logPrior(s);
                back[s] = static_cast<std::uint16_t>(s);
            }
        } else {
            const auto [stay, leave] = spanTransition(m_model, span.end - span.start);
            viterbiStep(m_model, stay, leave, m_score, m_emit, m_next, back);
            std::swap(m_score, m_next);
            const double top = *std::max_element(m_score.begin(), m_score.end());
            for (double& v : m_score) v -= top;
        }
    }
    m_ends[at] = span.end;
    ++m_spans;
    std::size_t last = m_decided;
    while (last < m_spans && m_ends[last % ring] + m_lag <= span.end + 1e-9) ++last;
    if (last > m_decided) decideUpTo(last - 1, decided);
}

void OnlineSpanDecoder::decideUpTo(std::size_t last, std::vector<std::pair<std::size_t, std::size_t>>& decided) {
    const std::size_t ring = m_ends.size();
    m_trace.clear();
    if (m_posterior) {
        // Backward from the newest span down to the oldest undecided one.
        std::fill(m_beta.begin(), m_beta.end(), 0.0);
        for (std::size_t k = m_spans - 1;; --k) {
            if (k + 1 < m_spans) {
                const auto& tr = m_transition[(k + 1) % ring];
                m_nextBeta.swap(m_beta);
                backwardStep(m_model, m_nextBeta, m_evidence[(k + 1) % ring], tr.first, tr.second, m_ahead, m_beta);
            }
            if (k <= last) {
                combine(m_alpha[k % ring], m_beta, m_post);
                double chosen = 0.0;
                m_trace.push_back(decideFromPosterior(m_model, m_post, m_triad, chosen));
            }
            if (k == m_decided) break;
        }
    } else {
        std::size_t state = static_cast<std::size_t>(std::max_element(m_score.begin(), m_score.end()) - m_score.begin());
        for (std::size_t k = m_spans - 1;; --k) {
            if (k <= last) m_trace.push_back(state);
            if (k == m_decided) break;
            state = m_back[k % ring][state];
        }
    }
    // m_trace holds states of spans last, last-1, ..., m_decided.
    for (std::size_t i = m_trace.size(); i-- > 0;) decided.emplace_back(last - i, m_trace[i]);
    m_decided = last + 1;
}

void OnlineSpanDecoder::finish(std::vector<std::pair<std::size_t, std::size_t>>& decided) {
    if (m_spans > m_decided) decideUpTo(m_spans - 1, decided);
}

std::vector<ChordSegment> decodeChordSpansOnline(const ChordModel& model, std::span<const ChromaSpan> spans,
                                                 double lagSeconds, bool posterior) {
    OnlineSpanDecoder decoder(model, lagSeconds, posterior);
    std::vector<std::pair<std::size_t, std::size_t>> decided;
    for (const auto& s : spans) decoder.push(s, decided);
    decoder.finish(decided);
    std::vector<std::size_t> path(spans.size());
    for (const auto& [span, state] : decided) path[span] = state;
    return spanSegments(model, spans, path);
}

void holdChordsThroughRests(std::vector<ChordSegment>& segments, double seconds) {
    if (!(seconds > 0.0)) return;
    std::vector<ChordSegment> out;
    out.reserve(segments.size());
    for (ChordSegment& s : segments) {
        if (s.chord.isNoChord() && !out.empty() && !out.back().chord.isNoChord()) {
            const double held = std::min(s.end, s.start + seconds);
            out.back().end = held;
            if (s.end <= held) continue;
            s.start = held;
        } else if (!out.empty() && out.back().chord == s.chord && !s.chord.isNoChord()) {
            // The chord after a short rest is the one before it: one segment.
            out.back().end = s.end;
            continue;
        }
        out.push_back(s);
    }
    segments = std::move(out);
}

}  // namespace swarmpaint::music
