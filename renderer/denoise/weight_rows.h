// renderer/denoise/weight_rows.h — the NL-means patch distances of a row block, one window offset and
// one row at a time (shared by nlmeans in kernels.cpp and regress in regression.cpp), and the
// row-block parallel loop. Internal to renderer/denoise.
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

#include "renderer/denoise/kernels.h"
#include "renderer/denoise/weight_math.h"

namespace md3r::denoise_detail {

constexpr int kBlockRows = 4;  // rows per parallel task of the windowed filters

// Runs block(y0, y1) for consecutive row blocks of kBlockRows rows in parallel.
void parallel_blocks(int h, int threads, const std::function<void(int, int)>& block);

// t[ex] for ex in [0, W + 2f): the channel sum of the distance term between pixel (ex - f, ay) and
// (ex - f + dx, by), both clamped into the image; tmp holds W * C floats.
void patch_terms(const Plane& guide, const Plane& var, int ay, int by, int dx, int f, float k2,
                 std::vector<float>& tmp, float* t);

// The patch distances of pixel row y against row qy = y + dy shifted by dx: dist[x] for x in
// [x0, x1), the pixels whose neighbour (x + dx, qy) is inside the image. The NL-means weight is
// exp(-max(0, dist)), and dist > kMaxWeightExponent means weight < 1e-4: dropped.
struct WeightRow {
    int y = 0, qy = 0, dx = 0, x0 = 0, x1 = 0;
    const float* dist = nullptr;  // indexed by x
};

// Calls visit(row) for every row of [y0, y1) and every window offset (dy, dx) of the (2r+1)^2
// window whose neighbour row is inside the image, offsets in row order (dy outer, dx inner). The
// patch distance is computed once per (pixel, offset) and box-summed over the (2f+1)^2 patch,
// patch positions clamped into the image (kernels.h, "NL-means weights").
template <class Visit>
void for_weight_rows(const Plane& guide, const Plane& var, int r, int f, float k, int y0, int y1, Visit&& visit) {
    const int W = guide.w, H = guide.h, C = guide.c;
    const int ew = W + 2 * f, eh = (y1 - y0) + 2 * f;
    std::vector<float> T(static_cast<size_t>(ew) * eh), S(static_cast<size_t>(W) * eh), tmp(static_cast<size_t>(W) * C);
    std::vector<float> dist(W);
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
            WeightRow row;
            row.dx = dx;
            row.x0 = std::max(0, -dx);
            row.x1 = std::min(W, W - dx);
            row.dist = dist.data();
            for (int y = y0; y < y1; ++y) {
                row.y = y;
                row.qy = y + dy;
                if (row.qy < 0 || row.qy >= H) continue;
                for (int x = row.x0; x < row.x1; ++x) {
                    float d = 0.0f;  // vertical box over the patch
                    for (int i = 0; i <= 2 * f; ++i) d += S[static_cast<size_t>(y - y0 + i) * W + x];
                    dist[x] = d * inv_n;
                }
                visit(static_cast<const WeightRow&>(row));
            }
        }
    }
}

}  // namespace md3r::denoise_detail
