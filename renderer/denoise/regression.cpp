// renderer/denoise/regression.cpp — regress (kernels.h): the per-pixel weighted first-order fit. A
// row block's normal equations are summed in float, four horizontally adjacent pixels at a time in
// SSE2 lanes (x86-64's baseline), column chunk by column chunk over every window offset; a temporal
// neighbour's candidates are added per pixel, and each pixel's system is solved by Cholesky in double.
#include <algorithm>
#include <array>
#include <cmath>

#include <emmintrin.h>

#include "renderer/denoise/cross_frame.h"
#include "renderer/denoise/kernels.h"
#include "renderer/denoise/weight_math.h"
#include "renderer/denoise/weight_rows.h"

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

// What every candidate of a pixel's fit shares: the regressors' feature channels and the feature
// kernel's inverse widths.
struct FitSetup {
    int ch[kMaxFeatures];
    int D = 0, n = 1;  // regressors, unknowns (D + 1)
    int terms = 4;     // sums per pixel: n (n + 1) / 2 of X^T W X, 3 n of X^T W y
    float in2 = 0.0f, iz2 = 0.0f, ia2 = 0.0f;
    bool kernel = false;  // the feature kernel is multiplied in
};

FitSetup fit_setup(const Plane& F, const RegressionParams& p) {
    FitSetup s;
    for (int j = 0; p.first_order && j < F.c && s.D < kMaxFeatures; ++j)
        if (p.regressors >> j & 1u) s.ch[s.D++] = j;
    s.n = s.D + 1;
    s.terms = s.n * (s.n + 1) / 2 + 3 * s.n;
    s.in2 = 0.5f / (p.sigma_normal * p.sigma_normal);
    s.iz2 = 0.5f / (p.sigma_depth * p.sigma_depth);
    s.ia2 = 0.5f / (p.sigma_albedo * p.sigma_albedo);
    s.kernel = p.feature_weights && F.c >= 7;
    return s;
}

// The feature kernel's exponent between features fp and fq (normal, relative depth, albedo).
inline float kernel_exponent(const FitSetup& s, float n0, float n1, float n2, float zp, float zq, float a0, float a1,
                             float a2) {
    const float dn = n0 * n0 + n1 * n1 + n2 * n2;
    const float dz = sq((zp - zq) / std::max(std::max(zp, zq), 1e-4f));
    const float da = a0 * a0 + a1 * a1 + a2 * a2;
    return dn * s.in2 + dz * s.iz2 + da * s.ia2;
}

// One pixel's fit: the normal equations (packed lower triangle of X^T W X, row i at i(i+1)/2, then
// X^T W y), the range of the values fitted and 1 / the regressors' range over the window.
struct PixelFit {
    std::array<double, kMaxDim*(kMaxDim + 1) / 2 + 3 * kMaxDim> sums{};
    std::array<float, kMaxFeatures> scale{};
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
};

// Adds candidate q (features fq, value yq, NL-means weight w) of a neighbour frame to a pixel's fit.
void add_candidate(PixelFit& a, const FitSetup& s, const float* fp, const float* fq, const float* yq, float w) {
    if (s.kernel) {
        const float e = kernel_exponent(s, fp[0] - fq[0], fp[1] - fq[1], fp[2] - fq[2], fp[3], fq[3], fp[4] - fq[4],
                                        fp[5] - fq[5], fp[6] - fq[6]);
        if (e > kMaxWeightExponent) return;
        w *= exp_neg(e);
    }
    float xq[kMaxDim];
    xq[0] = 1.0f;
    for (int j = 0; j < s.D; ++j) xq[j + 1] = (fq[s.ch[j]] - fp[s.ch[j]]) * a.scale[j];
    double* P = a.sums.data();
    double* b = P + s.n * (s.n + 1) / 2;
    for (int i = 0; i < s.n; ++i) {
        const float wx = w * xq[i];
        for (int j = 0; j <= i; ++j) *P++ += wx * xq[j];
        for (int c = 0; c < 3; ++c) b[i * 3 + c] += wx * yq[c];
    }
    for (int c = 0; c < 3; ++c) a.lo[c] = std::min(a.lo[c], yq[c]), a.hi[c] = std::max(a.hi[c], yq[c]);
}

