#pragma once
// Radix-2 real FFT (private to the music module): the chroma front end's
// spectral analysis. A real frame of n samples (n a power of two) is packed
// into a complex sequence of n/2 points (even samples real, odd imaginary),
// transformed by an iterative decimation-in-time complex FFT, and split into
// the n/2 + 1 non-negative frequency bins.
//
// Single precision: the chroma path needs ~1e-5 relative accuracy (it works on
// magnitudes and whitens them), and float halves the memory traffic.
// All work buffers are allocated by the constructor; forward() allocates nothing.

#include <cstddef>
#include <span>
#include <vector>

namespace swarmpaint::music {

class RealFft {
public:
    // n: transform length in samples, a power of two >= 4.
    explicit RealFft(std::size_t n);

    std::size_t size() const { return m_n; }

    // X[k] = sum_t input[t] exp(-2 pi i k t / n) for k = 0..n/2, written as
    // re[k], im[k]. input.size() == n, re.size() == im.size() == n/2 + 1.
    void forward(std::span<const float> input, std::span<float> re, std::span<float> im);

private:
    std::size_t m_n;               // real length
    std::size_t m_half;            // complex length n/2
    std::vector<std::size_t> m_bitReverse;   // permutation of the n/2 complex points
    std::vector<float> m_twRe, m_twIm;       // per-stage twiddles, stage after stage
    std::vector<float> m_splitRe, m_splitIm; // exp(-2 pi i k / n), k = 0..n/2
    std::vector<float> m_zRe, m_zIm;         // work: the packed complex sequence
};

}  // namespace swarmpaint::music
