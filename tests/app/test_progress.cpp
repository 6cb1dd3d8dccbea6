// The progress bar's text: percent, bar, and a time left only once the pace
// is known.
#include "swarmpaint/app/progress.hpp"

#include <gtest/gtest.h>

#include <string>

namespace swarmpaint::app {
namespace {

TEST(Progress, TimeLeftOnlyOnceThePaceIsKnown) {
    // The first second and the first 2 %: a job's start says little of its pace.
    EXPECT_NE(formatProgress("painting", 0.5, 0.3).find("estimating"), std::string::npos);
    EXPECT_NE(formatProgress("painting", 0.01, 5.0).find("estimating"), std::string::npos);
    // A quarter done in 10 s: 30 s left.
    const std::string quarter = formatProgress("painting", 0.25, 10.0);
    EXPECT_NE(quarter.find("painting [#######.......................]  25%  30 s left"), std::string::npos) << quarter;
    // Long jobs in minutes: 5 % in 30 s -> 570 s, 10 min.
    EXPECT_NE(formatProgress("analysing", 0.05, 30.0).find("10 min left"), std::string::npos);
    // Done, and fractions out of range clamped.
    EXPECT_NE(formatProgress("x", 1.0, 3.0).find("100%  done"), std::string::npos);
    EXPECT_NE(formatProgress("x", 7.0, 3.0).find("100%  done"), std::string::npos);
    EXPECT_NE(formatProgress("x", -1.0, 3.0).find("  0%  estimating"), std::string::npos);
}

}  // namespace
}  // namespace swarmpaint::app