// Adds the candidates of one neighbour frame: its (2 temporal_r + 1)^2 pixels around the
// reprojected position of (x, y), in row order, those inside the image.
void add_neighbour_candidates(PixelFit& a, const FitSetup& s, const Plane& guide, const Plane& var, const Plane& F,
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

// beta0 of the ridge-regularised fit into out; the weighted mean when the system is singular.
void solve_fit(const PixelFit& a, int n, float* out) {
    const double* P = a.sums.data();
    const double* b = P + n * (n + 1) / 2;
    const double wsum = P[0];  // >= 1: the centre's own weight
    for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(b[c] / wsum);
    if (n == 1) return;
    std::array<double, kMaxDim * kMaxDim> A;
    for (int i = 0, k = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) A[i * kMaxDim + j] = P[k++];
    for (int j = 1; j < n; ++j) A[j * kMaxDim + j] += 1e-3 * wsum;  // ridge on the slopes only
    std::array<double, kMaxDim * 3> rhs;
    std::copy(b, b + 3 * n, rhs.begin());
    if (!cholesky_solve(A, rhs, n)) return;
    float fit[3];
    for (int c = 0; c < 3; ++c) {
        fit[c] = static_cast<float>(rhs[c]);
        if (!std::isfinite(fit[c])) return;
    }
    for (int c = 0; c < 3; ++c) out[c] = std::clamp(fit[c], a.lo[c], a.hi[c]);  // never outside the fitted values
}

// A plane's channels one after the other (channel c of pixel i at v[c * w * h + i]).
struct ChannelPlanes {
    int w = 0, h = 0;
    std::vector<float> v;
    const float* row(int c, int y) const { return v.data() + (static_cast<size_t>(c) * h + y) * w; }
};

ChannelPlanes channels_of(const Plane& p) {
    ChannelPlanes out{p.w, p.h, std::vector<float>(p.v.size())};
    const size_t n = static_cast<size_t>(p.w) * p.h;
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < p.c; ++c) out.v[c * n + i] = p.v[i * p.c + c];
    return out;
}

// A row block's sums in groups of four horizontally adjacent pixels (rows padded to a multiple of
// four), each group's values together so that one pointer reaches them: per value v (the fit's
// sums in PixelFit's order, then the range lo[3], hi[3], then the regressors' inverse ranges) four
// lanes, at group * stride + 4 v + lane.
// The storage is the caller's (a worker thread's, reused from block to block: fresh large
// allocations would cost a page fault per 4 KB every block).
struct BlockSums {
    int wp = 0, stride = 0, lo_at = 0, hi_at = 0, scale_at = 0;
    std::vector<float>& v;
    BlockSums(std::vector<float>& storage, int w, int rows, const FitSetup& s)
        : wp((w + 3) / 4 * 4), lo_at(s.terms), hi_at(s.terms + 3), scale_at(s.terms + 6), v(storage) {
        stride = 4 * (scale_at + s.D);
        v.assign(static_cast<size_t>(wp / 4) * rows * stride, 0.0f);
        for (size_t g = 0; g < v.size(); g += stride)
            for (int l = 0; l < 4; ++l)
                for (int c = 0; c < 3; ++c) v[g + 4 * (lo_at + c) + l] = 1e30f, v[g + 4 * (hi_at + c) + l] = -1e30f;
    }
    // Value 0 of block pixel (row, x), lane included.
    float* at(int row, int x) { return v.data() + (static_cast<size_t>(row) * (wp / 4) + x / 4) * stride + x % 4; }
    const float* at(int row, int x) const { return const_cast<BlockSums*>(this)->at(row, x); }
};

// 1 / (largest |F_q - F_p| over the window) per regressor, 0 for a constant one, for rows [y0, y1)
// (the wanted pixels only, when a mask is given).
void block_scales(BlockSums& bs, const Plane& F, const FitSetup& s, int y0, int y1, int r,
                  const std::vector<uint8_t>* wanted) {
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < F.w; ++x) {
            if (wanted && !(*wanted)[static_cast<size_t>(y) * F.w + x]) continue;  // never solved
            const float* fp = F.at(x, y);
            float range[kMaxFeatures] = {};
            for (int qy = std::max(0, y - r); qy <= std::min(F.h - 1, y + r); ++qy)
                for (int qx = std::max(0, x - r); qx <= std::min(F.w - 1, x + r); ++qx) {
                    const float* fq = F.at(qx, qy);
                    for (int j = 0; j < s.D; ++j) range[j] = std::max(range[j], std::fabs(fq[s.ch[j]] - fp[s.ch[j]]));
                }
            float* g = bs.at(y - y0, x);
            for (int j = 0; j < s.D; ++j) g[4 * (bs.scale_at + j)] = range[j] > 1e-6f ? 1.0f / range[j] : 0.0f;
        }
}

