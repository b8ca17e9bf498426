// tests/unit/texture_mip_test.cpp — MIP pyramid, bilinear/trilinear lookups, wrap addressing,
// straight alpha, LOD selection, constant textures and alpha masks.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "renderer/texture/texture.h"

namespace md3r {
namespace {

ImageRGBA make_image(int w, int h, const std::function<vec4(int, int)>& f) {
    ImageRGBA img;
    img.width = w;
    img.height = h;
    img.pixels.resize(4 * static_cast<size_t>(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const vec4 v = f(x, y);
            float* p = img.at(x, y);
            p[0] = v.r; p[1] = v.g; p[2] = v.b; p[3] = v.a;
        }
    return img;
}

ImageRGBA checker(int w, int h) {
    return make_image(w, h, [](int x, int y) { return ((x + y) & 1) ? vec4(1.0f) : vec4(0.0f, 0.0f, 0.0f, 1.0f); });
}

void expect_vec4_near(const vec4& a, const vec4& b, float tol, const char* what = "") {
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], tol) << what << " component " << c;
}

TEST(TextureMip, LevelCountReachesOneByOne) {
    auto t = Texture::create(checker(256, 64));
    EXPECT_EQ(t->levels(), 9);
    EXPECT_EQ(t->level_width(1), 128);
    EXPECT_EQ(t->level_height(1), 32);
    EXPECT_EQ(t->level_width(8), 1);
    EXPECT_EQ(t->level_height(8), 1);
    auto npot = Texture::create(checker(5, 3));
    EXPECT_EQ(npot->levels(), 3);  // 5x3, 2x1, 1x1
    EXPECT_EQ(npot->level_width(1), 2);
    EXPECT_EQ(npot->level_height(1), 1);
    EXPECT_EQ(Texture::create(checker(1, 1))->levels(), 1);
}

TEST(TextureMip, ConstantImageStaysConstantAtEveryLevel) {
    const vec4 c(0.3f, 0.6f, 0.9f, 0.7f);
    auto t = Texture::create(make_image(12, 7, [&](int, int) { return c; }));
    for (int l = 0; l < t->levels(); ++l)
        for (float s : {0.0f, 0.13f, 0.5f, 0.97f})
            expect_vec4_near(t->sample_lod(vec2(s, 1.0f - s), static_cast<float>(l) + 0.25f), c, 1e-5f);
}

TEST(TextureMip, CheckerAveragesToHalfAtCoarsestLevelAndLargeFootprint) {
    auto t = Texture::create(checker(8, 8));
    const vec4 grey(0.5f, 0.5f, 0.5f, 1.0f);
    expect_vec4_near(t->sample_lod(vec2(0.3f, 0.6f), static_cast<float>(t->levels() - 1)), grey, 1e-6f);
    expect_vec4_near(t->sample(vec2(0.1f, 0.2f), vec2(1.0f, 0.0f), vec2(0.0f, 1.0f)), grey, 1e-6f);
    // Level 1 of a 1-texel checker is already uniform grey.
    expect_vec4_near(t->sample_lod(vec2(0.77f, 0.01f), 1.0f), grey, 1e-6f);
    // Zero derivatives: level 0, a texel centre is pure black or white.
    EXPECT_FLOAT_EQ(t->sample(vec2(0.5f / 8, 0.5f / 8)).r, 0.0f);
    EXPECT_FLOAT_EQ(t->sample(vec2(1.5f / 8, 0.5f / 8)).r, 1.0f);
}

TEST(TextureMip, NonPowerOfTwoUsesExactAreaAverage) {
    // 5x5 checker with white where x+y is odd: 12 of 25 texels are white.
    auto t = Texture::create(checker(5, 5));
    EXPECT_NEAR(t->sample_lod(vec2(0.5f), 10.0f).r, 12.0f / 25.0f, 1e-6f);
    EXPECT_NEAR(t->average().r, 12.0f / 25.0f, 1e-6f);
    // 3x1 ramp 0, 0.3, 0.9: level 1 is one texel of the mean 0.4.
    auto ramp = Texture::create(make_image(3, 1, [](int x, int) {
        const float v[3] = {0.0f, 0.3f, 0.9f};
        return vec4(v[x], v[x], v[x], 1.0f);
    }));
    ASSERT_EQ(ramp->levels(), 2);
    EXPECT_NEAR(ramp->sample_lod(vec2(0.2f, 0.5f), 1.0f).g, 0.4f, 1e-6f);
}

TEST(TextureBilinear, ExactAtTexelCentresAndLinearBetween) {
    auto value = [](int x, int y) { return vec4(0.1f * x, 0.05f * y, 0.01f * (x * y), 1.0f); };
    auto t = Texture::create(make_image(6, 4, value));
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 6; ++x)
            expect_vec4_near(t->sample(vec2((x + 0.5f) / 6, (y + 0.5f) / 4)), value(x, y), 1e-6f);
    // Halfway between texel (1,2) and (2,2), a quarter of the way to (1,3).
    const vec4 expect = 0.75f * (0.5f * value(1, 2) + 0.5f * value(2, 2)) + 0.25f * (0.5f * value(1, 3) + 0.5f * value(2, 3));
    expect_vec4_near(t->sample(vec2(2.0f / 6, 2.75f / 4)), expect, 1e-6f);
}

