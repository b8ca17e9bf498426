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

// Dimensions per path vertex: 8 + 16 * depth + {0: light pick, 1-2: light, 3-5: bsdf, 6: RR}.
uint32_t dim_base(int depth) { return 8u + 16u * static_cast<uint32_t>(depth); }
// Per-light NEE samples (when every light is sampled) get their own range: 2 dims per light.
uint32_t dim_light(int depth, int light) { return 0x20000000u + 64u * static_cast<uint32_t>(depth) + 2u * static_cast<uint32_t>(light); }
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

struct SurfaceResult {
    bool found = false;
    SurfaceHit sh;
    const Material* mat = nullptr;
    vec4 base{1.0f};
    vec3 additive{0.0f};  // emission of additive surfaces passed on the way
};

// Closest surface the ray "sees" in (tmin, tmax), skipping surfaces that let it through.
SurfaceResult find_surface(const TraceContext& ctx, Ray ray, int depth, const SampleRng& rng,
                           const CameraRay* cr, uint64_t& rays) {
    SurfaceResult r;
    const Accel& accel = *ctx.scene->accel;
    for (int pass = 0; pass < kMaxPassThrough; ++pass) {
        Hit hit;
        ++rays;
        if (!accel.intersect(ray, hit)) return r;
        const TriangleMesh& mesh = accel.mesh(hit.mesh);
        const Material& mat = material_of(*ctx.scene, mesh.material);
        SurfaceHit sh = make_surface_hit(mesh, hit, ray);
        bool through = false;
        vec4 base(1.0f);
        if (mat.kind == Material::Hidden || (sh.back_face && !mat.two_sided)) {
            through = true;
        } else {
            if (cr) compute_st_derivatives(sh, *cr, ctx.diff_scale);
            base = mat.base_color(sh.uv, sh.dst_dx, sh.dst_dy);
            switch (mat.kind) {
                case Material::Additive:
                    r.additive += vec3(base) * base.a * mat.emission_scale;
                    through = true;
                    break;
                case Material::Cutout:
                    through = base.a < mat.alpha_cutoff;
                    break;
                case Material::Translucent:
                    through = rng.uniform(dim_pass(depth, pass)) >= base.a;
                    break;
                default:
                    break;
            }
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

// Fraction of light arriving from `dir` over distance `dist` (0 blocked .. 1 free).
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
        switch (mat.kind) {
            case Material::Hidden:
            case Material::Additive:
                break;
            case Material::Cutout:
                if (mat.base_color(sh.uv).a >= mat.alpha_cutoff) return 0.0f;
                break;
            case Material::Translucent:
                T *= 1.0f - std::clamp(mat.base_color(sh.uv).a, 0.0f, 1.0f);
                if (T <= 0.0f) return 0.0f;
                break;
            default:
                return 0.0f;
        }
        ray.origin = offset_for_direction(sh.p, sh.ng, ray.dir);
        ray.tmax = ray.tmax - hit.t;
        if (!(ray.tmax > 0.0f)) return T;
    }
    return 0.0f;
}

// Nearest area light along the ray (index, distance), -1 if none.
int nearest_area_light(const LightList& lights, const Ray& ray, float& t_out) {
    int best = -1;
    float best_t = ray.tmax;
    for (size_t i = 0; i < lights.size(); ++i) {
        if (lights[i]->infinite()) continue;
        Ray r = ray;
        r.tmax = best_t;
        float t;
        if (lights[i]->intersect(r, t) && t < best_t) {
            best_t = t;
            best = static_cast<int>(i);
        }
    }
    t_out = best_t;
    return best;
}

}  // namespace

