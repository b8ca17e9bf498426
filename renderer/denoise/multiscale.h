// renderer/denoise/multiscale.h — the denoiser's coarse scales (DenoiseOptions::scales): a frame's
// inputs at half the resolution, and the combination that takes the fine result's low frequencies
// from the coarse result. Internal to renderer/denoise.
#pragma once

#include <vector>

#include "renderer/denoise/denoise.h"

namespace md3r::denoise_detail {

// The 2x2 block means of an interleaved w x h buffer of c floats per pixel (blocks cut at odd
// borders): a ((w + 1) / 2) x ((h + 1) / 2) buffer.
std::vector<float> block_means(const std::vector<float>& v, int w, int h, int c);

// The inputs averaged over 2x2 pixel blocks (blocks cut at odd borders): beauty, halves of colour,
// albedo and normal as box means (each half stays the mean of its own samples); depth the block's
// nearest surface, as the film's depth is the nearest sample's.
DenoiseInput coarse_input(const DenoiseInput& in);

// fine (w x h RGB) += the bilinear upsampling of (coarse - the 2x2 box means of fine): the coarse
// result's low frequencies replace fine's, fine's detail above them is kept. Clamped at 0.
void replace_low_frequencies(std::vector<float>& fine, int w, int h, const std::vector<float>& coarse);

}  // namespace md3r::denoise_detail
