#include "swarmpaint/music/key_finder.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>

namespace swarmpaint::music {
namespace {

// Temperley's profiles from the Kostka-Payne corpus (Music and Probability,
// 2007), tonic first: the share of segments in which each scale degree
// sounds. They separate a key from its parallel far better than Krumhansl &
// Kessler's probe-tone ratings (the minor third: 0.082 in major, 0.618 in
// minor), which read an A minor i-V7 vamp as A major.
constexpr std::array<double, 12> kMajorProfile{0.748, 0.060, 0.488, 0.082, 0.670, 0.460,
                                               0.096, 0.715, 0.104, 0.366, 0.057, 0.400};
constexpr std::array<double, 12> kMinorProfile{0.712, 0.084, 0.474, 0.618, 0.049, 0.460,
                                               0.105, 0.747, 0.404, 0.067, 0.133, 0.330};

struct LogProfiles {
    std::array<std::array<double, 12>, 24> logp{};
    LogProfiles() {
        for (int mode = 0; mode < 2; ++mode) {
            const auto& prof = mode == 0 ? kMajorProfile : kMinorProfile;
            double sum = 0.0;
            for (double v : prof) sum += v;
            for (int tonic = 0; tonic < 12; ++tonic) {
                for (int pc = 0; pc < 12; ++pc) {
                    logp[static_cast<std::size_t>(mode * 12 + tonic)][static_cast<std::size_t>(pc)] =
                        std::log(prof[static_cast<std::size_t>((pc - tonic + 12) % 12)] / sum);
                }
            }
        }
    }
};

const LogProfiles& profiles() {
    static const LogProfiles p;
    return p;
}

std::array<double, 12> frameDistribution(const ChromaFrame& f, double bassWeight) {
    std::array<double, 12> d{};
    for (std::size_t i = 0; i < 12; ++i) {
        d[i] = std::max(0.0, static_cast<double>(f.treble[i])) + bassWeight * std::max(0.0, static_cast<double>(f.bass[i]));
    }
    return d;
}

void normalise(std::array<double, 12>& d) {
    double s = 0.0;
    for (double v : d) s += v;
    if (s > 0.0) {
        for (double& v : d) v /= s;
    }
}

// Steps on the circle of fifths between two tonics (0..6).
int fifthsApart(int a, int b) {
    const int steps = ((b - a) * 7 % 12 + 12) % 12;   // semitones -> fifths
    return std::min(steps, 12 - steps);
}

// Relatedness of two keys for modulation: 0 = the same, small = close.
double keyDistance(int from, int to) {
    const Key a = keyFromIndex(from), b = keyFromIndex(to);
    // Compare as the relative major's tonic so that relative keys are close.
    const int ta = a.minor ? (a.tonic + 3) % 12 : a.tonic;
    const int tb = b.minor ? (b.tonic + 3) % 12 : b.tonic;
    double d = fifthsApart(ta, tb);
    if (a.minor != b.minor) d += 0.5;
    if (a.tonic == b.tonic && a.minor != b.minor) d = std::min(d, 1.5);   // parallel keys
    return d;
}

}  // namespace

std::array<double, 24> keyLogLikelihoods(const std::array<double, 12>& distribution) {
    std::array<double, 24> out{};
    const auto& p = profiles();
    for (std::size_t k = 0; k < 24; ++k) {
        double s = 0.0;
        for (std::size_t i = 0; i < 12; ++i) s += distribution[i] * p.logp[k][i];
        out[k] = s;
    }
    return out;
}

Key estimateGlobalKey(std::span<const ChromaFrame> frames, const KeyConfig& config) {
    std::array<double, 12> total{};
    for (const auto& f : frames) {
        const auto d = frameDistribution(f, config.bassWeight);
        for (std::size_t i = 0; i < 12; ++i) total[i] += d[i];
    }
    normalise(total);
    const auto ll = keyLogLikelihoods(total);
    return keyFromIndex(static_cast<int>(std::max_element(ll.begin(), ll.end()) - ll.begin()));
}

std::vector<KeySegment> estimateLocalKeys(std::span<const ChromaFrame> frames, const KeyConfig& config) {
    std::vector<KeySegment> out;
    if (frames.empty()) return out;
    // Blocks of about blockSeconds.
    struct Block {
        double start, end;
        std::array<double, 12> dist;
        bool silent;
    };
    std::vector<Block> blocks;
    const double t0 = frames.front().time;
    std::size_t i = 0;
    while (i < frames.size()) {
        const double blockStart = t0 + static_cast<double>(blocks.size()) * config.blockSeconds;
        const double blockEnd = blockStart + config.blockSeconds;
        Block b{blockStart, blockEnd, {}, true};
        while (i < frames.size() && frames[i].time < blockEnd) {
            const auto d = frameDistribution(frames[i], config.bassWeight);
            for (std::size_t k = 0; k < 12; ++k) b.dist[k] += d[k];
            ++i;
        }
        double s = 0.0;
        for (double v : b.dist) s += v;
        b.silent = s <= 0.0;
        normalise(b.dist);
        blocks.push_back(b);
    }

    // Evidence per block: the chroma of the window around it.
    {
        const auto half = static_cast<std::ptrdiff_t>(std::lround(0.5 * config.contextSeconds / config.blockSeconds));
        std::vector<std::array<double, 12>> raw;
        for (const auto& b : blocks) raw.push_back(b.dist);
        const auto count = static_cast<std::ptrdiff_t>(blocks.size());
        for (std::ptrdiff_t k = 0; k < count; ++k) {
            std::array<double, 12> sum{};
            for (std::ptrdiff_t j = std::max<std::ptrdiff_t>(0, k - half); j <= std::min(count - 1, k + half); ++j) {
                for (std::size_t pc = 0; pc < 12; ++pc) sum[pc] += raw[static_cast<std::size_t>(j)][pc];
            }
            normalise(sum);
            blocks[static_cast<std::size_t>(k)].dist = sum;
        }
    }

    // Transition log-probabilities.
    const double leave = std::min(0.5, config.blockSeconds / config.meanKeySeconds);
    std::array<std::array<double, 24>, 24> trans{};
    for (int a = 0; a < 24; ++a) {
        double norm = 0.0;
        for (int b = 0; b < 24; ++b) {
            if (b != a) norm += std::exp(-keyDistance(a, b));
        }
        for (int b = 0; b < 24; ++b) {
            trans[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] =
                b == a ? std::log1p(-leave) : std::log(leave) - keyDistance(a, b) - std::log(norm);
        }
    }

    const std::size_t n = blocks.size();
    std::vector<std::array<double, 24>> score(n);
    std::vector<std::array<std::uint8_t, 24>> back(n);
    auto emission = [&](const Block& b) {
        std::array<double, 24> e{};
        if (b.silent) return e;   // no evidence
        const auto ll = keyLogLikelihoods(b.dist);
        for (std::size_t k = 0; k < 24; ++k) e[k] = config.concentration * ll[k];
        return e;
    };
    score[0] = emission(blocks[0]);
    for (std::size_t t = 1; t < n; ++t) {
        const auto e = emission(blocks[t]);
        for (std::size_t b = 0; b < 24; ++b) {
            double best = -std::numeric_limits<double>::infinity();
            std::uint8_t arg = 0;
            for (std::size_t a = 0; a < 24; ++a) {
                const double v = score[t - 1][a] + trans[a][b];
                if (v > best) {
                    best = v;
                    arg = static_cast<std::uint8_t>(a);
                }
            }
            score[t][b] = best + e[b];
            back[t][b] = arg;
        }
    }
    std::vector<int> path(n);
    path[n - 1] = static_cast<int>(std::max_element(score[n - 1].begin(), score[n - 1].end()) - score[n - 1].begin());
    for (std::size_t t = n - 1; t > 0; --t) path[t - 1] = back[t][static_cast<std::size_t>(path[t])];

    for (std::size_t t = 0; t < n; ++t) {
        const Key k = keyFromIndex(path[t]);
        if (!out.empty() && out.back().key == k) {
            out.back().end = blocks[t].end;
        } else {
            out.push_back({t == 0 ? std::min(0.0, blocks[t].start) : blocks[t].start, blocks[t].end, k});
        }
    }
    out.back().end = std::max(out.back().end, frames.back().time);
    return out;
}

std::vector<int> estimateRunningKeys(std::span<const ChromaFrame> frames, double timeConstantSeconds,
                                     const KeyConfig& config) {
    std::vector<int> out(frames.size(), -1);
    std::array<double, 12> sum{};
    double last = frames.empty() ? 0.0 : frames.front().time;
    bool heard = false;
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const double decay = std::exp(-std::max(0.0, frames[k].time - last) / timeConstantSeconds);
        last = frames[k].time;
        const auto d = frameDistribution(frames[k], config.bassWeight);
        double total = 0.0;
        for (std::size_t i = 0; i < 12; ++i) {
            sum[i] = sum[i] * decay + d[i];
            total += sum[i];
        }
        heard = heard || total > 0.0;
        if (!heard) continue;
        std::array<double, 12> dist = sum;
        normalise(dist);
        const auto ll = keyLogLikelihoods(dist);
        out[k] = static_cast<int>(std::max_element(ll.begin(), ll.end()) - ll.begin());
    }
    return out;
}

Key keyAt(std::span<const KeySegment> keys, double time) {
    if (keys.empty()) return Key{};
    for (const auto& k : keys) {
        if (time < k.end) return k.key;
    }
    return keys.back().key;
}

}  // namespace swarmpaint::music
