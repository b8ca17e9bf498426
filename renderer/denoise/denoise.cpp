// renderer/denoise/denoise.cpp — input checks and the denoiser's pipeline: feature prefilter,
// demodulation, cross-filtered first-order regression of the two halves, remodulation, at each scale
// (the coarse scales' inputs and their combination: multiscale.cpp).
#include "renderer/denoise/denoise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "renderer/denoise/kernels.h"
#include "renderer/denoise/multiscale.h"

namespace md3r {

using denoise_detail::Plane;

// What prepare_denoise keeps of a frame (denoise.h PreparedDenoiseFrame).
struct denoise_detail::PreparedInputs {
    Plane F;                       // prefiltered features (prefiltered_features)
    Plane div;                     // demodulation divisor
    Plane c[2];                    // demodulated colour halves
    Plane var;                     // their per-half variance
    std::vector<float> color[2];   // the raw colour halves (error blend)
    std::vector<float> beauty;     // the noisy beauty (may be empty: mean of the halves)
    std::vector<uint8_t> background_edge;  // per pixel: a surface whose 3x3 shows background (raw fit)
};

namespace {

Expected<void> check_buffer(const std::vector<float>& v, const char* name, int w, int h, int c,
                            const std::string& source) {
    const size_t want = static_cast<size_t>(w) * h * c;
    if (v.size() != want)
        return fail(SourceLoc{source}, std::string("denoise: buffer '") + name + "' has " + std::to_string(v.size()) +
                                           " values, expected " + std::to_string(want));
    for (size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i])) {
            const size_t p = i / c;
            return fail(SourceLoc{source}, std::string("denoise: buffer '") + name + "' is not finite at pixel (" +
                                               std::to_string(p % w) + ", " + std::to_string(p / w) + ")");
        }
    return {};
}

Expected<void> check_input(const DenoiseInput& in, const std::string& src) {
    if (in.width <= 0 || in.height <= 0 || in.width > 65536 || in.height > 65536)
        return fail(SourceLoc{src}, "denoise: invalid size " + std::to_string(in.width) + "x" + std::to_string(in.height));
    const int w = in.width, h = in.height;
    struct Item {
        const std::vector<float>* v;
        const char* name;
        int c;
    };
    const Item items[] = {{&in.color[0], "half0 colour", 3},  {&in.color[1], "half1 colour", 3},
                          {&in.albedo[0], "half0 albedo", 3}, {&in.albedo[1], "half1 albedo", 3},
                          {&in.normal[0], "half0 normal", 3}, {&in.normal[1], "half1 normal", 3},
                          {&in.depth, "depth", 1},            {&in.beauty, "beauty", 3}};
    for (const Item& it : items) {
        if (it.v == &in.beauty && in.beauty.empty()) continue;  // optional
        if (auto r = check_buffer(*it.v, it.name, w, h, it.c, src); !r) return fail(r.error());
    }
    return {};
}

float sq(float v) { return v * v; }

Plane plane_of(const std::vector<float>& v, int w, int h, int c) {
    Plane p(w, h, c);
    p.v = v;
    return p;
}

// The features: prefiltered normal (0-2), depth (3), prefiltered albedo (4-6), screen position
// (7-8); which of them the fit uses is the options' choice (regressor_mask).
// Albedo and normal are NL-means filtered on themselves with the variance of their mean from their
// two halves; depth is the nearest sample's (not a mean), so it carries no sample noise to remove.
Plane prefiltered_features(const DenoiseInput& in, const DenoiseOptions& o, Plane& albedo_out) {
    const int w = in.width, h = in.height;
    const int nf = 9;
    Plane F(w, h, nf);
    for (int which = 0; which < 2; ++which) {
        const auto& src = which == 0 ? in.albedo : in.normal;
        const Plane a = plane_of(src[0], w, h, 3), b = plane_of(src[1], w, h, 3);
        const Plane m = denoise_detail::mean_of(a, b);
        const Plane v = denoise_detail::half_variance(a, b, o.threads, 0.5f);
        const Plane f = denoise_detail::nlmeans(m, m, v, o.feature_radius, 1, o.feature_k, o.threads);
        for (size_t i = 0, n = static_cast<size_t>(w) * h; i < n; ++i)
            for (int c = 0; c < 3; ++c) {
                if (which == 1) F.v[i * nf + c] = f.v[i * 3 + c];
                else F.v[i * nf + 4 + c] = f.v[i * 3 + c];
            }
        if (which == 0) albedo_out = f;
    }
    for (size_t i = 0, n = static_cast<size_t>(w) * h; i < n; ++i) {
        F.v[i * nf + 3] = in.depth[i];
        F.v[i * nf + 7] = static_cast<float>(i % w);
        F.v[i * nf + 8] = static_cast<float>(i / w);
    }
    return F;
}

