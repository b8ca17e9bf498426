// tests/render/cutout_test.cpp — alpha cut-out materials through the renderer, for camera rays
// (coverage) and shadow rays (shadow shape), and the shadow catcher's alpha.
#include <gtest/gtest.h>

#include "renderer/light/environment.h"
#include "renderer/light/sun.h"
#include "tests/render/render_test_scene.h"

namespace md3r::test {

namespace {

// 64x64 image: s < 0.5 transparent (alpha 0), s >= 0.5 opaque.
ImageRGBA half_alpha_image() {
    ImageRGBA im;
    im.width = im.height = 64;
    im.pixels.assign(4 * 64 * 64, 1.0f);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 32; ++x) im.at(x, y)[3] = 0.0f;
    return im;
}

Material cutout() {
    Material m = lambert(vec3(0.8f));
    m.kind = Material::Cutout;
    m.base = Texture::create(half_alpha_image());
    return m;
}

// The alpha test lives in the accel (one rule for every ray): the mesh carries the mask.
const AlphaMask* half_alpha_mask() {
    static const AlphaMask mask = make_alpha_mask(half_alpha_image(), AlphaMask::Func::GE128);
    return &mask;
}

TriangleMesh masked(TriangleMesh m) {
    m.alpha = half_alpha_mask();
    return m;
}

}  // namespace

TEST(Cutout, CameraRaysPassTransparentTexels) {
    TestScene ts;
    // Quad facing the camera (+Z), s runs along +x, filling the view.
    ts.add(masked(make_quad(vec3(-2, -2, -3), vec3(4, 0, 0), vec3(0, 4, 0))), cutout());
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(1.0f)));
    look(ts.scene.camera, vec3(0), vec3(0, 0, -1), vec3(0, 1, 0), 30.0f);
    const FrameImage img = ts.render(box_settings(16, 8, 16));
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 7; ++x) EXPECT_EQ(pixel(img, "A", x, y), 0.0f) << x << "," << y;
        for (int x = 9; x < 16; ++x) EXPECT_EQ(pixel(img, "A", x, y), 1.0f) << x << "," << y;
    }
}

TEST(Cutout, ShadowRaysPassTransparentTexels) {
    const float rho = 0.5f, E = 2.0f;
    TestScene ts;
    ts.add(make_ground(0.0f, 50.0f), lambert(vec3(rho)));
    // Occluder at y = 1 facing down (its back faces the camera above, so camera rays skip it),
    // s along +x: the -x half is transparent.
    ts.add(masked(make_quad(vec3(-1, 1, -1), vec3(2, 0, 0), vec3(0, 0, 2))), cutout());
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<SunLight>(vec3(0, 1, 0), 0.0f, vec3(E)));
    look(ts.scene.camera, vec3(0, 3, 0), vec3(0), vec3(0, 0, -1), 20.0f);  // sees [-0.53, 0.53]^2
    RenderSettings s = box_settings(16, 16, 8);
    s.max_depth = 1;  // direct light only (the occluder's underside would bounce light back)
    const FrameImage img = ts.render(s);
    const float lit = rho / 3.14159265f * E;
    EXPECT_NEAR(region_stats(img, "R", 0, 0, 6, 16).mean, lit, 1e-4);   // under the transparent half
    EXPECT_NEAR(region_stats(img, "R", 10, 0, 16, 16).mean, 0.0, 1e-6); // under the opaque half
    EXPECT_EQ(pixel(img, "id.object", 2, 8), 1.0f);  // camera saw the ground, not the occluder
}

TEST(ShadowCatcher, AlphaIsShadowAmountAndColourIsTransparent) {
    TestScene ts;
    Material ground = lambert(vec3(0.5f));
    ground.shadow_catcher = true;
    ts.add(make_ground(0.0f, 50.0f), ground);
    Material blocker = lambert(vec3(0.5f));
    ts.add(make_quad(vec3(0, 1, -1), vec3(2, 0, 0), vec3(0, 0, 2)), blocker);  // faces down, x in [0, 2]
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<SunLight>(vec3(0, 1, 0), 0.0f, vec3(2.0f)));
    look(ts.scene.camera, vec3(0, 3, 0), vec3(0), vec3(0, 0, -1), 20.0f);
    const FrameImage img = ts.render(box_settings(16, 16, 4));
    EXPECT_NEAR(region_stats(img, "A", 0, 0, 6, 16).mean, 0.0, 1e-6);   // lit: no shadow
    EXPECT_NEAR(region_stats(img, "A", 10, 0, 16, 16).mean, 1.0, 1e-6); // fully shadowed
    EXPECT_EQ(region_stats(img, "R", 0, 0, 16, 16).mean, 0.0);
}

}  // namespace md3r::test
