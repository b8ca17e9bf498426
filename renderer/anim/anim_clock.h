// renderer/anim/anim_clock.h — the stateless animation clock: (animation, start time, speed, t) →
// which two MD3 frames to blend and by how much.
//
// This is the closed form of the engine's per-client-frame lerpFrame state machine
// (docs/md3-format.md §clock), in milliseconds like the engine:
//   A = t_start + initialLerp;  for t >= A, e = (t - A)·speed, k = floor(e / frameLerp) + 1,
//   frame_b = seq(k), frame_a = seq(k-1), alpha = (e - (k-1)·frameLerp) / frameLerp,
// where seq(n) applies the engine's loop / hold / reverse rule to frame offset n. During
// [t_start, A) the pose blends from the previous animation's frame to seq(0).
#pragma once

#include <optional>
#include <vector>

namespace md3r {

// A pose between two MD3 frames: position = lerp(frame_a, frame_b, alpha).
struct FrameBlend {
    int frame_a = 0;
    int frame_b = 0;
    float alpha = 0.0f;  // weight of frame_b (the engine's 1 - backlerp)
    // The sequence's neighbours (frame before frame_a, after frame_b) for cubic interpolation;
    // -1 = same as frame_a / frame_b. Not part of equality.
    int frame_before = -1;
    int frame_after = -1;
    bool operator==(const FrameBlend& o) const {
        return frame_a == o.frame_a && frame_b == o.frame_b && alpha == o.alpha;
    }
};

// The timing fields of one animation.cfg record (after the legs skip), see loaders/q3.
struct AnimTiming {
    int first_frame = 0;
    int num_frames = 1;
    int loop_frames = 0;
    double frame_lerp_ms = 50.0;     // engine: (int)(1000 / fps)
    double initial_lerp_ms = 50.0;
    bool reversed = false;
};

// Frame at offset n into the animation (engine CG_RunLerpFrame steps 4-5).
int anim_sequence_frame(const AnimTiming& a, long long n);

// One playing animation: started at start_ms, played at `speed` (1 = normal).
struct AnimPlay {
    AnimTiming timing;
    double start_ms = 0.0;
    double speed = 1.0;
};

// Pose of `play` at time t_ms (t_ms >= play.start_ms). `previous_frame` is the frame the previous
// animation had reached when this one started (the engine blends from it during initialLerp);
// without one the animation starts at its first frame.
FrameBlend evaluate_animation(const AnimPlay& play, double t_ms, std::optional<int> previous_frame);

// A channel (legs or torso) plays a list of animations, each starting at its own time.
// Sorted by start time; before the first start, the first animation holds its first frame.
FrameBlend evaluate_channel(const std::vector<AnimPlay>& plays, double t_ms);

}  // namespace md3r
