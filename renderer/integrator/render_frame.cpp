// renderer/integrator/render_frame.cpp — the tile loop: TBB tiles in a task_arena, FTZ/DAZ per
// tile task, deterministic per-sample RNG, film resolve, ray counts summed in tile order.
#include "renderer/integrator/render_frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "renderer/core/tiles.h"
#include "renderer/core/zsobol.h"
#include "renderer/film/film.h"
#include "renderer/film/matte_film.h"
#include "renderer/integrator/adaptive_passes.h"
#include "renderer/integrator/path_tracer.h"

namespace md3r {

namespace {

// Shadow rays need the pass-through loop only for Translucent materials (the accel's filters
// handle one-sided, cut-out and shadowless meshes).
bool materials_all_opaque(const RenderScene& scene) {
    for (const auto& m : scene.materials)
        if (m.kind == Material::Translucent) return false;
    return true;
}

bool any_shadow_catcher(const RenderScene& scene) {
    for (const auto& m : scene.materials)
        if (m.shadow_catcher) return true;
    return false;
}

// Every light's and material's group indexes RenderScene::light_groups (or is 0 without groups).
bool light_groups_valid(const RenderScene& scene) {
    const size_t n = std::max<size_t>(scene.light_groups.size(), 1);
    for (const auto& l : scene.lights)
        if (l->group >= n) return false;
    for (const auto& m : scene.materials)
        if (m.light_group >= n) return false;
    return true;
}

// Cryptomatte levels and light groups within what the film keeps.
Expected<void> check_aov_settings(const RenderScene& scene, const RenderSettings& settings) {
    if (scene.light_groups.size() > static_cast<size_t>(kMaxLightGroups))
        return fail(SourceLoc{}, "render_frame: more than " + std::to_string(kMaxLightGroups) + " light groups");
    if (!light_groups_valid(scene))
        return fail(SourceLoc{}, "render_frame: a light or material names a light group past RenderScene::light_groups");
    if (settings.cryptomatte_levels < 0 || settings.cryptomatte_levels > kMaxCryptoLevels)
        return fail(SourceLoc{}, "render_frame: cryptomatte_levels must be in 0.." + std::to_string(kMaxCryptoLevels));
    return {};
}

// The film's total filter weight of every pixel (what its channels are divided by).
std::vector<float> pixel_weights(const Film& film) {
    std::vector<float> w(static_cast<size_t>(film.width()) * film.height());
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) w[static_cast<size_t>(y) * film.width() + x] = film.pixel(x, y).weight;
    return w;
}

bool any_area_light(const RenderScene& scene) {
    for (const auto& l : scene.lights)
        if (!l->infinite()) return true;
    return false;
}

struct TileCounts {
    uint64_t rays = 0, rejected = 0, traced = 0;  // queries, NaN/Inf samples, camera samples
};

// What adaptive sampling tests for convergence: the radiance, or for a shadow-catcher sample (whose
// beauty is empty and whose shadow goes to alpha) the fraction of its direct light not occluded.
vec3 convergence_signal(const FilmSample& fs) {
    if (!fs.catcher) return fs.radiance;
    return vec3(fs.catcher_unoccluded > 0.0f ? fs.catcher_occluded / fs.catcher_unoccluded : 0.0f);
}

// A frame's per-pixel sampling: camera samples [range) of one pixel into the films.
struct PixelSampling {
    const TraceContext& ctx;
    const Camera& camera;
    const FilterSampler& filter;
    const RenderSettings& settings;
    Film& film;
    LightGroupFilm& groups;
    AdaptivePasses& adaptive;
    bool mattes_on;

