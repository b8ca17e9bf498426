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

#include "loaders/base/render_options.h"  // SamplerKind
#include "renderer/core/rng.h"

namespace md3r {

namespace sobol_detail {

inline uint32_t reverse_bits(uint32_t x) {
    x = __builtin_bswap32(x);  // bytes, then nibbles, pairs and bits within each byte
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    return ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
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
// direction numbers of the set bits of v placed at byte b of the index, stored bit-reversed (the
// scramble below works on reversed values, so the reversal is folded into the table).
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
                uint32_t rev = 0;
                for (int k = 0; k < 32; ++k) rev |= ((r >> k) & 1u) << (31 - k);
                t[b][x] = rev;
            }
    }
};
inline constexpr Sobol1Tables kSobol1Reversed{};
// reverse_bits(sobol1(i)).
inline uint32_t sobol1_reversed(uint32_t i) {
    const auto& t = kSobol1Reversed.t;
    return t[0][i & 0xffu] ^ t[1][(i >> 8) & 0xffu] ^ t[2][(i >> 16) & 0xffu] ^ t[3][i >> 24];
}
inline uint32_t sobol1(uint32_t i) { return reverse_bits(sobol1_reversed(i)); }

inline uint32_t hash32(uint64_t key, uint64_t v) { return static_cast<uint32_t>(mix64(key + (v + 1) * 0x9e3779b97f4a7c15ULL) >> 32); }

// 32-bit fixed point → float in [0, 1) (top 24 bits, never 1.0).
inline float to_unit(uint32_t x) { return static_cast<float>(x >> 8) * (1.0f / 16777216.0f); }

}  // namespace sobol_detail

// The scramble seeds of one pixel. Each is a pure function of (pixel key, dimension), the same for
// every sample of the pixel, so it is hashed on first use and looked up by the pixel's later
// samples. The cache covers the camera and path-vertex dimensions (below 256) and the first 256
// of the per-light range (path_tracer.cpp); other dimensions are hashed every time. One per pixel
// and thread (about 3 KB); the numbers are the same with or without it.
class PixelSeeds {
public:
    static constexpr uint32_t kLightDims = 0x20000000u;  // start of the per-light dimension range

    explicit PixelSeeds(uint64_t pixel_key) : key_(pixel_key) {}
    uint64_t key() const { return key_; }
    // Seed of the sample-index shuffle of dimension pair `pair` (dims 2 pair, 2 pair + 1).
    uint32_t pair_seed(uint32_t pair) const {
        return cached(pair, kLightDims / 2, kPairSpan, pair_, pair_valid_, key_);
    }
    // Seed of the Owen scramble of dimension `dim`.
    uint32_t coord_seed(uint32_t dim) const {
        return cached(dim, kLightDims, kCoordSpan, coord_, coord_valid_, key_ ^ 0xa5a5a5a5a5a5a5a5ULL);
    }

private:
    static constexpr uint32_t kPairSpan = 128, kCoordSpan = 256;
    template <size_t N, size_t W>
    static uint32_t cached(uint32_t v, uint32_t high_base, uint32_t span, uint32_t (&values)[N], uint64_t (&valid)[W],
                           uint64_t key) {
        uint32_t slot;
        if (v < span) slot = v;
        else if (v - high_base < span) slot = span + (v - high_base);
        else return sobol_detail::hash32(key, v);
        const uint64_t bit = 1ull << (slot & 63u);
        if (!(valid[slot >> 6] & bit)) {
            values[slot] = sobol_detail::hash32(key, v);
            valid[slot >> 6] |= bit;
        }
        return values[slot];
    }
    uint64_t key_;
    mutable uint64_t pair_valid_[2 * kPairSpan / 64] = {}, coord_valid_[2 * kCoordSpan / 64] = {};
    mutable uint32_t pair_[2 * kPairSpan], coord_[2 * kCoordSpan];
};

class PathSampler {
public:
    // The key of a pixel's streams (compute once per pixel).
    static uint64_t pixel_key(uint64_t seed, int frame, int x, int y) { return SampleRng(seed, frame, x, y, -1).key(); }

