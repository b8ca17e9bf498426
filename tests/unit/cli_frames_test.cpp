// tests/unit/cli_frames_test.cpp — `render`, `submit` and `farm-status` resolve frames and outputs
// the same way (docs/farm.md): frames outside the scene range are dropped with a note, none left is
// a usage error; one frame may be written to a still name without a frame number; --set overrides
// reach submit's plan and its tasks.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;
namespace fs = std::filesystem;

namespace {
std::string exe() { return MD3R_EXE; }
std::string tiny() { return std::string(MD3R_SOURCE_DIR) + "/tests/farm/tiny.toml"; }  // frames 1-8
std::string turntable() { return std::string(MD3R_SOURCE_DIR) + "/scenes/turntable.toml"; }  // frames 1-48
std::string q(const fs::path& p) {  // shell-quoted (test paths hold no single quote)
    std::string s = "'";
    s += p.string();
    s += '\'';
    return s;
}
}  // namespace

TEST(CliFrames, FramesAllOutsideTheSceneRangeAreAUsageError) {
    auto dir = test::scratch_dir("cli_frames_outside");
    for (const std::string& cmd : {" render " + tiny() + " --res 8x6 --spp 1 --frames 100-110 --out " + q(dir / "t.####.exr"),
                                  " submit slurm " + tiny() + " --frames 100-110 --dry-run",
                                  " farm-status 1 --no-wait --scene " + tiny() + " --frames 100-110"}) {
        auto r = test::run_command(exe() + cmd);
        EXPECT_EQ(r.status, 2) << cmd << "\n" << r.err << r.out;
        EXPECT_NE(r.err.find("--frames: frames '100-110' are all outside the scene range 1-8"), std::string::npos) << cmd << "\n" << r.err;
    }
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(CliFrames, FramesPartlyOutsideAreDroppedWithANote) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_frames_partly");
    auto r = test::run_command(exe() + " render " + tiny() + " --res 8x6 --spp 1 --no-preview --frames 7-10 --out " +
                               q(dir / "t.####.exr"));
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_NE(r.err.find("frames 9-10 are outside the scene range 1-8 and are not rendered"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("2 frames requested, 2 rendered"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(dir / "t.0007.exr"));
    EXPECT_TRUE(fs::exists(dir / "t.0008.exr"));
    EXPECT_FALSE(fs::exists(dir / "t.0009.exr"));

    auto s = test::run_command(exe() + " submit slurm " + tiny() + " --frames 7-10 --dry-run");
    ASSERT_EQ(s.status, 0) << s.err;
    EXPECT_NE(s.out.find("2 frames (7-8)"), std::string::npos) << s.out;
    EXPECT_NE(s.err.find("frames 9-10 are outside the scene range 1-8 and are not submitted"), std::string::npos) << s.err;
}

TEST(CliFrames, SubmitOverridesAreCheckedAppliedAndPassedToEveryTask) {
    // --set moves the planned frames like render's own --set, and each task's render gets it.
    auto s = test::run_command(exe() + " submit slurm " + tiny() +
                               " --set frames.range='\"3-6\"' --set render.spp=2 --chunk 2 --dry-run");
    ASSERT_EQ(s.status, 0) << s.err;
    EXPECT_NE(s.out.find("4 frames (3-6)"), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("'--set' 'frames.range=\"3-6\"' '--set' 'render.spp=2'"), std::string::npos) << s.out;
    // A bad override fails before anything is queued, as it would in every task.
    for (const std::string& cmd : {" submit slurm " + tiny() + " --set render.sppp=2 --dry-run",
                                  " farm-status 1 --no-wait --scene " + tiny() + " --set render.sppp=2"}) {
        auto r = test::run_command(exe() + cmd);
        EXPECT_EQ(r.status, 2) << cmd << "\n" << r.err << r.out;
        EXPECT_NE(r.err.find("render.sppp"), std::string::npos) << cmd << "\n" << r.err;
        EXPECT_EQ(r.out.find("#SBATCH"), std::string::npos) << r.out;
    }
}

TEST(CliFrames, OneFrameOfAMultiFrameSceneToAStillName) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_frames_still");
    // --out is relative to the current folder.
    auto r = test::run_command("cd " + q(dir) + " && " + exe() + " render " + turntable() +
                               " --frames 7 --res 8x6 --spp 1 --set render.max_depth=1 --out still.exr");
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    EXPECT_TRUE(fs::exists(dir / "still.exr"));
    EXPECT_TRUE(fs::exists(dir / "still.png"));
    EXPECT_TRUE(fs::exists(dir / "still.exr.json"));
    auto two = test::run_command("cd " + q(dir) + " && " + exe() + " render " + turntable() + " --frames 7-8 --out still2.exr");
    EXPECT_EQ(two.status, 2);
    EXPECT_NE(two.err.find("--out: 'still2.exr' has no frame number (#### or %04d) but 2 frames are requested"), std::string::npos)
        << two.err;
    EXPECT_FALSE(fs::exists(dir / "still2.exr"));
}
