// tests/render/furnace_test.cpp — energy conservation and analytic direct lighting through the
// whole renderer: white furnace, a diffuse plane under a constant sky, a sun-lit Lambert plane.
//
// Tolerances: each test measures the standard error of the mean over its pixels (pixels use
// independent random streams) and requires |mean - expected| < 5 sigma; the furnace also requires
// the 0.5% bound of the spec and that 5 sigma itself is below it (so the test is sharp enough).
#include <gtest/gtest.h>

#include "renderer/light/environment.h"
#include "renderer/light/sun.h"
#include "tests/render/render_test_scene.h"

namespace md3r::test {

TEST(Furnace, WhiteDiffuseSphereUnderUnitSkyRendersOne) {
    TestScene ts;
    ts.add(make_icosphere(vec3(0.0f), 1.0f, 3), lambert(vec3(1.0f)));
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(1.0f)));
    look(ts.scene.camera, vec3(0, 0, 4), vec3(0), vec3(0, 1, 0), 16.0f);  // sphere fills the frame
    RenderSettings s = box_settings(32, 32, 512);
    s.max_depth = 64;
    const FrameImage img = ts.render(s);
    ASSERT_EQ(img.width, 32);
    const Stats a = region_stats(img, "A", 0, 0, 32, 32);
    EXPECT_DOUBLE_EQ(a.mean, 1.0);  // every pixel sees the sphere
    for (const char* ch : {"R", "G", "B"}) {
        const Stats st = region_stats(img, ch, 0, 0, 32, 32);
        SCOPED_TRACE(ch);
        EXPECT_LT(5.0 * st.stderr_, 0.005) << "test not sharp enough";
        EXPECT_NEAR(st.mean, 1.0, 0.005);
        EXPECT_NEAR(st.mean, 1.0, 5.0 * st.stderr_ + 1e-4);
    }
}

TEST(Furnace, DiffusePlaneUnderConstantSkyRendersAlbedo) {
    const float rho = 0.45f;
    TestScene ts;
    ts.add(make_ground(0.0f, 100.0f), lambert(vec3(rho)));
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(1.0f)));
    look(ts.scene.camera, vec3(0, 2, 0), vec3(0), vec3(0, 0, -1), 30.0f);
    RenderSettings s = box_settings(24, 24, 128);
    const FrameImage img = ts.render(s);
    const Stats st = region_stats(img, "G", 0, 0, 24, 24);
    EXPECT_NEAR(st.mean, rho, 5.0 * st.stderr_ + 1e-4) << "stderr " << st.stderr_;
    EXPECT_LT(st.stderr_, 0.01 * rho);
    EXPECT_DOUBLE_EQ(region_stats(img, "A", 0, 0, 24, 24).mean, 1.0);
    // First-hit AOVs: albedo, up-facing normal, depth 2 along the view axis, id 1 (id 0 + 1).
    EXPECT_NEAR(pixel(img, "albedo.R", 12, 12), rho, 1e-5);
    EXPECT_NEAR(pixel(img, "N.y", 12, 12), 1.0, 1e-5);
    EXPECT_NEAR(pixel(img, "Z", 12, 12), 2.0, 1e-3);
    EXPECT_EQ(pixel(img, "id.object", 12, 12), 1.0f);
}

// L = rho / pi * E * cos(theta), for a sun disk (cone-sampled, MIS with the BSDF) and a delta sun.
class SunPlane : public ::testing::TestWithParam<float> {};

TEST_P(SunPlane, LambertPlaneMatchesAnalyticIrradiance) {
    const float diameter = GetParam();
    const float rho = 0.6f, E = 3.0f, theta = glm::radians(40.0f);
    TestScene ts;
    ts.add(make_ground(0.0f, 100.0f), lambert(vec3(rho)));
    ASSERT_TRUE(ts.commit());
    const vec3 to_sun(std::sin(theta), std::cos(theta), 0.0f);
    ts.scene.lights.push_back(std::make_shared<SunLight>(to_sun, diameter, vec3(E)));
    look(ts.scene.camera, vec3(0, 2, 0), vec3(0), vec3(0, 0, -1), 30.0f);
    const FrameImage img = ts.render(box_settings(16, 16, 64));
    const double expected = rho / 3.14159265358979 * E * std::cos(theta);
    const Stats st = region_stats(img, "R", 0, 0, 16, 16);
    EXPECT_NEAR(st.mean, expected, 5.0 * st.stderr_ + 1e-4 * expected) << "stderr " << st.stderr_;
}

INSTANTIATE_TEST_SUITE_P(Diameters, SunPlane, ::testing::Values(0.0f, 0.53f, 5.0f));

TEST(Furnace, TransparentFilmHidesBackgroundButKeepsObject) {
    TestScene ts;
    ts.add(make_icosphere(vec3(0.0f), 1.0f, 2), lambert(vec3(1.0f)));
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(1.0f)));
    look(ts.scene.camera, vec3(0, 0, 4), vec3(0), vec3(0, 1, 0), 60.0f);
    RenderSettings s = box_settings(16, 16, 8);
    s.transparent_film = true;
    const FrameImage img = ts.render(s);
    EXPECT_EQ(pixel(img, "A", 0, 0), 0.0f);
    EXPECT_EQ(pixel(img, "R", 0, 0), 0.0f);
    EXPECT_EQ(pixel(img, "id.object", 0, 0), 0.0f);
    EXPECT_EQ(pixel(img, "A", 8, 8), 1.0f);
    EXPECT_GT(pixel(img, "R", 8, 8), 0.5f);
}

}  // namespace md3r::test
