// tests/render/determinism_test.cpp — the image is a pure function of (scene, settings): bit-identical
// for 1 and 2 threads and any tile size, and different for a different seed.
#include <gtest/gtest.h>

#include <cstring>

#include "renderer/light/area_lights.h"
#include "renderer/light/environment.h"
#include "renderer/light/sun.h"
#include "tests/render/render_test_scene.h"

namespace md3r::test {

namespace {

uint64_t image_hash(const FrameImage& img) {
    uint64_t h = 1469598103934665603ULL;  // FNV-1a over channel names and float bits
    for (const auto& c : img.channels) {
        for (char ch : c.name) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ULL;
        for (float f : c.data) {
            uint32_t b;
            std::memcpy(&b, &f, 4);
            h = (h ^ b) * 1099511628211ULL;
        }
    }
    return h;
}

}  // namespace

TEST(Determinism, ImageHashIndependentOfThreadsAndTileSize) {
    TestScene ts;
    ts.add(make_ground(0.0f, 20.0f), lambert(vec3(0.5f)));
    Material glossy;
    glossy.base_factor = vec3(0.7f, 0.3f, 0.2f);
    glossy.roughness = 0.3f;
    ts.add(make_icosphere(vec3(0, 1, 0), 1.0f, 2, true), glossy);
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(0.3f, 0.4f, 0.6f)));
    ts.scene.lights.push_back(std::make_shared<SunLight>(vec3(1, 2, 1), 0.53f, vec3(3.0f)));
    ts.scene.lights.push_back(std::make_shared<SphereLight>(vec3(-2, 2.5f, 1), 0.3f, vec3(10.0f)));
    look(ts.scene.camera, vec3(0, 2, 5), vec3(0, 0.8f, 0), vec3(0, 1, 0), 45.0f);
    for (const SamplerKind sampler : {SamplerKind::Sobol, SamplerKind::ZSobol, SamplerKind::Independent}) {
        RenderSettings s;
        s.width = 37;
        s.height = 23;
        s.spp = 6;
        s.seed = 3;
        s.sampler = sampler;
        s.threads = 1;
        s.tile_size = 16;
        const uint64_t h1 = image_hash(ts.render(s));
        s.threads = 2;
        const uint64_t h2 = image_hash(ts.render(s));
        s.tile_size = 7;
        const uint64_t h3 = image_hash(ts.render(s));
        s.tile_size = 64;
        const uint64_t h4 = image_hash(ts.render(s));
        EXPECT_EQ(h1, h2) << int(sampler);
        EXPECT_EQ(h1, h3) << int(sampler);
        EXPECT_EQ(h1, h4) << int(sampler);
        s.seed = 4;
        EXPECT_NE(image_hash(ts.render(s)), h1) << int(sampler);
    }
}

TEST(Determinism, ReportsRayCountsAndHonoursCancel) {
    TestScene ts;
    ts.add(make_ground(0.0f, 20.0f), lambert(vec3(0.5f)));
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<SunLight>(vec3(0, 1, 0), 0.0f, vec3(1.0f)));
    look(ts.scene.camera, vec3(0, 2, 0), vec3(0), vec3(0, 0, -1), 30.0f);
    RenderSettings s = box_settings(8, 8, 2);
    s.max_depth = 1;
    RenderStats st;
    uint64_t last_done = 0, last_total = 0;
    RenderProgress prog;
    prog.callback = [&](uint64_t d, uint64_t t) { last_done = std::max(last_done, d); last_total = t; };
    auto r = render_frame(ts.scene, s, &prog, &st);
    ASSERT_TRUE(r.ok());
    // Per sample: camera ray + one NEE shadow ray to the overhead sun + one bounce ray (escapes).
    EXPECT_EQ(st.rays, 8u * 8u * 2u * 3u);
    EXPECT_EQ(r->extra.at("rays"), std::to_string(st.rays));
    EXPECT_EQ(last_done, 128u);
    EXPECT_EQ(last_total, 128u);
    RenderProgress cancel;
    cancel.cancel = true;
    EXPECT_FALSE(render_frame(ts.scene, s, &cancel).ok());
}

}  // namespace md3r::test