FilmSample trace_camera_sample(const TraceContext& ctx, const CameraRay& cr, const SampleRng& rng, uint64_t& rays) {
    const RenderScene& scene = *ctx.scene;
    const RenderSettings& set = *ctx.settings;
    const LightList& lights = scene.lights;
    const LightSelector selector(lights);
    const Sampling mode = set.sampling;
    const float time = cr.ray.time;

    FilmSample out;
    vec3 L(0.0f), beta(1.0f);
    Ray ray = cr.ray;
    float prev_pdf = 0.0f;   // solid-angle pdf of the BSDF sample that produced `ray`
    vec3 prev_p(0.0f);       // origin of that sample (for light pdfs)

    // Weight of emission found by BSDF sampling (camera rays: 1).
    auto bsdf_hit_weight = [&](int depth, const Light& light, const vec3& dir) -> float {
        if (depth == 0) return 1.0f;
        if (light.delta()) return 0.0f;
        switch (mode) {
            case Sampling::Bsdf: return 1.0f;
            case Sampling::Light: return 0.0f;
            case Sampling::Mis:
            default: {
                const float pl = selector.probability(0) * light.pdf(prev_p, dir);
                return power_heuristic(prev_pdf, pl);
            }
        }
    };

    for (int depth = 0;; ++depth) {
        float t_light = kInf;
        const int area = nearest_area_light(lights, ray, t_light);
        Ray sray = ray;
        sray.tmax = std::min(ray.tmax, t_light);
        const SurfaceResult sr = find_surface(ctx, sray, depth, rng, depth == 0 ? &cr : nullptr, rays);
        L += beta * sr.additive;

        if (!sr.found) {
            if (area >= 0) {
                const Light& light = *lights[area];
                L += beta * light.radiance(ray.dir) * bsdf_hit_weight(depth, light, ray.dir);
                if (depth == 0) out.alpha = 1.0f;
            } else {
                const bool background = depth == 0;
                if (!(background && set.transparent_film))
                    for (const auto& lp : lights)
                        if (lp->infinite()) L += beta * lp->radiance(ray.dir) * bsdf_hit_weight(depth, *lp, ray.dir);
            }
            break;
        }

        const SurfaceHit& sh = sr.sh;
        const Material& mat = *sr.mat;
        const vec3 base_rgb = vec3(sr.base);
        if (depth == 0) {
            out.hit = true;
            out.alpha = 1.0f;
            out.albedo = base_rgb;
            out.normal = sh.n;
            const vec4 pc = scene.camera.world_to_camera(time) * vec4(sh.p, 1.0f);
            out.depth = -pc.z;
            const TriangleMesh& m = scene.accel->mesh(sh.mesh);
            out.ids[0] = static_cast<float>(m.object_id + 1u);
            out.ids[1] = static_cast<float>(m.part_id + 1u);
            out.ids[2] = static_cast<float>(m.surface_id + 1u);
            const int K = std::max(m.time_steps(), 1);
            const vec3 p0 = mesh_point_at_step(m, sh.prim, sh.b1, sh.b2, 0);
            const vec3 p1 = mesh_point_at_step(m, sh.prim, sh.b1, sh.b2, K - 1);
            vec2 f0, f1;
            if (scene.camera.project(p0, 0.0f, f0) && scene.camera.project(p1, 1.0f, f1)) out.motion = f1 - f0;
        }

        if (mat.unlit) {
            L += beta * base_rgb;
            break;
        }
        if (mat.emissive()) L += beta * mat.emission * mat.emission_scale;

        const vec3 wo_world = -ray.dir;
        const Frame frame(sh.n);
        const vec3 wo = frame.to_local(wo_world);
        const Bsdf bsdf(base_rgb, mat.specular, mat.roughness);
        const uint32_t db = dim_base(depth);

        if (depth == 0 && mat.shadow_catcher) {
            // Direct light with and without occluders; the film turns the ratio into alpha.
            out.catcher = true;
            const int n_nee = selector.sample_all() ? static_cast<int>(lights.size()) : 1;
            for (int k = 0; k < n_nee; ++k) {
                float prob = 1.0f;
                const int li = selector.sample_all() ? k : selector.pick(rng.uniform(db), prob);
                if (li < 0) continue;
                const uint32_t dl = selector.sample_all() ? dim_light(depth, k) : db + 1;
                const LightSample ls = lights[li]->sample(sh.p, rng.uniform2(dl));
                const float cosn = glm::dot(ls.wi, sh.n);
                if (ls.pdf > 0.0f && cosn > 0.0f && glm::dot(ls.wi, sh.ng) > 0.0f) {
                    const float e = luminance(ls.radiance) * cosn / (ls.pdf * prob);
                    out.catcher_unoccluded += e;
                    out.catcher_occluded +=
                        e * transmittance(ctx, offset_ray_origin(sh.p, sh.ng), ls.wi, ls.dist, time, rays);
                }
            }
            break;
        }

        if (depth >= set.max_depth) break;

        // Next-event estimation: every light when there are few, else one picked uniformly.
        const int n_nee = lights.empty() ? 0 : (selector.sample_all() ? static_cast<int>(lights.size()) : 1);
        for (int k = 0; k < n_nee; ++k) {
            float prob = 1.0f;
            const int li = selector.sample_all() ? k : selector.pick(rng.uniform(db), prob);
            const Light& light = *lights[li];
            const bool do_nee = mode != Sampling::Bsdf || light.delta();
            if (!do_nee) continue;
            const uint32_t dl = selector.sample_all() ? dim_light(depth, k) : db + 1;
            const LightSample ls = light.sample(sh.p, rng.uniform2(dl));
            if (!(ls.pdf > 0.0f) || glm::dot(ls.wi, sh.ng) <= 0.0f) continue;
            const vec3 wi = frame.to_local(ls.wi);
            const vec3 f = bsdf.eval(wo, wi) * std::max(0.0f, wi.z);
            if (!(max_component(f * ls.radiance) > 0.0f)) continue;
            const float T = transmittance(ctx, offset_ray_origin(sh.p, sh.ng), ls.wi, ls.dist, time, rays);
            if (T <= 0.0f) continue;
            const float pl = ls.pdf * prob;
            float w = 1.0f;
            if (!ls.delta && mode == Sampling::Mis) w = power_heuristic(pl, bsdf.pdf(wo, wi));
            L += beta * f * ls.radiance * (T * w / pl);
        }

        // BSDF sampling for the next segment.
        const BsdfSample bs = bsdf.sample(wo, vec3(rng.uniform(db + 3), rng.uniform(db + 4), rng.uniform(db + 5)));
        if (!bs.ok) break;
        const vec3 wi_world = glm::normalize(frame.to_world(bs.wi));
        if (glm::dot(wi_world, sh.ng) <= 0.0f) break;  // below the geometric surface
        beta *= bs.weight;
        if (!(max_component(beta) > 0.0f) || !std::isfinite(max_component(beta))) break;
        prev_pdf = bs.pdf;
        prev_p = sh.p;

        if (set.russian_roulette && depth + 1 >= set.rr_start_depth) {
            const float q = std::clamp(1.0f - max_component(beta), 0.0f, 0.95f);
            if (rng.uniform(db + 6) < q) break;
            beta /= 1.0f - q;
        }

        ray.origin = offset_ray_origin(sh.p, sh.ng);
        ray.dir = wi_world;
        ray.tmin = 0.0f;
        ray.tmax = kInf;
        ray.time = time;
    }
    out.radiance = L;
    if (out.catcher) out.radiance = vec3(0.0f);
    return out;
}

}  // namespace md3r
