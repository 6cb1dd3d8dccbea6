// Where output files go: regular files replaced atomically, symlinks
// followed, devices and pipes written in place.
#include "swarmpaint/core/file.hpp"

#include "testing.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>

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

}  // namespace
}  // namespace swarmpaint
