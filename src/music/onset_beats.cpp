#include "swarmpaint/music/onset_beats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swarmpaint::music {
namespace {

std::vector<double> onsetEnvelope(std::span<const std::pair<double, double>> onsets, std::size_t length,
                                  const OnsetBeatConfig& c) {
    std::vector<double> raw(length, 0.0);
    for (const auto& [t, w] : onsets) {
        const auto i = static_cast<long>(std::lround(t * c.envelopeRate));
        if (i >= 0 && static_cast<std::size_t>(i) < length && w > 0.0) raw[static_cast<std::size_t>(i)] += w;
    }
    const double sigma = std::max(1e-3, c.smoothingSeconds * c.envelopeRate);   // envelope samples
    const int half = static_cast<int>(std::ceil(3.0 * sigma));
    std::vector<double> kernel(static_cast<std::size_t>(2 * half + 1));
    for (int k = -half; k <= half; ++k) kernel[static_cast<std::size_t>(k + half)] = std::exp(-0.5 * k * k / (sigma * sigma));
    std::vector<double> env(length, 0.0);
    for (std::size_t i = 0; i < length; ++i) {
        if (raw[i] == 0.0) continue;
        for (int k = -half; k <= half; ++k) {
            const long j = static_cast<long>(i) + k;
            if (j >= 0 && static_cast<std::size_t>(j) < length) env[static_cast<std::size_t>(j)] += raw[i] * kernel[static_cast<std::size_t>(k + half)];
        }
    }
    // Scale to unit standard deviation so that the tightness means the same for any piece.
    const double mean = std::accumulate(env.begin(), env.end(), 0.0) / static_cast<double>(std::max<std::size_t>(1, length));
    double var = 0.0;
    for (double v : env) var += (v - mean) * (v - mean);
    const double sd = std::sqrt(var / static_cast<double>(std::max<std::size_t>(1, length)));
    if (sd > 0.0) {
        for (double& v : env) v /= sd;
    }
    return env;
}

// Fractional period in envelope samples, or 0.
double estimatePeriod(const std::vector<double>& env, const OnsetBeatConfig& c) {
    const auto minLag = static_cast<std::size_t>(std::floor(60.0 * c.envelopeRate / c.maxBpm));
    const auto maxLag = static_cast<std::size_t>(std::ceil(60.0 * c.envelopeRate / c.minBpm));
    if (env.size() < 2 * maxLag || minLag < 2) return 0.0;
    const std::size_t topLag = 2 * maxLag + 2;   // the double of every period
    std::vector<double> acc(topLag + 1, 0.0);
    const auto window = std::max<std::size_t>(2 * maxLag, static_cast<std::size_t>(c.windowSeconds * c.envelopeRate));
    const std::size_t hop = window / 2;
    std::vector<double> local(topLag + 1);
    for (std::size_t start = 0; start + maxLag < env.size(); start += hop) {
        const std::size_t end = std::min(env.size(), start + window);
        double zero = 0.0;
        for (std::size_t i = start; i < end; ++i) zero += env[i] * env[i];
        if (zero <= 0.0) continue;
        for (std::size_t lag = minLag / 2; lag <= topLag; ++lag) {
            double s = 0.0;
            for (std::size_t i = start; i + lag < end; ++i) s += env[i] * env[i + lag];
            local[lag] = s / zero;
        }
        for (std::size_t lag = minLag / 2; lag <= topLag; ++lag) acc[lag] += local[lag];
    }
    // Autocorrelation at a fractional lag (linear interpolation); 0 outside.
    auto at = [&](double lag) {
        if (lag < 0.0) return 0.0;
        const auto i = static_cast<std::size_t>(lag);
        if (i + 1 >= acc.size()) return 0.0;
        const double f = lag - static_cast<double>(i);
        return (1.0 - f) * acc[i] + f * acc[i + 1];
    };
    // A beat period is also confirmed by its half and its double (the pulse
    // below it and the bar above): in duple music a period of three pulses
    // (a dotted beat) has nothing at its half, so a stream of even eighths is
    // not read in dotted quarters just because they sit nearer the prior.
    auto weighted = [&](std::size_t lag) {
        const double bpm = 60.0 * c.envelopeRate / static_cast<double>(lag);
        const double o = std::log2(bpm / c.priorBpm) / c.priorOctaves;
        const auto l = static_cast<double>(lag);
        const double strength = acc[lag] + c.levelWeight * (at(0.5 * l) + at(2.0 * l));
        return strength * std::exp(-0.5 * o * o);
    };
    std::size_t best = 0;
    double bestScore = 0.0;
    for (std::size_t lag = minLag; lag <= maxLag; ++lag) {
        // Only local maxima of the autocorrelation are periods.
        if (acc[lag] < acc[lag - 1] || acc[lag] < acc[lag + 1]) continue;
        const double s = weighted(lag);
        if (s > bestScore) {
            bestScore = s;
            best = lag;
        }
    }
    if (best == 0) return 0.0;
    // Parabolic refinement of the peak.
    const double a = acc[best - 1], b = acc[best], d = acc[best + 1];
    const double denom = a - 2.0 * b + d;
    const double shift = denom < 0.0 ? std::clamp(0.5 * (a - d) / denom, -0.5, 0.5) : 0.0;
    return static_cast<double>(best) + shift;
}

}  // namespace

