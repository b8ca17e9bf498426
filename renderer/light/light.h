// renderer/light/light.h — light interface for next-event estimation and MIS.
//
// All pdfs are per unit solid angle at the shading point. Infinite lights (environments, sun)
// are reached by rays that miss the scene; area lights (sphere, quad) are analytic shapes that
// are not in the accel: the integrator intersects them itself (intersect()) and adds the emission
// of every light a ray passes before its surface. Lights are not occluders: no light casts a
// shadow of another light, and a ray goes on through a light (as in Cycles).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "loaders/base/math.h"
#include "renderer/core/frame.h"
#include "renderer/core/ray.h"

namespace md3r {

struct LightSample {
    vec3 wi{0.0f};        // unit direction from the shading point towards the light
    float dist = std::numeric_limits<float>::infinity();  // distance to the sampled point (inf: infinite light)
    vec3 radiance{0.0f};  // incident radiance (delta lights: irradiance at normal incidence)
    float pdf = 0.0f;     // solid angle (delta lights: 1)
    bool delta = false;
};

// Which rays and lobes a light reaches (the scene's light.camera/shadow/diffuse/specular).
struct LightVisibility {
    bool camera = true;    // camera rays see it (false: they pass through / miss it)
    bool shadow = true;    // occluders block it (false: shadow rays towards it are not traced)
    bool diffuse = true;   // the diffuse lobe reflects it
    bool specular = true;  // the specular lobes (single- and multiple-scatter GGX) reflect it
};

class Light {
public:
    virtual ~Light() = default;
    LightVisibility visibility;
    uint8_t group = 0;  // light group AOV it adds to (RenderScene::light_groups; 0 = "default")
    virtual LightSample sample(const vec3& p, vec2 u) const = 0;
    // Solid-angle density with which sample() would produce wi from p (0 for delta lights).
    virtual float pdf(const vec3& p, const vec3& wi) const = 0;
    // The same for a receiving surface with (shading) normal n, which a light may use to put its
    // samples where they count (the constant environment samples n's cosine-weighted hemisphere).
    // Default: the normal-free versions.
    virtual LightSample sample_at(const vec3& p, const vec3& /*n*/, vec2 u) const { return sample(p, u); }
    virtual float pdf_at(const vec3& p, const vec3& /*n*/, const vec3& wi) const { return pdf(p, wi); }
    // count (<= kMaxBatch) samples at one receiving point: out[i] is exactly sample_at(p, frame.n,
    // u[i]), where frame is Frame(n) of that normal (the integrator has it built already). A light
    // may compute them side by side (the constant environment does, in SIMD lanes). Default: one
    // sample_at each.
    static constexpr int kMaxBatch = 8;
    virtual void sample_at_n(const vec3& p, const Frame& frame, const vec2* u, int count, LightSample* out) const {
        for (int i = 0; i < count; ++i) out[i] = sample_at(p, frame.n, u[i]);
    }
    // Radiance arriving along -dir from this light: for infinite lights the radiance seen by a ray
    // escaping in direction dir; for area lights the radiance of the surface point hit by the ray.
    virtual vec3 radiance(const vec3& dir) const = 0;
    // Area lights: nearest hit distance in (tmin, tmax). Infinite lights: false.
    virtual bool intersect(const Ray& /*ray*/, float& /*t*/) const { return false; }
    virtual bool infinite() const = 0;
    virtual bool delta() const { return false; }
    // Estimated irradiance (luminance) the light gives a surface at p with normal n, occlusion
    // ignored. It only guides which light next-event estimation picks among many
    // (light_selection.h), so it may be rough, but 0 only where the light cannot reach (p, n).
    virtual float importance(const vec3& p, const vec3& n) const = 0;
    // The part of the hemisphere above p that the light covers (its solid angle / 2 pi, at most 1):
    // what several samples of it average over. An environment covers all of it, a sun or a small
    // distant lamp almost none (one shadow ray already tells whether it is blocked).
    virtual float hemisphere_share(const vec3& p) const = 0;
};

using LightList = std::vector<std::shared_ptr<const Light>>;

}  // namespace md3r
