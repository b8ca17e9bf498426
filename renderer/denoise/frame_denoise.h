// renderer/denoise/frame_denoise.h — the denoiser on a rendered frame (FrameImage): which channels
// it reads, the error naming a missing one, and how the result is stored.
//
// Reads R,G,B (or noisy.R/G/B when present: a frame denoised before is denoised again from its
// noisy beauty), half0.R/G/B, half1.R/G/B, half0.albedo.R/G/B, half1.albedo.R/G/B, half0.N.x/y/z,
// half1.N.x/y/z and Z. Afterwards R,G,B hold the denoised beauty and noisy.R/G/B the noisy one;
// every other channel (A, the features, the half-buffers) is kept as it was.
#pragma once

#include <string>
#include <vector>

#include "loaders/base/expected.h"
#include "renderer/core/frame_image.h"
#include "renderer/denoise/denoise.h"

namespace md3r {

// The channels denoise_frame needs (besides R,G,B or noisy.R/G/B).
const std::vector<std::string>& denoise_channels();

// The denoiser's input from a frame; fails, located at `source`, naming the first missing channel.
Expected<DenoiseInput> denoise_input_of(const FrameImage& img, const std::string& source);

// Denoises img in place (see header comment); adds extra["denoiser"] and extra["denoise_seconds"].
Expected<void> denoise_frame(FrameImage& img, const DenoiseOptions& opt, const std::string& source);

}  // namespace md3r
