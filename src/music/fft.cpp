#include "fft.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace swarmpaint::music {

RealFft::RealFft(std::size_t n) : m_n(n), m_half(n / 2) {
    if (n < 4 || (n & (n - 1)) != 0) throw std::invalid_argument("RealFft: length must be a power of two >= 4");
    const std::size_t h = m_half;
    int bits = 0;
    while ((std::size_t{1} << bits) < h) ++bits;
    m_bitReverse.resize(h);
    for (std::size_t i = 0; i < h; ++i) {
        std::size_t r = 0;
        for (int b = 0; b < bits; ++b)
            if ((i >> b) & 1u) r |= std::size_t{1} << (bits - 1 - b);
        m_bitReverse[i] = r;
    }
    // Twiddles of the stage with butterflies of span `len` (len = 2, 4, ..., h):
    // exp(-2 pi i j / len), j = 0..len/2-1, stored contiguously so the inner
    // loop reads them with unit stride. Total h - 1 values. Computed in double.
    m_twRe.reserve(h);
    m_twIm.reserve(h);
    for (std::size_t len = 2; len <= h; len *= 2) {
        for (std::size_t j = 0; j < len / 2; ++j) {
            const double a = -2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(len);
            m_twRe.push_back(static_cast<float>(std::cos(a)));
            m_twIm.push_back(static_cast<float>(std::sin(a)));
        }
    }
    m_splitRe.resize(h + 1);
    m_splitIm.resize(h + 1);
    for (std::size_t k = 0; k <= h; ++k) {
        const double a = -2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
        m_splitRe[k] = static_cast<float>(std::cos(a));
        m_splitIm[k] = static_cast<float>(std::sin(a));
    }
    m_zRe.resize(h);
    m_zIm.resize(h);
}

void RealFft::forward(std::span<const float> input, std::span<float> re, std::span<float> im) {
    if (input.size() != m_n || re.size() != m_half + 1 || im.size() != m_half + 1)
        throw std::invalid_argument("RealFft::forward: wrong buffer sizes");
    const std::size_t h = m_half;
    float* zr = m_zRe.data();
    float* zi = m_zIm.data();
    // Pack z[t] = x[2t] + i x[2t+1] in bit-reversed order.
    for (std::size_t t = 0; t < h; ++t) {
        const std::size_t r = m_bitReverse[t];
        zr[r] = input[2 * t];
        zi[r] = input[2 * t + 1];
    }
    // Iterative radix-2 decimation in time.
    const float* twr = m_twRe.data();
    const float* twi = m_twIm.data();
    for (std::size_t len = 2; len <= h; len *= 2) {
        const std::size_t half = len / 2;
        for (std::size_t base = 0; base < h; base += len) {
            float* ar = zr + base;
            float* ai = zi + base;
            float* br = ar + half;
            float* bi = ai + half;
            for (std::size_t j = 0; j < half; ++j) {
                const float tr = br[j] * twr[j] - bi[j] * twi[j];
                const float ti = br[j] * twi[j] + bi[j] * twr[j];
                br[j] = ar[j] - tr;
                bi[j] = ai[j] - ti;
                ar[j] += tr;
                ai[j] += ti;
            }
        }
        twr += half;
        twi += half;
    }
    // Split: E[k] = (Z[k] + conj Z[h-k]) / 2 is the transform of the even
    // samples, O[k] = (Z[k] - conj Z[h-k]) / 2i that of the odd ones, and
    // X[k] = E[k] + exp(-2 pi i k / n) O[k].
    for (std::size_t k = 0; k <= h; ++k) {
        const std::size_t a = k % h;
        const std::size_t b = (h - k) % h;
        const float er = 0.5f * (zr[a] + zr[b]);
        const float ei = 0.5f * (zi[a] - zi[b]);
        // (Z[k] - conj Z[h-k]) / 2 = (dr, di); dividing by i gives (di, -dr).
        const float dr = 0.5f * (zr[a] - zr[b]);
        const float di = 0.5f * (zi[a] + zi[b]);
        const float or_ = di;
        const float oi = -dr;
        re[k] = er + m_splitRe[k] * or_ - m_splitIm[k] * oi;
        im[k] = ei + m_splitRe[k] * oi + m_splitIm[k] * or_;
    }
}

}  // namespace swarmpaint::music
