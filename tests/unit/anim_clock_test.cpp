// Tests for renderer/anim/anim_clock: the stateless animation timing against hand-computed frames.
#include <gtest/gtest.h>

#include "renderer/anim/anim_clock.h"

using namespace md3r;

namespace {
AnimTiming timing(int first, int num, int loop, double lerp_ms, bool reversed = false) {
    AnimTiming t;
    t.first_frame = first;
    t.num_frames = num;
    t.loop_frames = loop;
    t.frame_lerp_ms = lerp_ms;
    t.initial_lerp_ms = lerp_ms;
    t.reversed = reversed;
    return t;
}
void expect_blend(const FrameBlend& b, int a, int c, float alpha) {
    EXPECT_EQ(b.frame_a, a);
    EXPECT_EQ(b.frame_b, c);
    EXPECT_NEAR(b.alpha, alpha, 1e-5f);
}
}  // namespace

TEST(AnimClock, LoopingAnimationWrapsAfterInitialLerp) {
    AnimPlay p{timing(10, 5, 5, 100.0), 0.0, 1.0};
    expect_blend(evaluate_animation(p, 50.0, std::nullopt), 10, 10, 0.0f);   // initial lerp, fresh entity
    expect_blend(evaluate_animation(p, 100.0, std::nullopt), 10, 11, 0.0f);  // A = 100 ms
    expect_blend(evaluate_animation(p, 150.0, std::nullopt), 10, 11, 0.5f);
    expect_blend(evaluate_animation(p, 550.0, std::nullopt), 14, 10, 0.5f);  // seq(5) wraps to first
    expect_blend(evaluate_animation(p, 650.0, std::nullopt), 10, 11, 0.5f);
}

TEST(AnimClock, NonLoopingAnimationHoldsLastFrameWithoutBlend) {
    AnimPlay p{timing(20, 3, 0, 100.0), 0.0, 1.0};
    expect_blend(evaluate_animation(p, 250.0, std::nullopt), 21, 22, 0.5f);
    expect_blend(evaluate_animation(p, 350.0, std::nullopt), 22, 22, 0.0f);
    expect_blend(evaluate_animation(p, 99999.0, std::nullopt), 22, 22, 0.0f);
}

TEST(AnimClock, ReversedAnimationRunsBackwards) {
    AnimPlay p{timing(10, 5, 5, 100.0, true), 0.0, 1.0};
    expect_blend(evaluate_animation(p, 150.0, std::nullopt), 14, 13, 0.5f);
    EXPECT_EQ(anim_sequence_frame(p.timing, 4), 10);
    EXPECT_EQ(anim_sequence_frame(p.timing, 5), 14);
}

TEST(AnimClock, PartialLoopRestartsInsideTheAnimation) {
    AnimTiming t = timing(0, 10, 8, 50.0);
    EXPECT_EQ(anim_sequence_frame(t, 9), 9);
    EXPECT_EQ(anim_sequence_frame(t, 10), 2);   // (0 % 8) + 10 - 8
    EXPECT_EQ(anim_sequence_frame(t, 17), 9);
    EXPECT_EQ(anim_sequence_frame(t, 18), 2);
}

TEST(AnimClock, ZeroFrameAnimationShowsFirstMinusOne) {
    AnimTiming t = timing(192, 0, 0, 1000.0);  // merman LEGS_TURN "192 0 0 1"
    EXPECT_EQ(anim_sequence_frame(t, 0), 191);
}

TEST(AnimClock, TransitionBlendsFromPreviousFrame) {
    std::vector<AnimPlay> ch = {{timing(10, 5, 5, 100.0), 0.0, 1.0}, {timing(40, 4, 4, 100.0), 1000.0, 1.0}};
    // At 999 ms the first animation is at e = 899: k = 9, seq(8) = 13 -> seq(9) = 14.
    expect_blend(evaluate_channel(ch, 999.0), 13, 14, 0.99f);
    // At 1000 ms it shows frame 14 exactly (alpha 0), so the second one blends from 14 to its first frame.
    expect_blend(evaluate_channel(ch, 1050.0), 14, 40, 0.5f);
    expect_blend(evaluate_channel(ch, 1100.0), 40, 41, 0.0f);
    // Before the first start the first animation holds its first frame.
    expect_blend(evaluate_channel(ch, -5.0), 10, 10, 0.0f);
}

TEST(AnimClock, SpeedScalesPlayback) {
    AnimPlay p{timing(0, 10, 10, 100.0), 0.0, 2.0};
    // initial lerp shortens to 50 ms; after it, 50 ms of wall time is one frame.
    expect_blend(evaluate_animation(p, 75.0, std::nullopt), 0, 1, 0.5f);
    expect_blend(evaluate_animation(p, 150.0, std::nullopt), 2, 3, 0.0f);
}
