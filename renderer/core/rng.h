// renderer/core/rng.h — counter-based deterministic random numbers.
//
// Every random number of a render is a pure function of (seed, frame, pixel x, y, sample index,
// dimension): a 64-bit key is hashed from the first five with a splitmix64/murmur-style finaliser,
// and uniform(dim) hashes the key with the dimension. No state, no thread ids, so an image is
// bit-identical for any thread count or tile size.
#pragma once

#include <cstdint>

#include "loaders/base/math.h"

namespace md3r {

// splitmix64 finaliser (bijective 64-bit mix).
inline uint64_t mix64(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// Top 24 bits → float in [0, 1) (never 1.0).
inline float bits_to_unit_float(uint64_t h) {
    return static_cast<float>(h >> 40) * (1.0f / 16777216.0f);
}

class SampleRng {
public:
    SampleRng() = default;
    explicit SampleRng(uint64_t key) : key_(key) {}
    SampleRng(uint64_t seed, int frame, int x, int y, int sample) {
        uint64_t k = mix64(seed ^ 0x6a09e667f3bcc909ULL);
        k = mix64(k ^ static_cast<uint32_t>(frame));
        k = mix64(k ^ ((static_cast<uint64_t>(static_cast<uint32_t>(x)) << 32) | static_cast<uint32_t>(y)));
        key_ = mix64(k ^ (static_cast<uint64_t>(static_cast<uint32_t>(sample)) * 0x9e3779b97f4a7c15ULL));
    }
    // Uniform float in [0, 1) for dimension `dim`.
    float uniform(uint32_t dim) const { return bits_to_unit_float(mix64(key_ + (uint64_t(dim) + 1) * 0x9e3779b97f4a7c15ULL)); }
    vec2 uniform2(uint32_t dim) const { return {uniform(dim), uniform(dim + 1)}; }
    uint64_t key() const { return key_; }

private:
    uint64_t key_ = 0;
};

}  // namespace md3r
