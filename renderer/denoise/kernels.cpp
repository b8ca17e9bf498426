// renderer/denoise/kernels.cpp — row-parallel loop, half-buffer variance, NL-means weights and
// filter, per-pixel weighted first-order regression (see kernels.h).
#include "renderer/denoise/kernels.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace md3r::denoise_detail {

namespace {

int clampi(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }

constexpr int kMaxFeatures = 8;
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
            // E[(a-b)^2] = 2 var_half.
            for (int c = 0; c < a.c; ++c) o[c] *= 0.5f * scale / static_cast<float>(n);
        }
    });
    return out;
}

float patch_weight(const Plane& guide, const Plane& var, int px, int py, int qx, int qy, int f, float k) {
    const float k2 = k * k;
    float sum = 0.0f;
    int n = 0;
    for (int dy = -f; dy <= f; ++dy)
        for (int dx = -f; dx <= f; ++dx) {
            const int ax = clampi(px + dx, 0, guide.w - 1), ay = clampi(py + dy, 0, guide.h - 1);
            const int bx = clampi(qx + dx, 0, guide.w - 1), by = clampi(qy + dy, 0, guide.h - 1);
            const float* up = guide.at(ax, ay);
            const float* uq = guide.at(bx, by);
            const float* vp = var.at(ax, ay);
            const float* vq = var.at(bx, by);
            for (int c = 0; c < guide.c; ++c) {
                const float d = up[c] - uq[c];
                sum += (d * d - (vp[c] + std::min(vp[c], vq[c]))) / (1e-10f + k2 * (vp[c] + vq[c]));
                ++n;
            }
        }
    return std::exp(-std::max(0.0f, sum / static_cast<float>(n)));
}

Plane nlmeans(const Plane& data, const Plane& guide, const Plane& var, int r, int f, float k, int threads) {
    Plane out(data.w, data.h, data.c);
    parallel_rows(data.h, threads, [&](int y) {
        std::vector<double> acc(static_cast<size_t>(data.c));
        for (int x = 0; x < data.w; ++x) {
            std::fill(acc.begin(), acc.end(), 0.0);
            double wsum = 0.0;
            for (int qy = std::max(0, y - r); qy <= std::min(data.h - 1, y + r); ++qy)
                for (int qx = std::max(0, x - r); qx <= std::min(data.w - 1, x + r); ++qx) {
                    const float w = patch_weight(guide, var, x, y, qx, qy, f, k);
                    if (w < 1e-4f) continue;
                    const float* d = data.at(qx, qy);
                    for (int c = 0; c < data.c; ++c) acc[c] += static_cast<double>(w) * d[c];
                    wsum += w;
                }
            float* o = out.at(x, y);
            for (int c = 0; c < data.c; ++c) o[c] = static_cast<float>(acc[c] / wsum);  // wsum >= 1 (self)
        }
    });
    return out;
}

namespace {

struct Window {
    int x0, x1, y0, y1;
};

// Weighted first-order fit at (x, y) into out; the weighted mean when p.first_order is off or the
// system is singular.
void fit_pixel(const Plane& y, const Plane& guide, const Plane& var, const Plane& F, const RegressionParams& p,
               int x, int yy, const Window& win, float* out) {
    const int D = p.first_order ? std::min(F.c, kMaxFeatures) : 0, n = D + 1;
    const float* fp = F.at(x, yy);
    std::array<float, kMaxFeatures> scale{};
    for (int qy = win.y0; qy <= win.y1; ++qy)
        for (int qx = win.x0; qx <= win.x1; ++qx) {
            const float* fq = F.at(qx, qy);
            for (int j = 0; j < D; ++j) scale[j] = std::max(scale[j], std::fabs(fq[j] - fp[j]));
        }
    for (int j = 0; j < D; ++j) scale[j] = scale[j] > 1e-6f ? 1.0f / scale[j] : 0.0f;
    std::array<double, kMaxDim * kMaxDim> A{};
    std::array<double, kMaxDim * 3> b{};
    std::array<double, kMaxDim> xq{};
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (int qy = win.y0; qy <= win.y1; ++qy)
        for (int qx = win.x0; qx <= win.x1; ++qx) {
            const double w = patch_weight(guide, var, x, yy, qx, qy, p.f, p.k);
            if (w < 1e-4) continue;
            const float* fq = F.at(qx, qy);
            const float* yq = y.at(qx, qy);
            xq[0] = 1.0;
            for (int j = 0; j < D; ++j) xq[j + 1] = (fq[j] - fp[j]) * scale[j];
            for (int i = 0; i < n; ++i) {
                for (int j = 0; j <= i; ++j) A[i * kMaxDim + j] += w * xq[i] * xq[j];
                for (int c = 0; c < 3; ++c) b[i * 3 + c] += w * xq[i] * yq[c];
            }
            for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], yq[c]), hi[c] = std::max(hi[c], yq[c]);
        }
    const double wsum = A[0];  // >= 1: the centre's own weight
    for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(b[c] / wsum);
    if (n == 1) return;
    for (int j = 1; j < n; ++j) A[j * kMaxDim + j] += 1e-3 * wsum;  // ridge on the slopes only
    if (!cholesky_solve(A, b, n)) return;
    float fit[3];
    for (int c = 0; c < 3; ++c) {
        fit[c] = static_cast<float>(b[c]);
        if (!std::isfinite(fit[c])) return;
    }
    for (int c = 0; c < 3; ++c) out[c] = std::clamp(fit[c], lo[c], hi[c]);  // never outside the fitted values
}

}  // namespace

Plane regress(const Plane& y, const Plane& guide, const Plane& var, const Plane& features, const RegressionParams& p,
              int threads) {
    Plane out(y.w, y.h, y.c);
    parallel_rows(y.h, threads, [&](int yy) {
        for (int x = 0; x < y.w; ++x) {
            const Window win{std::max(0, x - p.r), std::min(y.w - 1, x + p.r), std::max(0, yy - p.r),
                             std::min(y.h - 1, yy + p.r)};
            fit_pixel(y, guide, var, features, p, x, yy, win, out.at(x, yy));
        }
    });
    return out;
}

}  // namespace md3r::denoise_detail