    void run(int x, int y, SampleRange range, PixelMattes& pixel_mattes, TileCounts& c) const {
        // Independent sampler: time stratified over the pixel's samples with a per-pixel
        // Cranley–Patterson shift (the Sobol sampler's dimension 4 is stratified already).
        const uint64_t pixel_key = PathSampler::pixel_key(settings.seed, settings.frame, x, y);
        const float shift = SampleRng(pixel_key).uniform(4);
        const ZSobolPixel block = settings.sampler == SamplerKind::ZSobol
                                      ? zsobol_pixel(settings.seed, settings.frame, x, y, settings.spp)
                                      : ZSobolPixel{pixel_key, 0};
        const PixelSeeds seeds(block.tile_key);
        const float spp_f = static_cast<float>(settings.spp);
        for (int s = range.begin; s < range.end; ++s) {
            const PathSampler rng(settings.sampler, seeds, settings.seed, settings.frame, x, y, s, block.base);
            const FilterSampler::Offset fo = filter.sample(rng.uniform2(0));
            const vec2 off = fo.offset;
            const float w = fo.weight;
            float t = rng.uniform(4);
            if (settings.sampler == SamplerKind::Independent) {
                t = (static_cast<float>(s) + t) / spp_f + shift;
                t -= std::floor(t);
            }
            t = std::clamp(t, 0.0f, 0.99999994f);
            const vec2 film_pos(static_cast<float>(x) + 0.5f + off.x, static_cast<float>(y) + 0.5f + off.y);
            // The lens sample only moves the origin of a camera with an aperture.
            const vec2 lens_u = camera.aperture_radius > 0.0f ? rng.uniform2(2) : vec2(0.5f);
            const CameraRay cr = camera.generate_ray(film_pos, lens_u, t, false);
            FilmSample fs = trace_camera_sample(ctx, cr, rng, c.rays);
            if (!std::isfinite(fs.radiance.r + fs.radiance.g + fs.radiance.b)) {
                ++c.rejected;  // counted and reported (stats, sidecar, log), never silently zeroed
                fs.radiance = vec3(0.0f);
                fs.groups.fill(vec3(0.0f));
            }
            film.add(x, y, fs, off, w, s);
            if (groups.enabled() && !fs.catcher) groups.add(x, y, fs.groups, w);
            if (mattes_on) pixel_mattes.add(fs.crypto, fs.hit, w);
            ++c.traced;
            adaptive.add(x, y, s, convergence_signal(fs) * w, w, fs.ids[0]);
        }
    }
};

// render_frame's preconditions: an accel, a resolution, spp, bounces, filter, threads and AOVs in range.
Expected<void> check_settings(const RenderScene& scene, const RenderSettings& settings) {
    if (!scene.accel) return fail(Error::internal("render_frame: no accel"));
    if (settings.width <= 0 || settings.height <= 0 || settings.width > 65536 || settings.height > 65536)
        return fail(SourceLoc{}, "render_frame: invalid resolution " + std::to_string(settings.width) + "x" +
                                     std::to_string(settings.height));
    if (settings.spp <= 0) return fail(SourceLoc{}, "render_frame: spp must be > 0");
    if (settings.max_depth < 0) return fail(SourceLoc{}, "render_frame: max_depth must be >= 0");
    if (!(settings.filter_radius > 0.0f) || settings.filter_radius > 8.0f)
        return fail(SourceLoc{}, "render_frame: filter_radius must be in (0, 8]");
    if (settings.threads < 0) return fail(SourceLoc{}, "render_frame: threads must be >= 0");
    return check_aov_settings(scene, settings);
}

// What every path of the frame needs to know about the scene and the settings.
TraceContext trace_context_of(const RenderScene& local, const RenderSettings& settings) {
    TraceContext ctx;
    ctx.scene = &local;
    ctx.settings = &settings;
    ctx.all_opaque = materials_all_opaque(local);
    ctx.any_area_light = any_area_light(local);
    for (const auto& l : local.lights) ctx.lobe_limited_lights |= !l->visibility.diffuse || !l->visibility.specular;
    // A shadow catcher's frame is a premultiplied layer for a plate: the background is empty.
    ctx.transparent_background = settings.transparent_film || any_shadow_catcher(local);
    ctx.light_groups = !local.light_groups.empty();
    ctx.camera_still = local.camera.still_between_frames();
    ctx.diff_scale = std::max(0.125f, 1.0f / std::sqrt(static_cast<float>(settings.spp)));
    return ctx;
}

// Pixels that adaptive sampling stopped before the last pass store their Cryptomatte accumulation
// (kept between passes in `saved`, one per pixel) once every pass has run.
void store_stopped_mattes(const AdaptivePasses& adaptive, const std::vector<PixelMattes::Saved>& saved,
                          MatteFilm& mattes) {
    for (int y = 0; y < adaptive.height(); ++y)
        for (int x = 0; x < adaptive.width(); ++x) {
            if (adaptive.active(x, y)) continue;
            PixelMattes pixel_mattes;
            pixel_mattes.restore(saved[static_cast<size_t>(y) * adaptive.width() + x]);
            mattes.store(x, y, pixel_mattes);
        }
}

struct FrameFilms {
    const Film& film;
    const MatteFilm& mattes;
    const LightGroupFilm& groups;
};

// The frame's channels from its films, with its camera matrices and counts (also into *stats).
FrameImage resolve_frame(const FrameFilms& f, const RenderScene& local, const RenderSettings& settings,
                         const std::vector<TileCounts>& tile_counts, double seconds, RenderStats* stats) {
    uint64_t rays = 0, rejected = 0, traced = 0;
    for (const TileCounts& t : tile_counts) {
        rays += t.rays;
        rejected += t.rejected;
        traced += t.traced;
    }

    FrameImage img = f.film.resolve(settings.adaptive);
    f.mattes.append_channels(img, local.crypto_layers);
    if (f.groups.enabled()) f.groups.append_channels(img, local.light_groups, pixel_weights(f.film));
    f.film.append_half_channels(img);
    img.world_to_camera = local.camera.world_to_camera(0.5f);
    img.world_to_ndc = local.camera.world_to_ndc(0.5f);
    img.frame = settings.frame;
    img.spp = settings.spp;
    img.render_seconds = seconds;
    RenderStats st;
    st.rays = rays;
    st.camera_samples = traced;
    st.rejected_samples = rejected;
    st.seconds = seconds;
    img.extra["rays"] = std::to_string(rays);
    img.extra["mrays_per_s"] = std::to_string(st.mrays_per_second());
    img.extra["rejected_samples"] = std::to_string(rejected);
    img.extra["spp_mean"] = std::to_string(static_cast<double>(traced) / (static_cast<double>(settings.width) * settings.height));
    if (stats) *stats = st;
    return img;
}

}  // namespace

