// renderer/farm/frame_range.h — the --frames grammar every farm manager can fill, and clamping.
//
//   SPEC  := ITEM ( SEP ITEM )*      SEP = ',' or whitespace (spaces around ',' are ignored)
//   ITEM  := N | N '-' N [STEP] | N '..' N [STEP]
//   STEP  := ('x' | ':' | 'step') INT
// N may be negative ("-8--5"). The end is inclusive. start > end is a descending range
// ("10-1", OpenCue's "10-1x-1"); a negative step needs start >= end. ':' is read as STEP (Slurm,
// Open Job Description), not OpenCue's interleave. Step 0, empty items and garbage are errors.
// The result is sorted ascending and de-duplicated, so output never depends on item order.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "loaders/base/expected.h"

namespace md3r {

// Upper bound on how many frames one spec may expand to, repeats included (bad input must not
// allocate or loop without bound).
inline constexpr size_t kMaxFramesPerSpec = 1000000;

// `max_frames` bounds the expansion (tests and the fuzzer use smaller bounds).
Expected<std::vector<int>> parse_frame_spec(std::string_view spec, size_t max_frames = kMaxFramesPerSpec);

// Frames of `frames` inside [lo, hi] (order kept).
std::vector<int> clamp_frames(const std::vector<int>& frames, int lo, int hi);

// The --frame-start/--frame-end/--frame-step form: start..end by step, clamped to the scene range
// [scene_lo, scene_hi] (a farm's last chunk may ask past the end: OpenCue #1129). Error when step
// < 1, or when nothing is left after clamping.
Expected<std::vector<int>> frames_from_start_end(int start, int end, int step, int scene_lo, int scene_hi);

// Compact spec for sorted frames: {1,2,3,5,7,9,10} -> "1-3,5-9x2,10". parse_frame_spec() of it
// gives the frames back.
std::string format_frame_spec(const std::vector<int>& sorted_frames);

}  // namespace md3r
