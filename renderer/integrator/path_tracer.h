// renderer/integrator/path_tracer.h — radiance and first-hit AOVs of one camera sample.
//
// Unidirectional path tracer: next-event estimation (one light picked uniformly) + BSDF sampling
// combined with the power heuristic, for every light type including environments and the sun
// disk; Russian roulette from rr_start_depth; one ray.time for the whole path. Surfaces the
// engine would not draw (back faces of one-sided meshes, Hidden, Cutout below the cutoff,
// Translucent with probability 1 - alpha) let the ray continue; Additive surfaces add their
// emission and let it continue. Shadow rays pass through Hidden/Additive/Cutout holes, are
// attenuated by (1 - alpha) through Translucent surfaces, and are blocked by any other surface
// whichever side faces them.
#pragma once

#include <cstdint>

#include "renderer/core/rng.h"
#include "renderer/film/film.h"
#include "renderer/integrator/render_scene.h"

namespace md3r {

struct TraceContext {
    const RenderScene* scene = nullptr;
    const RenderSettings* settings = nullptr;
    bool all_opaque = true;   // shadow rays may use Accel::occluded
    float diff_scale = 1.0f;  // ray-differential scale (1/sqrt(spp), >= 1/8)
};

// RNG dimensions 0..4 are the film (0,1), lens (2,3) and time (4) samples of the caller.
FilmSample trace_camera_sample(const TraceContext& ctx, const CameraRay& cr, const SampleRng& rng, uint64_t& rays);

}  // namespace md3r
