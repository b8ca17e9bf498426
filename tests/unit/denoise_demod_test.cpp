// The denoiser's demodulation inside surfaces (renderer/denoise/denoise.cpp divisor_of): a texture
// with a near-black channel (the small interior eps keeps its demodulated values from following the
// texture), texture noise shared by the colour and albedo halves (the raw albedo costs nothing), and
// a half-covered row next to background, where the prefiltered albedo and the larger eps stay, and a
// horizon whose coverage ramps along the row, where the undemodulated fit is taken.
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <iostream>
#include <random>

#include "renderer/denoise/denoise.h"
#include "tests/unit/denoise_test_metrics.h"

namespace md3r {
namespace {

using test::rmse;
using Rgb = std::array<float, 3>;

// A w x h frame of a flat surface (normal (0, 1, 0), depth 1) whose albedo half k at (x, y) is
// true_albedo(x, y) * (1 + t), t ~ N(0, texture_noise^2) (the half's samples saw more or less of
// the texture), colour half k = albedo half k * (shade(x) + N(0, sigma^2)) (the irradiance
// estimate's noise, as in a Lambertian render); truth = true_albedo * shade.
struct Frame {
    DenoiseInput in;
    std::vector<float> truth;
};

Frame make(int w, int h, const std::function<Rgb(int, int)>& true_albedo, float texture_noise, float sigma,
           unsigned seed) {
    Frame f;
    f.in.width = w;
    f.in.height = h;
    const size_t n = static_cast<size_t>(w) * h;
    std::mt19937 rng(seed);
    std::normal_distribution<float> noise(0.0f, sigma), tex(0.0f, texture_noise);
    for (int k = 0; k < 2; ++k) {
        f.in.color[k].resize(n * 3);
        f.in.albedo[k].resize(n * 3);
        f.in.normal[k].assign(n * 3, 0.0f);
        for (size_t i = 0; i < n; ++i) f.in.normal[k][i * 3 + 1] = 1.0f;
    }
    f.in.depth.assign(n, 1.0f);
    f.truth.resize(n * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const Rgb a = true_albedo(x, y);
            const float shade = 0.3f + 0.6f * static_cast<float>(x) / static_cast<float>(w - 1);
            for (int k = 0; k < 2; ++k) {
                const float t = 1.0f + tex(rng);  // the half's samples saw more or less of the texture
                for (int c = 0; c < 3; ++c) {
                    const size_t j = (static_cast<size_t>(y) * w + x) * 3 + c;
                    f.in.albedo[k][j] = std::max(0.0f, a[c] * t);
                    f.in.color[k][j] = f.in.albedo[k][j] * (shade + noise(rng));
                }
            }
            for (int c = 0; c < 3; ++c) f.truth[(static_cast<size_t>(y) * w + x) * 3 + c] = a[c] * shade;
        }
    return f;
}

std::vector<float> raw_of(const DenoiseInput& in) {
    std::vector<float> r(in.color[0].size());
    for (size_t i = 0; i < r.size(); ++i) r[i] = 0.5f * (in.color[0][i] + in.color[1][i]);
    return r;
}

DenoiseOptions old_demodulation() {  // before the fourth round: prefiltered albedo + 0.01 everywhere
    DenoiseOptions o;
    o.demod_raw_albedo = false;
    return o;
}

// RMSE against the truth of the raw mean, the denoised frame and the frame denoised the old way.
struct Errors {
    double raw = 0.0, now = 0.0, before = 0.0;
};

Errors errors_of(const Frame& f, const char* what) {
    auto now = denoise(f.in);
    auto before = denoise(f.in, old_demodulation());
    EXPECT_TRUE(now && before);
    if (!now || !before) return {};
    const int w = f.in.width;
    const Errors e{rmse(raw_of(f.in), f.truth, w), rmse(now->color, f.truth, w), rmse(before->color, f.truth, w)};
    std::cout << "[ measured ] " << what << ": RMSE raw " << e.raw << " denoised " << e.now << " (before " << e.before
              << ")\n";
    return e;
}

// A w x h texture of independent uniform values: channel c in [lo[c], hi[c]].
std::vector<Rgb> random_texture(int w, int h, const Rgb& lo, const Rgb& hi) {
    std::mt19937 rng(3);
    std::vector<Rgb> t(static_cast<size_t>(w) * h);
    for (Rgb& v : t)
        for (int c = 0; c < 3; ++c) v[c] = std::uniform_real_distribution<float>(lo[c], hi[c])(rng);
    return t;
}

TEST(DenoiseDemod, NearBlackChannelOfATextureIsFilteredAcrossTheTexture) {
    // The teal parts of a skin: red albedo varying per pixel in [0, 0.03] (close enough for the
    // albedo kernel), green and blue flat. With eps 0.01 the demodulated red a / (a + eps) L swings
    // between 0 and 0.75 L, which the patch distance (over all channels) reads as detail.
    const std::vector<Rgb> texture = random_texture(64, 48, {0.0f, 0.5f, 0.6f}, {0.03f, 0.5f, 0.6f});
    const Frame f = make(64, 48, [&](int x, int y) { return texture[static_cast<size_t>(y) * 64 + x]; }, 0.0f, 0.1f, 5);
    const Errors e = errors_of(f, "near-black texture channel");
    const double raw = e.raw, a = e.now, b = e.before;
    // Measured 2.6x less error than raw, 0.49x the old demodulation's (2.5x / 0.7x demanded).
    EXPECT_LT(a, raw / 2.5);
    EXPECT_LT(a, 0.7 * b) << "the interior eps must help on a near-black channel";
}

TEST(DenoiseDemod, TextureNoiseSharedByColourAndAlbedoIsNoWorse) {
    // A random per-pixel texture whose halves each saw it with 3 % error, the colour's too. Here the
    // albedo prefilter hardly blurs (the texture's steps are larger than its noise), so the raw
    // albedo's gain on bench-still (a prefilter that blurs a minified skin) does not show: measured
    // 0.99x the old demodulation's error. A guard that the raw divisor costs nothing (<= 1.005x).
    const std::vector<Rgb> texture = random_texture(64, 48, {0.2f, 0.2f, 0.2f}, {0.8f, 0.8f, 0.8f});
    const Frame f = make(64, 48, [&](int x, int y) { return texture[static_cast<size_t>(y) * 64 + x]; }, 0.03f, 0.05f, 9);
    const Errors e = errors_of(f, "shared texture noise");
    const double raw = e.raw, a = e.now, b = e.before;
    EXPECT_LT(a, 1.005 * b);
    EXPECT_LT(a, raw / 1.25);
}

TEST(DenoiseDemod, AHalfCoveredRowNextToBackgroundKeepsItsError) {
    // Rows 0-9 background (depth 1e10, albedo 0, colour 1), row 10 half covered (albedo 0.25,
    // colour 0.5 + half the surface's), noisy; the pixels of row 10 see background in their 3x3, so
    // they keep the prefiltered albedo + 0.01: their error stays that of the old demodulation (within
    // 3 %; the interior rows below change, and the filter's window reaches row 10).
    Frame f = make(64, 48, [](int, int) { return Rgb{0.5f, 0.5f, 0.5f}; }, 0.0f, 0.05f, 13);
    for (int k = 0; k < 2; ++k)
        for (size_t i = 0; i < 11 * 64; ++i) {
            const bool half = i >= 10 * 64;
            for (int c = 0; c < 3; ++c) {
                f.in.albedo[k][i * 3 + c] = half ? 0.25f : 0.0f;
                f.in.color[k][i * 3 + c] = half ? 0.5f + 0.5f * f.in.color[k][i * 3 + c] : 1.0f;
                if (k == 0) f.truth[i * 3 + c] = half ? 0.5f + 0.5f * f.truth[i * 3 + c] : 1.0f;
            }
            if (!half) f.in.depth[i] = 1e10f;
        }
    auto now = denoise(f.in);
    auto before = denoise(f.in, old_demodulation());
    ASSERT_TRUE(now && before);
    auto row10 = [&](const std::vector<float>& v) {
        const std::vector<float> a(v.begin() + 10 * 64 * 3, v.begin() + 11 * 64 * 3),
            t(f.truth.begin() + 10 * 64 * 3, f.truth.begin() + 11 * 64 * 3);
        return rmse(a, t, 64);
    };
    const double raw = row10(raw_of(f.in)), a = row10(now->color), b = row10(before->color);
    std::cout << "[ measured ] half-covered row: RMSE raw " << raw << " denoised " << a << " (before " << b << ")\n";
    EXPECT_LT(a, 1.03 * b);
    EXPECT_LT(a, raw);
}

TEST(DenoiseDemod, AHorizonWhoseCoverageRampsAlongTheRowIsFittedUndemodulated) {
    // bench-still's horizon: background above (depth 1e10, albedo 0, colour 1), ground below (albedo
    // 0.5, colour 0.45), and between them one row whose coverage ramps from 5 % to 95 % along it, so
    // its albedo (0.5 x coverage) and colour (a mix of ground and sky) differ pixel by pixel. Colour
    // over that albedo varies 19-fold along the row; the colour itself only from 0.97 to 0.48. The
    // row's pixels see background in their 3x3, so the colour's own fit replaces the demodulated one.
    // Measured 0.66x the demodulated fit's error there (0.0128 against 0.0193; raw 0.0223).
    const int w = 64, h = 40;
    Frame f = make(w, h, [](int, int) { return Rgb{0.5f, 0.5f, 0.5f}; }, 0.0f, 0.0f, 17);
    std::mt19937 rng(23);
    std::normal_distribution<float> noise(0.0f, 0.03f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = static_cast<size_t>(y) * w + x;
            const float cov = y < 10 ? 0.0f : (y == 10 ? 0.05f + 0.9f * static_cast<float>(x) / (w - 1) : 1.0f);
            const float truth = cov * 0.45f + (1.0f - cov) * 1.0f;
            if (y < 10) f.in.depth[i] = 1e10f;
            for (int c = 0; c < 3; ++c) {
                f.truth[i * 3 + c] = truth;
                for (int k = 0; k < 2; ++k) {
                    f.in.albedo[k][i * 3 + c] = 0.5f * cov;
                    f.in.color[k][i * 3 + c] = y < 10 ? 1.0f : truth + noise(rng);
                }
            }
        }
    DenoiseOptions demodulated;
    demodulated.raw_fit_at_background = false;
    auto now = denoise(f.in);
    auto before = denoise(f.in, demodulated);
    ASSERT_TRUE(now && before);
    auto row10 = [&](const std::vector<float>& v) {
        const std::vector<float> a(v.begin() + 10 * w * 3, v.begin() + 11 * w * 3),
            t(f.truth.begin() + 10 * w * 3, f.truth.begin() + 11 * w * 3);
        return rmse(a, t, w);
    };
    const double raw = row10(raw_of(f.in)), a = row10(now->color), b = row10(before->color);
    std::cout << "[ measured ] horizon row: RMSE raw " << raw << " denoised " << a << " (demodulated " << b << ")\n";
    EXPECT_LT(a, 0.8 * b);
    EXPECT_LT(a, raw);
}

}  // namespace
}  // namespace md3r
