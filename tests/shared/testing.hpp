#pragma once
// Helpers shared by the test executables.

#include "swarmpaint/canvas/image.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace swarmpaint::testing {

// A fresh, empty directory under the build tree for one test's files:
// <build>/tests/scratch/<name>, characters other than [A-Za-z0-9._-] -> '_'.
std::filesystem::path scratchDir(const std::string& name);

// tests/<relative>, in the source tree.
std::filesystem::path sourcePath(const std::string& relative);

// Compares two images channel by channel. Images of different sizes give
// sameSize = false, maxChannelDiff = 255 and shareDiffering = 1.
struct ImageDiff {
    bool sameSize = false;
    int maxChannelDiff = 0;           // largest |a - b| over all channels, 0..255
    double shareDiffering = 0.0;      // share of pixels with some channel over the tolerance
};
ImageDiff compareImages(const canvas::Image8& a, const canvas::Image8& b, int channelTolerance);

// Golden-image check against tests/golden/<goldenName>.png (an absolute
// goldenName is used as is): passes when sizes match and at most `maxShare` of
// the pixels differ by more than `channelTolerance` in some channel. On failure
// writes actual.png and diff.png (|actual - golden| per channel, times 16,
// clamped) into scratchDir(goldenName) and says where.
// With SWARMPAINT_UPDATE_GOLDEN=1 in the environment the golden file is
// (re)written from `actual` instead, and the check fails so it is never silent.
::testing::AssertionResult matchesGolden(const canvas::Image8& actual, const std::string& goldenName,
                                         int channelTolerance, double maxShare);

// A file's whole contents ("" when it cannot be read).
std::string readFile(const std::filesystem::path& path);

// Runs `commandLine` through the shell in `dir` (stdin from /dev/null) and
// collects its exit code (-1 if it did not exit normally), stdout and stderr.
// `environment` is put in front, e.g. "env -u DISPLAY".
struct CommandResult {
    int code = -1;
    std::string out;
    std::string err;
};
CommandResult runCommand(const std::string& commandLine, const std::filesystem::path& dir,
                         const std::string& environment = "");

}  // namespace swarmpaint::testing