Expected<FrameImage> render_frame(const RenderScene& scene, const RenderSettings& settings, RenderProgress* progress,
                                  RenderStats* stats) {
    if (auto ok = check_settings(scene, settings); !ok) return fail(ok.error());

    const auto t_start = std::chrono::steady_clock::now();

    // The camera renders at the settings' resolution. A scene whose camera is prepared at it (the
    // shot's prepare_frame) renders as it is; any other is copied once with its camera re-prepared.
    std::optional<RenderScene> resized;
    if (!scene.camera.prepared_for(settings.width, settings.height)) {
        resized = scene;
        resized->camera.width = settings.width;
        resized->camera.height = settings.height;
        resized->camera.prepare();
    }
    const RenderScene& local = resized ? *resized : scene;

    const TraceContext ctx = trace_context_of(local, settings);

    const FilterSampler filter(PixelFilter{settings.filter, settings.filter_radius});  // importance-sampled offsets
    Film film(settings.width, settings.height, settings.half_buffers);
    MatteFilm mattes(settings.width, settings.height, settings.cryptomatte_levels);
    LightGroupFilm groups(settings.width, settings.height, static_cast<int>(local.light_groups.size()));
    AdaptivePasses adaptive(settings, settings.width, settings.height);
    // A pixel rendered over several passes keeps its Cryptomatte accumulation between them.
    std::vector<PixelMattes::Saved> saved_mattes;
    if (adaptive.on() && mattes.enabled()) saved_mattes.resize(static_cast<size_t>(settings.width) * settings.height);
    const PixelSampling sampling{ctx, local.camera, filter, settings, film, groups, adaptive, mattes.enabled()};
    const std::vector<Tile> tiles = make_tiles(settings.width, settings.height, settings.tile_size);
    std::vector<TileCounts> tile_counts(tiles.size());
    const uint64_t total = static_cast<uint64_t>(settings.width) * settings.height * settings.spp;
    std::atomic<bool> cancelled{false};

    auto render_tile = [&](const Tile& tile, size_t pass) {
        if ((progress && progress->cancel.load()) || cancelled.load()) {
            cancelled = true;
            return;
        }
        ScopedFtzDaz ftz;
        const SampleRange range = adaptive.passes()[pass];
        const bool last = adaptive.last_pass(pass);
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                if (!adaptive.active(x, y)) continue;
                const size_t i = static_cast<size_t>(y) * settings.width + x;
                PixelMattes pixel_mattes;
                if (!saved_mattes.empty() && pass > 0) pixel_mattes.restore(saved_mattes[i]);
                sampling.run(x, y, range, pixel_mattes, tile_counts[tile.index]);
                if (!mattes.enabled()) continue;
                if (saved_mattes.empty() || last) mattes.store(x, y, pixel_mattes);
                else saved_mattes[i] = pixel_mattes.save();
            }
        if (progress) {
            const uint64_t n = static_cast<uint64_t>(tile.x1 - tile.x0) * (tile.y1 - tile.y0) * (range.end - range.begin);
            const uint64_t done = progress->samples_done.fetch_add(n) + n;
            if (progress->callback) {
                std::lock_guard<std::mutex> lock(progress->mutex);
                progress->callback(done, total);
            }
        }
    };

    const int threads = settings.threads > 0 ? settings.threads : tbb::task_arena::automatic;
    tbb::task_arena arena(threads);
    for (size_t pass = 0; pass < adaptive.passes().size() && !cancelled.load(); ++pass) {
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<size_t>(0, tiles.size(), 1), [&](const tbb::blocked_range<size_t>& r) {
                for (size_t i = r.begin(); i != r.end(); ++i) render_tile(tiles[i], pass);
            });
        });
        adaptive.end_pass(pass);
    }
    if (cancelled.load()) return fail(SourceLoc{}, "render cancelled");
    if (!saved_mattes.empty()) store_stopped_mattes(adaptive, saved_mattes, mattes);

    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    return resolve_frame(FrameFilms{film, mattes, groups}, local, settings, tile_counts, seconds, stats);
}

}  // namespace md3r
