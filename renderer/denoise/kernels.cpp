// renderer/denoise/kernels.cpp — row-parallel loop, half-buffer variance, NL-means weights and
// filter, per-pixel weighted first-order regression with its neighbour-frame candidates (see kernels.h).
#include "renderer/denoise/kernels.h"
#include "renderer/denoise/cross_frame.h"
#include "renderer/denoise/weight_math.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace md3r::denoise_detail {

namespace {

constexpr int kMaxFeatures = 9;  // normal, depth, albedo, screen position
constexpr int kMaxDim = kMaxFeatures + 1;

// Solves A x = b (n x n, symmetric, lower triangle used) for 3 right-hand sides by Cholesky;
// false when A is not numerically positive definite.
bool cholesky_solve(std::array<double, kMaxDim * kMaxDim>& A, std::array<double, kMaxDim * 3>& b, int n) {
    for (int j = 0; j < n; ++j) {
        double d = A[j * kMaxDim + j];
        for (int k = 0; k < j; ++k) d -= A[j * kMaxDim + k] * A[j * kMaxDim + k];
        if (!(d > 1e-12)) return false;
        const double l = std::sqrt(d);
        A[j * kMaxDim + j] = l;
        for (int i = j + 1; i < n; ++i) {
            double s = A[i * kMaxDim + j];
            for (int k = 0; k < j; ++k) s -= A[i * kMaxDim + k] * A[j * kMaxDim + k];
            A[i * kMaxDim + j] = s / l;
        }
    }
    for (int c = 0; c < 3; ++c) {
        for (int i = 0; i < n; ++i) {  // L z = b
            double s = b[i * 3 + c];
            for (int k = 0; k < i; ++k) s -= A[i * kMaxDim + k] * b[k * 3 + c];
            b[i * 3 + c] = s / A[i * kMaxDim + i];
        }
        for (int i = n - 1; i >= 0; --i) {  // L^T x = z
            double s = b[i * 3 + c];
            for (int k = i + 1; k < n; ++k) s -= A[k * kMaxDim + i] * b[k * 3 + c];
            b[i * 3 + c] = s / A[i * kMaxDim + i];
        }
    }
    return true;
}

}  // namespace

void parallel_rows(int h, int threads, const std::function<void(int)>& fn) {
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<int>(0, h, 1), [&](const tbb::blocked_range<int>& r) {
            for (int y = r.begin(); y != r.end(); ++y) fn(y);
        });
    });
}

Plane mean_of(const Plane& a, const Plane& b) {
    Plane m(a.w, a.h, a.c);
    for (size_t i = 0; i < m.v.size(); ++i) m.v[i] = 0.5f * (a.v[i] + b.v[i]);
    return m;
}

Plane half_variance(const Plane& a, const Plane& b, int threads, float scale) {
    Plane out(a.w, a.h, a.c);
    parallel_rows(a.h, threads, [&](int y) {
        for (int x = 0; x < a.w; ++x) {
            float* o = out.at(x, y);
            int n = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int qx = x + dx, qy = y + dy;
                    if (qx < 0 || qy < 0 || qx >= a.w || qy >= a.h) continue;
                    ++n;
                    const float* pa = a.at(qx, qy);
                    const float* pb = b.at(qx, qy);
                    for (int c = 0; c < a.c; ++c) o[c] += (pa[c] - pb[c]) * (pa[c] - pb[c]);
                }
            // E[(a-b)^2] = 2 var_half; the pixel's own term counts once more (half the weight), so
            // at an edge the other side's different noise (the sky above the horizon has none)
            // does not dilute it.
            const float *pa = a.at(x, y), *pb = b.at(x, y);
            for (int c = 0; c < a.c; ++c)
                o[c] = 0.25f * scale * (o[c] / static_cast<float>(n) + (pa[c] - pb[c]) * (pa[c] - pb[c]));
        }
    });
    return out;
}

