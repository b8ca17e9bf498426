// renderer/denoise/kernels.h — the denoiser's building blocks on interleaved float planes: the
// row-parallel loop, half-buffer variance, the NL-means filter (feature prefilter) and the per-pixel
// weighted first-order regression. Internal to renderer/denoise.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace md3r::denoise_detail {

// An interleaved image: c floats per pixel, row-major, row 0 = top.
struct Plane {
    int w = 0, h = 0, c = 0;
    std::vector<float> v;
    Plane() = default;
    Plane(int w_, int h_, int c_) : w(w_), h(h_), c(c_), v(static_cast<size_t>(w_) * h_ * c_, 0.0f) {}
    float* at(int x, int y) { return v.data() + (static_cast<size_t>(y) * w + x) * c; }
    const float* at(int x, int y) const { return v.data() + (static_cast<size_t>(y) * w + x) * c; }
};

// Runs fn(y) for every row in [0, h) on `threads` TBB workers (0 = all); each row's work must only
// write that row, so the result does not depend on the thread count.
void parallel_rows(int h, int threads, const std::function<void(int)>& fn);

// (a + b) / 2 per value.
Plane mean_of(const Plane& a, const Plane& b);

// Variance of the mean of ONE half per pixel and channel, from the two independent halves:
// E[(a - b)^2] = 2 sigma_half^2, estimated as the mean of the pixel's own (a - b)^2 and its 3x3
// neighbourhood's average (clamped at the borders), so an edge pixel's estimate is not diluted by
// the other side's different noise. scale multiplies the result (0.5 gives the variance of the mean
// of both halves). Zero exactly when the halves agree over the whole 3x3 neighbourhood.
Plane half_variance(const Plane& a, const Plane& b, int threads, float scale = 1.0f);

// NL-means weights (Rousselle et al. 2012), used by nlmeans and regress: the weight of neighbour q for
// centre p on `guide` with per-pixel variance `var` is exp(-max(0, d)), d the mean over the
// (2f+1)^2 patch (clamped at the borders) and the channels of
// ((u_p - u_q)^2 - (var_p + min(var_p, var_q))) / (1e-10 + k^2 (var_p + var_q)); weights below 1e-4
// are dropped.

// NL-means filter of `data` with weights from (guide, var) over a (2r+1)^2 window.
Plane nlmeans(const Plane& data, const Plane& guide, const Plane& var, int r, int f, float k, int threads);

struct RegressionParams {
    int r = 4, f = 1;
    float k = 0.45f;
    bool first_order = true;  // false: weighted mean (zeroth order)
    unsigned regressors = 0xfu;  // bit j set: feature channel j enters the fit (at most 9 channels)
    // Feature kernel multiplied into the NL-means weight (features laid out normal xyz, depth,
    // albedo rgb, ...): exp(-|dn|^2 / 2 sn^2 - rel_dz^2 / 2 sz^2 - |da|^2 / 2 sa^2), rel_dz = |dz| / max(z).
    float sigma_normal = 0.25f, sigma_depth = 0.05f, sigma_albedo = 0.1f;
    bool feature_weights = true;
    int temporal_r = 1;  // window around the reprojected position in each neighbour frame: (2t+1)^2
    const std::vector<uint8_t>* wanted = nullptr;  // per pixel, nonzero: fit it (others come out 0); null: all
};

// A neighbour frame's candidates for regress (temporal filtering): its data and guide planes,
// variance and features (same size and layout as the current frame's) and, per pixel of the
// current frame, the integer offset (dx, dy; y down) to the reprojected position in it.
struct NeighbourPlanes {
    const Plane* y = nullptr;
    const Plane* guide = nullptr;
    const Plane* var = nullptr;
    const Plane* F = nullptr;
    const std::vector<int>* offset = nullptr;  // 2 per pixel
};

// Per pixel: weights from (guide, var) over the window times the feature kernel; fits y ~ beta0 + beta . (F_q - F_p) by
// weighted least squares (features scaled to the window's range, small ridge) and returns beta0.
// Falls back to the weighted mean when the normal equations are not positive definite.
// With neighbours, each pixel's window also takes the (2 temporal_r + 1)^2 candidates of every
// neighbour frame around its reprojected position (after the pixel's own frame's, in the order
// given): NL-means weight between the current guide's patch and the neighbour guide's patch, times
// the feature kernel against the neighbour's features (which rejects occluded / disoccluded ones).
Plane regress(const Plane& y, const Plane& guide, const Plane& var, const Plane& features,
              const RegressionParams& p, int threads, const std::vector<NeighbourPlanes>& neighbours = {});

}  // namespace md3r::denoise_detail
