// tests/unit/farm_pattern_test.cpp — output path patterns: ####, %04d, negatives, errors.
#include <gtest/gtest.h>

#include "renderer/farm/frame_pattern.h"

namespace md3r {
namespace {

std::string ex(const char* p, int f) {
    auto r = expand_frame_pattern(p, f);
    EXPECT_TRUE(r.ok()) << p << ": " << (r.ok() ? "" : r.error().str());
    return r.ok() ? *r : std::string("<error>");
}

TEST(FarmFramePattern, ExpandsHashesAndPrintfPadding) {
    EXPECT_EQ(ex("out/shot.####.exr", 42), "out/shot.0042.exr");
    EXPECT_EQ(ex("out/shot.#.exr", 42), "out/shot.42.exr");
    EXPECT_EQ(ex("out/shot.%04d.exr", 7), "out/shot.0007.exr");
    EXPECT_EQ(ex("out/shot.%d.exr", 7), "out/shot.7.exr");
    EXPECT_EQ(ex("out/shot.%6d.exr", 7), "out/shot.     7.exr");
    EXPECT_EQ(ex("f_####.exr", 12345), "f_12345.exr");
    EXPECT_EQ(ex("d####/f.####.exr", 3), "d0003/f.0003.exr");
    EXPECT_EQ(ex("100%%/f.%03d.exr", 5), "100%/f.005.exr");
}

TEST(FarmFramePattern, NegativeFramesFollowPrintfWidth) {
    EXPECT_EQ(ex("f.####.exr", -5), "f.-005.exr");
    EXPECT_EQ(ex("f.%04d.exr", -5), "f.-005.exr");
    EXPECT_EQ(ex("f.#.exr", -12), "f.-12.exr");
}

TEST(FarmFramePattern, RejectsPatternsWithoutOrWithBadPlaceholders) {
    for (const char* p : {"out/shot.exr", "f.%s.exr", "f.%04.exr", "f.%0d.exr", "f.%", "f.%123d.exr", "100%%.exr"}) {
        EXPECT_FALSE(expand_frame_pattern(p, 1).ok()) << p;
        EXPECT_FALSE(pattern_has_frame(p)) << p;
    }
    EXPECT_TRUE(pattern_has_frame("a.####.exr"));
    EXPECT_TRUE(pattern_has_frame("a.%04d.exr"));
    EXPECT_EQ(frame_pattern_glob("out/s.####.exr"), "out/s.*.exr");
    EXPECT_EQ(frame_pattern_glob("out/s.%04d.exr"), "out/s.*.exr");
}

}  // namespace
}  // namespace md3r
