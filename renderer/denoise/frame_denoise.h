// renderer/denoise/frame_denoise.h — the denoiser on a rendered frame (FrameImage): which channels
// it reads, the error naming a missing one, and how the result is stored.
//
// Reads R,G,B (or noisy.R/G/B when present: a frame denoised before is denoised again from its
// noisy beauty), half0.R/G/B, half1.R/G/B, half0.albedo.R/G/B, half1.albedo.R/G/B, half0.N.x/y/z,
// half1.N.x/y/z and Z. Afterwards R,G,B hold the denoised beauty and noisy.R/G/B the noisy one;
// every other channel (A, the features, the half-buffers) is kept as it was. The temporal pass
// also reads the motion channels forward.u/v and backward.u/v (docs/aovs.md: pixels per frame, +v up).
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

// The motion channels the temporal pass needs.
const std::vector<std::string>& motion_channels();

// Per pixel of img, the offset (dx, dy; pixels, +y down, 2 floats per pixel) to its surface point in
// the frame `step` frames later (step < 0: earlier), from forward.u/v (step > 0) or backward.u/v
// (step < 0) times |step| (the motion is taken as linear). Fails naming a missing channel.
Expected<std::vector<float>> reprojection_offsets(const FrameImage& img, int step, const std::string& source);

// Temporal denoise of img in place: `current` is prepare_denoise(denoise_input_of(img)), the
// neighbours carry their offsets (reprojection_offsets). Stores like denoise_frame; extra["denoiser"]
// names the neighbours' count.
Expected<void> denoise_frame_temporal(FrameImage& img, const PreparedDenoiseFrame& current,
                                      const std::vector<TemporalNeighbour>& neighbours, const DenoiseOptions& opt,
                                      const std::string& source);

}  // namespace md3r
