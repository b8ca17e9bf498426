// tests/render/light_visibility_test.cpp — light.camera / shadow / diffuse / specular: what each
// flag hides, and that the rest of the image is unchanged (bit for bit where the paths are the
// same, within the measured noise elsewhere).
#include <gtest/gtest.h>

#include "renderer/light/area_lights.h"
#include "renderer/light/sun.h"
#include "tests/render/render_test_scene.h"

namespace md3r::test {

namespace {

constexpr float kLe = 20.0f;

std::shared_ptr<SphereLight> sphere_light(const LightVisibility& vis, vec3 at = vec3(0.0f, 1.0f, 0.0f)) {
    auto l = std::make_shared<SphereLight>(at, 0.25f, vec3(kLe));
    l->visibility = vis;
    return l;
}

// A 24 x 24 view straight down at a sphere light over a ground of material `ground`.
FrameImage render_under_light(const Material& ground, const LightVisibility& vis, int spp, uint64_t seed = 7) {
    TestScene ts;
    ts.add(make_ground(0.0f, 20.0f), ground);
    EXPECT_TRUE(ts.commit());
    ts.scene.lights.push_back(sphere_light(vis));
    look(ts.scene.camera, vec3(0.0f, 3.0f, 0.0f), vec3(0.0f), vec3(0, 0, -1), 40.0f);
    RenderSettings s = box_settings(24, 24, spp);
    s.max_depth = 1;
    s.seed = seed;
    return ts.render(s);
}

LightVisibility with(bool camera, bool shadow, bool diffuse, bool specular) { return {camera, shadow, diffuse, specular}; }

}  // namespace

TEST(LightVisibility, CameraOffHidesTheDiskAndLeavesEveryOtherPixelBitIdentical) {
    const FrameImage on = render_under_light(lambert(vec3(0.5f)), with(true, true, true, true), 16);
    const FrameImage off = render_under_light(lambert(vec3(0.5f)), with(false, true, true, true), 16);
    // The disk (centre pixels): the light itself over the lit ground below it (a light is not an
    // occluder: the camera ray goes on through it), then the lit ground alone, by the same paths.
    EXPECT_LT(pixel(off, "R", 12, 12), 0.2f * kLe);
    EXPECT_GT(pixel(off, "R", 12, 12), 0.0f);
    EXPECT_NEAR(pixel(on, "R", 12, 12), kLe + pixel(off, "R", 12, 12), 1e-4f);
    // Away from the disk (radius ~4.2 px about the image centre) nothing changed: the same camera
    // rays, the same paths.
    int compared = 0;
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x) {
            if (std::abs(x + 0.5f - 12.0f) < 6.0f && std::abs(y + 0.5f - 12.0f) < 6.0f) continue;
            ASSERT_EQ(pixel(on, "R", x, y), pixel(off, "R", x, y)) << x << "," << y;
            ++compared;
        }
    EXPECT_GT(compared, 380);
}

TEST(LightVisibility, ShadowOffShinesThroughAnOccluderAsIfItWereNotThere) {
    // An occluder between the light and the ground, facing down: one-sided, so the camera above
    // sees through its back while shadow and bounce rays from the ground hit its front.
    auto render = [](bool occluder, bool shadow) {
        TestScene ts;
        ts.add(make_ground(0.0f, 20.0f), lambert(vec3(0.5f)));
        if (occluder) ts.add(make_quad(vec3(-0.6f, 0.5f, -0.6f), vec3(1.2f, 0, 0), vec3(0, 0, 1.2f)), lambert(vec3(0.5f)));
        EXPECT_TRUE(ts.commit());
        ts.scene.lights.push_back(sphere_light(with(false, shadow, true, true), vec3(0.0f, 1.5f, 0.0f)));
        look(ts.scene.camera, vec3(0.0f, 3.0f, 0.0f), vec3(0.0f), vec3(0, 0, -1), 20.0f);
        RenderSettings s = box_settings(16, 16, 64);
        s.max_depth = 1;
        return ts.render(s);
    };
    const Stats free_ground = region_stats(render(false, true), "R", 4, 4, 12, 12);
    const Stats shadowed = region_stats(render(true, true), "R", 4, 4, 12, 12);
    const Stats unshadowed = region_stats(render(true, false), "R", 4, 4, 12, 12);
    EXPECT_LT(shadowed.mean, 0.2 * free_ground.mean);
    EXPECT_NEAR(unshadowed.mean, free_ground.mean, 5.0 * std::hypot(unshadowed.stderr_, free_ground.stderr_));
}