// Four float lanes: a full load / store, or (Full = false) lane 0 alone, so that a row's last pixels
// take the very operations of the others (SSE arithmetic is IEEE per lane).
template <bool Full>
inline __m128 load(const float* p) {
    if constexpr (Full) return _mm_loadu_ps(p);
    else return _mm_load_ss(p);
}
template <bool Full>
inline void store(float* p, __m128 v) {
    if constexpr (Full) _mm_storeu_ps(p, v);
    else _mm_store_ss(p, v);
}
inline __m128 splat(float v) { return _mm_set1_ps(v); }
inline __m128 add(__m128 a, __m128 b) { return _mm_add_ps(a, b); }
inline __m128 sub(__m128 a, __m128 b) { return _mm_sub_ps(a, b); }
inline __m128 mul(__m128 a, __m128 b) { return _mm_mul_ps(a, b); }
inline __m128 select(__m128 mask, __m128 a, __m128 b) { return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b)); }

// exp_neg (weight_math.h) lane by lane, the same operations.
inline __m128 exp_neg4(__m128 x) {
    const __m128 t = mul(_mm_xor_ps(x, splat(-0.0f)), splat(1.44269504f));
    const __m128i truncated = _mm_cvttps_epi32(t);
    const __m128i e = _mm_add_epi32(truncated, _mm_castps_si128(_mm_cmpgt_ps(_mm_cvtepi32_ps(truncated), t)));
    const __m128 fr = sub(t, _mm_cvtepi32_ps(e));
    const __m128 p = add(splat(1.0f),
                         mul(fr, add(splat(0.69314718f),
                                     mul(fr, add(splat(0.24022651f),
                                                 mul(fr, add(splat(0.05550411f), mul(fr, splat(0.00961813f)))))))));
    return mul(p, _mm_castsi128_ps(_mm_slli_epi32(_mm_add_epi32(e, _mm_set1_epi32(127)), 23)));
}

// The inputs of one WeightRow's candidates: the values and features of the candidates, the
// features of the pixels.
struct RowInputs {
    const float* yq[3];
    const float *fp[7], *fq[7];  // the feature kernel's channels
    const float *rp[kMaxFeatures], *rq[kMaxFeatures];  // the regressors
};

RowInputs row_inputs(const FitSetup& s, const ChannelPlanes& F, const ChannelPlanes& Y, const WeightRow& row) {
    RowInputs r;
    for (int c = 0; c < 3; ++c) r.yq[c] = Y.row(c, row.qy) + row.dx;
    for (int c = 0; c < 7 && s.kernel; ++c) r.fp[c] = F.row(c, row.y), r.fq[c] = F.row(c, row.qy) + row.dx;
    for (int j = 0; j < s.D; ++j) r.rp[j] = F.row(s.ch[j], row.y), r.rq[j] = F.row(s.ch[j], row.qy) + row.dx;
    return r;
}

