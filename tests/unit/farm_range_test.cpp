// tests/unit/farm_range_test.cpp — the --frames grammar: every farm manager's syntax, errors, clamping.
#include <gtest/gtest.h>

#include "renderer/farm/frame_range.h"

namespace md3r {
namespace {

std::vector<int> v(std::initializer_list<int> l) { return l; }

struct ValidCase {
    const char* spec;
    std::vector<int> frames;
    const char* origin;
};

TEST(FarmFrameRange, AcceptsEachFarmManagersSyntax) {
    const ValidCase cases[] = {
        {"5", v({5}), "single"},
        {"1-10", v({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}), "range"},
        {"1-10x3", v({1, 4, 7, 10}), "OpenCue/Nuke/Deadline x step"},
        {"1-10:3", v({1, 4, 7, 10}), "Slurm/OpenJD ':' is step, not interleave"},
        {"1-7:2", v({1, 3, 5, 7}), "Slurm --array=1-7:2"},
        {"500-520step4", v({500, 504, 508, 512, 516, 520}), "Deadline step"},
        {"105,200-212x3,1-3", v({1, 2, 3, 105, 200, 203, 206, 209, 212}), "Deadline list, sorted"},
        {"1,3,7-11:2", v({1, 3, 7, 9, 11}), "OpenJD"},
        {"3, 5-7, 47", v({3, 5, 6, 7, 47}), "Flamenco comma+space"},
        {"1-4x1 8-10x1", v({1, 2, 3, 4, 8, 9, 10}), "Nuke space-separated"},
        {"-3", v({-3}), "Nuke bare negative"},
        {"-8--5", v({-8, -7, -6, -5}), "Nuke negative range"},
        {"0-10x3, 100, -10--2x2", v({-10, -8, -6, -4, -2, 0, 3, 6, 9, 100}), "cioseq"},
        {"10-1x-1", v({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}), "OpenCue negative step"},
        {"10-1", v({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}), "descending"},
        {"10-1x3", v({1, 4, 7, 10}), "descending with positive step counts from the start"},
        {"1..4", v({1, 2, 3, 4}), "Blender"},
        {"1001-1004", v({1001, 1002, 1003, 1004}), "VFX shot start"},
        {"1-3,2-4,3", v({1, 2, 3, 4}), "de-duplicated"},
        {"  7  ", v({7}), "surrounding spaces"},
        {"1-10x20", v({1}), "step larger than range"},
    };
    for (const auto& c : cases) {
        auto r = parse_frame_spec(c.spec);
        ASSERT_TRUE(r.ok()) << c.spec << " (" << c.origin << "): " << r.error().str();
        EXPECT_EQ(*r, c.frames) << c.spec << " (" << c.origin << ")";
    }
}

TEST(FarmFrameRange, RejectsGarbageWithAClearMessage) {
    const char* bad[] = {"",      " ",      ",",      "1,",     ",1",     "1,,2",  "a",       "1-",     "-",
                         "1-10x0", "1-10:0", "1-10x",  "1-10y3", "1-10x-1", "1x2",   "1-2-3",   "1e3",    "5-",
                         "99999999999", "1-10:5:2", "1-10 x2", "1;2", "0x10", "1-1000000000"};
    for (const char* s : bad) {
        auto r = parse_frame_spec(s);
        ASSERT_FALSE(r.ok()) << "accepted '" << s << "'";
        EXPECT_NE(r.error().str().find("frame spec"), std::string::npos) << s << ": " << r.error().str();
    }
    auto z = parse_frame_spec("1-10x0");
    ASSERT_FALSE(z.ok());
    EXPECT_NE(z.error().str().find("step 0"), std::string::npos) << z.error().str();
}

TEST(FarmFrameRange, StartEndStepIsClampedToTheSceneRange) {
    // OpenCue #1129: the last chunk of 72 frames at chunk 10 asks for 71-80.
    auto r = frames_from_start_end(71, 80, 1, 1, 72);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(*r, v({71, 72}));
    auto s = frames_from_start_end(1, 10, 4, 3, 100);
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(*s, v({5, 9}));
    EXPECT_FALSE(frames_from_start_end(200, 210, 1, 1, 72).ok());
    EXPECT_FALSE(frames_from_start_end(1, 10, 0, 1, 72).ok());
    EXPECT_FALSE(frames_from_start_end(10, 1, 1, 1, 72).ok());
    EXPECT_EQ(clamp_frames(v({-5, 0, 1, 48, 49}), 1, 48), v({1, 48}));
}

TEST(FarmFrameRange, FormatRoundTripsThroughTheParser) {
    EXPECT_EQ(format_frame_spec(v({1, 2, 3, 5, 7, 9, 10})), "1-3,5-9x2,10");
    EXPECT_EQ(format_frame_spec(v({4})), "4");
    EXPECT_EQ(format_frame_spec(v({-3, -2})), "-3--2");
    const std::vector<std::vector<int>> lists = {v({1, 2, 3, 5, 7, 9, 10}), v({-10, -8, 0, 1, 2, 100}), v({1001, 1003, 1005}),
                                                 v({7, 20})};
    for (const auto& l : lists) {
        auto r = parse_frame_spec(format_frame_spec(l));
        ASSERT_TRUE(r.ok()) << format_frame_spec(l);
        EXPECT_EQ(*r, l) << format_frame_spec(l);
    }
}

TEST(FarmFrameRange, ExpansionIsBoundedToAMillionFramesRepeatsIncluded) {
    // The bound itself is accepted.
    auto ok = parse_frame_spec("1-1000000");
    ASSERT_TRUE(ok.ok()) << ok.error().str();
    EXPECT_EQ(ok->size(), kMaxFramesPerSpec);
    auto over = parse_frame_spec("0-1000000");
    ASSERT_FALSE(over.ok());
    EXPECT_EQ(over.error().str(), "--frames:1:1: more than 1000000 frames in frame spec '0-1000000'");
    // Repeated ranges expand to one set of frames but cost their full length each: 40 copies of a
    // 50,000-frame range is 2,000,000 frames of work and is refused at the item that crosses 1,000,000.
    std::string rep;
    for (int i = 0; i < 40; ++i) rep += i ? ",1-50000" : "1-50000";
    auto r = parse_frame_spec(rep);
    ASSERT_FALSE(r.ok());
    const std::string msg = r.error().str();
    EXPECT_EQ(msg.rfind("--frames:1:161: more than 1000000 frames in frame spec '1-50000,1-50000,", 0), 0u) << msg;
    // The long spec is shown by its first 77 characters, not in full.
    EXPECT_NE(msg.find("...'"), std::string::npos) << msg;
    EXPECT_LT(msg.size(), 160u) << msg;
    // --frame-start/--frame-end/--frame-step: the same bound, before the list is built.
    auto se = frames_from_start_end(0, 2000000, 1, 0, 10);
    ASSERT_FALSE(se.ok());
    EXPECT_EQ(se.error().str(), "--frame-start/--frame-end: more than 1000000 frames");
    EXPECT_FALSE(frames_from_start_end(0, 2000000, 2, 0, 10).ok());  // 1,000,001 frames at step 2
    EXPECT_TRUE(frames_from_start_end(0, 1999998, 2, 0, 10).ok());   // 1,000,000
}

}  // namespace
}  // namespace md3r
