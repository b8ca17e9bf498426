// tests/render/denoise_albedo_test.cpp — the half-buffers' albedo (FilmSample::denoise_albedo): the
// first hit's directional albedo, diffuse and specular lobes, which the denoiser divides colour by;
// the albedo AOV stays the base colour (docs/aovs.md, docs/denoiser.md step 2).
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/light/environment.h"
#include "renderer/material/bsdf.h"
#include "tests/render/render_test_scene.h"

namespace md3r::test {

// Two quads facing the camera, base colour 0.2 both: the left one with the default GGX lobe (F0 0.04,
// roughness 0.6), the right one Lambertian. The left half-buffers' albedo is the BSDF's directional
// albedo at the pixel's view cosine (0.2 of diffuse less what the lobe reflects, plus the lobe's own
// ~0.04), the right one's the base colour; the albedo AOV is the base colour on both.
TEST(DenoiseAlbedo, HalfBuffersCarryTheDirectionalAlbedoTheAovTheBaseColour) {
    TestScene ts;
    Material glossy = lambert(vec3(0.2f));
    glossy.specular = 0.04f;
    glossy.roughness = 0.6f;
    ts.add(make_quad(vec3(-2.0f, -1.0f, -3.0f), vec3(2.0f, 0, 0), vec3(0, 2.0f, 0)), glossy);
    ts.add(make_quad(vec3(0.0f, -1.0f, -3.0f), vec3(2.0f, 0, 0), vec3(0, 2.0f, 0)), lambert(vec3(0.2f)));
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(1.0f)));
    look(ts.scene.camera, vec3(0), vec3(0, 0, -1), vec3(0, 1, 0), 40.0f);
    RenderSettings s = box_settings(16, 8, 4);
    s.half_buffers = true;
    const FrameImage img = ts.render(s);
    const Bsdf bsdf(vec3(0.2f), 0.04f, 0.6f);
    // Pixel (4, 4) and (11, 4): the view direction through the pixel centre, and its cosine with +Z.
    const float tan_half = std::tan(glm::radians(20.0f));
    auto view_cosine = [&](int x, int y) {
        const vec3 d(((x + 0.5f) / 16.0f * 2.0f - 1.0f) * tan_half * 2.0f, (1.0f - (y + 0.5f) / 8.0f * 2.0f) * tan_half, -1.0f);
        return -glm::normalize(d).z;
    };
    const float expected = bsdf.albedo_at(view_cosine(4, 4)).r;
    EXPECT_GT(expected, 0.22f) << "the lobe adds its own reflection";
    for (const char* half : {"half0.albedo.R", "half1.albedo.R"}) {
        EXPECT_NEAR(pixel(img, half, 4, 4), expected, 0.003f) << half;
        EXPECT_NEAR(pixel(img, half, 11, 4), 0.2f, 0.001f) << half;
    }
    EXPECT_NEAR(pixel(img, "albedo.R", 4, 4), 0.2f, 0.001f);
    EXPECT_NEAR(pixel(img, "albedo.R", 11, 4), 0.2f, 0.001f);
}

}  // namespace md3r::test
