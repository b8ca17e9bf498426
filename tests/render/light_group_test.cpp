// tests/render/light_group_test.cpp — light group AOVs: per pixel the groups sum to the beauty (in
// float, before any half conversion); each group equals the beauty of the same scene with every
// other group's lights switched off (same paths: light selection, pdfs and roulette do not depend
// on radiance), covering next-event estimation, MIS-weighted BSDF hits of an area light, the
// environment and an emissive surface; the beauty is bit-identical with and without groups;
// shadow-catcher pixels carry no group light.
#include <gtest/gtest.h>

#include "renderer/light/area_lights.h"
#include "renderer/light/environment.h"
#include "renderer/light/sun.h"
#include "tests/render/render_test_scene.h"

namespace md3r::test {

namespace {

const vec3 kSky(0.3f, 0.4f, 0.6f), kSun(3.0f), kRim(12.0f, 10.0f, 8.0f), kGlow(2.0f, 0.5f, 0.2f);

// Ground, a glossy sphere, an emissive panel; sky (default group), sun (key), sphere light (rim),
// panel emission (glow). `on`: which groups keep their radiance (bit g = group g).
struct GroupScene {
    TestScene ts;
    explicit GroupScene(unsigned on = 0xf, bool catcher = false, bool grouped = true) {
        auto keep = [&](int g, const vec3& c) { return (on >> g) & 1u ? c : vec3(0.0f); };
        Material ground = lambert(vec3(0.5f));
        ground.shadow_catcher = catcher;
        ts.add(make_ground(0.0f, 20.0f), ground);
        Material glossy;
        glossy.base_factor = vec3(0.7f, 0.3f, 0.2f);
        glossy.roughness = 0.3f;
        ts.add(make_icosphere(vec3(0, 1, 0), 1.0f, 2, true), glossy);
        Material panel = lambert(vec3(0.2f));
        panel.emission = keep(3, kGlow);
        panel.light_group = grouped ? 3 : 0;
        ts.add(make_quad(vec3(1.5f, 0.2f, -1.0f), vec3(0, 0, 1.2f), vec3(0, 1.2f, 0)), panel);
        EXPECT_TRUE(ts.commit());
        auto sky = std::make_shared<ConstantEnvironment>(keep(0, kSky));
        auto sun = std::make_shared<SunLight>(vec3(1, 2, 1), 0.53f, keep(1, kSun));
        auto rim = std::make_shared<SphereLight>(vec3(-2, 2.5f, -1), 0.4f, keep(2, kRim));
        if (grouped) {
            sun->group = 1;
            rim->group = 2;
            ts.scene.light_groups = {"default", "key", "rim", "glow"};
        }
        ts.scene.lights = {sky, sun, rim};
        look(ts.scene.camera, vec3(0, 1.8f, 5.5f), vec3(0, 0.8f, 0), vec3(0, 1, 0), 45.0f);
    }
    FrameImage render() {
        RenderSettings s;
        s.width = 48;
        s.height = 32;
        s.spp = 8;
        s.seed = 11;
        s.max_depth = 4;
        // One sample per light: each light's sampling is then independent of the other lights'
        // power, so a group equals the render with only its lights on exactly (with more, the first
        // hit shares them by importance, LightSelector::samples_of: equal in expectation only).
        s.light_samples = 1;
        return ts.render(s);
    }
};

const char* kGroups[4] = {"default", "key", "rim", "glow"};
const char* kComp[3] = {".R", ".G", ".B"};

std::string group_channel(int g, int c) { return std::string("lightgroup_") + kGroups[g] + kComp[c]; }

}  // namespace

TEST(LightGroups, GroupsSumToTheBeautyInEveryPixel) {
    GroupScene gs;
    const FrameImage img = gs.render();
    for (int c = 0; c < 3; ++c) {
        const auto& beauty = channel(img, kComp[c] + 1);
        double group_total[4] = {0, 0, 0, 0};
        for (size_t i = 0; i < beauty.size(); ++i) {
            double sum = 0.0;
            for (int g = 0; g < 4; ++g) {
                const OutputChannel* ch = img.find(group_channel(g, c));
                ASSERT_NE(ch, nullptr) << group_channel(g, c);
                EXPECT_FALSE(ch->half);
                sum += ch->data[i];
                group_total[g] += ch->data[i];
            }
            EXPECT_NEAR(sum, beauty[i], 2e-6 + 2e-6 * std::abs(beauty[i])) << "pixel " << i << kComp[c];
        }
        for (int g = 0; g < 4; ++g) EXPECT_GT(group_total[g], 1.0) << kGroups[g] << " lights something";
    }
}

TEST(LightGroups, EachGroupIsTheBeautyWithOnlyItsLightsOn) {
    GroupScene all;
    const FrameImage img = all.render();
    for (int g = 0; g < 4; ++g) {
        GroupScene only(1u << g);
        const FrameImage ref = only.render();
        for (int c = 0; c < 3; ++c) {
            const auto& want = channel(ref, kComp[c] + 1);
            const auto& got = channel(img, group_channel(g, c).c_str());
            for (size_t i = 0; i < want.size(); ++i)
                ASSERT_NEAR(got[i], want[i], 1e-5 + 1e-5 * std::abs(want[i])) << kGroups[g] << kComp[c] << " pixel " << i;
        }
    }
}

TEST(LightGroups, BeautyIsBitIdenticalWithoutGroupsAndNoChannelsAreAdded) {
    GroupScene grouped, plain(0xf, false, false);
    const FrameImage a = grouped.render(), b = plain.render();
    for (const char* c : {"R", "G", "B", "A"}) EXPECT_EQ(channel(a, c), channel(b, c)) << c;
    for (const auto& ch : b.channels) EXPECT_NE(ch.name.rfind("lightgroup_", 0), 0u) << ch.name;
}

TEST(LightGroups, ShadowCatcherPixelsHoldNoGroupLight) {
    GroupScene gs(0xf, true);
    const FrameImage img = gs.render();
    const auto& z = channel(img, "Z");
    const auto& beauty = channel(img, "R");
    int catcher_pixels = 0;
    for (size_t i = 0; i < beauty.size(); ++i) {
        double sum = 0.0;
        for (int g = 0; g < 4; ++g) sum += channel(img, group_channel(g, 0).c_str())[i];
        EXPECT_NEAR(sum, beauty[i], 2e-6 + 2e-6 * std::abs(beauty[i])) << "pixel " << i;
        catcher_pixels += z[i] > 0.0f && beauty[i] == 0.0f;
    }
    EXPECT_GT(catcher_pixels, 50);
}

TEST(LightGroups, LightsPastTheGroupListAreRefused) {
    GroupScene gs;
    gs.ts.scene.light_groups = {"default", "key"};  // the rim light names group 2
    RenderSettings s;
    s.width = s.height = 4;
    s.spp = 1;
    EXPECT_FALSE(render_frame(gs.ts.scene, s).ok());
}

}  // namespace md3r::test
