// The denoiser's coarse scales (renderer/denoise/multiscale.h, DenoiseOptions::scales): the 2x2 block
// means and the low-frequency replacement on known buffers, and, on synthetic noisy images, that the
// scales lower a flat field's residual noise well below one scale's without blurring a step edge.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "renderer/denoise/denoise.h"
#include "renderer/denoise/multiscale.h"
#include "tests/unit/denoise_test_metrics.h"

namespace md3r {
namespace {

using test::rmse;

TEST(DenoiseScales, BlockMeansAverageEachBlockAndCutOddBorders) {
    // 3 x 2 pixels of one channel: blocks {0, 1, 3, 4} and {2, 5} (cut at the odd right border).
    const std::vector<float> v = {1, 2, 3, 4, 5, 6};
    const std::vector<float> m = denoise_detail::block_means(v, 3, 2, 1);
    ASSERT_EQ(m.size(), 2u);
    EXPECT_FLOAT_EQ(m[0], 3.0f);
    EXPECT_FLOAT_EQ(m[1], 4.5f);
}

TEST(DenoiseScales, CoarseEqualToTheFinesBlockMeansChangesNothing) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const int w = 13, h = 9;
    std::vector<float> fine(static_cast<size_t>(w) * h * 3);
    for (float& v : fine) v = u(rng);
    const std::vector<float> before = fine;
    denoise_detail::replace_low_frequencies(fine, w, h, denoise_detail::block_means(fine, w, h, 3));
    for (size_t i = 0; i < fine.size(); ++i) EXPECT_NEAR(fine[i], before[i], 1e-6f) << i;
}

TEST(DenoiseScales, ACoarseOffsetMovesTheFineImageByItsUpsampling) {
    const int w = 8, h = 6;
    std::vector<float> fine(static_cast<size_t>(w) * h * 3, 0.25f);
    std::vector<float> coarse = denoise_detail::block_means(fine, w, h, 3);
    for (float& v : coarse) v += 0.5f;  // a constant shift survives bilinear upsampling exactly
    denoise_detail::replace_low_frequencies(fine, w, h, coarse);
    for (float v : fine) EXPECT_FLOAT_EQ(v, 0.75f);
}

// A flat first hit (albedo 1, normal +y, depth 1) with colour truth(x, y) plus independent
// Gaussian noise per half.
DenoiseInput noisy(int w, int h, float sigma, unsigned seed, float (*truth)(int, int), std::vector<float>& exact) {
    DenoiseInput in;
    in.width = w;
    in.height = h;
    const size_t n = static_cast<size_t>(w) * h;
    std::mt19937 rng(seed);
    std::normal_distribution<float> noise(0.0f, sigma);
    exact.resize(n * 3);
    in.depth.assign(n, 1.0f);
    for (int k = 0; k < 2; ++k) {
        in.color[k].resize(n * 3);
        in.albedo[k].assign(n * 3, 1.0f);
        in.normal[k].assign(n * 3, 0.0f);
        for (size_t i = 0; i < n; ++i) in.normal[k][i * 3 + 1] = 1.0f;
    }
    for (size_t i = 0; i < n * 3; ++i) {
        exact[i] = truth(static_cast<int>(i / 3 % w), static_cast<int>(i / 3 / w));
        for (int k = 0; k < 2; ++k) in.color[k][i] = exact[i] + noise(rng);
    }
    return in;
}

std::vector<float> denoised(const DenoiseInput& in, int scales) {
    DenoiseOptions o;
    o.scales = scales;
    auto out = denoise(in, o);
    EXPECT_TRUE(out) << out.error().str();
    return out ? out->color : std::vector<float>{};
}

TEST(DenoiseScales, CoarseScalesCutAFlatFieldsResidualNoise) {
    std::vector<float> truth;
    const DenoiseInput in = noisy(128, 96, 0.1f, 5, [](int, int) { return 0.5f; }, truth);
    const double one = rmse(denoised(in, 1), truth, 128), three = rmse(denoised(in, 3), truth, 128);
    // One scale leaves the 9x9 window's residual, low-frequency noise; the half- and quarter-
    // resolution fits average over 4x and 16x the area (their own windows, weights and blends cost
    // some of that). Measured 1.33x less error; demand 1.2x.
    std::cout << "[ measured ] flat field RMSE, 1 scale " << one << ", 3 scales " << three << " (" << one / three << "x)\n";
    EXPECT_LT(three, one / 1.2);
}

TEST(DenoiseScales, CoarseScalesKeepAStepEdge) {
    std::vector<float> truth;
    const DenoiseInput in = noisy(128, 96, 0.05f, 9, [](int x, int) { return x < 61 ? 0.2f : 0.8f; }, truth);
    const std::vector<float> one = denoised(in, 1), three = denoised(in, 3);
    // The coarse results blur the step over their windows, but the step is the same in the fine
    // result's block means, so their difference (what is added back) stays near zero at the edge.
    // Measured: the two columns each side of the edge err 0.94x one scale's (0.0118 against
    // 0.0125); a blurred edge would err by ~0.1.
    const double e1 = rmse(one, truth, 128, 59, 63), e3 = rmse(three, truth, 128, 59, 63);
    std::cout << "[ measured ] step edge RMSE near the edge, 1 scale " << e1 << ", 3 scales " << e3 << "\n";
    EXPECT_LT(e3, 1.1 * e1);
    EXPECT_LT(e3, 0.02);
    EXPECT_LT(rmse(three, truth, 128, 8, 50), rmse(one, truth, 128, 8, 50));  // and the flat side gains
}

}  // namespace
}  // namespace md3r