// Candidates (x + dx, qy) of pixels x .. x + 3 (Full; x a multiple of 4) or of x alone, whose
// group's values start at g (lane included): the NL-means weight from the patch distance times the
// feature kernel, dropped (weight 0, range untouched) where either is < 1e-4; then the fit's sums.
// N: the number of unknowns (kMaxDim: the setup's, at run time); fixed, the loops unroll.
template <bool Full, int N>
inline void add_candidates(const RowInputs& r, const FitSetup& s, const BlockSums& bs, const float* dist, int x,
                           float* g) {
    const int n = N == kMaxDim ? s.n : N;
    const __m128 limit = splat(kMaxWeightExponent);
    const __m128 d = load<Full>(dist + x);
    __m128 keep = _mm_cmple_ps(d, limit);
    __m128 w = exp_neg4(_mm_min_ps(_mm_max_ps(_mm_setzero_ps(), d), limit));
    if (s.kernel) {
        __m128 f[7];
        for (int c = 0; c < 7; ++c) f[c] = sub(load<Full>(r.fp[c] + x), load<Full>(r.fq[c] + x));
        const __m128 zp = load<Full>(r.fp[3] + x), zq = load<Full>(r.fq[3] + x);
        const __m128 dn = add(add(mul(f[0], f[0]), mul(f[1], f[1])), mul(f[2], f[2]));
        const __m128 rz = _mm_div_ps(f[3], _mm_max_ps(_mm_max_ps(zp, zq), splat(1e-4f)));
        const __m128 dz = mul(rz, rz);
        const __m128 da = add(add(mul(f[4], f[4]), mul(f[5], f[5])), mul(f[6], f[6]));
        const __m128 e = add(add(mul(dn, splat(s.in2)), mul(dz, splat(s.iz2))), mul(da, splat(s.ia2)));
        keep = _mm_and_ps(keep, _mm_cmple_ps(e, limit));
        w = mul(w, exp_neg4(_mm_min_ps(e, limit)));
    }
    w = _mm_and_ps(keep, w);
    __m128 xq[N];
    xq[0] = splat(1.0f);
    for (int j = 1; j < n; ++j)
        xq[j] = mul(sub(load<Full>(r.rq[j - 1] + x), load<Full>(r.rp[j - 1] + x)), load<Full>(g + 4 * (bs.scale_at + j - 1)));
    __m128 yq[3];
    for (int c = 0; c < 3; ++c) yq[c] = load<Full>(r.yq[c] + x);
    float* sum = g;
    for (int i = 0; i < n; ++i) {
        const __m128 wx = mul(w, xq[i]);
        for (int j = 0; j <= i; ++j, sum += 4) store<Full>(sum, add(load<Full>(sum), mul(wx, xq[j])));
    }
    for (int i = 0; i < n; ++i) {
        const __m128 wx = mul(w, xq[i]);
        for (int c = 0; c < 3; ++c, sum += 4) store<Full>(sum, add(load<Full>(sum), mul(wx, yq[c])));
    }
    for (int c = 0; c < 3; ++c) {
        float* lo = g + 4 * (bs.lo_at + c);
        float* hi = g + 4 * (bs.hi_at + c);
        const __m128 l = load<Full>(lo), h = load<Full>(hi);
        store<Full>(lo, select(keep, _mm_min_ps(l, yq[c]), l));
        store<Full>(hi, select(keep, _mm_max_ps(h, yq[c]), h));
    }
}

// Adds one WeightRow's candidates of pixels [xa, xb) to the block's sums: single lanes up to a
// multiple of four, then four at a time, then single lanes.
template <int N>
void add_row(BlockSums& bs, const FitSetup& s, const ChannelPlanes& F, const ChannelPlanes& Y, const WeightRow& row,
             int y0, int xa, int xb) {
    const RowInputs r = row_inputs(s, F, Y, row);
    const int rowi = row.y - y0;
    int x = xa;
    for (; x < xb && x % 4 != 0; ++x) add_candidates<false, N>(r, s, bs, row.dist, x, bs.at(rowi, x));
    for (; x + 4 <= xb; x += 4) add_candidates<true, N>(r, s, bs, row.dist, x, bs.at(rowi, x));
    for (; x < xb; ++x) add_candidates<false, N>(r, s, bs, row.dist, x, bs.at(rowi, x));
}

// A row block's patch distances, every WeightRow of for_weight_rows in its order, kept so that
// the sums can be taken a column chunk at a time (the chunk's sums stay in the L1 cache).
struct BlockDistances {
    std::vector<WeightRow> rows;  // dist re-pointed into values
    std::vector<size_t> start;    // each row's first value (its x0) in values
    std::vector<float> values;
};

// Fills bd (a worker thread's, reused from block to block).
void block_distances(BlockDistances& bd, const Plane& guide, const Plane& var, const RegressionParams& p, int y0, int y1) {
    bd.rows.clear();
    bd.start.clear();
    bd.values.clear();
    const int window = (2 * p.r + 1) * (2 * p.r + 1);
    bd.rows.reserve(static_cast<size_t>(window) * (y1 - y0));
    bd.values.reserve(static_cast<size_t>(window) * (y1 - y0) * guide.w);
    for_weight_rows(guide, var, p.r, p.f, p.k, y0, y1, [&](const WeightRow& row) {
        bd.rows.push_back(row);
        bd.start.push_back(bd.values.size());
        bd.values.insert(bd.values.end(), row.dist + row.x0, row.dist + row.x1);
    });
    for (size_t j = 0; j < bd.rows.size(); ++j) bd.rows[j].dist = bd.values.data() + bd.start[j] - bd.rows[j].x0;
}