TEST(LightVisibility, DiffuseAndSpecularOnlyLightsAddUpToTheFullLight) {
    Material glossy = lambert(vec3(0.4f, 0.5f, 0.6f));
    glossy.specular = 0.5f;
    glossy.roughness = 0.3f;
    constexpr int kSpp = 256;
    const FrameImage both = render_under_light(glossy, with(false, true, true, true), kSpp, 11);
    const FrameImage diffuse = render_under_light(glossy, with(false, true, true, false), kSpp, 12);
    const FrameImage specular = render_under_light(glossy, with(false, true, false, true), kSpp, 13);
    for (const char* c : {"R", "G", "B"}) {
        const Stats b = region_stats(both, c, 0, 0, 24, 24), d = region_stats(diffuse, c, 0, 0, 24, 24),
                    s = region_stats(specular, c, 0, 0, 24, 24);
        EXPECT_GT(d.mean, 0.1 * b.mean) << c;
        EXPECT_GT(s.mean, 0.05 * b.mean) << c;
        // Per-pixel noise is independent between the three renders; spatial variation is shared,
        // so compare pixel by pixel through the region means of the per-pixel sums.
        double sum = 0.0, sum2 = 0.0;
        for (int i = 0; i < 24 * 24; ++i) {
            const double r = channel(diffuse, c)[i] + channel(specular, c)[i] - channel(both, c)[i];
            sum += r;
            sum2 += r * r;
        }
        const double mean = sum / 576.0, se = std::sqrt(std::max(0.0, sum2 / 576.0 - mean * mean) / 575.0);
        EXPECT_NEAR(mean, 0.0, 5.0 * se + 1e-6) << c << ": diffuse-only + specular-only - both";
    }
    // A Lambert ground has no specular lobe: the specular-only light leaves it black, and the
    // diffuse-only light is the full light exactly.
    const FrameImage lam_both = render_under_light(lambert(vec3(0.5f)), with(false, true, true, true), 8);
    const FrameImage lam_diffuse = render_under_light(lambert(vec3(0.5f)), with(false, true, true, false), 8);
    const FrameImage lam_specular = render_under_light(lambert(vec3(0.5f)), with(false, true, false, true), 8);
    EXPECT_EQ(channel(lam_both, "R"), channel(lam_diffuse, "R"));
    EXPECT_EQ(region_stats(lam_specular, "R", 0, 0, 24, 24).mean, 0.0);
}

TEST(LightVisibility, LightsCastNoShadowsSoTheirContributionsAdd) {
    // A sphere light hidden from the camera hangs between the sun and the ground. Lights are not
    // occluders: the sun lights the ground through it, so sun + sphere = sun alone + sphere alone.
    auto render = [](bool sun, bool sphere) {
        TestScene ts;
        ts.add(make_ground(0.0f, 20.0f), lambert(vec3(0.5f)));
        EXPECT_TRUE(ts.commit());
        if (sun) ts.scene.lights.push_back(std::make_shared<SunLight>(vec3(0, 1, 0), 0.5f, vec3(3.0f)));
        if (sphere) ts.scene.lights.push_back(sphere_light(with(false, true, true, true), vec3(0.0f, 0.6f, 0.0f)));
        look(ts.scene.camera, vec3(0.0f, 3.0f, 0.0f), vec3(0.0f), vec3(0, 0, -1), 12.0f);
        RenderSettings s = box_settings(16, 16, 64);
        s.max_depth = 1;
        return ts.render(s);
    };
    const Stats both = region_stats(render(true, true), "R", 4, 4, 12, 12);
    const Stats sun = region_stats(render(true, false), "R", 4, 4, 12, 12);
    const Stats sphere = region_stats(render(false, true), "R", 4, 4, 12, 12);
    // The sun alone gives albedo/pi * E = 0.5/pi * 3 under the sphere; a shadow would remove most of it.
    EXPECT_NEAR(sun.mean, 0.5 / M_PI * 3.0, 0.01);
    const double err = std::sqrt(both.stderr_ * both.stderr_ + sun.stderr_ * sun.stderr_ + sphere.stderr_ * sphere.stderr_);
    EXPECT_NEAR(both.mean, sun.mean + sphere.mean, 5.0 * err + 1e-4);
    EXPECT_GT(sphere.mean, 0.2 * sun.mean) << "the sphere light must matter for the test to mean anything";
}

}  // namespace md3r::test
