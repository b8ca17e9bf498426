// tests/render/adaptive_test.cpp — adaptive sampling (docs/sampling.md): a pixel whose samples all
// agree stops at the first checkpoint, a noisy one keeps sampling up to the cap, the spp AOV and the
// stats count exactly the samples traced, and the frame is bit-identical for 1 and 2 threads.
#include <gtest/gtest.h>

#include "renderer/light/area_lights.h"
#include "renderer/light/environment.h"
#include "tests/render/render_test_scene.h"

namespace md3r::test {

TEST(AdaptiveSampling, ConvergedPixelsStopEarlyNoisyOnesKeepSampling) {
    TestScene ts;
    // Left half of the view: a Lambert wall lit by a small sphere light; right half: sky.
    ts.add(make_quad(vec3(-4, -2, -3), vec3(4, 0, 0), vec3(0, 4, 0)), lambert(vec3(0.5f)));
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<SphereLight>(vec3(-1.5f, 0, -1.5f), 0.5f, vec3(20.0f)));
    ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(1.0f)));
    look(ts.scene.camera, vec3(0), vec3(0, 0, -1), vec3(0, 1, 0), 40.0f);
    RenderSettings s = box_settings(16, 8, 256);
    s.max_depth = 1;
    s.sampling = Sampling::Bsdf;  // the small light found by BSDF sampling alone: very noisy
    s.adaptive = true;
    s.min_spp = 16;
    s.noise_threshold = 0.01f;
    RenderStats stats;
    auto img = render_frame(ts.scene, s, nullptr, &stats);
    ASSERT_TRUE(img.ok());
    const auto& spp = channel(*img, "spp");
    ASSERT_EQ(spp.size(), 128u);
    double total = 0.0;
    int wall_continued = 0;
    for (int y = 0; y < 8; ++y) {
        EXPECT_EQ(spp[y * 16 + 15], 16.0f) << "sky pixel: every sample is exactly 1";
        for (int x = 0; x < 5; ++x) wall_continued += spp[y * 16 + x] > 16.0f;
        for (int x = 0; x < 16; ++x) {
            EXPECT_LE(spp[y * 16 + x], 256.0f);
            total += spp[y * 16 + x];
        }
    }
    // The lit wall is noisy: most of its pixels go past the first checkpoint (measured 30 of 40; a
    // pixel whose 16 samples all missed the light looks converged — the weakness of a per-pixel test
    // that keeps adaptive sampling off by default, docs/sampling.md).
    EXPECT_GE(wall_continued, 24) << "of 40 wall pixels";
    EXPECT_EQ(static_cast<double>(stats.camera_samples), total);
    EXPECT_LT(total, 128.0 * 256.0);
    // Off: every pixel gets spp samples and there is no spp channel.
    s.adaptive = false;
    auto fixed = render_frame(ts.scene, s, nullptr, &stats);
    ASSERT_TRUE(fixed.ok());
    EXPECT_EQ(fixed->find("spp"), nullptr);
    EXPECT_EQ(stats.camera_samples, 128u * 256u);
}

TEST(AdaptiveSampling, FrameIsBitIdenticalForAnyThreadCount) {
    TestScene ts;
    ts.add(make_icosphere(vec3(0, 0, -3), 1.0f, 3, true), lambert(vec3(0.6f)));
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<SphereLight>(vec3(2, 2, 0), 0.2f, vec3(20.0f)));
    look(ts.scene.camera, vec3(0), vec3(0, 0, -1), vec3(0, 1, 0), 50.0f);
    RenderSettings s = box_settings(24, 24, 128);
    s.adaptive = true;
    s.threads = 1;
    s.tile_size = 8;
    auto a = render_frame(ts.scene, s);
    s.threads = 2;
    s.tile_size = 5;
    auto b = render_frame(ts.scene, s);
    ASSERT_TRUE(a.ok() && b.ok());
    for (const char* ch : {"R", "G", "B", "A", "spp"}) EXPECT_EQ(channel(*a, ch), channel(*b, ch)) << ch;
}

}  // namespace md3r::test
