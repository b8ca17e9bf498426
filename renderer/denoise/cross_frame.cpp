// renderer/denoise/cross_frame.cpp — patch distances between the current frame and a neighbour
// frame (see cross_frame.h).
#include "renderer/denoise/cross_frame.h"

#include <algorithm>
#include <cmath>

#include "renderer/denoise/weight_math.h"

namespace md3r::denoise_detail {

// The distance term of one pixel pair: pixel a of (g, v) against pixel b of another frame's (ng, nv),
// summed over the channels (the patch distance of kernels.h is the mean of these over the patch).
float pair_term(const Plane& g, const Plane& v, const Plane& ng, const Plane& nv, int ax, int ay, int bx, int by,
                float k2) {
    const float *up = g.at(ax, ay), *uq = ng.at(bx, by), *vp = v.at(ax, ay), *vq = nv.at(bx, by);
    float t = 0.0f;
    for (int c = 0; c < g.c; ++c) {
        const float d = up[c] - uq[c];
        t += (d * d - (vp[c] + std::min(vp[c], vq[c]))) / (1e-10f + k2 * (vp[c] + vq[c]));
    }
    return t;
}

// One neighbour's pair terms for a block of rows: for every pixel a of rows [r0, r1) and window
// offset j, term(a, a + offset(a) + d_j), so that a pixel whose patch has the same offset everywhere
// (locally uniform motion, the common case) sums cached terms instead of recomputing them; NaN where
// that position is outside the image (the patch is then computed directly, clamped).
NeighbourTerms::NeighbourTerms(const Plane& g, const Plane& v, const NeighbourPlanes& nb, int r0_, int r1_, int t_,
                               float k2)
    : r0(r0_), r1(r1_), t(t_), K((2 * t_ + 1) * (2 * t_ + 1)), T(static_cast<size_t>(r1_ - r0_) * g.w * K) {
    for (int ay = r0; ay < r1; ++ay)
        for (int ax = 0; ax < g.w; ++ax) {
            const size_t i = static_cast<size_t>(ay) * g.w + ax;
            const int cx = ax + (*nb.offset)[2 * i], cy = ay + (*nb.offset)[2 * i + 1];
            float* out = &T[(static_cast<size_t>(ay - r0) * g.w + ax) * K];
            for (int dy = -t, j = 0; dy <= t; ++dy)
                for (int dx = -t; dx <= t; ++dx, ++j) {
                    const int bx = cx + dx, by = cy + dy;
                    const bool inside = bx >= 0 && by >= 0 && bx < g.w && by < g.h;
                    out[j] = inside ? pair_term(g, v, *nb.guide, *nb.var, ax, ay, bx, by, k2) : std::nanf("");
                }
        }
}

// The NL-means patch distance between pixel (x, y) and candidate (qx, qy) = (x, y) + offset(x, y) +
// d_j of the neighbour: the patch's pair terms (cached when the patch position lies inside the image,
// has the same offset and its partner is inside; else computed with clamped positions), in a fixed order.
float cross_frame_distance(const Plane& g, const Plane& v, const NeighbourPlanes& nb, const NeighbourTerms& cache,
                           int x, int y, int qx, int qy, int j, int f, float k2) {
    const std::vector<int>& off = *nb.offset;
    const size_t ip = static_cast<size_t>(y) * g.w + x;
    float sum = 0.0f;
    for (int ey = -f; ey <= f; ++ey)
        for (int ex = -f; ex <= f; ++ex) {
            const int ax = x + ex, ay = y + ey;
            float t = std::nanf("");
            if (ax >= 0 && ay >= 0 && ax < g.w && ay < g.h && ay >= cache.r0 && ay < cache.r1) {
                const size_t ia = static_cast<size_t>(ay) * g.w + ax;
                if (off[2 * ia] == off[2 * ip] && off[2 * ia + 1] == off[2 * ip + 1])
                    t = cache.T[(static_cast<size_t>(ay - cache.r0) * g.w + ax) * cache.K + j];
            }
            if (std::isnan(t))
                t = pair_term(g, v, *nb.guide, *nb.var, clampi(ax, 0, g.w - 1), clampi(ay, 0, g.h - 1),
                              clampi(qx + ex, 0, g.w - 1), clampi(qy + ey, 0, g.h - 1), k2);
            sum += t;
        }
    return sum / static_cast<float>((2 * f + 1) * (2 * f + 1) * g.c);
}

}  // namespace md3r::denoise_detail