// The feature channels the fit regresses on (bit j = channel j of prefiltered_features).
unsigned regressor_mask(const DenoiseOptions& o) {
    unsigned m = 0xfu;  // normal, depth
    if (o.albedo_feature) m |= 0x70u;
    if (o.position_feature) m |= 0x180u;
    return m;
}

// How pixel i's 3x3 is covered: 0 when some pixel of it shows background (depth outside (0, 1e9):
// the film writes 1e10 where no sample hit, tests 0), so albedo means there are diluted by coverage;
// 1 when all hit a surface but the depth jumps by > 10 % (an occlusion edge); 2 otherwise.
int coverage_class(const std::vector<float>& depth, int w, int h, size_t i) {
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    int cls = 2;
    for (int qy = std::max(0, y - 1); qy <= std::min(h - 1, y + 1); ++qy)
        for (int qx = std::max(0, x - 1); qx <= std::min(w - 1, x + 1); ++qx) {
            const float z = depth[static_cast<size_t>(qy) * w + qx];
            if (!(z > 0.0f && z < 1e9f)) return 0;
            if (std::fabs(z - depth[i]) > 0.1f * std::max(z, depth[i])) cls = 1;
        }
    return cls;
}

// Demodulation divisor per pixel and channel: albedo + eps, 1 where nothing was hit. The albedo
// is the prefiltered one, eps albedo_eps. With demod_raw_albedo, where no pixel of the 3x3 shows
// background, eps is interior_albedo_eps, and where the depth is continuous too the albedo is the
// raw mean of the halves (the same samples as the colour's, so their texture noise divides out).
Plane divisor_of(const Plane& albedo, const DenoiseInput& in, const DenoiseOptions& o) {
    Plane d(albedo.w, albedo.h, 3);
    for (size_t i = 0, n = static_cast<size_t>(albedo.w) * albedo.h; i < n; ++i) {
        const float* a = &albedo.v[i * 3];
        float raw[3];
        const int cls = o.demod_raw_albedo ? coverage_class(in.depth, albedo.w, albedo.h, i) : 0;
        for (int c = 0; c < 3; ++c) raw[c] = 0.5f * (in.albedo[0][i * 3 + c] + in.albedo[1][i * 3 + c]);
        if (cls == 2) a = raw;
        const bool hit = o.demodulate && (a[0] > 0.0f || a[1] > 0.0f || a[2] > 0.0f);
        const float eps = cls > 0 ? o.interior_albedo_eps : o.albedo_eps;
        for (int c = 0; c < 3; ++c) d.v[i * 3 + c] = hit ? std::max(a[c], 0.0f) + eps : 1.0f;
    }
    return d;
}

// Per pixel, the weight of the filtered result against the noisy one, from the two halves: each half
// filtered (F_k) is compared with the other, independent half (C_1-k), whose noise adds its own
// variance: E[(F_0 - C_1)^2] ~ MSE(F_0) + var(C_1). So over a (2s+1)^2 box, MSE(filtered) ~
// mean((F_0 - C_1)^2 + (F_1 - C_0)^2) / 2 - mean((C_0 - C_1)^2) / 2, and MSE(noisy mean) ~
// mean((C_0 - C_1)^2) / 4. The output is the mean of F_0 and F_1, whose noise comes from different
// halves, so its error is about half of one filtered half's: the blend takes MSE(filtered) / 2
// (docs/decisions/denoiser.md "Ninth round": 0.7-2.1 % less error on adaptive frames, uniform ones
// within ±0.6 %). The blend weights each by the other's error (inverse-error weighting),
// so where the filter blurs detail that is not noise (emission, features the AOVs lack) the noisy
// value comes back. Returns t per pixel: output = t * filtered + (1 - t) * noisy.
std::vector<float> blend_weights(const std::vector<float> (&color)[2], int w, int h, const Plane& F0, const Plane& F1,
                                 int s, int threads) {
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
    denoise_detail::parallel_rows(h, threads, [&](int y) {
        for (int x = 0; x < w; ++x) {
            double a = 0.0, b = 0.0;
            int n = 0;
            for (int qy = std::max(0, y - s); qy <= std::min(h - 1, y + s); ++qy)
                for (int qx = std::max(0, x - s); qx <= std::min(w - 1, x + s); ++qx, ++n) {
                    a += ed[static_cast<size_t>(qy) * w + qx];
                    b += er[static_cast<size_t>(qy) * w + qx];
                }
            const double mse_f = 0.5 * std::max(0.0, (a - 0.5 * b) / n), mse_r = 0.25 * b / n;
            t[static_cast<size_t>(y) * w + x] = mse_f + mse_r > 0.0 ? static_cast<float>(mse_r / (mse_f + mse_r)) : 1.0f;
        }
    });
    return t;
}

