// renderer/denoise/denoise.h — the feature-guided Monte Carlo denoiser on plain float buffers: the
// inputs (two half-buffers of beauty and features), the options and the one entry point.
//
// Method (docs/denoiser.md, docs/decisions/denoiser.md): at each of up to three scales (the frame,
// then its 2x2 and 4x4 block means; the coarser result supplies the finer one's low frequencies),
// colour is demodulated by the albedo
// (prefiltered near background, the raw mean inside surfaces); each half of the beauty is filtered
// by a per-pixel weighted first-order regression of
// colour on the features (normal and depth; optionally albedo, screen position) over a square
// window, with NL-means weights computed on the *other* half (cross filtering, so weights and data
// have independent noise) times a feature kernel; the two filtered halves are averaged,
// remodulated and blended with the noisy beauty by errors cross-validated between the halves.
// Features are first NL-means prefiltered with variances from their own two halves. Every output pixel is computed
// independently from the inputs (tbb::parallel_for over row blocks, no reductions across pixels),
// so the result is bit-identical for any thread count.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "loaders/base/expected.h"

namespace md3r {

// Buffers are row-major, row 0 = top; RGB buffers interleave 3 floats per pixel, depth is 1 float.
// Half 0 holds the camera samples of even index, half 1 the odd ones; each is its own weighted mean.
struct DenoiseInput {
    int width = 0, height = 0;
    std::vector<float> beauty;     // the full noisy estimate (3/pixel); empty = mean of the halves
    std::vector<float> color[2];   // beauty halves (3/pixel)
    std::vector<float> albedo[2];  // first-hit albedo halves (3/pixel; 0 = background)
    std::vector<float> normal[2];  // first-hit normal halves (3/pixel, unnormalised means are fine)
    std::vector<float> depth;      // camera-space depth (1/pixel, 0 = background)
};

struct DenoiseOptions {
    int radius = 4;            // regression window: (2r+1)^2 pixels (measured: 3-4 best on bench-still)
    int patch = 2;             // NL-means patch: (2f+1)^2 pixels (1 before the ninth round)
    float k = 0.8f;            // NL-means bandwidth on colour (relative to the noise; 0.45 with one scale, 0.6 with a 3x3 patch)
    int feature_radius = 3;    // feature prefilter window
    float feature_k = 0.6f;    // feature prefilter bandwidth
    float albedo_eps = 0.01f;  // demodulation: colour / (albedo + eps), near background
    bool demodulate = true;
    // Where no pixel of the 3x3 shows background, eps is interior_albedo_eps; where the depth is also
    // continuous the divisor is the raw mean albedo of the halves (the colour's own samples, so their
    // texture noise divides out) instead of the prefiltered one. Measured on bench-still 640x360
    // (docs/decisions/denoiser.md "Fourth round"): character interior 13 % less error at 16 spp.
    bool demod_raw_albedo = true;
    float interior_albedo_eps = 0.001f;
    // Where a surface pixel's 3x3 shows background, the fit of the colour itself (not demodulated)
    // is taken instead (measured: bench-still's horizon and sky-side edges 20 % less error).
    bool raw_fit_at_background = true;
    bool regression = true;    // false: NL-means weighted mean instead of the first-order fit
    bool feature_weights = true;  // multiply a normal/depth/albedo kernel into the NL-means weights
    float sigma_normal = 0.25f, sigma_depth = 0.05f, sigma_albedo = 0.1f;  // its widths (depth: relative)
    bool albedo_feature = false;  // also regress on albedo (off: demodulation already divides it out)
    bool position_feature = false;  // also regress on the screen position (x, y) (measured: off)
    bool second_pass = false;  // filter both halves again with weights from the first pass's mean (measured: off)
    float second_k = 1.0f;     // its NL-means bandwidth
    bool blend = true;         // blend with the noisy beauty by the errors estimated from the halves
    int blend_radius = 3;      // box of that estimate: (2s+1)^2
    // Scales: 2 also denoises the frame at half resolution and takes the result's low frequencies
    // from there (renderer/denoise/multiscale.h); 3 recurses once more (quarter resolution). Measured
    // (docs/decisions/denoiser.md "Eighth round"): 3 lowers the adaptive recipe's error 14 % on
    // bench-still, 3 % on the turntable; never raised it. The temporal pass runs every scale.
    int scales = 3;
    int threads = 0;           // 0 = all
    // Temporal filtering (denoise_temporal): candidates per neighbour frame, (2t+1)^2 around the
    // motion-reprojected position. Measured on bench-still (docs/decisions/denoiser.md): 1 meets the
    // flicker target within the cost target; 2 flickers 4 % less (13 % before the scales) for 1.4x
    // the cost of 1.
    int temporal_radius = 1;
    int temporal_frames = 1;
};

struct DenoiseOutput {
    int width = 0, height = 0;
    std::vector<float> color;  // denoised RGB (3/pixel), finite, >= 0
};

// Fails (located at `source`, e.g. the EXR's name) on a size mismatch or a non-finite input value,
// naming the buffer and the pixel. Pixels whose colour has zero variance (equal halves in the
// whole 3x3 neighbourhood) are returned unchanged.
Expected<DenoiseOutput> denoise(const DenoiseInput& in, const DenoiseOptions& opt = {},
                                const std::string& source = "denoise");

// ---- Temporal filtering (docs/denoiser.md "Animation") ----

namespace denoise_detail {
struct PreparedInputs;
}

// A frame's filter inputs (prefiltered features, demodulated halves, their variance, the halves and
// beauty for the blend), computed once and shared by every output that uses the frame: its own and
// its neighbours' in a temporal pass. About 30 floats per pixel, and 31 % more for the coarse scales.
struct PreparedDenoiseFrame {
    int width = 0, height = 0;
    std::shared_ptr<const denoise_detail::PreparedInputs> inputs;
    std::shared_ptr<const PreparedDenoiseFrame> coarse;  // the next scale (2x2 block means); null at the last
};

// Checks `in` (as denoise does) and prepares it at each of opt.scales scales; the options' feature
// prefilter and demodulation apply.
Expected<PreparedDenoiseFrame> prepare_denoise(DenoiseInput in, const DenoiseOptions& opt = {},
                                        const std::string& source = "denoise");

// A neighbour frame for the temporal filter: its prepared inputs and, for every pixel of the
// CURRENT frame, the offset (dx, dy) in pixels (+x right, +y DOWN, 2 floats per pixel) from the
// pixel to where its surface point lies in the neighbour (rounded to the nearest pixel).
struct TemporalNeighbour {
    const PreparedDenoiseFrame* frame = nullptr;
    std::vector<float> offset;
};

// Denoises `current` with candidates from the neighbours too (the regression window takes
// (2 temporal_radius + 1)^2 pixels of each around the reprojected position; their weights come from
// the patch distance to the current frame's guide half and the feature kernel against their
// features, so occluded or disoccluded candidates get ~0 weight), at every scale the frames were
// prepared with (a coarse scale's offsets are the 2x2 means of the finer one's, halved). With no
// neighbours the result is bit-identical to denoise(). Fails on a neighbour of another size or with
// fewer scales, or a non-finite offset.
Expected<DenoiseOutput> denoise_temporal(const PreparedDenoiseFrame& current, const std::vector<TemporalNeighbour>& neighbours,
                                const DenoiseOptions& opt = {}, const std::string& source = "denoise");

}  // namespace md3r