    // `seeds` belongs to pixel (x, y) (with the zsobol sampler: to its tile, and the pixel's samples
    // start at `index_base` of the tile's sequence, renderer/core/zsobol.h) and outlives the sampler.
    PathSampler(SamplerKind kind, const PixelSeeds& seeds, uint64_t seed, int frame, int x, int y, int sample,
                uint32_t index_base = 0)
        : kind_(kind), seeds_(&seeds), index_(index_base + static_cast<uint32_t>(sample)),
          rev_index_(sobol_detail::reverse_bits(index_base + static_cast<uint32_t>(sample))) {
        if (kind_ == SamplerKind::Independent) rng_ = SampleRng(seed, frame, x, y, sample);
    }

    float uniform(uint32_t dim) const {
        if (kind_ == SamplerKind::Independent) return rng_.uniform(dim);
        return coordinate(shuffled_index(dim >> 1), dim);
    }
    vec2 uniform2(uint32_t dim) const {
        if (kind_ == SamplerKind::Independent) return rng_.uniform2(dim);
        if (dim & 1u) return {uniform(dim), uniform(dim + 1)};  // straddles two pairs
        const uint32_t i = shuffled_index(dim >> 1);
        return {coordinate(i, dim), coordinate(i, dim + 1)};
    }
    // Sample j of m taken within this camera sample from the even dimension pair `dim`: Sobol
    // index s m + j, so a pixel's N camera samples draw N m points of one (0,2)-sequence (and each
    // camera sample's own m points are an aligned block of it: stratified among themselves when m
    // is a power of two). With m = 1 this is uniform2(dim). Used for several light samples at one
    // vertex (docs/sampling.md); `dim` must be even.
    vec2 uniform2_split(uint32_t dim, uint32_t j, uint32_t m) const {
        if (kind_ == SamplerKind::Independent) return rng_.uniform2(split_dim(dim, j));
        const uint32_t i = split_index(dim >> 1, j, m);
        return {coordinate(i, dim), coordinate(i, dim + 1)};
    }
    // All m of them at once: out[j] = uniform2_split(dim, j, m) for j < m, bit for bit; for m a
    // power of two the pair's seeds are looked up once and four samples are formed per SSE2
    // instruction (path_sampler_simd.cpp; the reversed index s m + j comes from the sample's).
    void uniform2_split_all(uint32_t dim, uint32_t m, vec2* out) const;
    // The first coordinate of uniform2_split(dim, j, m).
    float uniform_split(uint32_t dim, uint32_t j, uint32_t m) const {
        if (kind_ == SamplerKind::Independent) return rng_.uniform(split_dim(dim, j));
        return coordinate(split_index(dim >> 1, j, m), dim);
    }
    SamplerKind kind() const { return kind_; }

private:
    SamplerKind kind_;
    SampleRng rng_;
    const PixelSeeds* seeds_;
    uint32_t index_;      // the sample index
    uint32_t rev_index_;  // the sample index, bit-reversed

    // Independent numbers of split sample j > 0 live above every integrator dimension (< 2^31).
    static uint32_t split_dim(uint32_t dim, uint32_t j) { return j == 0 ? dim : dim ^ (0x80000000u | (j << 20)); }
    uint32_t split_index(uint32_t pair, uint32_t j, uint32_t m) const {
        using namespace sobol_detail;
        const uint32_t rev = m == 1 ? rev_index_ : reverse_bits(index_ * m + j);
        return reverse_bits(lower_bits_permutation(rev, seeds_->pair_seed(pair)));
    }

    // Shuffle: bit k of the index flips by a function of its bits above k, so the first 2^m
    // samples are one aligned block of 2^m Sobol points (a (0,m,2)-net), in a random order. This
    // is owen_scramble(index, seed) with the inner reversal precomputed.
    uint32_t shuffled_index(uint32_t pair) const {
        using namespace sobol_detail;
        return reverse_bits(lower_bits_permutation(rev_index_, seeds_->pair_seed(pair)));
    }
    // owen_scramble(sobol_d(i), seed): the scramble reverses its input, which undoes sobol0's
    // reversal and is folded into sobol1's table.
    float coordinate(uint32_t i, uint32_t dim) const {
        using namespace sobol_detail;
        const uint32_t reversed = (dim & 1u) ? sobol1_reversed(i) : i;
        return to_unit(reverse_bits(lower_bits_permutation(reversed, seeds_->coord_seed(dim))));
    }
};

}  // namespace md3r
