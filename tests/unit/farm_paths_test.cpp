// tests/unit/farm_paths_test.cpp — plan_frames, the one resolution of frames and output paths that
// `render`, `submit` and `farm-status` share: frames outside the scene range are dropped (an error
// when none is left), a single still may use a name without a frame number, --out is relative to the
// working directory and output.path to the scene folder.
#include <gtest/gtest.h>

#include "loaders/scene/scene_parser.h"
#include "renderer/farm/farm_paths.h"

namespace md3r {
namespace {

namespace fs = std::filesystem;

SceneDesc scene_1_48() {
    auto s = parse_scene("[frames]\nrange = \"1-48\"\n[output]\npath = \"out/shot.####.exr\"\n"
                         "[camera]\nposition = [0.0, 1.0, 3.0]\nlook_at = \"s\"\n[[character]]\nname = \"s\"\nmodel = \"sarge\"\n",
                         "shot.toml", "/shots/a");
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().str());
    return s.ok() ? std::move(*s) : SceneDesc{};
}

TEST(FarmPaths, WholeRangeAndScenePatternsByDefault) {
    auto p = plan_frames(scene_1_48(), {});
    ASSERT_TRUE(p.ok()) << p.error().str();
    EXPECT_EQ(p->frames.size(), 48u);
    EXPECT_EQ(p->frames.front(), 1);
    EXPECT_EQ(p->exr(7), fs::path("/shots/a/out/shot.0007.exr"));
    EXPECT_EQ(p->preview(7), fs::path("/shots/a/out/shot.0007.png"));
}

TEST(FarmPaths, FramesOutsideTheSceneRangeAreDroppedAndNoneLeftIsAnError) {
    FrameRequest r;
    r.spec = "40-52";
    auto p = plan_frames(scene_1_48(), r);
    ASSERT_TRUE(p.ok()) << p.error().str();
    EXPECT_EQ(p->frames, (std::vector<int>{40, 41, 42, 43, 44, 45, 46, 47, 48}));
    EXPECT_EQ(p->dropped, (std::vector<int>{49, 50, 51, 52}));
    r.spec = "100-110";
    auto none = plan_frames(scene_1_48(), r);
    ASSERT_FALSE(none.ok());
    EXPECT_EQ(none.error().str(), "--frames: frames '100-110' are all outside the scene range 1-48");
    FrameRequest se;
    se.start = 100;
    se.end = 110;
    EXPECT_FALSE(plan_frames(scene_1_48(), se).ok());
    se.start = 47;
    auto tail = plan_frames(scene_1_48(), se);
    ASSERT_TRUE(tail.ok());
    EXPECT_EQ(tail->frames, (std::vector<int>{47, 48}));
}

TEST(FarmPaths, ASingleStillMayHaveNoFrameNumber) {
    FrameRequest r;
    r.spec = "7";
    r.out = "still.exr";
    auto p = plan_frames(scene_1_48(), r);
    ASSERT_TRUE(p.ok()) << p.error().str();
    EXPECT_EQ(p->frames, std::vector<int>{7});
    EXPECT_EQ(p->exr(7), fs::current_path() / "still.exr");  // --out is relative to the working directory
    EXPECT_EQ(p->preview(7), fs::current_path() / "still.png");
    r.spec = "7-8";
    auto two = plan_frames(scene_1_48(), r);
    ASSERT_FALSE(two.ok());
    EXPECT_EQ(two.error().str(), "--out: 'still.exr' has no frame number (#### or %04d) but 2 frames are requested");
    const FrameRequest png{"7", {}, {}, 1, "still.png"};
    EXPECT_FALSE(plan_frames(scene_1_48(), png).ok());
}

TEST(FarmPaths, FramesAndStartEndTogetherAreRefused) {
    FrameRequest r;
    r.spec = "1-4";
    r.start = 1;
    EXPECT_FALSE(plan_frames(scene_1_48(), r).ok());
}

}  // namespace
}  // namespace md3r
