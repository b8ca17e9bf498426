// loaders/base/render_options.h — RenderOptions: the user's render settings, and the one home of
// every render default.
//
// The scene file's [render] table (SceneRender in loaders/scene extends it), the command-line
// overrides and `md3render preview` (both edit a SceneDesc) and the path tracer (RenderSettings in
// renderer/integrator extends it) all start from these initialisers, so each default is written
// once; docs/scene-format.md's defaults are tested against them (tests/unit/scene_defaults_test.cpp).
#pragma once

#include <cstdint>

namespace md3r {

// Pixel reconstruction filter (renderer/film/filter.h).
enum class FilterKind { Box, Gaussian, BlackmanHarris };
// Random numbers of a camera sample (renderer/core/path_sampler.h): Sobol per pixel, Sobol shared by
// a tile's pixels in a scrambled Z order (blue-noise error, renderer/core/zsobol.h), or independent
// (tests).
enum class SamplerKind : uint8_t { Sobol, ZSobol, Independent };

struct RenderOptions {
    int width = 960, height = 540;
    int spp = 64;                  // camera samples per pixel (the cap with adaptive sampling)
    int max_depth = 8;             // path vertices that receive next-event estimation / bounce
    // Next-event samples per light at the first surface a camera ray hits (1..8); deeper vertices
    // take one. Combined with the BSDF sample by the multi-sample power heuristic.
    int light_samples = 4;
    uint64_t seed = 0;
    int threads = 0;               // 0 = all hardware threads
    FilterKind filter = FilterKind::Gaussian;
    float filter_radius = 1.5f;    // pixels
    SamplerKind sampler = SamplerKind::Sobol;
    bool transparent_film = false;  // the background camera rays see adds no radiance (RGB premultiplied)
    // Adaptive sampling (docs/sampling.md): a pixel stops at the first checkpoint (min_spp, then
    // doubling) where it and its neighbours have converged to noise_threshold; spp is the cap.
    bool adaptive = true;
    float noise_threshold = 0.01f;
    int min_spp = 0;               // 0 = automatic: max(16, spp / 16), at most spp
};

// `md3render preview`'s own framing (docs/cli.md); every other preview setting is RenderOptions'.
inline constexpr int kPreviewWidth = 640, kPreviewHeight = 480;
inline constexpr float kPreviewFovDeg = 35.0f;

// The game folder assets come from when neither the scene nor the command line names one.
inline constexpr const char* kDefaultBaseDir = "/usr/share/games/openarena/baseoa";

}  // namespace md3r
