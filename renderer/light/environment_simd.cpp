// renderer/light/environment_simd.cpp — ConstantEnvironment::sample_at_n: the cosine-weighted
// hemisphere samples of one receiving point four at a time in SSE2 lanes (x86-64's baseline).
//
// Every lane performs the very operations of the scalar path (sample_cosine_hemisphere in
// renderer/core/sampling.h, Frame::to_world, glm::normalize, cosine_hemisphere_pdf) in the same
// order, and SSE arithmetic is IEEE per lane, so each sample is bit for bit sample_at's; the batch
// only overlaps the latencies of four divisions and square roots (the light sampling's cost at a
// first hit, where render.light_samples samples share one point).
#include "renderer/light/environment.h"

#include <emmintrin.h>

#include <algorithm>
#include <cstddef>
#include <limits>

#include "renderer/core/sampling.h"

namespace md3r {

// The rows sample_at_n stores: {wi, dist} and {radiance, pdf}, 16 bytes each.
static_assert(offsetof(LightSample, wi) == 0 && offsetof(LightSample, dist) == 12 &&
              offsetof(LightSample, radiance) == 16 && offsetof(LightSample, pdf) == 28);

namespace {

struct Lanes {
    __m128 x, y, z;
};

inline __m128 select(__m128 mask, __m128 a, __m128 b) { return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b)); }
inline __m128 mul_add(__m128 a, __m128 b, __m128 c) { return _mm_add_ps(_mm_mul_ps(a, b), c); }  // (a b) + c, two roundings

// sample_cosine_hemisphere of four points (ux, uy), lane by lane.
Lanes cosine_hemisphere4(__m128 ux, __m128 uy) {
    const __m128 one = _mm_set1_ps(1.0f), two = _mm_set1_ps(2.0f), zero = _mm_setzero_ps();
    const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
    const __m128 ox = _mm_sub_ps(_mm_mul_ps(two, ux), one), oy = _mm_sub_ps(_mm_mul_ps(two, uy), one);
    const __m128 horizontal = _mm_cmpgt_ps(_mm_and_ps(ox, abs_mask), _mm_and_ps(oy, abs_mask));
    const __m128 r = select(horizontal, ox, oy), num = select(horizontal, oy, ox);
    const __m128 t = _mm_and_ps(_mm_cmpneq_ps(r, zero), _mm_div_ps(num, r));  // r != 0 ? num / r : 0
    const __m128 x = _mm_mul_ps(_mm_set1_ps(kPi / 4.0f), t), x2 = _mm_mul_ps(x, x);
    __m128 s = mul_add(x2, _mm_set1_ps(-1.0f / 5040.0f), _mm_set1_ps(1.0f / 120.0f));
    s = mul_add(x2, s, _mm_set1_ps(-1.0f / 6.0f));
    s = _mm_mul_ps(x, mul_add(x2, s, one));
    __m128 c = mul_add(x2, _mm_set1_ps(1.0f / 40320.0f), _mm_set1_ps(-1.0f / 720.0f));
    c = mul_add(x2, c, _mm_set1_ps(1.0f / 24.0f));
    c = mul_add(x2, c, _mm_set1_ps(-0.5f));
    c = mul_add(x2, c, one);
    const __m128 a = _mm_mul_ps(r, c), b = _mm_mul_ps(r, s);
    Lanes d;
    d.x = select(horizontal, a, b);
    d.y = select(horizontal, b, a);
    const __m128 rest = _mm_sub_ps(_mm_sub_ps(one, _mm_mul_ps(d.x, d.x)), _mm_mul_ps(d.y, d.y));
    d.z = _mm_sqrt_ps(_mm_max_ps(rest, zero));  // std::max(0, rest): 0 for NaN and -0 as well
    return d;
}

// normalize(frame.to_world(local)) lane by lane: (x t + y b) + z n, then v * (1 / sqrt(v.v)).
Lanes to_world_normalized(const Frame& f, const Lanes& l) {
    auto axis = [&](float t, float b, float n) {
        return _mm_add_ps(_mm_add_ps(_mm_mul_ps(l.x, _mm_set1_ps(t)), _mm_mul_ps(l.y, _mm_set1_ps(b))),
                          _mm_mul_ps(l.z, _mm_set1_ps(n)));
    };
    Lanes w{axis(f.t.x, f.b.x, f.n.x), axis(f.t.y, f.b.y, f.n.y), axis(f.t.z, f.b.z, f.n.z)};
    const __m128 len2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(w.x, w.x), _mm_mul_ps(w.y, w.y)), _mm_mul_ps(w.z, w.z));
    const __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), _mm_sqrt_ps(len2));
    return {_mm_mul_ps(w.x, inv), _mm_mul_ps(w.y, inv), _mm_mul_ps(w.z, inv)};
}

}  // namespace

void ConstantEnvironment::sample_at_n(const vec3&, const Frame& frame, const vec2* u, int count, LightSample* out) const {
    for (int first = 0; first < count; first += 4) {
        const int lanes = std::min(4, count - first);
        // The lanes are assembled in registers from scalar loads (unused ones at 0.5): a 16-byte
        // load of four scalar stores cannot be forwarded from the store buffer and stalls.
        const vec2 half(0.5f);
        const vec2* v = u + first;
        const vec2& a = v[0];
        const vec2& b = lanes > 1 ? v[1] : half;
        const vec2& c = lanes > 2 ? v[2] : half;
        const vec2& d = lanes > 3 ? v[3] : half;
        const Lanes local = cosine_hemisphere4(_mm_setr_ps(a.x, b.x, c.x, d.x), _mm_setr_ps(a.y, b.y, c.y, d.y));
        const Lanes wi = to_world_normalized(frame, local);
        // cosine_hemisphere_pdf lane by lane: z > 0 ? z / pi (as z * kInvPi) : 0 (also for NaN).
        const __m128 pdf = _mm_and_ps(_mm_cmpgt_ps(local.z, _mm_setzero_ps()), _mm_mul_ps(local.z, _mm_set1_ps(kInvPi)));
        // Each sample is written as two 16-byte rows, {wi, dist} and {radiance, pdf}, so that the
        // caller's copy of a sample (sample_direct) loads what one store wrote: reloading fields
        // stored one by one in 16-byte loads stalls store forwarding.
        __m128 w0 = wi.x, w1 = wi.y, w2 = wi.z, w3 = _mm_set1_ps(std::numeric_limits<float>::infinity());
        _MM_TRANSPOSE4_PS(w0, w1, w2, w3);
        __m128 r0 = _mm_set1_ps(radiance_.x), r1 = _mm_set1_ps(radiance_.y), r2 = _mm_set1_ps(radiance_.z), r3 = pdf;
        _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
        const __m128 wrow[4] = {w0, w1, w2, w3}, rrow[4] = {r0, r1, r2, r3};
        for (int i = 0; i < lanes; ++i) {
            LightSample& s = out[first + i];
            _mm_storeu_ps(&s.wi.x, wrow[i]);        // wi, dist = inf
            _mm_storeu_ps(&s.radiance.x, rrow[i]);  // radiance, pdf
            s.delta = false;
        }
    }
}

}  // namespace md3r
