#pragma once
// A single-producer single-consumer ring of samples: the sound card's
// callback pushes what it plays, the analysis thread pops. Preallocated,
// lock-free, never blocks: a push that does not fit drops what does not fit
// and counts it (the analysis falls behind rather than the sound stuttering).

#include <atomic>
#include <cstddef>
#include <span>
#include <vector>

namespace swarmpaint {

template <typename T>
class SpscRing {
public:
    // Holds up to `capacity` items (at least 1).
    explicit SpscRing(std::size_t capacity) : m_buffer(capacity + 1) {}

    // Producer thread only. Returns how many items were taken.
    std::size_t push(std::span<const T> items) {
        const std::size_t head = m_head.load(std::memory_order_relaxed);
        const std::size_t tail = m_tail.load(std::memory_order_acquire);
        const std::size_t n = m_buffer.size();
        const std::size_t room = (tail + n - head - 1) % n;
        const std::size_t take = items.size() < room ? items.size() : room;
        for (std::size_t i = 0; i < take; ++i) m_buffer[(head + i) % n] = items[i];
        m_head.store((head + take) % n, std::memory_order_release);
        if (take < items.size()) m_dropped.fetch_add(items.size() - take, std::memory_order_relaxed);
        return take;
    }

    // Consumer thread only. Fills `out` with up to out.size() items; returns how many.
    std::size_t pop(std::span<T> out) {
        const std::size_t tail = m_tail.load(std::memory_order_relaxed);
        const std::size_t head = m_head.load(std::memory_order_acquire);
        const std::size_t n = m_buffer.size();
        const std::size_t have = (head + n - tail) % n;
        const std::size_t take = out.size() < have ? out.size() : have;
        for (std::size_t i = 0; i < take; ++i) out[i] = m_buffer[(tail + i) % n];
        m_tail.store((tail + take) % n, std::memory_order_release);
        return take;
    }

    std::size_t capacity() const { return m_buffer.size() - 1; }
    // Items pushed that did not fit, so far.
    std::size_t dropped() const { return m_dropped.load(std::memory_order_relaxed); }

private:
    std::vector<T> m_buffer;
    std::atomic<std::size_t> m_head{0};   // next write
    std::atomic<std::size_t> m_tail{0};   // next read
    std::atomic<std::size_t> m_dropped{0};
};

}  // namespace swarmpaint
