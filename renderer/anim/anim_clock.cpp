// renderer/anim/anim_clock.cpp — stateless animation timing (see anim_clock.h for the formula).
#include "renderer/anim/anim_clock.h"

#include <algorithm>
#include <cmath>

namespace md3r {

int anim_sequence_frame(const AnimTiming& a, long long n) {
    if (a.num_frames <= 0) return a.first_frame - 1;  // engine: f = -1 (merman LEGS_TURN shows first-1)
    long long f = std::max(0LL, n);
    if (f >= a.num_frames) {
        f -= a.num_frames;
        if (a.loop_frames > 0) {
            f = (f % a.loop_frames) + a.num_frames - a.loop_frames;
        } else {
            f = a.num_frames - 1;  // non-looping: hold the last frame
        }
    }
    return a.reversed ? a.first_frame + a.num_frames - 1 - static_cast<int>(f)
                      : a.first_frame + static_cast<int>(f);
}

FrameBlend evaluate_animation(const AnimPlay& play, double t_ms, std::optional<int> previous_frame) {
    const AnimTiming& a = play.timing;
    const double lerp = std::max(1.0, a.frame_lerp_ms);
    const double speed = play.speed > 0.0 ? play.speed : 1.0;
    const double initial = std::max(0.0, a.initial_lerp_ms) / speed;
    const double blend_end = play.start_ms + initial;
    const int first = anim_sequence_frame(a, 0);
    if (t_ms < blend_end) {
        if (!previous_frame || initial <= 0.0) return {first, first, 0.0f};
        float w = static_cast<float>(std::clamp((t_ms - play.start_ms) / initial, 0.0, 1.0));
        return {*previous_frame, first, w};
    }
    const double e = (t_ms - blend_end) * speed;
    const long long k = static_cast<long long>(std::floor(e / lerp)) + 1;
    // Saturated non-looping animations hold with no blend (engine: frameTime = now, backlerp 0).
    if (a.loop_frames <= 0 && k - 1 >= a.num_frames - 1) {
        int last = anim_sequence_frame(a, a.num_frames - 1);
        return {last, last, 0.0f};
    }
    FrameBlend b;
    b.frame_a = anim_sequence_frame(a, k - 1);
    b.frame_b = anim_sequence_frame(a, k);
    b.alpha = static_cast<float>(std::clamp((e - static_cast<double>(k - 1) * lerp) / lerp, 0.0, 1.0));
    b.frame_before = k >= 2 ? anim_sequence_frame(a, k - 2) : b.frame_a;
    b.frame_after = anim_sequence_frame(a, k + 1);
    return b;
}

FrameBlend evaluate_channel(const std::vector<AnimPlay>& plays, double t_ms) {
    if (plays.empty()) return {};
    if (t_ms < plays.front().start_ms) {
        int f = anim_sequence_frame(plays.front().timing, 0);
        return {f, f, 0.0f};
    }
    size_t i = 0;
    while (i + 1 < plays.size() && plays[i + 1].start_ms <= t_ms) ++i;
    std::optional<int> previous;
    if (i > 0) {
        // The frame the previous animation was heading to when this one started.
        FrameBlend prev = evaluate_channel({plays.begin(), plays.begin() + static_cast<long>(i)}, plays[i].start_ms);
        previous = prev.alpha > 0.0f ? prev.frame_b : prev.frame_a;
    }
    return evaluate_animation(plays[i], t_ms, previous);
}

}  // namespace md3r
