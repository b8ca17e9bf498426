// renderer/accel/bvh_policy.h — the rule that resolves BvhPolicy::Auto to Refit or Rebuild.
// Pure logic (no Embree); the numbers behind it are in docs/decisions/bvh-update.md.
#pragma once

#include <cstdint>

#include "renderer/accel/accel.h"

namespace md3r {

// Auto refits only if the caller expects at most this many rays per frame. From bench_bvh:
// refit saves (rebuild_ms - refit_ms) of build per frame but makes every incoherent ray slower
// by (1/refit_rate - 1/rebuild_rate). Break-even at the worst measured frame: ~770 rays for the
// 2.4k-triangle character, ~7,000 for 200k triangles; the smaller one, rounded down.
inline constexpr uint64_t kAutoRefitMaxRaysPerFrame = 500;

struct PolicyInputs {
    bool any_multistep_dynamic = false;   // some dynamic mesh has K > 1 time steps
    uint64_t expected_rays = 0;           // 0 = unknown
};

// Never returns Auto.
BvhPolicy resolve_policy(BvhPolicy requested, const PolicyInputs& in);

}  // namespace md3r
