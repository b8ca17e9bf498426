// tests/render/adaptive_test.cpp — adaptive sampling (docs/sampling.md): a pixel whose samples all
// agree stops at the first checkpoint, a noisy one keeps sampling up to the cap, the spp AOV and the
// stats count exactly the samples traced, and the frame is bit-identical for 1 and 2 threads.
#include <gtest/gtest.h>

#include "renderer/integrator/adaptive_passes.h"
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
        for (int x = 10; x < 16; ++x)
            EXPECT_EQ(spp[y * 16 + x], 16.0f) << "sky pixel " << x << "," << y << ": every sample is exactly 1";
        for (int x = 0; x < 5; ++x) wall_continued += spp[y * 16 + x] > 16.0f;
        for (int x = 0; x < 16; ++x) {
            EXPECT_LE(spp[y * 16 + x], 256.0f);
            total += spp[y * 16 + x];
        }
    }
    // The lit wall is noisy: every one of its pixels goes past the first checkpoint. With a per-pixel
    // test (before the neighbourhood) 10 of these 40 stopped there, their 16 samples having all
    // missed the light by chance (docs/sampling.md).
    EXPECT_EQ(wall_continued, 40) << "of 40 wall pixels";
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

// A shadow catcher's beauty is empty: its shadow is in alpha, from the occluded and unoccluded light
// of its samples. The test follows that (the lit fraction of a catcher sample), so a soft shadow's
// penumbra keeps sampling, where a test on RGB alone would stop every catcher pixel at min_spp.
TEST(AdaptiveSampling, ShadowCatcherPenumbraKeepsSampling) {
    TestScene ts;
    Material ground = lambert(vec3(0.5f));
    ground.shadow_catcher = true;
    ts.add(make_ground(0.0f, 50.0f), ground);
    ts.add(make_quad(vec3(-0.5f, 1, -0.5f), vec3(1, 0, 0), vec3(0, 0, 1)), lambert(vec3(0.5f)));  // blocker, facing down
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<SphereLight>(vec3(0.3f, 3, 0), 0.6f, vec3(30.0f)));  // soft shadow
    look(ts.scene.camera, vec3(0, 6, 0.01f), vec3(0), vec3(0, 1, 0), 50.0f);  // straight down
    RenderSettings s = box_settings(32, 32, 256);
    s.adaptive = true;
    s.min_spp = 16;
    auto img = render_frame(ts.scene, s);
    ASSERT_TRUE(img.ok());
    const auto& A = channel(*img, "A");
    const auto& spp = channel(*img, "spp");
    const auto& id = channel(*img, "id.object");
    int penumbra = 0, penumbra_sampled = 0;
    for (size_t i = 0; i < A.size(); ++i) {
        if (id[i] != 1.0f || A[i] < 0.1f || A[i] > 0.9f) continue;  // catcher pixels in partial shadow
        ++penumbra;
        penumbra_sampled += spp[i] > 16.0f;
    }
    ASSERT_GE(penumbra, 20);
    EXPECT_GE(penumbra_sampled, penumbra * 9 / 10) << "of " << penumbra << " penumbra pixels";
}

// The stopping rule on synthetic samples (AdaptivePasses alone): 5x5 pixels, min_spp 8.
RenderSettings rule_settings() {
    RenderSettings s;
    s.spp = 64;
    s.min_spp = 8;
    s.adaptive = true;
    s.noise_threshold = 0.01f;
    return s;
}

TEST(AdaptiveSampling, NeighboursOfANoisyPixelKeepSamplingTheRestStops) {
    AdaptivePasses ap(rule_settings(), 5, 5);
    ASSERT_EQ(ap.passes().size(), 4u);  // [0,8) [8,16) [16,32) [32,64)
    EXPECT_EQ(ap.passes()[0].end, 8);
    EXPECT_EQ(ap.passes()[3].end, 64);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x)
            for (int s = 0; s < 8; ++s) {
                // Every pixel sees a constant 0.5, except (1, 1), whose samples swing between 0 and 4.
                const float v = (x == 1 && y == 1) ? (s < 4 ? 0.0f : 4.0f) : 0.5f;
                ap.add(x, y, s, vec3(v), 1.0f);
            }
    ap.end_pass(0);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x)
            EXPECT_EQ(ap.active(x, y), x <= 2 && y <= 2) << x << "," << y;
}