// The regression's parameters from the options.
denoise_detail::RegressionParams regression_params(const DenoiseOptions& opt) {
    denoise_detail::RegressionParams rp;
    rp.r = opt.radius;
    rp.f = opt.patch;
    rp.k = opt.k;
    rp.first_order = opt.regression;
    rp.regressors = regressor_mask(opt);
    rp.feature_weights = opt.feature_weights;
    rp.sigma_normal = opt.sigma_normal;
    rp.sigma_depth = opt.sigma_depth;
    rp.sigma_albedo = opt.sigma_albedo;
    rp.temporal_r = std::clamp(opt.temporal_radius, 0, 64);
    return rp;
}

// The neighbours' integer offsets and planes for half k's fit (data: their half k, guide: their
// half 1 - k, as for the current frame).
struct NeighbourSet {
    std::vector<std::vector<int>> offsets;
    std::vector<denoise_detail::NeighbourPlanes> planes[2];
};

Expected<NeighbourSet> neighbour_set(const PreparedDenoiseFrame& cur, const std::vector<TemporalNeighbour>& nbs,
                                     const std::string& source) {
    NeighbourSet set;
    const size_t n = static_cast<size_t>(cur.width) * cur.height;
    const float limit = 2.0f * static_cast<float>(std::max(cur.width, cur.height));
    set.offsets.reserve(nbs.size());  // stable addresses for the planes below
    for (size_t j = 0; j < nbs.size(); ++j) {
        const TemporalNeighbour& nb = nbs[j];
        const std::string which = "neighbour " + std::to_string(j + 1);
        if (!nb.frame || !nb.frame->inputs || nb.frame->width != cur.width || nb.frame->height != cur.height)
            return fail(SourceLoc{source}, "denoise: " + which + " is not a prepared frame of the same size (" +
                                               std::to_string(cur.width) + "x" + std::to_string(cur.height) + ")");
        if (nb.offset.size() != 2 * n)
            return fail(SourceLoc{source}, "denoise: " + which + "'s offsets have " + std::to_string(nb.offset.size()) +
                                               " values, expected " + std::to_string(2 * n));
        std::vector<int> off(2 * n);
        for (size_t i = 0; i < 2 * n; ++i) {
            if (!std::isfinite(nb.offset[i]))
                return fail(SourceLoc{source}, "denoise: " + which + "'s offset is not finite at pixel (" +
                                                   std::to_string(i / 2 % cur.width) + ", " +
                                                   std::to_string(i / 2 / cur.width) + ")");
            off[i] = static_cast<int>(std::lround(std::clamp(nb.offset[i], -limit, limit)));
        }
        set.offsets.push_back(std::move(off));
        const denoise_detail::PreparedInputs& p = *nb.frame->inputs;
        for (int k = 0; k < 2; ++k) set.planes[k].push_back({&p.c[k], &p.c[1 - k], &p.var, &p.F, &set.offsets.back()});
    }
    return set;
}

// Whether a frame of this size gets a coarser scale (the coarse frame keeps at least 4x4 pixels).
bool has_coarse_scale(int w, int h, const DenoiseOptions& opt) { return opt.scales > 1 && w >= 8 && h >= 8; }

DenoiseOptions coarse_options(const DenoiseOptions& opt) {
    DenoiseOptions o = opt;
    o.scales = opt.scales - 1;
    return o;
}