namespace {

constexpr int kBlockRows = 4;  // rows per parallel task of the windowed filters

// t[ex] for ex in [0, W + 2f): the channel sum of the distance term between pixel (ex - f, ay) and
// (ex - f + dx, by), both clamped into the image; tmp holds W * C floats. The interior runs over
// contiguous values (vectorisable), the clamped ends one by one.
void patch_terms(const Plane& guide, const Plane& var, int ay, int by, int dx, int f, float k2,
                 std::vector<float>& tmp, float* t) {
    const int W = guide.w, C = guide.c, ew = W + 2 * f;
    auto term = [&](int ax, int bx) {
        const float *up = guide.at(ax, ay), *uq = guide.at(bx, by), *vp = var.at(ax, ay), *vq = var.at(bx, by);
        float sum = 0.0f;
        for (int c = 0; c < C; ++c) {
            const float d = up[c] - uq[c];
            sum += (d * d - (vp[c] + std::min(vp[c], vq[c]))) / (1e-10f + k2 * (vp[c] + vq[c]));
        }
        return sum;
    };
    const int a0 = std::max(0, -dx), a1 = std::min(W, W - dx);  // ax with ax and ax + dx inside
    for (int ex = 0; ex < ew; ++ex) {
        const int ax = ex - f;
        if (ax >= a0 && ax < a1) {
            ex = a1 - 1 + f;  // interior below
            continue;
        }
        t[ex] = term(clampi(ax, 0, W - 1), clampi(ax + dx, 0, W - 1));
    }
    if (a1 <= a0) return;
    const int m = (a1 - a0) * C;
    const float *up = guide.at(a0, ay), *uq = guide.at(a0 + dx, by), *vp = var.at(a0, ay), *vq = var.at(a0 + dx, by);
    float* o = tmp.data();
    for (int i = 0; i < m; ++i) {
        const float d = up[i] - uq[i];
        o[i] = (d * d - (vp[i] + std::min(vp[i], vq[i]))) / (1e-10f + k2 * (vp[i] + vq[i]));
    }
    for (int ax = a0; ax < a1; ++ax) {
        float sum = 0.0f;
        for (int c = 0; c < C; ++c) sum += o[(ax - a0) * C + c];
        t[ax + f] = sum;
    }
}

// Calls visit(x, y, qx, qy, w) for every pixel (x, y) of rows [y0, y1) and every neighbour q in
// the image within its (2r+1)^2 window, with its NL-means weight w >= 1e-4 (kernels.h),
// offsets in a fixed order. The patch distance is computed once per (pixel, offset) and box-summed
// over the patch, with patch positions clamped into the image.
template <class Visit>
void for_weights(const Plane& guide, const Plane& var, int r, int f, float k, int y0, int y1, Visit&& visit) {
    const int W = guide.w, H = guide.h, C = guide.c;
    const int ew = W + 2 * f, eh = (y1 - y0) + 2 * f;
    std::vector<float> T(static_cast<size_t>(ew) * eh), S(static_cast<size_t>(W) * eh), tmp(static_cast<size_t>(W) * C);
    const float k2 = k * k, inv_n = 1.0f / static_cast<float>((2 * f + 1) * (2 * f + 1) * C);
    for (int dy = -r; dy <= r; ++dy) {
        if (y1 + dy <= 0 || y0 + dy >= H) continue;  // no neighbour of this row offset is inside
        for (int dx = -r; dx <= r; ++dx) {
            for (int ey = 0; ey < eh; ++ey) {  // distance term of each (clamped) patch position
                const int ay = clampi(y0 - f + ey, 0, H - 1), by = clampi(y0 - f + ey + dy, 0, H - 1);
                patch_terms(guide, var, ay, by, dx, f, k2, tmp, &T[static_cast<size_t>(ey) * ew]);
                const float* t = &T[static_cast<size_t>(ey) * ew];
                float* s = &S[static_cast<size_t>(ey) * W];  // horizontal box over the patch
                for (int x = 0; x < W; ++x) {
                    float h = 0.0f;
                    for (int i = 0; i <= 2 * f; ++i) h += t[x + i];
                    s[x] = h;
                }
            }
            for (int y = y0; y < y1; ++y) {
                const int qy = y + dy;
                if (qy < 0 || qy >= H) continue;
                for (int x = std::max(0, -dx); x < std::min(W, W - dx); ++x) {
                    float d = 0.0f;  // vertical box over the patch
                    for (int i = 0; i <= 2 * f; ++i) d += S[static_cast<size_t>(y - y0 + i) * W + x];
                    d *= inv_n;
                    if (d > kMaxWeightExponent) continue;  // weight < 1e-4
                    visit(x, y, x + dx, qy, exp_neg(std::max(0.0f, d)));
                }
            }
        }
    }
}

// Runs block(y0, y1) for consecutive row blocks in parallel.
void parallel_blocks(int h, int threads, const std::function<void(int, int)>& block) {
    const int blocks = (h + kBlockRows - 1) / kBlockRows;
    parallel_rows(blocks, threads, [&](int b) { block(b * kBlockRows, std::min(h, (b + 1) * kBlockRows)); });
}

}  // namespace

