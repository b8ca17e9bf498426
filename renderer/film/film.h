// renderer/film/film.h — per-pixel accumulation of beauty and first-hit AOVs → FrameImage.
//
// Each pixel is written by exactly one tile task, in fixed sample order, so the merge is just the
// disjoint union of tiles (deterministic). Beauty RGBA, albedo and normal are filter-weighted
// means; depth, ids and motion are taken from the pixel's sample nearest the pixel centre
// (first in sample order on ties), because averaging them is meaningless.
//
// Output channels: R,G,B,A (half; RGB premultiplied by coverage as usual for EXR), albedo.R/G/B
// (half), N.x/N.y/N.z (half, world space, renormalised mean), Z (float, camera-space distance
// along the view axis; kBackgroundDepth where no sample hit), id.object/id.part/id.surface
// (float, id + 1, 0 = background), forward.u/v and backward.u/v (float, pixels to the next /
// previous frame, +v up, Nuke's motion layer); with adaptive sampling also spp (float, camera
// samples the pixel received). docs/aovs.md is the reference for these conventions.
// With half-buffers on (the denoiser's input, renderer/denoise) append_half_channels adds
// half0.R/G/B, half1.R/G/B (float), half0.albedo.R/G/B, half1.albedo.R/G/B, half0.N.x/y/z,
// half1.N.x/y/z (half): the same weighted means over the camera samples of even (half0) and odd
// (half1) sample index only; the halves' albedo is FilmSample::denoise_albedo.
#pragma once

#include <vector>

#include "loaders/base/math.h"
#include "renderer/core/big_buffer.h"
#include "renderer/core/frame_image.h"
#include "renderer/film/light_group_film.h"

namespace md3r {

// Z of pixels where no camera sample hit a surface: "very far", as Blender's Z pass writes it (a
// finite value, so Z-based tools never meet an infinity).
inline constexpr float kBackgroundDepth = 1.0e10f;

// What one camera sample produced.
struct FilmSample {
    vec3 radiance{0.0f};
    float alpha = 0.0f;      // coverage of a non-background primary hit (0..1)
    bool hit = false;        // primary hit (AOVs valid)
    vec3 albedo{0.0f};           // the first hit's base colour (the albedo AOV)
    // What the first hit reflects toward the camera of white light from everywhere: the BSDF's
    // directional albedo, diffuse and specular lobes (= albedo for a Lambertian). The half-buffers'
    // albedo, which the denoiser divides the colour by (docs/denoiser.md, step 2).
    vec3 denoise_albedo{0.0f};
    vec3 normal{0.0f};
    float depth = 0.0f;
    float ids[3] = {0.0f, 0.0f, 0.0f};  // already id + 1
    float crypto[3] = {0.0f, 0.0f, 0.0f};  // Cryptomatte ids of the hit: object, material, asset
    GroupRadiance groups{};  // radiance per light group (only with light groups; sums to radiance)
    vec2 forward{0.0f}, backward{0.0f};  // film motion to the next / previous frame, pixels, +y up (docs/aovs.md)
    // Shadow catcher at the primary hit: direct light with and without occluders (luminance).
    bool catcher = false;
    float catcher_occluded = 0.0f, catcher_unoccluded = 0.0f;
};

struct PixelAccum {
    vec3 rgb{0.0f};
    float alpha = 0.0f;
    float weight = 0.0f;
    vec3 albedo{0.0f};
    vec3 normal{0.0f};
    float best_d2 = 1e30f;
    float depth = 0.0f;
    float ids[3] = {0.0f, 0.0f, 0.0f};
    vec2 forward{0.0f}, backward{0.0f};
    float catcher_weight = 0.0f, catcher_occ = 0.0f, catcher_unocc = 0.0f;
    uint32_t samples = 0;  // camera samples added (adaptive sampling: where samples went)
};

// The two half-buffers of one pixel: weighted sums over the samples of even / odd index.
struct HalfAccum {
    vec3 rgb{0.0f};
    float weight = 0.0f;
    vec3 albedo{0.0f};
    vec3 normal{0.0f};
};

class Film {
public:
    // halves: also accumulate the even/odd half-buffers (40 more bytes per pixel per half).
    Film(int width, int height, bool halves = false);
    int width() const { return w_; }
    int height() const { return h_; }
    // offset: sample position minus pixel centre (pixels); weight: filter weight (> 0). The radiance
    // must be finite: render_frame rejects and counts non-finite samples before they get here.
    // sample_index: the camera sample's index in its pixel (its parity picks the half-buffer).
    void add(int x, int y, const FilmSample& s, vec2 offset, float weight, int sample_index = 0);
    const PixelAccum& pixel(int x, int y) const { return px_[static_cast<size_t>(y) * w_ + x]; }
    // Resolve to channels (see header comment); with_spp adds the float channel "spp" (samples per
    // pixel, for adaptive sampling).
    FrameImage resolve(bool with_spp = false) const;
    // Appends the half-buffer channels (see header comment); nothing when halves are off.
    void append_half_channels(FrameImage& img) const;

private:
    int w_, h_;
    BigVector<PixelAccum> px_;
    BigVector<HalfAccum> halves_;  // 2 per pixel (even, odd) when on, else empty
};

}  // namespace md3r