// The neighbours of the coarse scale: their coarse frames, and the offsets' 2x2 block means halved
// (each offset clamped first as neighbour_set clamps it, so the means stay finite).
Expected<std::vector<TemporalNeighbour>> coarse_neighbours(const PreparedDenoiseFrame& cur,
                                                           const std::vector<TemporalNeighbour>& nbs,
                                                           const std::string& source) {
    const int w = cur.width, h = cur.height;
    const float limit = 2.0f * static_cast<float>(std::max(w, h));
    std::vector<TemporalNeighbour> out;
    for (size_t j = 0; j < nbs.size(); ++j) {
        if (!nbs[j].frame->coarse)
            return fail(SourceLoc{source}, "denoise: neighbour " + std::to_string(j + 1) +
                                               " was prepared with fewer scales than the current frame");
        std::vector<float> clamped(nbs[j].offset.size());
        for (size_t i = 0; i < clamped.size(); ++i) clamped[i] = 0.5f * std::clamp(nbs[j].offset[i], -limit, limit);
        out.push_back({nbs[j].frame->coarse.get(), denoise_detail::block_means(clamped, w, h, 2)});
    }
    return out;
}

}  // namespace

Expected<PreparedDenoiseFrame> prepare_denoise(DenoiseInput in, const DenoiseOptions& opt, const std::string& source) {
    if (auto r = check_input(in, source); !r) return fail(r.error());
    const int w = in.width, h = in.height;
    std::shared_ptr<const PreparedDenoiseFrame> coarse;
    if (has_coarse_scale(w, h, opt)) {
        MD3R_TRY(PreparedDenoiseFrame c, prepare_denoise(denoise_detail::coarse_input(in), coarse_options(opt), source));
        coarse = std::make_shared<const PreparedDenoiseFrame>(std::move(c));
    }
    const size_t n = static_cast<size_t>(w) * h;
    auto p = std::make_shared<denoise_detail::PreparedInputs>();
    Plane albedo;
    p->F = prefiltered_features(in, opt, albedo);
    p->div = divisor_of(albedo, in, opt);
    for (int k = 0; k < 2; ++k) {
        p->c[k] = plane_of(in.color[k], w, h, 3);
        for (size_t i = 0; i < n * 3; ++i) p->c[k].v[i] /= p->div.v[i];
    }
    p->var = denoise_detail::half_variance(p->c[0], p->c[1], opt.threads);
    if (opt.raw_fit_at_background) {
        p->background_edge.resize(n);
        for (size_t i = 0; i < n; ++i)  // a surface (some sample hit) with background in its 3x3
            p->background_edge[i] = in.depth[i] > 0.0f && in.depth[i] < 1e9f && coverage_class(in.depth, w, h, i) == 0;
    }
    for (int k = 0; k < 2; ++k) p->color[k] = std::move(in.color[k]);
    p->beauty = std::move(in.beauty);
    PreparedDenoiseFrame out;
    out.width = w;
    out.height = h;
    out.inputs = std::move(p);
    out.coarse = std::move(coarse);
    return out;
}

Expected<DenoiseOutput> denoise(const DenoiseInput& in, const DenoiseOptions& opt, const std::string& source) {
    MD3R_TRY(const PreparedDenoiseFrame prepared, prepare_denoise(in, opt, source));
    return denoise_temporal(prepared, {}, opt, source);
}

