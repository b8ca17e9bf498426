// renderer/core/path_sampler.h — the random numbers of one camera sample: a low-discrepancy
// Owen-scrambled Sobol sampler (default) or independent hashed numbers (SampleRng, for tests).
//
// Sobol mode: dimensions come in pairs (2k, 2k + 1). Each pair of pixel p is its own randomisation
// of the first two Sobol dimensions (a (0,2)-sequence): the sample index is shuffled by a nested
// uniform scramble keyed by (p, pair), and each coordinate is Owen-scrambled with its own key, by
// hashing in reversed bit order (Burley 2020, "Practical hash-based Owen scrambling"; Laine and
// Karras 2011). So within a pixel the first N samples of every pair are stratified in 2D for any
// N (perfectly for powers of two), pairs and pixels are decorrelated, and every number is still a
// pure function of (seed, frame, pixel, sample index, dimension): bit-identical for any thread
// count. The integrator's dimension layout (path_tracer.cpp) puts every 2D decision on an even
// dimension. Sample indices past 2^32 wrap (far beyond any spp limit).
#pragma once

#include <cstdint>

#include "renderer/core/rng.h"

namespace md3r {

enum class SamplerKind : uint8_t { Sobol, Independent };

namespace sobol_detail {

inline uint32_t reverse_bits(uint32_t x) {
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
    return (x >> 16) | (x << 16);
}

// A bijection of 32-bit words in which each bit depends only on the bits below it (multiplication
// by even constants carries upwards only): applied to bit-reversed values it is an Owen scramble.
inline uint32_t lower_bits_permutation(uint32_t x, uint32_t seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

// Nested uniform (Owen) scramble of a value whose most significant bit is the coarsest digit: each
// bit flips by a function of the bits above it.
inline uint32_t owen_scramble(uint32_t x, uint32_t seed) {
    return reverse_bits(lower_bits_permutation(reverse_bits(x), seed));
}

// First two Sobol dimensions of index i (bit 31 = the coarsest digit).
inline uint32_t sobol0(uint32_t i) { return reverse_bits(i); }
// The second dimension's generator matrix applied byte by byte: table[b][v] is the XOR of the
// direction numbers of the set bits of v placed at byte b of the index.
struct Sobol1Tables {
    uint32_t t[4][256];
    constexpr Sobol1Tables() : t{} {
        uint32_t dir[32] = {};
        uint32_t v = 1u << 31;
        for (int k = 0; k < 32; ++k, v ^= v >> 1) dir[k] = v;
        for (int b = 0; b < 4; ++b)
            for (int x = 0; x < 256; ++x) {
                uint32_t r = 0;
                for (int k = 0; k < 8; ++k)
                    if (x & (1 << k)) r ^= dir[8 * b + k];
                t[b][x] = r;
            }
    }
};
inline constexpr Sobol1Tables kSobol1{};
inline uint32_t sobol1(uint32_t i) {
    return kSobol1.t[0][i & 0xffu] ^ kSobol1.t[1][(i >> 8) & 0xffu] ^ kSobol1.t[2][(i >> 16) & 0xffu] ^
           kSobol1.t[3][i >> 24];
}

inline uint32_t hash32(uint64_t key, uint64_t v) { return static_cast<uint32_t>(mix64(key + (v + 1) * 0x9e3779b97f4a7c15ULL) >> 32); }

// 32-bit fixed point → float in [0, 1) (top 24 bits, never 1.0).
inline float to_unit(uint32_t x) { return static_cast<float>(x >> 8) * (1.0f / 16777216.0f); }

}  // namespace sobol_detail

class PathSampler {
public:
    // The key of a pixel's streams (compute once per pixel).
    static uint64_t pixel_key(uint64_t seed, int frame, int x, int y) { return SampleRng(seed, frame, x, y, -1).key(); }

    PathSampler(SamplerKind kind, uint64_t seed, int frame, int x, int y, int sample)
        : PathSampler(kind, pixel_key(seed, frame, x, y), seed, frame, x, y, sample) {}
    PathSampler(SamplerKind kind, uint64_t pixel_key, uint64_t seed, int frame, int x, int y, int sample)
        : kind_(kind), pixel_key_(pixel_key), index_(static_cast<uint32_t>(sample)) {
        if (kind_ == SamplerKind::Independent) rng_ = SampleRng(seed, frame, x, y, sample);
    }

    float uniform(uint32_t dim) const {
        if (kind_ == SamplerKind::Independent) return rng_.uniform(dim);
        const uint32_t i = shuffled_index(dim >> 1);
        return coordinate(i, dim);
    }
    vec2 uniform2(uint32_t dim) const {
        if (kind_ == SamplerKind::Independent) return rng_.uniform2(dim);
        if (dim & 1u) return {uniform(dim), uniform(dim + 1)};  // straddles two pairs
        const uint32_t i = shuffled_index(dim >> 1);
        return {coordinate(i, dim), coordinate(i, dim + 1)};
    }
    SamplerKind kind() const { return kind_; }

private:
    SamplerKind kind_;
    SampleRng rng_;
    uint64_t pixel_key_;
    uint32_t index_;

    // Shuffle: bit k of the index flips by a function of its bits above k, so the first 2^m
    // samples are one aligned block of 2^m Sobol points (a (0,m,2)-net), in a random order.
    uint32_t shuffled_index(uint32_t pair) const {
        return sobol_detail::owen_scramble(index_, sobol_detail::hash32(pixel_key_, pair));
    }
    float coordinate(uint32_t i, uint32_t dim) const {
        using namespace sobol_detail;
        const uint32_t v = (dim & 1u) ? sobol1(i) : sobol0(i);
        return to_unit(owen_scramble(v, hash32(pixel_key_ ^ 0xa5a5a5a5a5a5a5a5ULL, dim)));
    }
};

}  // namespace md3r