OnsetBeats trackBeatsFromOnsets(std::span<const std::pair<double, double>> onsets, double duration,
                                const OnsetBeatConfig& c) {
    OnsetBeats out;
    double last = 0.0;
    for (const auto& o : onsets) last = std::max(last, o.first);
    const double end = duration > 0.0 ? std::max(duration, last) : last;
    const auto length = static_cast<std::size_t>(std::ceil(end * c.envelopeRate)) + 1;
    if (onsets.size() < 4 || length < 4) return out;
    const std::vector<double> env = onsetEnvelope(onsets, length, c);
    const double period = estimatePeriod(env, c);
    if (!(period > 0.0)) return out;
    out.periodSeconds = period / c.envelopeRate;

    // Dynamic programming: score[i] = max over predecessors j = i - d, d in
    // [minInterval P, maxInterval P], of score[j] + env[i] d / P
    // - tightness * log(d / P)^2: the onset strength at a beat weighed by
    // the time the beat covers.
    std::vector<double> score(length);
    std::vector<long> back(length, -1);
    const auto lo = static_cast<long>(std::max(1.0, std::round(c.minInterval * period)));
    const auto hi = std::max(lo, static_cast<long>(std::round(c.maxInterval * period)));
    std::vector<double> penalty(static_cast<std::size_t>(hi + 1), 0.0);
    std::vector<double> share(static_cast<std::size_t>(hi + 1), 0.0);   // d / P
    for (long d = lo; d <= hi; ++d) {
        const double r = static_cast<double>(d) / period;
        const double l = std::log(r);
        penalty[static_cast<std::size_t>(d)] = c.tightness * l * l;
        share[static_cast<std::size_t>(d)] = r;
    }
    for (std::size_t i = 0; i < length; ++i) {
        // Every beat after the first has a predecessor, even through a rest
        // (beats go on at the period), so the path spans the whole piece.
        // The first beat covers one period.
        double best = static_cast<long>(i) >= lo ? -1e300 : env[i];
        long arg = -1;
        for (long d = lo; d <= hi && static_cast<long>(i) - d >= 0; ++d) {
            const auto j = static_cast<std::size_t>(static_cast<long>(i) - d);
            const auto k = static_cast<std::size_t>(d);
            const double s = score[j] + env[i] * share[k] - penalty[k];
            if (s > best) {
                best = s;
                arg = static_cast<long>(j);
            }
        }
        score[i] = best;
        back[i] = arg;
    }
    // The last beat: the best score within the final period.
    const auto tailStart = length > static_cast<std::size_t>(hi) ? length - static_cast<std::size_t>(std::round(period)) : 0;
    std::size_t at = tailStart;
    for (std::size_t i = tailStart; i < length; ++i) {
        if (score[i] > score[at]) at = i;
    }
    for (long i = static_cast<long>(at); i >= 0; i = back[static_cast<std::size_t>(i)]) {
        out.beats.push_back(static_cast<double>(i) / c.envelopeRate);
    }
    std::reverse(out.beats.begin(), out.beats.end());
    return out;
}

}  // namespace swarmpaint::music
