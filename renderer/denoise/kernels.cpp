// renderer/denoise/kernels.cpp — row-parallel loops, half-buffer variance, the NL-means patch
// terms and filter (see kernels.h, weight_rows.h); the regression is in regression.cpp.
#include "renderer/denoise/kernels.h"
#include "renderer/denoise/weight_rows.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace md3r::denoise_detail {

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

void parallel_blocks(int h, int threads, const std::function<void(int, int)>& block) {
    const int blocks = (h + kBlockRows - 1) / kBlockRows;
    parallel_rows(blocks, threads, [&](int b) { block(b * kBlockRows, std::min(h, (b + 1) * kBlockRows)); });
}


Plane nlmeans(const Plane& data, const Plane& guide, const Plane& var, int r, int f, float k, int threads) {
    Plane out(data.w, data.h, data.c);
    parallel_blocks(data.h, threads, [&](int y0, int y1) {
        const size_t n = static_cast<size_t>(y1 - y0) * data.w;
        std::vector<double> acc(n * data.c, 0.0), wsum(n, 0.0);
        for_weight_rows(guide, var, r, f, k, y0, y1, [&](const WeightRow& row) {
            for (int x = row.x0; x < row.x1; ++x) {
                const float dist = row.dist[x];
                if (dist > kMaxWeightExponent) continue;  // weight < 1e-4
                const float w = exp_neg(std::max(0.0f, dist));
                const size_t i = static_cast<size_t>(row.y - y0) * data.w + x;
                const float* d = data.at(x + row.dx, row.qy);
                for (int c = 0; c < data.c; ++c) acc[i * data.c + c] += static_cast<double>(w) * d[c];
                wsum[i] += w;
            }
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

}  // namespace md3r::denoise_detail
