// tests/render/blue_noise_test.cpp — render.sampler = "zsobol" (renderer/core/zsobol.h): the same
// mean as the per-pixel Sobol sampler, no more error per pixel, and an error that cancels between
// neighbouring pixels (blue noise), so that 4x4 block means of the error are far smaller than with
// the per-pixel sampler, whose error is white (block means 1/4 of the per-pixel error).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "renderer/light/area_lights.h"
#include "tests/render/render_test_scene.h"

namespace md3r::test {
namespace {

constexpr int kSide = 64;

// Direct light of a large sphere lamp on a Lambert ground: a smooth integrand, no occluder.
struct LampScene {
    TestScene ts;
    LampScene() {
        ts.add(make_ground(0.0f, 50.0f), lambert(vec3(0.5f)));
        EXPECT_TRUE(ts.commit());
        auto lamp = std::make_shared<SphereLight>(vec3(0.0f, 1.0f, 0.0f), 0.6f, vec3(2.0f));
        lamp->visibility.camera = false;
        ts.scene.lights.push_back(lamp);
        look(ts.scene.camera, vec3(0.8f, 3.0f, 0.0f), vec3(0.8f, 0.0f, 0.0f), vec3(0, 0, -1), 40.0f);
    }
    std::vector<float> render(SamplerKind sampler, int spp, uint64_t seed) {
        RenderSettings s = box_settings(kSide, kSide, spp);
        s.max_depth = 1;
        s.light_samples = 1;
        s.sampler = sampler;
        s.seed = seed;
        return channel(ts.render(s), "R");
    }
};

// RMS of the error and of its means over b x b blocks.
struct ErrorScales {
    double pixel = 0.0, block = 0.0, mean = 0.0;
};
ErrorScales error_scales(const std::vector<float>& img, const std::vector<float>& ref, int b) {
    ErrorScales e;
    for (size_t i = 0; i < img.size(); ++i) {
        const double d = double(img[i]) - ref[i];
        e.pixel += d * d;
        e.mean += d;
    }
    for (int by = 0; by < kSide; by += b)
        for (int bx = 0; bx < kSide; bx += b) {
            double sum = 0.0;
            for (int y = by; y < by + b; ++y)
                for (int x = bx; x < bx + b; ++x) sum += double(img[y * kSide + x]) - ref[y * kSide + x];
            e.block += (sum / (b * b)) * (sum / (b * b));
        }
    const double n = double(img.size());
    return {std::sqrt(e.pixel / n), std::sqrt(e.block * b * b / n), e.mean / n};
}

TEST(BlueNoise, ZSobolErrorCancelsBetweenNeighboursAndKeepsTheMean) {
    LampScene sc;
    const std::vector<float> ref = sc.render(SamplerKind::Sobol, 1024, 1);
    ErrorScales sobol, z;
    constexpr int kSeeds = 4;
    for (uint64_t seed = 10; seed < 10 + kSeeds; ++seed) {
        const ErrorScales s = error_scales(sc.render(SamplerKind::Sobol, 4, seed), ref, 4);
        const ErrorScales b = error_scales(sc.render(SamplerKind::ZSobol, 4, seed), ref, 4);
        sobol.pixel += s.pixel / kSeeds, sobol.block += s.block / kSeeds, sobol.mean += s.mean / kSeeds;
        z.pixel += b.pixel / kSeeds, z.block += b.block / kSeeds, z.mean += b.mean / kSeeds;
    }
    // White noise: block means carry ~1/4 of the per-pixel error.
    EXPECT_NEAR(sobol.block / sobol.pixel, 0.25, 0.05);
    EXPECT_LT(z.block / z.pixel, 0.5 * sobol.block / sobol.pixel)
        << "block/pixel error: sobol " << sobol.block / sobol.pixel << ", zsobol " << z.block / z.pixel;
    EXPECT_LT(z.pixel, 1.1 * sobol.pixel);
    // Unbiased: the image mean's error is within what its block errors allow (4 seeds, 256 blocks).
    EXPECT_LT(std::fabs(z.mean), 5.0 * z.block / std::sqrt(256.0 * kSeeds) + 1e-6);
}

}  // namespace
}  // namespace md3r::test