namespace {

// Where a surface pixel's 3x3 shows background, the albedo there is diluted by the coverage, and
// colour over it (demodulation) varies with the coverage far more than the colour itself: the
// horizon, the sky beside a silhouette. There the fits of the raw colour halves (same weights and features, no
// demodulation; the frame's own candidates only) replace the remodulated ones. Only those pixels
// are fitted. Measured (docs/decisions/denoiser.md "Eighth round"): bench-still's
// background edges 0.00427 → 0.00343, below their raw error, the frame 3 % less.
void take_raw_fit_at_background(const denoise_detail::PreparedInputs& in, const Plane& F,
                                denoise_detail::RegressionParams rp, int threads, Plane& F0, Plane& F1) {
    const int w = F.w, h = F.h;
    const Plane r0 = plane_of(in.color[0], w, h, 3), r1 = plane_of(in.color[1], w, h, 3);
    const Plane var = denoise_detail::half_variance(r0, r1, threads);
    rp.wanted = &in.background_edge;
    const Plane g0 = denoise_detail::regress(r0, r1, var, F, rp, threads);
    const Plane g1 = denoise_detail::regress(r1, r0, var, F, rp, threads);
    for (size_t i = 0, n = static_cast<size_t>(w) * h; i < n; ++i)
        if (in.background_edge[i])
            for (int c = 0; c < 3; ++c) F0.v[i * 3 + c] = g0.v[i * 3 + c], F1.v[i * 3 + c] = g1.v[i * 3 + c];
}

// One scale of denoise_temporal: the frame at its own resolution.
Expected<DenoiseOutput> denoise_one_scale(const PreparedDenoiseFrame& current, const std::vector<TemporalNeighbour>& neighbours,
                                          const DenoiseOptions& opt, const std::string& source) {
    if (!current.inputs) return fail(SourceLoc{source}, "denoise: the current frame was not prepared");
    MD3R_TRY(const NeighbourSet nbs, neighbour_set(current, neighbours, source));
    const denoise_detail::PreparedInputs& in = *current.inputs;
    const int w = current.width, h = current.height;
    const size_t n = static_cast<size_t>(w) * h;
    const Plane& F = in.F;
    const Plane& div = in.div;
    const Plane* c = in.c;
    const Plane& var = in.var;
    const denoise_detail::RegressionParams rp = regression_params(opt);
    // Cross filtering: each half is fitted with weights from the other half's noise.
    Plane f0 = denoise_detail::regress(c[0], c[1], var, F, rp, opt.threads, nbs.planes[0]);
    Plane f1 = denoise_detail::regress(c[1], c[0], var, F, rp, opt.threads, nbs.planes[1]);
    if (opt.second_pass) {  // again, both halves with the same weights, from the first pass's mean
        const Plane g = denoise_detail::mean_of(f0, f1);
        const Plane gvar = denoise_detail::half_variance(f0, f1, opt.threads, 0.5f);
        denoise_detail::RegressionParams rp2 = rp;
        rp2.k = opt.second_k;
        Plane g0 = denoise_detail::regress(c[0], g, gvar, F, rp2, opt.threads);
        f1 = denoise_detail::regress(c[1], g, gvar, F, rp2, opt.threads);
        f0 = std::move(g0);
    }
    Plane F0 = f0, F1 = f1;  // remodulated
    for (size_t i = 0; i < n * 3; ++i) F0.v[i] *= div.v[i], F1.v[i] *= div.v[i];
    if (!in.background_edge.empty()) take_raw_fit_at_background(in, F, rp, opt.threads, F0, F1);
    const std::vector<float> t =
        opt.blend ? blend_weights(in.color, w, h, F0, F1, opt.blend_radius, opt.threads) : std::vector<float>(n, 1.0f);
    DenoiseOutput out;
    out.width = w;
    out.height = h;
    out.color.resize(n * 3);
    for (size_t i = 0; i < n; ++i) {
        const float* v = &var.v[i * 3];
        const bool exact = v[0] == 0.0f && v[1] == 0.0f && v[2] == 0.0f;
        for (int ch = 0; ch < 3; ++ch) {
            const size_t j = i * 3 + ch;
            const float noisy = in.beauty.empty() ? 0.5f * (in.color[0][j] + in.color[1][j]) : in.beauty[j];
            const float d = t[i] * 0.5f * (F0.v[j] + F1.v[j]) + (1.0f - t[i]) * noisy;
            out.color[j] = exact ? noisy : (std::isfinite(d) ? std::max(d, 0.0f) : noisy);
        }
    }
    return out;
}

}  // namespace

Expected<DenoiseOutput> denoise_temporal(const PreparedDenoiseFrame& current, const std::vector<TemporalNeighbour>& neighbours,
                                const DenoiseOptions& opt, const std::string& source) {
    MD3R_TRY(DenoiseOutput fine, denoise_one_scale(current, neighbours, opt, source));
    if (!current.coarse) return fine;
    MD3R_TRY(const std::vector<TemporalNeighbour> coarse_nbs, coarse_neighbours(current, neighbours, source));
    MD3R_TRY(const DenoiseOutput coarse, denoise_temporal(*current.coarse, coarse_nbs, opt, source));
    denoise_detail::replace_low_frequencies(fine.color, fine.width, fine.height, coarse.color);
    return fine;
}

}  // namespace md3r
