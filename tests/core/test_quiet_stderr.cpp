// QuietStderr: muted inside, restored after, also when scopes nest or
// overlap from two threads (the loader thread opening a file while the UI
// thread opens the sound card).
#include "swarmpaint/core/quiet_stderr.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <thread>
#include <vector>

namespace swarmpaint {
namespace {

// Device and inode of what file descriptor 2 points at.
std::pair<dev_t, ino_t> stderrTarget() {
    struct stat st {};
    fstat(2, &st);
    return {st.st_dev, st.st_ino};
}

std::pair<dev_t, ino_t> devNull() {
    struct stat st {};
    stat("/dev/null", &st);
    return {st.st_dev, st.st_ino};
}

TEST(QuietStderr, MutesInsideAndRestoresAfterNestedScopes) {
    const auto before = stderrTarget();
    {
        const QuietStderr outer;
        EXPECT_EQ(stderrTarget(), devNull());
        {
            const QuietStderr inner;
            EXPECT_EQ(stderrTarget(), devNull());
        }
        EXPECT_EQ(stderrTarget(), devNull());   // the outer scope still mutes
    }
    EXPECT_EQ(stderrTarget(), before);
}

TEST(QuietStderr, OverlappingScopesFromThreadsNeverLoseStderr) {
    const auto before = stderrTarget();
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([] {
            for (int i = 0; i < 200; ++i) {
                const QuietStderr quiet;
            }
        });
    }
    for (auto& t : threads) t.join();
    EXPECT_EQ(stderrTarget(), before);
}

}  // namespace
}  // namespace swarmpaint
