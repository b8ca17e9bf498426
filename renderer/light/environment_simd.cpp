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

#include "renderer/core/sampling.h"

namespace md3r {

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
        alignas(16) float ux[4] = {0.5f, 0.5f, 0.5f, 0.5f}, uy[4] = {0.5f, 0.5f, 0.5f, 0.5f};
        for (int i = 0; i < lanes; ++i) {
            ux[i] = u[first + i].x;
            uy[i] = u[first + i].y;
        }
        const Lanes local = cosine_hemisphere4(_mm_load_ps(ux), _mm_load_ps(uy));
        const Lanes wi = to_world_normalized(frame, local);
        alignas(16) float x[4], y[4], z[4], lz[4];
        _mm_store_ps(x, wi.x);
        _mm_store_ps(y, wi.y);
        _mm_store_ps(z, wi.z);
        _mm_store_ps(lz, local.z);
        for (int i = 0; i < lanes; ++i) {
            LightSample& s = out[first + i];
            s = LightSample{};
            s.wi = vec3(x[i], y[i], z[i]);
            s.radiance = radiance_;
            s.pdf = cosine_hemisphere_pdf(lz[i]);
        }
    }
}

}  // namespace md3r
