// tests/unit/core_sampling_test.cpp — counter-based RNG and sampling warps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "renderer/core/frame.h"
#include "renderer/core/offset.h"
#include "renderer/core/rng.h"
#include "renderer/core/sampling.h"
#include "renderer/core/tiles.h"

namespace md3r {

TEST(SampleRng, IsAPureFunctionOfItsKey) {
    const SampleRng a(1, 2, 3, 4, 5), b(1, 2, 3, 4, 5);
    for (uint32_t d = 0; d < 100; ++d) EXPECT_EQ(a.uniform(d), b.uniform(d));
    EXPECT_NE(SampleRng(1, 2, 3, 4, 5).uniform(0), SampleRng(1, 2, 3, 4, 6).uniform(0));
    EXPECT_NE(SampleRng(1, 2, 3, 4, 5).uniform(0), SampleRng(1, 2, 4, 3, 5).uniform(0));
    EXPECT_NE(SampleRng(1, 2, 3, 4, 5).uniform(0), SampleRng(1, 3, 3, 4, 5).uniform(0));
}

TEST(SampleRng, UniformInUnitIntervalWithCorrectMoments) {
    double sum = 0.0, sum2 = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const float u = SampleRng(9, 0, i % 640, i / 640, 0).uniform(static_cast<uint32_t>(i % 7));
        ASSERT_GE(u, 0.0f);
        ASSERT_LT(u, 1.0f);
        sum += u;
        sum2 += u * u;
    }
    // mean 1/2 (sigma 0.29/sqrt(n) = 6.5e-4), second moment 1/3.
    EXPECT_NEAR(sum / n, 0.5, 5 * 6.5e-4);
    EXPECT_NEAR(sum2 / n, 1.0 / 3.0, 5 * 6.7e-4);
}

TEST(Sampling, CosineHemisphereHasCosineMoments) {
    // E[cos] under pdf cos/pi is 2/3; directions are unit and in the upper hemisphere.
    double sum = 0.0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const SampleRng r(1, 0, i, 0, 0);
        const vec3 w = sample_cosine_hemisphere(r.uniform2(0));
        ASSERT_NEAR(glm::length(w), 1.0f, 1e-4f);
        ASSERT_GE(w.z, 0.0f);
        sum += w.z;
    }
    EXPECT_NEAR(sum / n, 2.0 / 3.0, 5 * 0.236 / std::sqrt(double(n)));
}

TEST(Sampling, ConeSamplesStayInsideTheCone) {
    const float cmax = std::cos(0.1f);
    double sum = 0.0;
    for (int i = 0; i < 10000; ++i) {
        const vec3 w = sample_uniform_cone(SampleRng(2, 0, i, 0, 0).uniform2(0), cmax);
        ASSERT_GE(w.z, cmax - 1e-6f);
        sum += w.z;
    }
    EXPECT_NEAR(sum / 10000, (1.0 + cmax) / 2.0, 1e-4);  // z uniform in [cmax, 1]
    EXPECT_NEAR(uniform_cone_pdf(cmax) * 2 * kPi * (1 - cmax), 1.0, 1e-5);
}

TEST(Sampling, ConcentricDiskIsInsideUnitDisk) {
    for (int i = 0; i < 1000; ++i) EXPECT_LE(glm::length(sample_concentric_disk(SampleRng(3, 0, i, 0, 0).uniform2(0))), 1.0f + 1e-6f);
}

TEST(Frame, IsOrthonormalForAnyNormal) {
    for (int i = 0; i < 1000; ++i) {
        const vec3 n = sample_uniform_sphere(SampleRng(4, 0, i, 0, 0).uniform2(0));
        const Frame f(n);
        EXPECT_NEAR(glm::dot(f.t, f.b), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(f.t, f.n), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(f.t), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(glm::cross(f.t, f.b), n), 1.0f, 1e-4f);
        const vec3 w(0.3f, -0.5f, 0.8f);
        const vec3 back = f.to_world(f.to_local(w));
        EXPECT_NEAR(glm::length(back - w), 0.0f, 1e-5f);
    }
}

TEST(Offset, MovesOriginToTheNormalSideAtAnyScale) {
    for (float s : {0.001f, 1.0f, 2000.0f}) {
        const vec3 p(s, -s, 0.5f * s), n = glm::normalize(vec3(1, 2, 3));
        const vec3 o = offset_ray_origin(p, n);
        EXPECT_GT(glm::dot(o - p, n), 0.0f) << s;
        EXPECT_LT(glm::length(o - p), 1e-3f * std::max(1.0f, s)) << s;
    }
}

TEST(Tiles, CoverTheImageExactlyOnce) {
    const auto tiles = make_tiles(37, 23, 16);
    std::vector<int> hits(37 * 23, 0);
    for (const auto& t : tiles)
        for (int y = t.y0; y < t.y1; ++y)
            for (int x = t.x0; x < t.x1; ++x) ++hits[y * 37 + x];
    for (int h : hits) EXPECT_EQ(h, 1);
    EXPECT_EQ(tiles.size(), 3u * 2u);
}

}  // namespace md3r

namespace md3r {
namespace {

TEST(Sampling, QuarterTurnSinCosPolynomialsMatchLibmToFloatPrecision) {
    double worst = 0.0;
    for (int i = -4000; i <= 4000; ++i) {
        const float x = static_cast<float>(i) / 4000.0f * (kPi / 4.0f);
        float s, c;
        sincos_quarter(x, s, c);
        worst = std::max({worst, std::fabs(s - std::sin(static_cast<double>(x))), std::fabs(c - std::cos(static_cast<double>(x)))});
    }
    EXPECT_LT(worst, 4e-7);
}

TEST(Sampling, ConcentricDiskMatchesTheShirleyChiuMapWithLibmTrigonometry) {
    for (int i = 0; i < 2000; ++i) {
        const vec2 u = SampleRng(5, 0, i, 0, 0).uniform2(0);
        const float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
        const bool h = std::fabs(a) > std::fabs(b);
        const double r = h ? a : b, phi = h ? (kPi / 4.0) * (b / a) : kPi / 2.0 - (kPi / 4.0) * (a / b);
        const vec2 d = sample_concentric_disk(u);
        EXPECT_NEAR(d.x, r * std::cos(phi), 1e-6) << i;
        EXPECT_NEAR(d.y, r * std::sin(phi), 1e-6) << i;
    }
}

}  // namespace
}  // namespace md3r