// A silhouette pixel whose two samples on the character fall one in each half: the halves agree
// (mean 0.75 in both), so the half test alone passes it. Its samples saw two objects, and the
// error that mix has (coverage_error: 0.3 of the level here, threshold 0.01) keeps it and its
// neighbours sampling. The same values on one object pass.
TEST(AdaptiveSampling, ACoverageEdgeWhoseHalvesAgreeByChanceKeepsSampling) {
    for (const bool two_objects : {true, false}) {
        AdaptivePasses ap(rule_settings(), 5, 5);
        for (int y = 0; y < 5; ++y)
            for (int x = 0; x < 5; ++x)
                for (int s = 0; s < 8; ++s) {
                    const bool on_character = x == 1 && y == 1 && (s == 1 || s == 5);
                    const float object = on_character && two_objects ? 1.0f : 0.0f;  // 0: the sky
                    ap.add(x, y, s, vec3(on_character ? 0.0f : 1.0f), 1.0f, object);
                }
        ap.end_pass(0);
        for (int y = 0; y < 5; ++y)
            for (int x = 0; x < 5; ++x)
                EXPECT_EQ(ap.active(x, y), two_objects && x <= 2 && y <= 2) << two_objects << " " << x << "," << y;
    }
}

// A horizon: rows 0-2 see only sky (1.0, object 0: the sliver of ground in row 2 was missed by all
// of its first 8 samples), rows 3-4 only ground (0.5, object 1). Every pixel's halves agree exactly,
// so the error test passes them all. Rows 2 and 3 are at a coverage edge (a neighbour's first
// sample saw the other object): they fail the first checkpoint, and keep their neighbours (rows
// 1-4) sampling; row 0 stops. At the next checkpoint they stop. With one object everywhere all
// stop at the first.
TEST(AdaptiveSampling, ACoverageEdgeSkipsTheFirstCheckpointEvenWhenItsSamplesAgree) {
    for (const bool two_objects : {true, false}) {
        AdaptivePasses ap(rule_settings(), 5, 5);
        auto add_pass = [&](int begin, int end) {
            for (int y = 0; y < 5; ++y)
                for (int x = 0; x < 5; ++x)
                    for (int s = begin; s < end; ++s) {
                        if (!ap.active(x, y)) continue;
                        const bool ground = y >= 3;
                        ap.add(x, y, s, vec3(ground ? 0.5f : 1.0f), 1.0f, ground && two_objects ? 1.0f : 0.0f);
                    }
        };
        add_pass(0, 8);
        ap.end_pass(0);
        for (int y = 0; y < 5; ++y)
            for (int x = 0; x < 5; ++x)
                EXPECT_EQ(ap.active(x, y), two_objects && y >= 1) << two_objects << " " << x << "," << y;
        add_pass(8, 16);
        ap.end_pass(1);
        for (int y = 0; y < 5; ++y)
            for (int x = 0; x < 5; ++x) EXPECT_FALSE(ap.active(x, y)) << two_objects << " " << x << "," << y;
    }
}

TEST(AdaptiveSampling, TheTestComparesTheFirstHalfWithTheWholeNotEvenWithOdd) {
    // Samples alternating between two values (what an even/odd split of a stratified sequence sees
    // across a pixel's footprint) have the same mean in both halves of the run: converged. A run whose
    // second half differs from its first is not.
    AdaptivePasses ap(rule_settings(), 2, 1);
    for (int s = 0; s < 8; ++s) {
        ap.add(0, 0, s, vec3(s % 2 == 0 ? 0.2f : 0.8f), 1.0f);
        ap.add(1, 0, s, vec3(s < 4 ? 0.2f : 0.8f), 1.0f);
    }
    ap.end_pass(0);
    EXPECT_TRUE(ap.active(1, 0));
    EXPECT_TRUE(ap.active(0, 0)) << "its neighbour has not converged";
    AdaptivePasses first(rule_settings(), 1, 1);
    for (int s = 0; s < 8; ++s) first.add(0, 0, s, vec3(s % 2 == 0 ? 0.2f : 0.8f), 1.0f);
    first.end_pass(0);
    EXPECT_FALSE(first.active(0, 0));
}

TEST(AdaptiveSampling, OffMeansOnePassOfEverySample) {
    RenderSettings s = rule_settings();
    s.adaptive = false;
    AdaptivePasses ap(s, 3, 3);
    ASSERT_EQ(ap.passes().size(), 1u);
    EXPECT_EQ(ap.passes()[0].begin, 0);
    EXPECT_EQ(ap.passes()[0].end, 64);
    EXPECT_TRUE(ap.active(2, 2));
}

}  // namespace md3r::test
