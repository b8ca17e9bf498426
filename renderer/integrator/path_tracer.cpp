// renderer/integrator/path_tracer.cpp — the path tracing loop (NEE + MIS, pass-through surfaces).
#include "renderer/integrator/path_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer/core/frame.h"
#include "renderer/core/offset.h"
#include "renderer/core/sampling.h"
#include "renderer/integrator/shading.h"
#include "renderer/light/light_selection.h"
#include "renderer/material/bsdf.h"

namespace md3r {

namespace {

constexpr int kMaxPassThrough = 64;
constexpr float kInf = std::numeric_limits<float>::infinity();

// Dimensions per path vertex: 8 + 16 * depth + {0: light pick, 2-3: light position, 4-5: BSDF
// direction, 6: BSDF lobe, 7: Russian roulette}. 2D decisions sit on even dimensions, which the
// Sobol sampler stratifies jointly (renderer/core/path_sampler.h).
uint32_t dim_base(int depth) { return 8u + 16u * static_cast<uint32_t>(depth); }
// Per-light NEE samples (when every light is sampled) get their own range: 2 dims per light. The
// m light samples of a vertex are split samples of these dimensions (PathSampler::uniform2_split:
// sample index s m + j), as are a picking vertex's pick (+0) and position (+2, +3).
uint32_t dim_light(int depth, int light) { return 0x20000000u + 64u * static_cast<uint32_t>(depth) + 2u * static_cast<uint32_t>(light); }
constexpr int kMaxLightSamples = 8;
// Stochastic pass-through decisions get their own dimension range.
uint32_t dim_pass(int depth, int pass) { return 0x40000000u + 256u * static_cast<uint32_t>(depth) + static_cast<uint32_t>(pass); }

const Material& default_material() {
    static const Material m = [] {
        Material d;
        d.base_factor = vec3(0.5f);
        return d;
    }();
    return m;
}

const Material& material_of(const RenderScene& s, uint32_t index) {
    return index < s.materials.size() ? s.materials[index] : default_material();
}

// The path so far: radiance, throughput, and what the BSDF sample that produced the current ray
// leaves for weighting a light that ray reaches. With light groups, `groups` (the camera sample's
// FilmSample::groups) receives every radiance contribution once more, under its light's group.
struct PathState {
    vec3 L{0.0f}, beta{1.0f};
    float prev_pdf = 0.0f;           // solid-angle pdf of that BSDF sample
    vec3 prev_p{0.0f};               // its origin (for light pdfs)
    vec3 prev_n{0.0f, 0.0f, 1.0f};   // its shading normal
    vec3 prev_diffuse{1.0f};         // diffuse share of its f (only with lobe-limited lights)
    vec3* groups = nullptr;          // nullptr: the scene has no light groups

