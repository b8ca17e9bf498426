// tests/unit/core_zsobol_test.cpp — the blue-noise sampler's layout (renderer/core/zsobol.h): each
// pixel of a tile owns one aligned block of the tile's sequence, every aligned 2^k x 2^k group of
// pixels owns an aligned block too, so that the union of a 2x2 group's samples is a net (which the
// per-pixel sampler's is not), and every index fits 32 bits.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "renderer/core/path_sampler.h"
#include "renderer/core/zsobol.h"

namespace md3r {
namespace {

TEST(ZSobol, TileLevelLeavesRoomForEverySampleIndex) {
    EXPECT_EQ(zsobol_tile_level(1), 6);
    EXPECT_EQ(zsobol_tile_level(16), 6);
    EXPECT_EQ(zsobol_tile_level(1 << 17), 6);
    EXPECT_EQ(zsobol_tile_level(1 << 20), 4);
    for (int spp : {1, 3, 16, 100, 4096, 1 << 17, 1 << 20}) {
        const int level = zsobol_tile_level(spp);
        const uint64_t blocks = uint64_t{1} << (2 * level);
        const uint64_t per_block = uint64_t{1} << zsobol_detail::ceil_log2(static_cast<uint32_t>(spp));
        EXPECT_LE(blocks * per_block * 8, uint64_t{1} << 32) << spp;  // index m + j, m <= 8
    }
}

// Within a tile the blocks are a permutation of the tile's blocks, and each aligned 2^k square of
// pixels holds the blocks of one aligned run of 4^k.
TEST(ZSobol, PixelsOwnDistinctBlocksAndSquaresOwnAlignedRuns) {
    constexpr int kSpp = 16, kSide = 64;
    ASSERT_EQ(zsobol_tile_level(kSpp), 6);
    std::set<uint32_t> blocks;
    std::vector<uint32_t> order(kSide * kSide);
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            const ZSobolPixel p = zsobol_pixel(5, 2, 128 + x, 64 + y, kSpp);  // tile (2, 1)
            EXPECT_EQ(p.base % kSpp, 0u);
            EXPECT_EQ(p.tile_key, zsobol_pixel(5, 2, 128, 64, kSpp).tile_key);
            order[y * kSide + x] = p.base / kSpp;
            blocks.insert(p.base / kSpp);
        }
    EXPECT_EQ(blocks.size(), size_t{kSide * kSide});
    EXPECT_EQ(*blocks.rbegin(), uint32_t{kSide * kSide - 1});
    for (int k = 1; k <= 6; ++k) {
        const int side = 1 << k;
        for (int y0 = 0; y0 < kSide; y0 += side)
            for (int x0 = 0; x0 < kSide; x0 += side) {
                std::set<uint32_t> runs;
                for (int y = y0; y < y0 + side; ++y)
                    for (int x = x0; x < x0 + side; ++x) runs.insert(order[y * kSide + x] >> (2 * k));
                EXPECT_EQ(runs.size(), 1u) << "square " << side << " at " << x0 << "," << y0;
            }
    }
    // The order is scrambled: another frame orders the same tile differently, and not as plain Morton.
    int same = 0, morton = 0;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            same += zsobol_pixel(5, 3, 128 + x, 64 + y, kSpp).base / kSpp == order[y * kSide + x];
            uint32_t m = 0;
            for (int b = 0; b < 6; ++b) m |= (((x >> b) & 1u) << (2 * b)) | (((y >> b) & 1u) << (2 * b + 1));
            morton += m == order[y * kSide + x];
        }
    EXPECT_LT(same, kSide * kSide / 8);
    EXPECT_LT(morton, kSide * kSide / 8);
}

// Each elementary box of area 1/n holds exactly one of the n points.
bool is_net(const std::vector<vec2>& pts) {
    int m = 0;
    while ((1 << m) < static_cast<int>(pts.size())) ++m;
    for (int k = 0; k <= m; ++k) {
        std::set<int> boxes;
        for (const vec2& p : pts)
            boxes.insert(static_cast<int>(p.x * float(1 << k)) * (1 << (m - k)) + static_cast<int>(p.y * float(1 << (m - k))));
        if (static_cast<int>(boxes.size()) != static_cast<int>(pts.size())) return false;
    }
    return true;
}

// The 16 samples of each of a 2x2 group's pixels are a net, and so are their 64 together, in the
// camera pair and in a light pair's four split samples per camera sample; with the per-pixel
// sampler the union is not.
TEST(ZSobol, ATwoByTwoGroupsSamplesTogetherFormANet) {
    constexpr int kSpp = 16;
    for (const SamplerKind kind : {SamplerKind::ZSobol, SamplerKind::Sobol}) {
        std::vector<vec2> camera, light;
        for (int y = 10; y < 12; ++y)
            for (int x = 20; x < 22; ++x) {
                const ZSobolPixel b = kind == SamplerKind::ZSobol
                                          ? zsobol_pixel(1, 0, x, y, kSpp)
                                          : ZSobolPixel{PathSampler::pixel_key(1, 0, x, y), 0};
                const PixelSeeds seeds(b.tile_key);
                std::vector<vec2> own;
                for (int s = 0; s < kSpp; ++s) {
                    const PathSampler rng(kind, seeds, 1, 0, x, y, s, b.base);
                    own.push_back(rng.uniform2(0));
                    vec2 split[4];
                    rng.uniform2_split_all(PixelSeeds::kLightDims + 2, 4, split);
                    for (const vec2& u : split) light.push_back(u);
                }
                EXPECT_TRUE(is_net(own));
                camera.insert(camera.end(), own.begin(), own.end());
            }
        EXPECT_EQ(is_net(camera), kind == SamplerKind::ZSobol);
        EXPECT_EQ(is_net(light), kind == SamplerKind::ZSobol);
    }
}

}  // namespace
}  // namespace md3r