Plane nlmeans(const Plane& data, const Plane& guide, const Plane& var, int r, int f, float k, int threads) {
    Plane out(data.w, data.h, data.c);
    parallel_blocks(data.h, threads, [&](int y0, int y1) {
        const size_t n = static_cast<size_t>(y1 - y0) * data.w;
        std::vector<double> acc(n * data.c, 0.0), wsum(n, 0.0);
        for_weights(guide, var, r, f, k, y0, y1, [&](int x, int y, int qx, int qy, float w) {
            const size_t i = static_cast<size_t>(y - y0) * data.w + x;
            const float* d = data.at(qx, qy);
            for (int c = 0; c < data.c; ++c) acc[i * data.c + c] += static_cast<double>(w) * d[c];
            wsum[i] += w;
        });
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < data.w; ++x) {
                const size_t i = static_cast<size_t>(y - y0) * data.w + x;
                float* o = out.at(x, y);
                for (int c = 0; c < data.c; ++c) o[c] = static_cast<float>(acc[i * data.c + c] / wsum[i]);  // >= 1
            }
    });
    return out;
}

namespace {

// The normal equations of one pixel's fit (lower triangle of X^T W X, X^T W y) and the range of
// the values fitted.
struct FitAccum {
    std::array<double, kMaxDim * (kMaxDim + 1) / 2> P{};  // packed lower triangle, row i at i(i+1)/2
    std::array<double, kMaxDim * 3> b{};
    std::array<float, kMaxFeatures> scale{};
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
};

// 1 / (largest |F_q - F_p| over the window) per regressor (feature channel ch[j]), 0 for a constant one.
void feature_scales(const Plane& F, const int* ch, int D, int x, int y, int r, FitAccum& a) {
    const float* fp = F.at(x, y);
    for (int qy = std::max(0, y - r); qy <= std::min(F.h - 1, y + r); ++qy)
        for (int qx = std::max(0, x - r); qx <= std::min(F.w - 1, x + r); ++qx) {
            const float* fq = F.at(qx, qy);
            for (int j = 0; j < D; ++j) a.scale[j] = std::max(a.scale[j], std::fabs(fq[ch[j]] - fp[ch[j]]));
        }
    for (int j = 0; j < D; ++j) a.scale[j] = a.scale[j] > 1e-6f ? 1.0f / a.scale[j] : 0.0f;
}

// beta0 of the ridge-regularised fit into out; the weighted mean when the system is singular.
void solve_fit(FitAccum& a, int n, float* out) {
    const double wsum = a.P[0];  // >= 1: the centre's own weight
    for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(a.b[c] / wsum);
    if (n == 1) return;
    std::array<double, kMaxDim * kMaxDim> A;
    for (int i = 0, k = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) A[i * kMaxDim + j] = a.P[k++];
    for (int j = 1; j < n; ++j) A[j * kMaxDim + j] += 1e-3 * wsum;  // ridge on the slopes only
    if (!cholesky_solve(A, a.b, n)) return;
    float fit[3];
    for (int c = 0; c < 3; ++c) {
        fit[c] = static_cast<float>(a.b[c]);
        if (!std::isfinite(fit[c])) return;
    }
    for (int c = 0; c < 3; ++c) out[c] = std::clamp(fit[c], a.lo[c], a.hi[c]);  // never outside the fitted values
}

}  // namespace

