// renderer/integrator/path_tracer.h — radiance and first-hit AOVs of one camera sample.
//
// Unidirectional path tracer: next-event estimation (every light when there are few, else one
// picked uniformly) + BSDF sampling combined with the power heuristic, for every light type
// including environments and the sun disk; Russian roulette from rr_start_depth; one ray.time for
// the whole path. One visibility rule for every ray type (docs/material.md): back faces of
// one-sided meshes and cut-out texels are rejected inside the accel (renderer/accel/ray_filter.h),
// Additive surfaces add their emission and let camera/BSDF rays continue and never shadow,
// Translucent ones pass camera/BSDF rays with probability 1 - alpha and attenuate shadow rays by
// 1 - alpha; area lights block every ray but the shadow ray aimed at them. A shading normal facing
// away from the viewer is bent into the visible hemisphere (visible_shading_normal).
#pragma once

#include <cstdint>

#include "renderer/core/path_sampler.h"
#include "renderer/film/film.h"
#include "renderer/integrator/render_scene.h"

namespace md3r {

struct TraceContext {
    const RenderScene* scene = nullptr;
    const RenderSettings* settings = nullptr;
    bool all_opaque = true;   // no Translucent material: shadow rays may use Accel::occluded
    bool any_area_light = false;         // rays add the emission of the area lights they pass
    bool lobe_limited_lights = false;    // some light reaches only the diffuse or the specular lobes
    bool transparent_background = false; // camera rays that escape add nothing (transparent film, catcher)
    float diff_scale = 1.0f;  // ray-differential scale (1/sqrt(spp), >= 1/8)
    bool light_groups = false; // split the radiance by light group into FilmSample::groups
    bool camera_still = true;  // Camera::still_between_frames (a static mesh's motion is then exactly 0)
};

// The shading normal n if it faces wo (cos >= 0.01), else n bent towards wo in the plane of n and
// wo until cos = 0.01 (ng when n = -wo): a silhouette sample is shaded, not black.
vec3 visible_shading_normal(const vec3& n, const vec3& ng, const vec3& wo);

// RNG dimensions 0..4 are the film (0,1), lens (2,3) and time (4) samples of the caller.
FilmSample trace_camera_sample(const TraceContext& ctx, const CameraRay& cr, const PathSampler& rng, uint64_t& rays);

}  // namespace md3r
