// Synthetic images with known noise through the denoiser (renderer/denoise): a flat field, a step
// edge, a textured ramp with its albedo, a noisy row beside an exact region (the horizon),
// zero-variance and black inputs, bad input, and bit-identical results for any thread count. Each
// half-buffer gets independent Gaussian noise of known sigma.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <random>

#include "renderer/denoise/denoise.h"
#include "tests/unit/denoise_test_metrics.h"

namespace md3r {
namespace {

using test::all_finite;
using test::rmse;

using Fn = std::function<float(int, int)>;

struct Synthetic {
    DenoiseInput in;
    std::vector<float> truth;  // 3/pixel
};

// truth(x, y) = albedo(x, y) * shade(x, y) on all three channels; each half adds N(0, sigma^2)
// noise (seeded); albedo halves are exact (a flat first hit), normal (0, 1, 0), depth 1.
Synthetic make(int w, int h, const Fn& albedo, const Fn& shade, float sigma, unsigned seed = 7) {
    Synthetic s;
    s.in.width = w;
    s.in.height = h;
    const size_t n = static_cast<size_t>(w) * h;
    std::mt19937 rng(seed);
    std::normal_distribution<float> noise(0.0f, sigma);
    for (int k = 0; k < 2; ++k) {
        s.in.color[k].resize(n * 3);
        s.in.albedo[k].resize(n * 3);
        s.in.normal[k].assign(n * 3, 0.0f);
    }
    s.truth.resize(n * 3);
    s.in.depth.assign(n, 1.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                const size_t j = (static_cast<size_t>(y) * w + x) * 3 + c;
                const float a = albedo(x, y);
                s.truth[j] = a * shade(x, y);
                for (int k = 0; k < 2; ++k) {
                    s.in.color[k][j] = s.truth[j] + (sigma > 0.0f ? noise(rng) : 0.0f);
                    s.in.albedo[k][j] = a;
                    s.in.normal[k][j] = c == 1 ? 1.0f : 0.0f;
                }
            }
    return s;
}

std::vector<float> raw_of(const DenoiseInput& in) {
    std::vector<float> r(in.color[0].size());
    for (size_t i = 0; i < r.size(); ++i) r[i] = 0.5f * (in.color[0][i] + in.color[1][i]);
    return r;
}

Fn constant(float v) {
    return [v](int, int) { return v; };
}

TEST(Denoise, FlatFieldNoiseFallsByFactor) {
    const Synthetic s = make(64, 48, constant(1.0f), constant(0.5f), 0.1f);
    auto out = denoise(s.in);
    ASSERT_TRUE(out) << out.error().str();
    const double raw = rmse(raw_of(s.in), s.truth, 64), den = rmse(out->color, s.truth, 64);
    // Raw: 0.1 / sqrt(2) = 0.071. A 9x9 window of equal weights averages 81 pixels (up to 9x less
    // noise; fewer at the borders, where the window is cut, and the error blend gives some noise
    // back; the coarse scales average wider); measured 11.1x, demand 4x.
    std::cout << "[ measured ] flat field RMSE raw " << raw << " denoised " << den << " (" << raw / den << "x)\n";
    EXPECT_NEAR(raw, 0.0707, 0.005);
    EXPECT_LT(den, raw / 4.0) << "raw " << raw << " denoised " << den;
}

// Where the filter is unbiased (a flat field) the error blend should hand back little noise. Its
// estimate of the filtered error is a small difference of two noisy box sums, so some comes back
// anyway. The output averages the two filtered halves, whose noise is independent, so its error is
// half of one filtered half's, which is what the blend weighs against the noisy value's
// (denoise.cpp, blend_weights). Weighing one half's error instead: measured 2.22x the unblended
// output's error, against 1.55x now; demand at most 1.8x.
TEST(Denoise, OnAFlatFieldTheBlendGivesBackLittleNoise) {
    const Synthetic s = make(64, 48, constant(1.0f), constant(0.5f), 0.1f);
    DenoiseOptions no_blend;
    no_blend.blend = false;
    auto blended = denoise(s.in), filtered = denoise(s.in, no_blend);
    ASSERT_TRUE(blended && filtered);
    const double b = rmse(blended->color, s.truth, 64), f = rmse(filtered->color, s.truth, 64);
    std::cout << "[ measured ] flat field RMSE blended " << b << " filtered only " << f << " (" << b / f << "x)\n";
    EXPECT_LT(b, 1.8 * f) << "blended " << b << " filtered only " << f;
}

TEST(Denoise, StepEdgeSurvives) {
    const Synthetic s = make(64, 48, constant(1.0f), [](int x, int) { return x < 32 ? 0.2f : 0.8f; }, 0.05f);
    auto out = denoise(s.in);
    ASSERT_TRUE(out) << out.error().str();
    const double raw_edge = rmse(raw_of(s.in), s.truth, 64, 30, 34);
    const double den_edge = rmse(out->color, s.truth, 64, 30, 34);
    // The 0.6 step is 17 raw sigmas: NL-means weights across it vanish, so the two columns each side
    // lose noise without blur bias (a blurred edge errs by ~0.3); measured 2.5x less error there.
    std::cout << "[ measured ] step edge RMSE near the edge raw " << raw_edge << " denoised " << den_edge << "\n";
    EXPECT_LT(den_edge, raw_edge / 2.0) << "raw " << raw_edge << " denoised " << den_edge;
    EXPECT_LT(rmse(out->color, s.truth, 64, 8, 24), rmse(raw_of(s.in), s.truth, 64, 8, 24) / 4.0);
}

TEST(Denoise, TexturedRampKeepsTexture) {
    // Per-pixel texture (a 2-pixel checker of albedo 0.2 / 0.8) under a smooth light ramp.
    const Fn tex = [](int x, int y) { return ((x / 2 + y / 2) % 2) ? 0.8f : 0.2f; };
    const Fn ramp = [](int x, int) { return 0.3f + 0.7f * static_cast<float>(x) / 63.0f; };
    const Synthetic s = make(64, 48, tex, ramp, 0.08f);
    auto out = denoise(s.in);
    ASSERT_TRUE(out) << out.error().str();
    const double raw = rmse(raw_of(s.in), s.truth, 64), den = rmse(out->color, s.truth, 64);
    // Lost texture would leave an error of ~0.25 (half the checker contrast at mid ramp); measured 3.5x.
    EXPECT_LT(den, raw / 3.0) << "raw " << raw << " denoised " << den;
    DenoiseOptions no_demod;
    no_demod.demodulate = false;
    auto plain = denoise(s.in, no_demod);
    ASSERT_TRUE(plain);
    std::cout << "[ measured ] textured ramp RMSE raw " << raw << " denoised " << den << " without demodulation "
              << rmse(plain->color, s.truth, 64) << "\n";
    EXPECT_LT(den, rmse(plain->color, s.truth, 64)) << "demodulation must help on texture";
}

TEST(Denoise, NoisyRampingRowBesideAnExactRegionIsFiltered) {
    // The horizon of bench-still: an exact sky (no noise) above one row of strong coverage noise
    // whose true value ramps along the row (the edge is not quite horizontal), a mildly noisy ground
    // below. The row's variance estimate counts its own term, not only the 3x3 mean diluted by the
    // exact rows, so the filter averages along the row: measured 2.07x less error on the row (1.77x
    // with the 3x3 mean alone); demand 1.9x. The data are seeded, so the result is deterministic.
    auto truth_row = [](int x) { return 0.6f + 0.3f * static_cast<float>(x) / 63.0f; };
    const Fn shade = [&](int x, int y) { return y < 20 ? 1.0f : (y == 20 ? truth_row(x) : 0.5f); };
    Synthetic s = make(64, 40, constant(1.0f), shade, 0.02f);
    std::mt19937 rng(11);
    std::normal_distribution<float> noise(0.0f, 0.1f);
    for (int k = 0; k < 2; ++k)
        for (size_t j = 0; j < 20 * 64 * 3; ++j) s.in.color[k][j] = 1.0f;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 64 * 3; ++j) s.in.color[k][20 * 64 * 3 + j] = truth_row(j / 3) + noise(rng);
    auto row_rmse = [&](const std::vector<float>& v) {
        double e = 0.0;
        for (int j = 0; j < 64 * 3; ++j) e += std::pow(v[20 * 64 * 3 + j] - truth_row(j / 3), 2);
        return std::sqrt(e / (64 * 3));
    };
    auto out = denoise(s.in);
    ASSERT_TRUE(out) << out.error().str();
    const double raw = row_rmse(raw_of(s.in)), den = row_rmse(out->color);
    std::cout << "[ measured ] noisy ramping row beside an exact region: RMSE raw " << raw << " denoised " << den
              << " (" << raw / den << "x)\n";
    EXPECT_LT(den, raw / 1.9) << "raw " << raw << " denoised " << den;
}

TEST(Denoise, ZeroVarianceIsUnchanged) {
    const Fn tex = [](int x, int y) { return static_cast<float>((x * 7 + y * 13) % 17) / 16.0f; };
    Synthetic s = make(40, 30, tex, constant(0.7f), 0.0f);
    s.in.beauty = s.truth;
    auto out = denoise(s.in);
    ASSERT_TRUE(out) << out.error().str();
    EXPECT_EQ(0, std::memcmp(out->color.data(), s.truth.data(), s.truth.size() * sizeof(float)));
}

TEST(Denoise, BlackInputStaysBlackAndFinite) {
    Synthetic s = make(16, 12, constant(0.0f), constant(0.0f), 0.0f);
    s.in.depth.assign(16 * 12, 0.0f);
    auto out = denoise(s.in);
    ASSERT_TRUE(out) << out.error().str();
    for (float v : out->color) ASSERT_EQ(v, 0.0f);
    // Black with noise on one pixel only: still finite everywhere.
    s.in.color[0][3 * 50] = 5.0f;
    auto spot = denoise(s.in);
    ASSERT_TRUE(spot);
    EXPECT_TRUE(all_finite(spot->color));
}

TEST(Denoise, BitIdenticalForAnyThreadCount) {
    const Fn tex = [](int x, int y) { return ((x / 3 + y / 2) % 2) ? 0.9f : 0.3f; };
    const Synthetic s = make(57, 33, tex, [](int x, int y) { return 0.2f + 0.01f * (x + y); }, 0.1f);
    std::vector<float> first;
    for (int threads : {1, 2, 4}) {
        DenoiseOptions o;
        o.threads = threads;
        auto out = denoise(s.in, o);
        ASSERT_TRUE(out);
        if (first.empty()) first = out->color;
        else EXPECT_EQ(0, std::memcmp(first.data(), out->color.data(), first.size() * sizeof(float))) << threads;
    }
}

TEST(Denoise, BadInputIsALocatedError) {
    Synthetic s = make(8, 8, constant(1.0f), constant(0.5f), 0.1f);
    s.in.color[1][3 * (2 * 8 + 5) + 1] = std::nanf("");
    auto out = denoise(s.in, {}, "shot.0001.exr");
    ASSERT_FALSE(out);
    EXPECT_NE(out.error().str().find("shot.0001.exr"), std::string::npos) << out.error().str();
    EXPECT_NE(out.error().str().find("half1 colour"), std::string::npos) << out.error().str();
    EXPECT_NE(out.error().str().find("(5, 2)"), std::string::npos) << out.error().str();
    s = make(8, 8, constant(1.0f), constant(0.5f), 0.1f);
    s.in.depth.resize(3);
    auto sized = denoise(s.in);
    ASSERT_FALSE(sized);
    EXPECT_NE(sized.error().str().find("depth"), std::string::npos);
}

}  // namespace
}  // namespace md3r