TEST(TextureBilinear, WrapAddressing) {
    auto value = [](int x, int y) { return vec4(0.1f * x + 0.02f * y, 0.5f, 0.0f, 1.0f); };
    auto t = Texture::create(make_image(8, 4, value));
    expect_vec4_near(t->sample(vec2(1.25f, 0.4f)), t->sample(vec2(0.25f, 0.4f)), 1e-5f);
    expect_vec4_near(t->sample(vec2(-0.75f, 0.4f)), t->sample(vec2(0.25f, 0.4f)), 1e-5f);
    expect_vec4_near(t->sample(vec2(0.3f, 3.1f)), t->sample(vec2(0.3f, 0.1f)), 1e-5f);
    // s = 0 lies between the last and the first column: their average.
    expect_vec4_near(t->sample(vec2(0.0f, 0.5f / 4)), 0.5f * (value(7, 0) + value(0, 0)), 1e-6f);
    // Non-finite coordinates do not crash and give a valid texel.
    const vec4 nan = t->sample(vec2(NAN, INFINITY));
    EXPECT_TRUE(std::isfinite(nan.r));
}

TEST(TextureAlpha, ColourSurvivesAlphaZeroAndChannelsFilterOnTheirOwn) {
    // Uniform colour with alpha 0.25: filtered results keep the colour exactly.
    auto t = Texture::create(make_image(4, 4, [](int, int) { return vec4(0.8f, 0.2f, 0.4f, 0.25f); }));
    expect_vec4_near(t->sample(vec2(0.4f, 0.4f)), vec4(0.8f, 0.2f, 0.4f, 0.25f), 1e-6f);
    expect_vec4_near(t->sample_lod(vec2(0.4f, 0.4f), 1.5f), vec4(0.8f, 0.2f, 0.4f, 0.25f), 1e-6f);
    EXPECT_TRUE(t->has_alpha());
    // Half the texels transparent red, half opaque green: colour and alpha filter each on its own,
    // as GL does (the material decides what alpha means), so the mean colour is the texels' mean.
    auto mixed = Texture::create(make_image(4, 4, [](int x, int y) {
        return ((x + y) & 1) ? vec4(0.0f, 1.0f, 0.0f, 1.0f) : vec4(1.0f, 0.0f, 0.0f, 0.0f);
    }));
    const vec4 coarse = mixed->sample_lod(vec2(0.5f), 2.0f);
    expect_vec4_near(coarse, vec4(0.5f, 0.5f, 0.0f, 0.5f), 1e-6f);
    // A texel of alpha 0 keeps its colour (team skins are alpha 0 on most texels and drawn opaque).
    const vec4 clear = mixed->sample(vec2(0.5f / 4, 0.5f / 4));
    expect_vec4_near(clear, vec4(1.0f, 0.0f, 0.0f, 0.0f), 0.0f);
    EXPECT_NEAR(mixed->average().r, 0.5f, 1e-6f);
    EXPECT_FALSE(Texture::create(checker(2, 2))->has_alpha());
}

