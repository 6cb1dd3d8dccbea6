#include "swarmpaint/core/hash.hpp"
#include "swarmpaint/core/types.hpp"

#include <gtest/gtest.h>

namespace swarmpaint {
namespace {

TEST(PigmentSet, ParsesLettersInAnyOrder) {
    EXPECT_EQ(PigmentSet::parse("CMY")->bits(), 7);
    EXPECT_EQ(PigmentSet::parse("yc")->letters(), "CY");
    EXPECT_EQ(PigmentSet::parse("M")->count(), 1);
}

TEST(PigmentSet, RejectsBadLetters) {
    EXPECT_FALSE(PigmentSet::parse(""));
    EXPECT_FALSE(PigmentSet::parse("CC"));
    EXPECT_FALSE(PigmentSet::parse("CK"));
    EXPECT_FALSE(PigmentSet::parse("RGB"));
}

TEST(Fnv1a, KnownDigest) {
    Fnv1a h;
    h.bytes("a", 1);
    EXPECT_EQ(h.digest(), 0xaf63dc4c8601ec8cull);   // FNV-1a 64 of "a"
}

}  // namespace
}  // namespace swarmpaint
