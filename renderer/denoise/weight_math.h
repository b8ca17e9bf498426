// renderer/denoise/weight_math.h — the small inline helpers the denoiser's weight computations share:
// a fast exp(-x) for NL-means / feature weights, an integer clamp and a square. Internal to renderer/denoise.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace md3r::denoise_detail {

inline int clampi(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }
inline float sq(float v) { return v * v; }

// Weights below exp(-kMaxWeightExponent) ~ 1e-4 are dropped.
constexpr float kMaxWeightExponent = 9.2f;

// exp(-x) for x in [0, 10] to ~1e-4 relative: 2^(-x log2 e) as an exponent-bit shift times a
// degree-4 polynomial of the fraction (the NL-means weights need no more; std::exp is ~5x slower).
// floor(t) is taken as the truncation minus one where that is above t (t <= 0): the same value as
// std::floor, by the operations regression.cpp's exp_neg4 performs in SSE2 lanes.
inline float exp_neg(float x) {
    const float t = -x * 1.44269504f;
    const int truncated = static_cast<int>(t);
    const int e = truncated - (static_cast<float>(truncated) > t ? 1 : 0);  // floor(t), in [-15, 0]
    const float fr = t - static_cast<float>(e);  // [0, 1)
    const float p = 1.0f + fr * (0.69314718f + fr * (0.24022651f + fr * (0.05550411f + fr * 0.00961813f)));
    return p * std::bit_cast<float>(static_cast<uint32_t>(e + 127) << 23);
}

}  // namespace md3r::denoise_detail
