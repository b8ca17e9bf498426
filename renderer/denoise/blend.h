// renderer/denoise/blend.h — the denoiser's error estimates cross-validated between the two halves
// (each half filtered, compared with the other, independent half): the per-pixel blend of the
// filtered result with the noisy one, and the per-pixel choice between two filtered candidates.
// Internal to renderer/denoise.
#pragma once

#include <vector>

#include "renderer/denoise/kernels.h"

namespace md3r::denoise_detail {

// Per pixel t: output = t * (F0 + F1) / 2 + (1 - t) * noisy, by inverse-error weighting of the
// filtered and the noisy estimate's errors over a (2s+1)^2 box (denoise.cpp's pipeline comment).
// color: the raw halves (3/pixel); F0, F1: each half filtered and remodulated. spp (1/pixel, may be
// empty): the noisy error is then the mean per-sample variance over a (2sr+1)^2 box over the pixel's
// own sample count.
std::vector<float> blend_weights(const std::vector<float> (&color)[2], const std::vector<float>& spp, int w, int h,
                                 const Plane& F0, const Plane& F1, int s, int sr, int threads);

// Per pixel, keeps in (A0, A1) whichever candidate pair, (A0, A1) or (B0, B1), has the lower
// cross-validated error sum((A0 - C1)^2 + (A1 - C0)^2) over the (2s+1)^2 box (the term of the noisy
// halves' own variance is the same for both, so it drops out). Returns the share of pixels that took B.
double choose_candidate(const std::vector<float> (&color)[2], int w, int h, Plane& A0, Plane& A1, const Plane& B0,
                        const Plane& B1, int s, int threads);

}  // namespace md3r::denoise_detail
