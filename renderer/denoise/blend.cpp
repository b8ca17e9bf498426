// renderer/denoise/blend.cpp — the error estimates cross-validated between the two halves: the blend
// of the filtered result with the noisy one, and the choice between two filtered candidates.
#include "renderer/denoise/blend.h"

#include <algorithm>

namespace md3r::denoise_detail {

namespace {

float sq(float v) { return v * v; }

// Per pixel the sum of v over the (2s+1)^2 box around it (clamped at the borders) and, in n, its
// pixel count.
std::vector<double> box_sum(const std::vector<float>& v, int w, int h, int s, int threads, std::vector<int>& n) {
    std::vector<double> m(v.size());
    n.assign(v.size(), 0);
    parallel_rows(h, threads, [&](int y) {
        for (int x = 0; x < w; ++x) {
            double a = 0.0;
            int k = 0;
            for (int qy = std::max(0, y - s); qy <= std::min(h - 1, y + s); ++qy)
                for (int qx = std::max(0, x - s); qx <= std::min(w - 1, x + s); ++qx, ++k)
                    a += v[static_cast<size_t>(qy) * w + qx];
            m[static_cast<size_t>(y) * w + x] = a;
            n[static_cast<size_t>(y) * w + x] = k;
        }
    });
    return m;
}

// Per pixel, the weight of the filtered result against the noisy one, from the two halves: each half
// filtered (F_k) is compared with the other, independent half (C_1-k), whose noise adds its own
// variance: E[(F_0 - C_1)^2] ~ MSE(F_0) + var(C_1). So over a (2s+1)^2 box, MSE(filtered) ~
// mean((F_0 - C_1)^2 + (F_1 - C_0)^2) / 2 - mean((C_0 - C_1)^2) / 2, and MSE(noisy mean) ~
// mean((C_0 - C_1)^2) / 4. The blend weights each by the other's error (inverse-error weighting),
// so where the filter blurs detail that is not noise (emission, features the AOVs lack) the noisy
// value comes back. With a sample count per pixel (spp non-empty, adaptive frames) the noisy error
// is the box's mean per-sample variance n_q (C_0 - C_1)^2 / 4 over the pixel's own n_p, over a box of
// radius sr. Returns t per pixel: output = t * filtered + (1 - t) * noisy.
}  // namespace

std::vector<float> blend_weights(const std::vector<float> (&color)[2], const std::vector<float>& spp, int w, int h,
                                 const Plane& F0, const Plane& F1, int s, int sr, int threads) {
    std::vector<float> ed(static_cast<size_t>(w) * h), er(ed.size()), t(ed.size());
    for (size_t i = 0; i < ed.size(); ++i) {
        float a = 0.0f, b = 0.0f;
        for (int c = 0; c < 3; ++c) {
            const size_t j = i * 3 + c;
            const float c0 = color[0][j], c1 = color[1][j];
            a += 0.5f * (sq(F0.v[j] - c1) + sq(F1.v[j] - c0));
            b += sq(c0 - c1);
        }
        ed[i] = a;
        er[i] = b;
    }
    std::vector<int> n, nr;
    const std::vector<double> a = box_sum(ed, w, h, s, threads, n), b = box_sum(er, w, h, s, threads, n);
    std::vector<double> br;  // with spp: the sum of n_q (C_0 - C_1)^2 over the raw error's box
    if (!spp.empty()) {
        for (size_t i = 0; i < er.size(); ++i) er[i] *= std::max(spp[i], 1.0f);
        br = box_sum(er, w, h, sr, threads, nr);
    }
    for (size_t i = 0; i < t.size(); ++i) {
        const double mse_f = std::max(0.0, (a[i] - 0.5 * b[i]) / n[i]);
        const double mse_r = spp.empty() ? 0.25 * b[i] / n[i] : 0.25 * br[i] / nr[i] / std::max(spp[i], 1.0f);
        t[i] = mse_f + mse_r > 0.0 ? static_cast<float>(mse_r / (mse_f + mse_r)) : 1.0f;
    }
    return t;
}


namespace {

// Per pixel the cross-validated squared error of a candidate pair against the other halves.
std::vector<float> candidate_error(const std::vector<float> (&color)[2], const Plane& F0, const Plane& F1) {
    std::vector<float> e(color[0].size() / 3);
    for (size_t i = 0; i < e.size(); ++i) {
        float a = 0.0f;
        for (int c = 0; c < 3; ++c) {
            const size_t j = i * 3 + c;
            a += sq(F0.v[j] - color[1][j]) + sq(F1.v[j] - color[0][j]);
        }
        e[i] = a;
    }
    return e;
}

}  // namespace

double choose_candidate(const std::vector<float> (&color)[2], int w, int h, Plane& A0, Plane& A1, const Plane& B0,
                        const Plane& B1, int s, int threads) {
    std::vector<int> n;
    const std::vector<double> ea = box_sum(candidate_error(color, A0, A1), w, h, s, threads, n);
    const std::vector<double> eb = box_sum(candidate_error(color, B0, B1), w, h, s, threads, n);
    size_t took = 0;
    for (size_t i = 0; i < ea.size(); ++i) {
        if (!(eb[i] < ea[i])) continue;
        ++took;
        for (int c = 0; c < 3; ++c) A0.v[i * 3 + c] = B0.v[i * 3 + c], A1.v[i * 3 + c] = B1.v[i * 3 + c];
    }
    return ea.empty() ? 0.0 : static_cast<double>(took) / ea.size();
}

}  // namespace md3r::denoise_detail
