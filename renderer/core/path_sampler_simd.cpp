// renderer/core/path_sampler_simd.cpp — PathSampler::uniform2_split_all for power-of-two counts:
// four split samples per SSE2 instruction (x86-64's baseline).
//
// Integer lanes perform the scalar path's operations exactly (wrapping 32-bit multiplies, shifts,
// XORs; the float conversion of a 24-bit value and a power-of-two scale are exact), so every number
// is bit for bit the one uniform2_split returns. Only the second dimension's table lookups stay
// scalar (SSE2 has no gather).
#include "renderer/core/path_sampler.h"

#include <emmintrin.h>

#include <initializer_list>

namespace md3r {

namespace {

using namespace sobol_detail;

// Low 32 bits of a * b in each lane (SSE2 has only the 2-lane 32x32->64 multiply).
inline __m128i mul_lo(__m128i a, __m128i b) {
    const __m128i even = _mm_mul_epu32(a, b);
    const __m128i odd = _mm_mul_epu32(_mm_srli_epi64(a, 32), _mm_srli_epi64(b, 32));
    return _mm_unpacklo_epi32(_mm_shuffle_epi32(even, _MM_SHUFFLE(0, 0, 2, 0)),
                              _mm_shuffle_epi32(odd, _MM_SHUFFLE(0, 0, 2, 0)));
}

// reverse_bits lane by lane: halves, bytes, nibbles, pairs, bits.
inline __m128i reverse_bits4(__m128i x) {
    x = _mm_shufflehi_epi16(_mm_shufflelo_epi16(x, _MM_SHUFFLE(2, 3, 0, 1)), _MM_SHUFFLE(2, 3, 0, 1));
    x = _mm_or_si128(_mm_srli_epi16(x, 8), _mm_slli_epi16(x, 8));
    auto swap = [](__m128i v, int shift, uint32_t mask) {
        const __m128i m = _mm_set1_epi32(static_cast<int>(mask));
        return _mm_or_si128(_mm_and_si128(_mm_srli_epi32(v, shift), m), _mm_slli_epi32(_mm_and_si128(v, m), shift));
    };
    x = swap(x, 4, 0x0f0f0f0fu);
    x = swap(x, 2, 0x33333333u);
    return swap(x, 1, 0x55555555u);
}

// lower_bits_permutation lane by lane, one seed for all lanes.
inline __m128i lower_bits_permutation4(__m128i x, uint32_t seed) {
    x = _mm_add_epi32(x, _mm_set1_epi32(static_cast<int>(seed)));
    for (const uint32_t k : {0x6c50b47cu, 0xb82f1e52u, 0xc7afe638u, 0x8d22f6e6u})
        x = _mm_xor_si128(x, mul_lo(x, _mm_set1_epi32(static_cast<int>(k))));
    return x;
}

// to_unit lane by lane: (x >> 8) / 2^24.
inline __m128 to_unit4(__m128i x) {
    return _mm_mul_ps(_mm_cvtepi32_ps(_mm_srli_epi32(x, 8)), _mm_set1_ps(1.0f / 16777216.0f));
}

}  // namespace

void PathSampler::uniform2_split_all(uint32_t dim, uint32_t m, vec2* out) const {
    if (kind_ == SamplerKind::Independent || m < 2 || (m & (m - 1)) != 0) {
        for (uint32_t j = 0; j < m; ++j) out[j] = uniform2_split(dim, j, m);
        return;
    }
    const uint32_t ps = seeds_->pair_seed(dim >> 1), c0 = seeds_->coord_seed(dim), c1 = seeds_->coord_seed(dim + 1);
    const int shift = __builtin_ctz(m);  // reverse(s m + j) = (reverse(s) >> log2 m) | reverse(j), j < m
    const __m128i high = _mm_set1_epi32(static_cast<int>(rev_index_ >> shift));
    for (uint32_t j0 = 0; j0 < m; j0 += 4) {
        const __m128i j = _mm_setr_epi32(static_cast<int>(j0), static_cast<int>(j0 + 1), static_cast<int>(j0 + 2),
                                         static_cast<int>(j0 + 3));
        const __m128i i = reverse_bits4(lower_bits_permutation4(_mm_or_si128(high, reverse_bits4(j)), ps));
        alignas(16) uint32_t iv[4], s1[4];
        _mm_store_si128(reinterpret_cast<__m128i*>(iv), i);
        for (int l = 0; l < 4; ++l) s1[l] = sobol1_reversed(iv[l]);
        alignas(16) float x[4], y[4];
        _mm_store_ps(x, to_unit4(reverse_bits4(lower_bits_permutation4(i, c0))));
        _mm_store_ps(y, to_unit4(reverse_bits4(
                            lower_bits_permutation4(_mm_load_si128(reinterpret_cast<const __m128i*>(s1)), c1))));
        for (uint32_t l = 0; l < 4 && j0 + l < m; ++l) out[j0 + l] = {x[l], y[l]};
    }
}

}  // namespace md3r
