// The SPSC ring: order kept, overflow dropped and counted, and a producer
// and a consumer thread passing a million samples without loss or reordering.
#include "swarmpaint/core/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace swarmpaint {
namespace {

TEST(SpscRing, KeepsOrderDropsWhatDoesNotFitAndWraps) {
    SpscRing<int> ring(4);
    const std::vector<int> in = {1, 2, 3, 4, 5, 6};
    EXPECT_EQ(ring.push(in), 4u);
    EXPECT_EQ(ring.dropped(), 2u);
    std::vector<int> out(3);
    EXPECT_EQ(ring.pop(out), 3u);
    EXPECT_EQ(out, (std::vector<int>{1, 2, 3}));
    const std::vector<int> more = {7, 8};
    EXPECT_EQ(ring.push(more), 2u);   // wraps round the end
    std::vector<int> rest(8);
    EXPECT_EQ(ring.pop(rest), 3u);
    EXPECT_EQ((std::vector<int>(rest.begin(), rest.begin() + 3)), (std::vector<int>{4, 7, 8}));
    EXPECT_EQ(ring.pop(rest), 0u);
}

TEST(SpscRing, TwoThreadsPassEverythingInOrder) {
    SpscRing<int> ring(1000);
    constexpr int kCount = 1000000;
    std::thread producer([&] {
        std::vector<int> block(97);
        int next = 0;
        while (next < kCount) {
            const int n = std::min<int>(97, kCount - next);
            for (int i = 0; i < n; ++i) block[static_cast<std::size_t>(i)] = next + i;
            std::size_t done = 0;
            while (done < static_cast<std::size_t>(n)) {   // a test producer may retry; the callback does not
                done += ring.push(std::span<const int>(block.data() + done, static_cast<std::size_t>(n) - done));
            }
            next += n;
        }
    });
    std::vector<int> got;
    got.reserve(kCount);
    std::vector<int> buf(64);
    while (got.size() < static_cast<std::size_t>(kCount)) {
        const std::size_t n = ring.pop(buf);
        got.insert(got.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
    }
    producer.join();
    for (int i = 0; i < kCount; ++i) ASSERT_EQ(got[static_cast<std::size_t>(i)], i);
}

}  // namespace
}  // namespace swarmpaint