TEST(TextureLod, LongerDerivativeInLevelZeroTexelsPicksTheLevel) {
    auto t = Texture::create(checker(64, 16));
    EXPECT_FLOAT_EQ(t->lod(vec2(0.0f), vec2(0.0f)), 0.0f);
    EXPECT_FLOAT_EQ(t->lod(vec2(4.0f / 64, 0.0f), vec2(0.0f, 1.0f / 16)), 2.0f);   // 4 texels vs 1
    EXPECT_FLOAT_EQ(t->lod(vec2(1.0f / 64, 0.0f), vec2(0.0f, 8.0f / 16)), 3.0f);   // t direction longer
    EXPECT_NEAR(t->lod(vec2(3.0f / 64, 4.0f / 16), vec2(0.0f)), std::log2(5.0f), 1e-6f);  // vector length
    EXPECT_FLOAT_EQ(t->lod(vec2(0.5f / 64, 0.0f), vec2(0.0f)), 0.0f);             // magnification: level 0
    // Trilinear: halfway between level 1 and 2 averages the two bilinear lookups.
    auto ramp = Texture::create(make_image(8, 8, [](int x, int) { return vec4(x / 7.0f, 0, 0, 1); }));
    const vec2 st(0.3f, 0.6f);
    const float mid = ramp->sample_lod(st, 1.5f).r;
    EXPECT_NEAR(mid, 0.5f * (ramp->sample_lod(st, 1.0f).r + ramp->sample_lod(st, 2.0f).r), 1e-6f);
}

TEST(TextureConstant, IsOneTexelEverywhere) {
    auto t = Texture::constant(vec4(0.2f, 0.4f, 0.6f, 1.0f));
    EXPECT_EQ(t->width(), 1);
    EXPECT_EQ(t->levels(), 1);
    EXPECT_FALSE(t->has_alpha());
    expect_vec4_near(t->sample(vec2(0.9f, -3.2f), vec2(0.5f), vec2(0.1f)), vec4(0.2f, 0.4f, 0.6f, 1.0f), 1e-6f);
    EXPECT_NEAR(t->average().b, 0.6f, 1e-6f);
    auto half = Texture::constant(vec4(1.0f, 0.0f, 0.0f, 0.5f));
    EXPECT_TRUE(half->has_alpha());
    expect_vec4_near(half->sample(vec2(0.1f)), vec4(1.0f, 0.0f, 0.0f, 0.5f), 1e-6f);
}

TEST(TextureAlphaMask, QuantisesAlphaAndThresholds) {
    const float alphas[4] = {0.0f, 127.0f / 255.0f, 0.5f, 1.0f};
    auto img = make_image(4, 2, [&](int x, int y) { return vec4(1.0f, 1.0f, 1.0f, y == 0 ? alphas[x] : 1.0f - alphas[x]); });
    AlphaMask m = make_alpha_mask(img, AlphaMask::Func::GE128);
    ASSERT_EQ(m.width, 4);
    ASSERT_EQ(m.height, 2);
    ASSERT_EQ(m.alpha.size(), 8u);
    EXPECT_EQ(m.alpha[0], 0);
    EXPECT_EQ(m.alpha[1], 127);
    EXPECT_EQ(m.alpha[2], 128);  // round(127.5)
    EXPECT_EQ(m.alpha[3], 255);
    EXPECT_EQ(m.alpha[4], 255);  // row 1 (second row from the top) is the complement
    EXPECT_EQ(m.alpha[7], 0);
    // Thresholds through AlphaMask::passes at texel centres (row 0 = t near 0).
    auto centre = [](int x, int y) { return vec2((x + 0.5f) / 4, (y + 0.5f) / 2); };
    EXPECT_FALSE(m.passes(centre(1, 0).x, centre(1, 0).y));  // 127 < 128
    EXPECT_TRUE(m.passes(centre(2, 0).x, centre(2, 0).y));   // 128 >= 128
    AlphaMask gt0 = make_alpha_mask(img, AlphaMask::Func::GT0);
    EXPECT_FALSE(gt0.passes(centre(0, 0).x, centre(0, 0).y));
    EXPECT_TRUE(gt0.passes(centre(1, 0).x, centre(1, 0).y));
    AlphaMask lt = make_alpha_mask(img, AlphaMask::Func::LT128);
    EXPECT_TRUE(lt.passes(centre(1, 0).x, centre(1, 0).y));
    EXPECT_FALSE(lt.passes(centre(3, 0).x, centre(3, 0).y));
    EXPECT_TRUE(make_alpha_mask(ImageRGBA{}, AlphaMask::Func::GE128).alpha.empty());
}

}  // namespace
}  // namespace md3r
