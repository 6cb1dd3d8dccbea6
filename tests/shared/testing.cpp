#include "testing.hpp"

#include "swarmpaint/core/error.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace swarmpaint::testing {
namespace {

// Keeps names usable as one directory name: anything but [A-Za-z0-9._-] -> '_'.
std::string safeName(const std::string& name) {
    std::string out = name.empty() ? std::string("unnamed") : name;
    for (char& c : out) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                        c == '_' || c == '-';
        if (!ok) c = '_';
    }
    if (out == "." || out == "..") out = "_" + out;
    return out;
}

// Amplification of |a - b| in diff.png, so a difference of a few levels shows.
constexpr int kDiffGain = 16;

canvas::Image8 diffImage(const canvas::Image8& a, const canvas::Image8& b) {
    canvas::Image8 d;
    d.width = a.width;
    d.height = a.height;
    d.rgb.resize(a.rgb.size());
    for (std::size_t i = 0; i < a.rgb.size(); ++i) {
        const int diff = std::abs(int{a.rgb[i]} - int{b.rgb[i]});
        d.rgb[i] = static_cast<std::uint8_t>(std::min(255, diff * kDiffGain));
    }
    return d;
}

}  // namespace

std::filesystem::path scratchDir(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(SWARMPAINT_TEST_BINARY_DIR) / "scratch" / safeName(name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

std::filesystem::path sourcePath(const std::string& relative) {
    return std::filesystem::path(SWARMPAINT_TEST_SOURCE_DIR) / relative;
}

ImageDiff compareImages(const canvas::Image8& a, const canvas::Image8& b, int channelTolerance) {
    ImageDiff out;
    const std::size_t expected = 3 * static_cast<std::size_t>(std::max(a.width, 0)) * static_cast<std::size_t>(std::max(a.height, 0));
    out.sameSize = a.width == b.width && a.height == b.height && a.rgb.size() == expected && b.rgb.size() == expected;
    if (!out.sameSize) {
        out.maxChannelDiff = 255;
        out.shareDiffering = 1.0;
        return out;
    }
    const std::size_t pixels = expected / 3;
    std::size_t differing = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        int worst = 0;
        for (std::size_t c = 0; c < 3; ++c) {
            worst = std::max(worst, std::abs(int{a.rgb[3 * p + c]} - int{b.rgb[3 * p + c]}));
        }
        out.maxChannelDiff = std::max(out.maxChannelDiff, worst);
        if (worst > channelTolerance) ++differing;
    }
    out.shareDiffering = pixels > 0 ? static_cast<double>(differing) / static_cast<double>(pixels) : 0.0;
    return out;
}

::testing::AssertionResult matchesGolden(const canvas::Image8& actual, const std::string& goldenName,
                                         int channelTolerance, double maxShare) {
    // An absolute name is used as is (the helper's own tests keep their goldens in scratch).
    const std::filesystem::path golden = sourcePath("golden") / (goldenName + ".png");

    const char* update = std::getenv("SWARMPAINT_UPDATE_GOLDEN");
    if (update != nullptr && std::strcmp(update, "1") == 0) {
        try {
            std::filesystem::create_directories(golden.parent_path());
            canvas::writePng(golden.string(), actual, {{"Software", "swarmpaint golden test"}});
        } catch (const std::exception& e) {
            return ::testing::AssertionFailure() << "SWARMPAINT_UPDATE_GOLDEN=1: could not rewrite golden "
                                                 << golden << ": " << e.what();
        }
        return ::testing::AssertionFailure() << "SWARMPAINT_UPDATE_GOLDEN=1: rewrote golden " << golden << " ("
                                             << actual.width << "x" << actual.height
                                             << "); check it and run again without the variable";
    }

    const std::filesystem::path dir = scratchDir(goldenName);
    const std::filesystem::path actualPath = dir / "actual.png";
    const std::filesystem::path diffPath = dir / "diff.png";
    auto writeActual = [&]() -> std::string {
        try {
            canvas::writePng(actualPath.string(), actual);
            return "actual written to " + actualPath.string();
        } catch (const std::exception& e) {
            return std::string("could not write actual.png: ") + e.what();
        }
    };

    if (!std::filesystem::exists(golden)) {
        return ::testing::AssertionFailure() << "golden " << golden << " does not exist; " << writeActual()
                                             << "; run with SWARMPAINT_UPDATE_GOLDEN=1 to create it";
    }
    canvas::Image8 expected;
    try {
        expected = canvas::readPng(golden.string());
    } catch (const std::exception& e) {
        return ::testing::AssertionFailure() << "cannot read golden: " << e.what() << "; " << writeActual();
    }

    const ImageDiff diff = compareImages(actual, expected, channelTolerance);
    if (!diff.sameSize) {
        return ::testing::AssertionFailure() << "size " << actual.width << "x" << actual.height
                                             << " differs from golden " << golden << " (" << expected.width << "x"
                                             << expected.height << "); " << writeActual();
    }
    if (diff.shareDiffering > maxShare) {
        std::ostringstream message;
        message << "image differs from golden " << golden << ": " << diff.shareDiffering * 100.0
                << "% of the pixels differ by more than " << channelTolerance << " (allowed "
                << maxShare * 100.0 << "%), largest channel difference " << diff.maxChannelDiff << "; "
                << writeActual();
        try {
            canvas::writePng(diffPath.string(), diffImage(actual, expected));
            message << "; diff (|actual - golden| x " << kDiffGain << ") written to " << diffPath.string();
        } catch (const std::exception& e) {
            message << "; could not write diff.png: " << e.what();
        }
        return ::testing::AssertionFailure() << message.str();
    }
    return ::testing::AssertionSuccess();
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

CommandResult runCommand(const std::string& commandLine, const std::filesystem::path& dir, const std::string& environment) {
    const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
    const std::string cmd = "cd '" + dir.string() + "' && " + environment + (environment.empty() ? "" : " ") + commandLine +
                            " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
    const int status = std::system(cmd.c_str());
    CommandResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readFile(out);
    r.err = readFile(err);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return r;
}

}  // namespace swarmpaint::testing
