// Where output files go: regular files replaced atomically, symlinks
// followed, devices and pipes written in place.
#include "swarmpaint/core/file.hpp"

#include "testing.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <csignal>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace swarmpaint {
namespace {

namespace fs = std::filesystem;

void writeThrough(const OutputPlace& place, const std::string& text) {
    std::ofstream(place.temporary, std::ios::binary | std::ios::trunc) << text;
    ASSERT_EQ(commitOutput(place), 0);
}

std::string contents(const fs::path& p) { return testing::readFile(p); }

TEST(OutputPlace, ARegularFileIsReplacedThroughATemporaryBesideIt) {
    const fs::path dir = testing::scratchDir("output_place_regular");
    const fs::path file = dir / "a.txt";
    std::ofstream(file) << "old";
    const OutputPlace place = outputPlace(file.string());
    EXPECT_FALSE(place.direct);
    EXPECT_EQ(place.target, file.string());
    EXPECT_EQ(fs::path(place.temporary).parent_path(), dir);
    EXPECT_NE(place.temporary, place.target);
    EXPECT_NE(outputPlace(file.string()).temporary, place.temporary);   // a fresh name each time
    EXPECT_EQ(contents(file), "old");   // untouched until the commit
    writeThrough(place, "new");
    EXPECT_EQ(contents(file), "new");
    EXPECT_FALSE(fs::exists(place.temporary));

    // A file that does not exist yet, and an unfinished one thrown away.
    const OutputPlace fresh = outputPlace((dir / "b.txt").string());
    EXPECT_FALSE(fresh.direct);
    std::ofstream(fresh.temporary) << "half";
    discardOutput(fresh);
    EXPECT_FALSE(fs::exists(fresh.temporary));
    EXPECT_FALSE(fs::exists(dir / "b.txt"));
}

TEST(OutputPlace, ASymlinkKeepsBeingALinkToTheNewFile) {
    const fs::path dir = testing::scratchDir("output_place_link");
    fs::create_directories(dir / "real");
    std::ofstream(dir / "real" / "p.png") << "old";
    fs::create_symlink("real/p.png", dir / "link.png");
    fs::create_symlink("link.png", dir / "link2.png");   // a chain
    for (const char* name : {"link.png", "link2.png"}) {
        const OutputPlace place = outputPlace((dir / name).string());
        EXPECT_FALSE(place.direct);
        EXPECT_TRUE(fs::equivalent(place.target, dir / "real" / "p.png")) << place.target;
        writeThrough(place, name);
        EXPECT_TRUE(fs::is_symlink(dir / name));
        EXPECT_EQ(contents(dir / "real" / "p.png"), name);
    }
    // A dangling link names the file to create.
    fs::create_symlink("real/new.png", dir / "dangling.png");
    writeThrough(outputPlace((dir / "dangling.png").string()), "made");
    EXPECT_TRUE(fs::is_symlink(dir / "dangling.png"));
    EXPECT_EQ(contents(dir / "real" / "new.png"), "made");
}

TEST(OutputPlace, DevicesAndPipesAreWrittenInPlace) {
    const OutputPlace null = outputPlace("/dev/null");
    ASSERT_TRUE(null.direct);   // stop here rather than rename over /dev/null
    EXPECT_EQ(null.temporary, "/dev/null");
    writeThrough(null, "discarded");
    discardOutput(null);
    EXPECT_TRUE(fs::is_character_file("/dev/null"));

    const fs::path fifo = testing::scratchDir("output_place_fifo") / "pipe";
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const OutputPlace pipe = outputPlace(fifo.string());
    ASSERT_TRUE(pipe.direct);
    EXPECT_EQ(pipe.temporary, fifo.string());
    discardOutput(pipe);
    EXPECT_TRUE(fs::is_fifo(fifo));
}

// A process stopped by a signal removes its tracked temporaries and still
// dies of that signal; one that commits leaves only the finished file.
TEST(OutputPlace, ASignalRemovesTheTemporariesAndStillEndsTheProcess) {
    const fs::path dir = testing::scratchDir("output_place_signal");
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
        const std::string target = (dir / ("out" + std::to_string(sig) + ".png")).string();
        const std::string video = (dir / ("clip" + std::to_string(sig) + ".mp4")).string();
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            // A runner started with the signal ignored (nohup, a background
            // job) passes that on; the handler keeps an ignored signal ignored.
            std::signal(sig, SIG_DFL);
            removeTemporariesOnSignals();
            const OutputPlace place = outputPlace(target);
            std::ofstream(place.temporary) << "half a painting";
            std::ofstream(video) << "half a video";
            trackTemporary(video);
            const OutputPlace done = outputPlace(target + ".done");
            std::ofstream(done.temporary) << "complete";
            if (commitOutput(done) != 0) ::_exit(3);
            ::raise(sig);
            ::_exit(4);   // not reached
        }
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        ASSERT_TRUE(WIFSIGNALED(status)) << status;
        EXPECT_EQ(WTERMSIG(status), sig);
        EXPECT_EQ(contents(target + ".done"), "complete");
        EXPECT_FALSE(fs::exists(target));
        EXPECT_FALSE(fs::exists(video));
    }
    for (const auto& entry : fs::directory_iterator(dir)) {
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
    }
}

}  // namespace
}  // namespace swarmpaint