    // Adds contribution c (already times beta) of a light of group g.
    void emit(uint8_t g, const vec3& c) {
        L += c;
        if (groups) groups[g] += c;
    }
    // Only the group part of a contribution whose total the caller adds to L itself.
    void emit_group(uint8_t g, const vec3& c) const {
        if (groups) groups[g] += c;
    }
};

struct SurfaceResult {
    bool found = false;
    SurfaceHit sh;
    const Material* mat = nullptr;
    vec4 base{1.0f};
    vec3 additive{0.0f};  // emission of additive surfaces passed on the way
};

// Closest surface the ray "sees" in (tmin, tmax), skipping surfaces that let it through.
SurfaceResult find_surface(const TraceContext& ctx, Ray ray, int depth, const PathSampler& rng,
                           const CameraRay* cr, uint64_t& rays, const PathState& st) {
    SurfaceResult r;
    const Accel& accel = *ctx.scene->accel;
    for (int pass = 0; pass < kMaxPassThrough; ++pass) {
        Hit hit;
        ++rays;
        if (!accel.intersect(ray, hit)) return r;
        const TriangleMesh& mesh = accel.mesh(hit.mesh);
        const Material& mat = material_of(*ctx.scene, mesh.material);
        SurfaceHit sh = make_surface_hit(mesh, hit, ray);
        // Back faces of one-sided meshes and cut-out texels never reach here: the accel's filters
        // apply them to every ray type (renderer/accel/ray_filter.h).
        // Texture footprints (only a texture lookup reads them): the camera ray's differentials
        // are added here, for the camera samples that need them.
        if (cr && mat.base) {
            CameraRay full = *cr;
            ctx.scene->camera.add_differentials(full);
            compute_st_derivatives(sh, full, ctx.diff_scale);
        }
        const vec4 base = mat.base_color(sh.uv, sh.dst_dx, sh.dst_dy);
        bool through = false;
        if (mat.kind == Material::Additive) {
            const vec3 glow = vec3(base) * base.a * mat.emission_scale;
            r.additive += glow;
            st.emit_group(mat.light_group, st.beta * glow);
            through = true;
        } else if (mat.kind == Material::Translucent) {
            through = rng.uniform(dim_pass(depth, pass)) >= base.a;
        } else if (mat.kind == Material::Hidden) {
            through = true;  // (hidden surfaces are normally not even put in the accel)
        }
        if (!through) {
            r.found = true;
            r.sh = sh;
            r.mat = &mat;
            r.base = base;
            return r;
        }
        ray.origin = offset_for_direction(sh.p, sh.ng, ray.dir);
        ray.tmin = 0.0f;
        ray.tmax = ray.tmax - hit.t;
        if (!(ray.tmax > 0.0f)) return r;
    }
    return r;
}

// Fraction of light arriving from `dir` over distance `dist` (0 blocked .. 1 free). Surfaces obey
// the accel's visibility filters (as for camera and BSDF rays); Translucent surfaces attenuate by
// 1 - alpha. Lights are not occluders: they emit, they do not cast shadows (as in Cycles).
float transmittance(const TraceContext& ctx, const vec3& origin, const vec3& dir, float dist, float time,
                    uint64_t& rays) {
    Ray ray;
    ray.origin = origin;
    ray.dir = dir;
    ray.tmin = 0.0f;
    ray.tmax = std::isfinite(dist) ? dist * (1.0f - 1e-4f) : kInf;
    ray.time = time;
    const Accel& accel = *ctx.scene->accel;
    if (ctx.all_opaque) {
        ++rays;
        return accel.occluded(ray) ? 0.0f : 1.0f;
    }
    float T = 1.0f;
    for (int pass = 0; pass < kMaxPassThrough; ++pass) {
        Hit hit;
        ++rays;
        if (!accel.intersect(ray, hit)) return T;
        const TriangleMesh& mesh = accel.mesh(hit.mesh);
        const Material& mat = material_of(*ctx.scene, mesh.material);
        const SurfaceHit sh = make_surface_hit(mesh, hit, ray);
        if (mat.kind == Material::Translucent) {
            T *= 1.0f - std::clamp(mat.base_color(sh.uv).a, 0.0f, 1.0f);
            if (T <= 0.0f) return 0.0f;
        } else if (mat.kind != Material::Additive) {
            return 0.0f;
        }
        ray.origin = offset_for_direction(sh.p, sh.ng, ray.dir);
        ray.tmax = ray.tmax - hit.t;
        if (!(ray.tmax > 0.0f)) return T;
    }
    return 0.0f;
}

// One next-event sample at a surface point: which light (probability `prob`), its sample, and
// the transmittance along the shadow ray. k-th of n_nee samples; `valid` is false when the sample
// carries nothing (no light, zero pdf, below the geometric surface, blocked).
struct DirectSample {
    bool valid = false;
    const Light* light = nullptr;
    LightSample ls;
    float prob = 0.0f;
    float T = 0.0f;
};

// Light sample j of the m taken for light k (or of the m picks) at the vertex: split samples of
// the vertex's light dimensions, so the pixel's light samples stratify together. `pre`: light k's
// sample j already drawn (for_each_light_sample batches a light's samples), else null.
DirectSample sample_direct(const TraceContext& ctx, const LightSelector& selector, const SurfaceHit& sh, int depth,
                           int k, int j, int m, const PathSampler& rng, float time, uint64_t& rays,
                           bool delta_only = false, const LightSample* pre = nullptr) {
    DirectSample d;
    const LightList& lights = ctx.scene->lights;
    const uint32_t db = dim_base(depth), ju = static_cast<uint32_t>(j), mu = static_cast<uint32_t>(m);
    d.prob = 1.0f;
    const int li = selector.sample_all() ? k : selector.pick(rng.uniform_split(db, ju, mu), sh.p, sh.n, d.prob);
    if (li < 0) return d;
    d.light = lights[li].get();
    if (delta_only && !d.light->delta()) return d;
    if (pre) {
        d.ls = *pre;
    } else {
        const uint32_t dl = selector.sample_all() ? dim_light(depth, k) : db + 2;
        d.ls = d.light->sample_at(sh.p, sh.n, rng.uniform2_split(dl, ju, mu));
    }
    if (!(d.ls.pdf > 0.0f) || glm::dot(d.ls.wi, sh.ng) <= 0.0f) return d;
    // A light with visibility.shadow off shines through everything: no shadow ray.
    d.T = d.light->visibility.shadow ? transmittance(ctx, offset_ray_origin(sh.p, sh.ng), d.ls.wi, d.ls.dist, time, rays)
                                     : 1.0f;
    d.valid = true;
    return d;
}

int nee_count(const LightSelector& selector, const LightList& lights) {
    return lights.empty() ? 0 : (selector.sample_all() ? static_cast<int>(lights.size()) : 1);
}

// Film motion of the first hit's surface point, pixels with +y up (docs/aovs.md). With the camera's
// neighbour poses (the per-frame step sets them): the displacement from where the point is seen at
// this frame's shutter centre to where it is seen at the next (forward) and the previous (backward)
// frame's, whatever the sample's own time. Without them: the displacement across the shutter per
// frame of shutter, taken as linear (backward = -forward), none for an instantaneous shutter.
// `camera_still`: Camera::still_between_frames, taken once per frame (TraceContext).
void record_motion(const Camera& cam, bool camera_still, const TriangleMesh& m, const SurfaceHit& sh, FilmSample& out) {
    const int K = std::max(m.time_steps(), 1);
    if (cam.neighbour_poses) {
        if (!m.moves_between_frames() && camera_still) return;  // exactly 0
        const vec3 centre = mesh_point_at_time(m, sh.prim, sh.b1, sh.b2, 0.5f);
        vec2 here, there;
        if (!cam.project(centre, 0.5f, here)) return;
        for (int which = 0; which < 2; ++which) {
            // A mesh without that neighbour's positions is taken as still between frames.
            const vec3 p = m.has_frame_positions(which) ? mesh_point_in(m, m.frame_positions[which], sh.prim, sh.b1, sh.b2)
                                                        : centre;
            if (cam.project_at_neighbour(p, which, there))
                (which == 1 ? out.forward : out.backward) = vec2(there.x - here.x, here.y - there.y);
        }
        return;
    }
    if (K == 1 && cam.is_static()) return;  // nothing moves: the motion is exactly 0
    if (!(cam.shutter_frames > 0.0f)) return;  // an instantaneous shutter measures no motion
    const vec3 p0 = mesh_point_at_step(m, sh.prim, sh.b1, sh.b2, 0);
    const vec3 p1 = mesh_point_at_step(m, sh.prim, sh.b1, sh.b2, K - 1);
    vec2 f0, f1;
    if (cam.project(p0, 0.0f, f0) && cam.project(p1, 1.0f, f1)) {
        out.forward = vec2(f1.x - f0.x, f0.y - f1.y) / cam.shutter_frames;
        out.backward = -out.forward;
    }
}

// First-hit AOVs of the camera sample.
void record_first_hit(const TraceContext& ctx, const SurfaceHit& sh, const vec3& albedo, float time, FilmSample& out) {
    const RenderScene& scene = *ctx.scene;
    out.hit = true;
    out.alpha = 1.0f;
    out.albedo = albedo;
    out.denoise_albedo = albedo;  // the BSDF's directional albedo replaces it where there is a BSDF
    out.normal = sh.n;
    out.depth = scene.camera.view_depth(sh.p, time);
    const TriangleMesh& m = scene.accel->mesh(sh.mesh);
    out.ids[0] = static_cast<float>(m.object_id + 1u);
    out.ids[1] = static_cast<float>(m.part_id + 1u);
    out.ids[2] = static_cast<float>(m.surface_id + 1u);
    for (int l = 0; l < 3; ++l) out.crypto[l] = m.crypto[l];
    record_motion(scene.camera, ctx.camera_still, m, sh, out);
}

// The next-event samples of a vertex, the one loop both estimators below share: every light (few
// lights) with its share of the m samples each (LightSelector::samples_of), or m picks (many),
// except that a delta light sampled on its own is sampled once (its samples would all be the same).
// visit(d, count) gets every valid sample, blocked or not, with the number of samples its light
// takes. `frame` is Frame(sh.n): with every light sampled, a non-delta light draws its samples in
// one sample_at_n call (the same samples, side by side); the shadow rays and visits keep their order.
template <class Visit>
void for_each_light_sample(const TraceContext& ctx, const LightSelector& selector, const SurfaceHit& sh,
                           const Frame& frame, int depth, int m, const PathSampler& rng, float time, uint64_t& rays,
                           bool delta_only, Visit&& visit) {
    const LightList& lights = ctx.scene->lights;
    const int n = nee_count(selector, lights);
    const bool batched = selector.sample_all() && !delta_only;
    int mk[LightSelector::kSampleAllMax];  // samples of light k (sample_all), else m picks
    if (selector.sample_all()) {
        selector.samples_of_all(m, sh.p, sh.n, mk);
        for (int k = 0; k < n; ++k)
            if (lights[k]->delta()) mk[k] = 1;
    }
    // Storage for the batched samples, left uninitialised (sample_at_n assigns every one it is given).
    union Batch {
        Batch() {}
        LightSample s[LightSelector::kSampleAllMax][kMaxLightSamples];
    } pre;
    if (batched)
        for (int k = 0; k < n; ++k) {
            if (lights[k]->delta()) continue;
            vec2 u[kMaxLightSamples];
            rng.uniform2_split_all(dim_light(depth, k), static_cast<uint32_t>(mk[k]), u);
            lights[k]->sample_at_n(sh.p, frame, u, mk[k], pre.s[k]);
        }
    for (int j = 0; j < m; ++j)
        for (int k = 0; k < n; ++k) {
            const int count = selector.sample_all() ? mk[k] : m;
            if (j >= count) continue;
            const LightSample* given = batched && !lights[k]->delta() ? &pre.s[k][j] : nullptr;
            const DirectSample d = sample_direct(ctx, selector, sh, depth, k, j, count, rng, time, rays, delta_only, given);
            if (d.valid) visit(d, count);
        }
}

// Shadow catcher at the primary hit: direct light (luminance) with and without occluders, one
// sample per light; the film turns their ratio into alpha.
void shade_catcher(const TraceContext& ctx, const LightSelector& selector, const SurfaceHit& sh, const PathSampler& rng,
                   float time, uint64_t& rays, FilmSample& out) {
    out.catcher = true;
    for_each_light_sample(ctx, selector, sh, Frame(sh.n), 0, 1, rng, time, rays, false, [&](const DirectSample& d, int) {
        const float cosn = glm::dot(d.ls.wi, sh.n);
        if (cosn <= 0.0f) return;
        const float e = luminance(d.ls.radiance) * cosn / (d.ls.pdf * d.prob);
        out.catcher_unoccluded += e;
        out.catcher_occluded += e * d.T;
    });
}

// The part of f(wo, wi) that a light with visibility `vis` reaches (light.diffuse/specular).
vec3 lobes_reaching(const Bsdf& bsdf, const Bsdf::Outgoing& wo, const vec3& wi, const LightVisibility& vis) {
    if (vis.diffuse && vis.specular) return bsdf.eval(wo, wi);
    const Bsdf::LobeValues v = bsdf.eval_lobes(wo, wi);
    return (vis.diffuse ? v.diffuse : vec3(0.0f)) + (vis.specular ? v.specular : vec3(0.0f));
}

// Per channel, the diffuse lobe's share of f(wo, wi) (0 where f is 0).
vec3 diffuse_share(const Bsdf& bsdf, const Bsdf::Outgoing& wo, const vec3& wi) {
    const Bsdf::LobeValues v = bsdf.eval_lobes(wo, wi);
    const vec3 sum = v.diffuse + v.specular;
    vec3 share(0.0f);
    for (int c = 0; c < 3; ++c) share[c] = sum[c] > 0.0f ? v.diffuse[c] / sum[c] : 0.0f;
    return share;
}

// Light samples taken at a vertex of this depth (per light, or picks).
int light_samples_at(const TraceContext& ctx, int depth) {
    return depth == 0 ? std::clamp(ctx.settings->light_samples, 1, kMaxLightSamples) : 1;
}

// Next-event estimation at a path vertex (every light when there are few, else one picked), m
// samples each (one for a delta light sampled on its own); with the BSDF sample they form a
// multi-sample MIS estimator (power heuristic on m p_light against p_bsdf).
// The path's throughput times the result is its contribution; each light's share also goes to its
// group (st.emit_group).
vec3 estimate_direct(const TraceContext& ctx, const LightSelector& selector, const SurfaceHit& sh, const Frame& frame,
                     const Bsdf& bsdf, const Bsdf::Outgoing& wo, int depth, const PathSampler& rng, float time,
                     uint64_t& rays, const PathState& st) {
    vec3 L(0.0f);
    const Sampling mode = ctx.settings->sampling;
    // BSDF-only validation mode: only delta lights are sampled explicitly.
    const bool delta_only = mode == Sampling::Bsdf;
    for_each_light_sample(ctx, selector, sh, frame, depth, light_samples_at(ctx, depth), rng, time, rays, delta_only,
                          [&](const DirectSample& d, int samples) {
        if (d.T <= 0.0f) return;
        const vec3 wi = frame.to_local(d.ls.wi);
        const vec3 f = lobes_reaching(bsdf, wo, wi, d.light->visibility) * std::max(0.0f, wi.z);
        if (!(max_component(f * d.ls.radiance) > 0.0f)) return;
        const float pl = d.ls.pdf * d.prob, count = static_cast<float>(samples);
        float w = 1.0f;  // an unshadowed light is reached by next-event samples alone
        if (!d.ls.delta && mode == Sampling::Mis && d.light->visibility.shadow)
            w = power_heuristic(count * pl, bsdf.pdf(wo, wi));
        const vec3 c = f * d.ls.radiance * (d.T * w / (count * pl));
        L += c;
        st.emit_group(d.light->group, st.beta * c);
    });
    return L;
}

}  // namespace

vec3 visible_shading_normal(const vec3& n, const vec3& ng, const vec3& wo) {
    constexpr float kMinCos = 0.01f;
    const float c = glm::dot(n, wo);
    if (c >= kMinCos) return n;
    const vec3 perp = n - c * wo;  // n projected onto the plane normal to wo
    const float len = glm::length(perp);
    if (!(len > 1e-6f)) return ng;
    return glm::normalize(perp * (std::sqrt(1.0f - kMinCos * kMinCos) / len) + kMinCos * wo);
}

namespace {

// Weight of light `light` reached along `dir` by the ray of path depth `depth`: 1 for camera rays;
// else the MIS weight against next-event estimation, times the share of the lobes it reaches.
vec3 reached_light_weight(const TraceContext& ctx, const LightSelector& selector, const PathState& st, int depth,
                          int light_index, const vec3& dir) {
    const Light& light = *ctx.scene->lights[static_cast<size_t>(light_index)];
    if (depth == 0) return vec3(1.0f);
    if (light.delta() || !light.visibility.shadow) return vec3(0.0f);  // next-event estimation carries them
    float w = 1.0f;
    switch (ctx.settings->sampling) {
        case Sampling::Bsdf: break;
        case Sampling::Light: w = 0.0f; break;
        case Sampling::Mis:
        default:
            w = power_heuristic(st.prev_pdf,
                                static_cast<float>(selector.samples_of(light_index, light_samples_at(ctx, depth - 1),
                                                                       st.prev_p, st.prev_n)) *
                                    selector.probability(light_index, st.prev_p, st.prev_n) *
                                    light.pdf_at(st.prev_p, st.prev_n, dir));
    }
    const LightVisibility& v = light.visibility;
    if (v.diffuse && v.specular) return vec3(w);
    return w * ((v.diffuse ? st.prev_diffuse : vec3(0.0f)) + (v.specular ? vec3(1.0f) - st.prev_diffuse : vec3(0.0f)));
}

// Emission of every area light the ray passes before `t_surface` (lights are not occluders, so a
// ray goes on through them; camera rays skip lights hidden from the camera).
void add_area_lights(const TraceContext& ctx, const LightSelector& selector, int depth, const Ray& ray,
                     float t_surface, PathState& st, FilmSample& out) {
    const LightList& lights = ctx.scene->lights;
    for (int i = 0; i < static_cast<int>(lights.size()); ++i) {
        const Light& light = *lights[static_cast<size_t>(i)];
        if (light.infinite() || (depth == 0 && !light.visibility.camera)) continue;
        Ray r = ray;
        r.tmax = std::min(ray.tmax, t_surface);
        float t;
        if (!light.intersect(r, t)) continue;
        st.emit(light.group, st.beta * light.radiance(ray.dir) * reached_light_weight(ctx, selector, st, depth, i, ray.dir));
        if (depth == 0) out.alpha = 1.0f;
    }
}

// A ray that found no surface reaches the infinite lights (none for camera rays on a transparent
// film; camera rays skip lights hidden from the camera).
void add_escaped(const TraceContext& ctx, const LightSelector& selector, int depth, const Ray& ray, PathState& st) {
    if (depth == 0 && ctx.transparent_background) return;
    const LightList& lights = ctx.scene->lights;
    for (int i = 0; i < static_cast<int>(lights.size()); ++i) {
        const Light& light = *lights[static_cast<size_t>(i)];
        if (light.infinite() && (depth > 0 || light.visibility.camera))
            st.emit(light.group, st.beta * light.radiance(ray.dir) * reached_light_weight(ctx, selector, st, depth, i, ray.dir));
    }
}

// Samples the BSDF for the next segment, updates the throughput (with Russian roulette) and makes
// `ray` the next ray; false when the path ends.
bool continue_path(const TraceContext& ctx, const SurfaceHit& sh, const Frame& frame, const Bsdf& bsdf,
                   const Bsdf::Outgoing& wo, int depth, const PathSampler& rng, PathState& st, Ray& ray) {
    const RenderSettings& set = *ctx.settings;
    const uint32_t db = dim_base(depth);
    const vec2 dir_u = rng.uniform2(db + 4);  // = (uniform(db + 4), uniform(db + 5)), one index shuffle
    const BsdfSample bs = bsdf.sample(wo, vec3(rng.uniform(db + 6), dir_u.x, dir_u.y));
    if (!bs.ok) return false;
    const vec3 wi_world = glm::normalize(frame.to_world(bs.wi));
    if (glm::dot(wi_world, sh.ng) <= 0.0f) return false;  // below the geometric surface
    st.beta *= bs.weight;
    if (ctx.lobe_limited_lights) st.prev_diffuse = diffuse_share(bsdf, wo, bs.wi);
    if (!(max_component(st.beta) > 0.0f) || !std::isfinite(st.beta.r + st.beta.g + st.beta.b)) return false;  // any channel
    st.prev_pdf = bs.pdf;
    st.prev_p = sh.p;
    st.prev_n = sh.n;
    if (set.russian_roulette && depth + 1 >= set.rr_start_depth) {
        const float q = std::clamp(1.0f - max_component(st.beta), 0.0f, 0.95f);
        if (rng.uniform(db + 7) < q) return false;
        st.beta /= 1.0f - q;
    }
    ray.origin = offset_ray_origin(sh.p, sh.ng);
    ray.dir = wi_world;
    ray.tmin = 0.0f;
    ray.tmax = kInf;
    return true;  // ray.time stays the camera sample's
}

}  // namespace

FilmSample trace_camera_sample(const TraceContext& ctx, const CameraRay& cr, const PathSampler& rng, uint64_t& rays) {
    const RenderScene& scene = *ctx.scene;
    const LightSelector selector(scene.lights, ctx.settings->light_selection);
    const float time = cr.ray.time;
    FilmSample out;
    PathState st;
    if (ctx.light_groups) st.groups = out.groups.data();
    Ray ray = cr.ray;
    for (int depth = 0;; ++depth) {
        const SurfaceResult sr = find_surface(ctx, ray, depth, rng, depth == 0 ? &cr : nullptr, rays, st);
        st.L += st.beta * sr.additive;
        if (ctx.any_area_light)
            add_area_lights(ctx, selector, depth, ray, sr.found ? glm::length(sr.sh.p - ray.origin) : kInf, st, out);
        if (!sr.found) {
            add_escaped(ctx, selector, depth, ray, st);
            break;
        }

        SurfaceHit sh = sr.sh;
        const Material& mat = *sr.mat;
        const vec3 base_rgb = vec3(sr.base);
        const vec3 wo_world = -ray.dir;
        sh.n = visible_shading_normal(sh.n, sh.ng, wo_world);
        if (depth == 0) record_first_hit(ctx, sh, base_rgb, time, out);
        if (mat.unlit) {
            st.emit(mat.light_group, st.beta * base_rgb);
            break;
        }
        if (mat.emissive()) st.emit(mat.light_group, st.beta * mat.emission * mat.emission_scale);
        if (depth == 0 && mat.shadow_catcher) {
            shade_catcher(ctx, selector, sh, rng, time, rays, out);
            break;
        }
        if (depth >= ctx.settings->max_depth) break;

        const Frame frame(sh.n);
        const vec3 wo = frame.to_local(wo_world);
        const Bsdf bsdf(base_rgb, mat.specular, mat.roughness);
        const Bsdf::Outgoing bo = bsdf.outgoing(wo);  // wo's terms, shared by the vertex's light and BSDF samples
        if (depth == 0) out.denoise_albedo = bsdf.albedo_at(bo);
        st.L += st.beta * estimate_direct(ctx, selector, sh, frame, bsdf, bo, depth, rng, time, rays, st);
        if (!continue_path(ctx, sh, frame, bsdf, bo, depth, rng, st, ray)) break;
    }
    out.radiance = out.catcher ? vec3(0.0f) : st.L;
    if (out.catcher && st.groups) out.groups.fill(vec3(0.0f));  // a catcher pixel's light is in its alpha
    return out;
}

}  // namespace md3r
