// tests/unit/q3_regression_test.cpp — inputs found by the fuzzers (tests/fuzz) that broke an invariant
// of the q3 text parsers, embedded as bytes, each pinned to the behaviour after the fix.
#include <gtest/gtest.h>

#include <string>

#include "loaders/q3/animation_cfg.h"

namespace {

using namespace md3r;

// fuzz_animation_cfg (minimised): an fps of 1.5e40 is finite as a double but overflowed to inf in
// Animation::fps (a float), with frame_duration_ms 6e-38 ms.
const std::string kFpsBeyondFloat =
    "// PB\n"
    "219\t1\t0\t15444444444444444444444444444444444444444\t2\n"
    "153\t8\t8\tMP\n"
    "210\t1\t0\t15\t\x01""\x0d""/ LEGS_LAND\n"
    "211\t8\t0\t15\t\t/EPB\n"
    "219\t1\t0\t15\t\t// L// \n"
    "\t10\t10\t2\n"
    "153\t8\t8\t20\t\t// LEGS_WALKS_JUMP\n"
    "210\t1\t0\t15\t\x01""\x0d""/ LEGS_LAND\n"
    "211\t8\t0\t15\t\t// LEGS_JUMPB\n"
    "219\t1\t0\t15\t\t// LEGS_LANSO_GETFLAG\n"
    "B\n"
    "219\t1\t0\t15\t\t// LEGS_LANSO_GETFLAG\n"
    "LANSO_GETFLAG\n"
    "219\t1\t0\t15\t\t// LEGS_LANSO_GETFLAG\n"
    "LAG\n"
    "GS_TURN\n"
    "-90\t40\t0\t0\t\t// FLAG\n"
    "\t10\t10\t2\n"
    "153\t8\t8\t20\t\t// LEGS_WALKS_JUMP\n"
    "210\t1\t0\t15\t\x01""LAND\n"
    "211\t8\t0\t15\t\t// LEGS_JUMPB\n"
    "219\t1\t0\t15\t\t// LEGS_LANSO_GETFLAG\n"
    "\t10\t2\n"
    "153\t8\t8\t20\t\t// LEGS_WALKS_JUMP\n"
    "210\t1\t0\t15\t\x01""LAND\n"
    "211\t8\t0\t15\t\t// LEGS_JUMPB\n"
    "219\t1\t0\t15\t\t// LEGS_LANSO_GETFLAG\n"
    "";

TEST(Q3Regression, AnimationFpsBeyondFloatRangeIsAnErrorNotInfinity) {
    Diagnostics d;
    auto r = parse_animation_cfg(kFpsBeyondFloat, "animation.cfg", d);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "animation.cfg:2: animation BOTH_DEATH1: fps '15444444444444444444444444444444444444444' "
                               "is too large for a float");
}

TEST(Q3Regression, AnimationFpsAtFloatMaxIsStillAccepted) {
    std::string text;
    for (int i = 0; i < 25; ++i) text += std::to_string(i) + " 1 0 " + (i == 3 ? "3.4e38" : "20") + "\n";
    Diagnostics d;
    auto r = parse_animation_cfg(text, "animation.cfg", d);
    ASSERT_TRUE(r.ok()) << r.error().str();
    EXPECT_FLOAT_EQ(r->anims[3].fps, 3.4e38f);
    EXPECT_TRUE(d.contains("gives frameLerp 0 ms"));
}

}  // namespace