namespace {

// What every candidate of a pixel's fit shares: the regressors' feature channels and the feature
// kernel's inverse widths.
struct FitSetup {
    int ch[kMaxFeatures];
    int D = 0, n = 1;  // regressors, unknowns (D + 1)
    float in2 = 0.0f, iz2 = 0.0f, ia2 = 0.0f;
    bool kernel = false;  // the feature kernel is multiplied in
};

FitSetup fit_setup(const Plane& F, const RegressionParams& p) {
    FitSetup s;
    for (int j = 0; p.first_order && j < F.c && s.D < kMaxFeatures; ++j)
        if (p.regressors >> j & 1u) s.ch[s.D++] = j;
    s.n = s.D + 1;
    s.in2 = 0.5f / (p.sigma_normal * p.sigma_normal);
    s.iz2 = 0.5f / (p.sigma_depth * p.sigma_depth);
    s.ia2 = 0.5f / (p.sigma_albedo * p.sigma_albedo);
    s.kernel = p.feature_weights && F.c >= 7;
    return s;
}

// Adds candidate q (features fq, value yq, NL-means weight w) to the normal equations of the pixel
// with features fp, after the feature kernel (normal, relative depth, albedo).
inline void add_candidate(FitAccum& a, const FitSetup& s, const float* fp, const float* fq, const float* yq, float w) {
    if (s.kernel) {
        const float dn = sq(fp[0] - fq[0]) + sq(fp[1] - fq[1]) + sq(fp[2] - fq[2]);
        const float dz = sq((fp[3] - fq[3]) / std::max({fp[3], fq[3], 1e-4f}));
        const float da = sq(fp[4] - fq[4]) + sq(fp[5] - fq[5]) + sq(fp[6] - fq[6]);
        const float e = dn * s.in2 + dz * s.iz2 + da * s.ia2;
        if (e > kMaxWeightExponent) return;
        w *= exp_neg(e);
    }
    std::array<double, kMaxDim> xq;
    xq[0] = 1.0;
    for (int j = 0; j < s.D; ++j) xq[j + 1] = (fq[s.ch[j]] - fp[s.ch[j]]) * a.scale[j];
    double* P = a.P.data();
    for (int i = 0; i < s.n; ++i) {
        const double wx = w * xq[i];
        for (int j = 0; j <= i; ++j) *P++ += wx * xq[j];
        for (int c = 0; c < 3; ++c) a.b[i * 3 + c] += wx * yq[c];
    }
    for (int c = 0; c < 3; ++c) a.lo[c] = std::min(a.lo[c], yq[c]), a.hi[c] = std::max(a.hi[c], yq[c]);
}

// Adds the candidates of one neighbour frame: its (2 temporal_r + 1)^2 pixels around the
// reprojected position of (x, y), in row order, those inside the image.
void add_neighbour_candidates(FitAccum& a, const FitSetup& s, const Plane& guide, const Plane& var, const Plane& F,
                              const NeighbourPlanes& nb, const NeighbourTerms& cache, const RegressionParams& p, int x,
                              int y) {
    const size_t i = static_cast<size_t>(y) * guide.w + x;
    const int cx = x + (*nb.offset)[2 * i], cy = y + (*nb.offset)[2 * i + 1], t = p.temporal_r;
    const float k2 = p.k * p.k;
    const float* fp = F.at(x, y);
    for (int dy = -t, j = 0; dy <= t; ++dy)
        for (int dx = -t; dx <= t; ++dx, ++j) {
            const int qx = cx + dx, qy = cy + dy;
            if (qx < 0 || qy < 0 || qx >= guide.w || qy >= guide.h) continue;
            const float d = cross_frame_distance(guide, var, nb, cache, x, y, qx, qy, j, p.f, k2);
            if (d > kMaxWeightExponent) continue;
            add_candidate(a, s, fp, nb.F->at(qx, qy), nb.y->at(qx, qy), exp_neg(std::max(0.0f, d)));
        }
}

}  // namespace

Plane regress(const Plane& y, const Plane& guide, const Plane& var, const Plane& F, const RegressionParams& p,
              int threads, const std::vector<NeighbourPlanes>& neighbours) {
    Plane out(y.w, y.h, y.c);
    const FitSetup s = fit_setup(F, p);
    parallel_blocks(y.h, threads, [&](int y0, int y1) {
        std::vector<FitAccum> acc(static_cast<size_t>(y1 - y0) * y.w);
        for (int yy = y0; yy < y1; ++yy)
            for (int x = 0; x < y.w; ++x)
                feature_scales(F, s.ch, s.D, x, yy, p.r, acc[static_cast<size_t>(yy - y0) * y.w + x]);
        for_weights(guide, var, p.r, p.f, p.k, y0, y1, [&](int x, int yy, int qx, int qy, float w) {
            add_candidate(acc[static_cast<size_t>(yy - y0) * y.w + x], s, F.at(x, yy), F.at(qx, qy), y.at(qx, qy), w);
        });
        std::vector<NeighbourTerms> caches;  // pair terms of the block's rows and their patch margin
        const float k2 = p.k * p.k;
        for (const NeighbourPlanes& nb : neighbours)
            caches.emplace_back(guide, var, nb, std::max(0, y0 - p.f), std::min(y.h, y1 + p.f), p.temporal_r, k2);
        for (int yy = y0; yy < y1; ++yy)
            for (int x = 0; x < y.w; ++x) {
                FitAccum& a = acc[static_cast<size_t>(yy - y0) * y.w + x];
                for (size_t j = 0; j < neighbours.size(); ++j)
                    add_neighbour_candidates(a, s, guide, var, F, neighbours[j], caches[j], p, x, yy);
                solve_fit(a, s.n, out.at(x, yy));
            }
    });
    return out;
}

}  // namespace md3r::denoise_detail
