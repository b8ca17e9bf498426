// renderer/denoise/cross_frame.h — NL-means patch distances between a pixel of the current frame
// and a candidate of a neighbour frame (temporal filtering): the pair term, a row block's cache of
// pair terms along each pixel's reprojected window, and the patch distance from them. Internal to
// renderer/denoise.
#pragma once

#include <vector>

#include "renderer/denoise/kernels.h"

namespace md3r::denoise_detail {

// The distance term of one pixel pair: pixel a of (g, v) against pixel b of another frame's (ng, nv),
// summed over the channels (the patch distance of kernels.h is the mean of these over the patch).
float pair_term(const Plane& g, const Plane& v, const Plane& ng, const Plane& nv, int ax, int ay, int bx, int by,
                float k2);

// One neighbour's pair terms for a block of rows: for every pixel a of rows [r0, r1) and window
// offset j (row order over (2t+1)^2), term(a, a + offset(a) + d_j), so that a pixel whose patch has
// the same offset everywhere (locally uniform motion, the common case) sums cached terms instead of
// recomputing them; NaN where that position is outside the image.
struct NeighbourTerms {
    int r0 = 0, r1 = 0, t = 0, K = 1;
    std::vector<float> T;
    NeighbourTerms(const Plane& g, const Plane& v, const NeighbourPlanes& nb, int r0, int r1, int t, float k2);
};

// The NL-means patch distance between pixel (x, y) and candidate (qx, qy) = (x, y) + offset(x, y) +
// d_j of the neighbour: the mean of the patch's pair terms (cached when the patch position lies in
// the cache's rows, has the same offset and its partner is inside the image; else computed with
// clamped positions, the same value), summed in a fixed order.
float cross_frame_distance(const Plane& g, const Plane& v, const NeighbourPlanes& nb, const NeighbourTerms& cache,
                           int x, int y, int qx, int qy, int j, int f, float k2);

}  // namespace md3r::denoise_detail
