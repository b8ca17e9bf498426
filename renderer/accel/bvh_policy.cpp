// renderer/accel/bvh_policy.cpp — Auto → Refit | Rebuild (see bvh_policy.h).
#include "renderer/accel/bvh_policy.h"

namespace md3r {

BvhPolicy resolve_policy(BvhPolicy requested, const PolicyInputs& in) {
    if (requested != BvhPolicy::Auto) return requested;
    // Embree 3 rebuilds motion-blur geometry on every commit: refit settings gain nothing.
    if (in.any_multistep_dynamic) return BvhPolicy::Rebuild;
    // Refit saves build time but slows every ray; it wins only for very few rays per frame.
    if (in.expected_rays > 0 && in.expected_rays <= kAutoRefitMaxRaysPerFrame) return BvhPolicy::Refit;
    return BvhPolicy::Rebuild;
}

}  // namespace md3r
