// renderer/core/zsobol.h — where a pixel's samples sit in a tile-wide Sobol sequence, for the
// screen-space blue-noise sampler (render.sampler = "zsobol", docs/sampling.md).
//
// The image is cut into square tiles of 2^L pixels a side. All pixels of a tile share one scrambled
// Sobol sequence (one set of PixelSeeds, keyed by the tile), and each pixel takes its own aligned
// block of it: the block's number is the pixel's place along a Z (Morton) order of the tile whose
// four children are put in a hashed order at every node. So a pixel's samples are a stratified set
// as with the per-pixel sampler, and any 2x2, 4x4, ... group of pixels shares an aligned block of
// the sequence too: their errors compensate each other, and the error image is blue noise (Ahmed
// and Wonka 2020, "Screen-space blue-noise diffusion of Monte Carlo sampling error via hierarchical
// ordering of pixels"; the hashed child order gives the isotropy). The sample index of pixel sample
// s is base + s; a block holds 2^ceil(log2(spp)) samples and every index fits 32 bits together with
// the light-sample split (PathSampler::uniform2_split: index m + j, m <= 8), which sets L.
#pragma once

#include <cstdint>

#include "renderer/core/path_sampler.h"

namespace md3r {

struct ZSobolPixel {
    uint64_t tile_key;  // the key of the tile's PixelSeeds
    uint32_t base;      // index of the pixel's first sample in the tile's sequence
};

namespace zsobol_detail {

inline int ceil_log2(uint32_t v) {
    int k = 0;
    while (k < 31 && (1u << k) < v) ++k;
    return k;
}

// The 24 orders of a node's four children.
inline constexpr uint8_t kChildOrders[24][4] = {
    {0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 1, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {0, 3, 2, 1}, {1, 0, 2, 3}, {1, 0, 3, 2},
    {1, 2, 0, 3}, {1, 2, 3, 0}, {1, 3, 0, 2}, {1, 3, 2, 0}, {2, 0, 1, 3}, {2, 0, 3, 1}, {2, 1, 0, 3}, {2, 1, 3, 0},
    {2, 3, 0, 1}, {2, 3, 1, 0}, {3, 0, 1, 2}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 1, 2, 0}, {3, 2, 0, 1}, {3, 2, 1, 0}};

}  // namespace zsobol_detail

// Bits of a pixel's block: log2 of its samples (the cap `spp`), rounded up.
inline int zsobol_sample_bits(int spp) { return zsobol_detail::ceil_log2(static_cast<uint32_t>(spp < 1 ? 1 : spp)); }

// Log2 of the tile side for a frame of `spp` samples per pixel (the cap): 6 (64x64 pixels) unless
// the samples need the bits.
inline int zsobol_tile_level(int spp) {
    constexpr int kSplitBits = 3;  // light samples per camera sample, at most 8
    const int level = (32 - kSplitBits - zsobol_sample_bits(spp)) / 2;
    return level < 0 ? 0 : (level > 6 ? 6 : level);
}

// The tile and block of pixel (x, y) of frame `frame` (x, y >= 0).
inline ZSobolPixel zsobol_pixel(uint64_t seed, int frame, int x, int y, int spp) {
    const int level = zsobol_tile_level(spp);
    const uint32_t ux = static_cast<uint32_t>(x), uy = static_cast<uint32_t>(y);
    const uint64_t tile_key = PathSampler::pixel_key(seed, frame, static_cast<int>(ux >> level),
                                                     static_cast<int>(uy >> level)) ^ 0x2545f4914f6cdd1dULL;
    uint32_t order = 0;
    for (int l = level - 1; l >= 0; --l) {
        // The node is the 2^(l+1) square holding the pixel; its identity is (l, its corner).
        const uint64_t node = (static_cast<uint64_t>(l) << 58) ^ (static_cast<uint64_t>(ux >> (l + 1)) << 29) ^
                              static_cast<uint64_t>(uy >> (l + 1));
        const uint32_t child = ((ux >> l) & 1u) | (((uy >> l) & 1u) << 1);
        const uint32_t pick = sobol_detail::hash32(tile_key, node) % 24u;
        order = (order << 2) | zsobol_detail::kChildOrders[pick][child];
    }
    return {tile_key, order << zsobol_sample_bits(spp)};
}

}  // namespace md3r