// Whether some pixel of columns [x0, x1) and rows [y0, y1) is wanted (mask of w per row).
bool any_wanted(const std::vector<uint8_t>& wanted, int w, int x0, int x1, int y0, int y1) {
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            if (wanted[static_cast<size_t>(y) * w + x]) return true;
    return false;
}

// All candidates of the block's pixels, column chunk by column chunk (the chunk's sums stay in the
// L1 cache); within a chunk the rows in for_weight_rows' order, so every pixel takes its candidates
// in window order.
// With a wanted-pixel mask, chunks holding no wanted pixel are skipped.
void add_block(BlockSums& bs, const FitSetup& s, const ChannelPlanes& F, const ChannelPlanes& Y,
               const BlockDistances& bd, int y0, int y1, const std::vector<uint8_t>* wanted) {
    constexpr int kChunk = 32;  // pixels: 4 rows x 32 x 36 values x 4 bytes = 18 KB
    constexpr int kDefaultUnknowns = 5;  // 1 + normal (3) + depth: the default regressors
    for (int c0 = 0; c0 < F.w; c0 += kChunk) {
        if (wanted && !any_wanted(*wanted, F.w, c0, std::min(F.w, c0 + kChunk), y0, y1)) continue;
        for (const WeightRow& row : bd.rows) {
            const int xa = std::max(row.x0, c0), xb = std::min(row.x1, c0 + kChunk);
            if (xa >= xb) continue;
            if (s.n == kDefaultUnknowns) add_row<kDefaultUnknowns>(bs, s, F, Y, row, y0, xa, xb);
            else add_row<kMaxDim>(bs, s, F, Y, row, y0, xa, xb);
        }
    }
}

// Pixel (row, x)'s fit from the block's sums, ready for neighbour candidates and the solve.
PixelFit pixel_fit(const BlockSums& bs, const FitSetup& s, int row, int x) {
    PixelFit a;
    const float* g = bs.at(row, x);
    for (int k = 0; k < s.terms; ++k) a.sums[k] = g[4 * k];
    for (int j = 0; j < s.D; ++j) a.scale[j] = g[4 * (bs.scale_at + j)];
    for (int c = 0; c < 3; ++c) a.lo[c] = g[4 * (bs.lo_at + c)], a.hi[c] = g[4 * (bs.hi_at + c)];
    return a;
}

}  // namespace

Plane regress(const Plane& y, const Plane& guide, const Plane& var, const Plane& F, const RegressionParams& p,
              int threads, const std::vector<NeighbourPlanes>& neighbours) {
    Plane out(y.w, y.h, y.c);
    const FitSetup s = fit_setup(F, p);
    const ChannelPlanes Fc = channels_of(F), Yc = channels_of(y);
    parallel_blocks(y.h, threads, [&](int y0, int y1) {
        if (p.wanted && !any_wanted(*p.wanted, y.w, 0, y.w, y0, y1)) return;
        thread_local std::vector<float> sums;
        thread_local BlockDistances distances;
        BlockSums bs(sums, y.w, y1 - y0, s);
        block_scales(bs, F, s, y0, y1, p.r, p.wanted);
        block_distances(distances, guide, var, p, y0, y1);
        add_block(bs, s, Fc, Yc, distances, y0, y1, p.wanted);
        std::vector<NeighbourTerms> caches;  // pair terms of the block's rows and their patch margin
        const float k2 = p.k * p.k;
        for (const NeighbourPlanes& nb : neighbours)
            caches.emplace_back(guide, var, nb, std::max(0, y0 - p.f), std::min(y.h, y1 + p.f), p.temporal_r, k2);
        for (int yy = y0; yy < y1; ++yy)
            for (int x = 0; x < y.w; ++x) {
                if (p.wanted && !(*p.wanted)[static_cast<size_t>(yy) * y.w + x]) continue;
                PixelFit a = pixel_fit(bs, s, yy - y0, x);
                for (size_t j = 0; j < neighbours.size(); ++j)
                    add_neighbour_candidates(a, s, guide, var, F, neighbours[j], caches[j], p, x, yy);
                solve_fit(a, s.n, out.at(x, yy));
            }
    });
    return out;
}

}  // namespace md3r::denoise_detail
