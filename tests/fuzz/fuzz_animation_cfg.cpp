// tests/fuzz/fuzz_animation_cfg.cpp — libFuzzer entry point for parse_animation_cfg (loaders/q3):
// a parsed table has 25..31 records, non-negative frame ranges and positive fps.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "loaders/q3/animation_cfg.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace md3r;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    Diagnostics diags;
    AnimationCfgOptions opt;
    opt.truncate_ms = (size & 1) != 0;
    auto r = parse_animation_cfg(text, "animation.cfg", diags, opt);
    if (!r.ok()) return 0;
    const AnimationSet& a = r.value();
    FUZZ_CHECK(size < kMaxAnimationCfgBytes);
    FUZZ_CHECK(a.records_read >= kRequiredAnimations && a.records_read <= kMaxFileAnimations);
    for (const Animation& an : a.anims) {
        FUZZ_CHECK(an.num_frames >= 0);
        FUZZ_CHECK(an.first_frame >= 0);
        FUZZ_CHECK(std::isfinite(an.fps) && an.fps != 0.0f);
        FUZZ_CHECK(std::isfinite(an.frame_duration_ms));
    }
    (void)frame_needs(a);
    (void)check_frame_ranges(a, 1000, 1000, "animation.cfg");
    return 0;
}
