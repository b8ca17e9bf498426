// tests/render/motion_blur_test.cpp — deformation motion blur through the whole renderer.
//
// A tall quad facing the camera at z = -5 moves along x during the shutter (K = 2: linear;
// K = 3: piecewise linear through a middle step). The alpha of each pixel must equal the
// covered fraction of (pixel area x shutter time), integrated independently here with 20000
// time steps. Tolerance per pixel: 5 * sqrt(p (1 - p) / spp) + 0.005 (binomial bound; stratified
// time makes the real error smaller), i.e. the test uses coverage, not radiance.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "renderer/film/film.h"
#include "renderer/light/environment.h"
#include "tests/render/render_test_scene.h"

namespace md3r::test {

namespace {

// Quad [a, a + width] x [-10, 10] at z = -5 with its left edge at lefts[k] for time step k.
TriangleMesh moving_quad(const std::vector<float>& lefts, float width) {
    TriangleMesh m;
    const int K = static_cast<int>(lefts.size());
    m.allocate(4, K, false);
    for (int k = 0; k < K; ++k) {
        const float a = lefts[k];
        m.set_position(k, 0, vec3(a, -10, -5));
        m.set_position(k, 1, vec3(a + width, -10, -5));
        m.set_position(k, 2, vec3(a + width, 10, -5));
        m.set_position(k, 3, vec3(a, 10, -5));
    }
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

float left_at(const std::vector<float>& lefts, float t) {
    const int K = static_cast<int>(lefts.size());
    const float s = t * (K - 1);
    const int i = std::min(static_cast<int>(s), K - 2);
    return lefts[i] + (lefts[i + 1] - lefts[i]) * (s - i);
}

void check_motion(const std::vector<float>& lefts, float width) {
    const int W = 32, H = 4, spp = 1024;
    TestScene ts;
    ts.add(moving_quad(lefts, width), lambert(vec3(0.5f)), /*dynamic=*/true);
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(1.0f)));
    const float fov = 12.0f;  // the image spans x in [-4.2, 4.2] m at z = -5
    look(ts.scene.camera, vec3(0), vec3(0, 0, -1), vec3(0, 1, 0), fov);
    RenderSettings s = box_settings(W, H, spp);
    s.max_depth = 1;
    const FrameImage img = ts.render(s);
    // World x at z = -5 of film x: linear in film x for a plane parallel to the film.
    const float half_w = 5.0f * std::tan(glm::radians(fov) / 2) * (float(W) / H);
    auto world_x = [&](float fx) { return (2.0f * fx / W - 1.0f) * half_w; };
    int partial = 0;
    for (int x = 0; x < W; ++x) {
        const float xl = world_x(float(x)), xr = world_x(float(x + 1));
        double cov = 0.0;
        const int N = 20000;
        for (int i = 0; i < N; ++i) {
            const float t = (i + 0.5f) / N;
            const float a = left_at(lefts, t);
            cov += std::max(0.0f, std::min(xr, a + width) - std::max(xl, a)) / (xr - xl);
        }
        cov /= N;
        if (cov > 0.02 && cov < 0.98) ++partial;
        const double tol = 5.0 * std::sqrt(cov * (1.0 - cov) / spp) + 0.005;
        for (int y = 0; y < H; ++y) EXPECT_NEAR(pixel(img, "A", x, y), cov, tol) << "pixel " << x << "," << y;
    }
    EXPECT_GT(partial, 4) << "the motion must blur several pixels";
}

}  // namespace

TEST(MotionBlur, TwoStepQuadAlphaEqualsCoveredFraction) { check_motion({-3.0f, 1.0f}, 1.5f); }

TEST(MotionBlur, ThreeStepQuadAlphaFollowsPiecewiseLinearPath) { check_motion({-3.5f, 2.5f, 0.0f}, 1.0f); }

TEST(MotionBlur, MotionVectorIsScreenDisplacementOverShutter) {
    const int W = 32, H = 8;
    TestScene ts;
    // Wide quad that covers the centre pixel at all times; moves +1 m in x over the shutter.
    ts.add(moving_quad({-4.0f, -3.0f}, 8.0f), lambert(vec3(0.5f)), true);
    ASSERT_TRUE(ts.commit());
    const float fov = 30.0f;
    look(ts.scene.camera, vec3(0), vec3(0, 0, -1), vec3(0, 1, 0), fov);
    const FrameImage img = ts.render(box_settings(W, H, 4));
    const float half_w = 5.0f * std::tan(glm::radians(fov) / 2) * (float(W) / H);
    const float px_per_m = W / (2.0f * half_w);
    EXPECT_NEAR(pixel(img, "forward.u", 16, 4), 1.0f * px_per_m, 1e-3);
    EXPECT_NEAR(pixel(img, "forward.v", 16, 4), 0.0f, 1e-4);
    EXPECT_NEAR(pixel(img, "backward.u", 16, 4), -1.0f * px_per_m, 1e-3);
    EXPECT_NEAR(pixel(img, "Z", 16, 4), 5.0f, 1e-3);
    // The left column never sees the quad: background depth, no motion.
    EXPECT_EQ(pixel(img, "Z", 0, 4), kBackgroundDepth);
    EXPECT_EQ(pixel(img, "forward.u", 0, 4), 0.0f);
}

TEST(MotionBlur, MotionVectorIsPixelsPerFrameWithVUp) {
    const int W = 8, H = 32;
    TestScene ts;
    // A tall quad moving +0.5 m in y (up) over a shutter of half a frame: 1 m per frame.
    TriangleMesh m;
    m.allocate(4, 2, false);
    for (int k = 0; k < 2; ++k) {
        const float b = -4.0f + 0.5f * k;
        m.set_position(k, 0, vec3(-10, b, -5));
        m.set_position(k, 1, vec3(10, b, -5));
        m.set_position(k, 2, vec3(10, b + 8.0f, -5));
        m.set_position(k, 3, vec3(-10, b + 8.0f, -5));
    }
    m.indices = {0, 1, 2, 0, 2, 3};
    ts.add(std::move(m), lambert(vec3(0.5f)), true);
    ASSERT_TRUE(ts.commit());
    const float fov = 30.0f;
    look(ts.scene.camera, vec3(0), vec3(0, 0, -1), vec3(0, 1, 0), fov);
    ts.scene.camera.shutter_frames = 0.5f;
    const FrameImage img = ts.render(box_settings(W, H, 4));
    const float px_per_m = H / (2.0f * 5.0f * std::tan(glm::radians(fov) / 2));
    EXPECT_NEAR(pixel(img, "forward.v", 4, 16), 2.0f * 0.5f * px_per_m, 1e-3);  // up is +v
    EXPECT_NEAR(pixel(img, "forward.u", 4, 16), 0.0f, 1e-4);
    EXPECT_NEAR(pixel(img, "backward.v", 4, 16), -2.0f * 0.5f * px_per_m, 1e-3);
    // An instantaneous shutter measures no motion.
    ts.scene.camera.shutter_frames = 0.0f;
    EXPECT_EQ(pixel(ts.render(box_settings(W, H, 4)), "forward.v", 4, 16), 0.0f);
}

}  // namespace md3r::test

namespace md3r::test {

// With the neighbour frames given (as the per-frame step gives them), the vectors are the film
// displacement from the shutter centre to where the point is seen at the next (forward) and
// previous (backward) frame: measured, not assumed linear (the instantaneous shutter: ShotMotion).
TEST(MotionBlur, MotionVectorsMeasureToTheNeighbourFramesWhenGiven) {
    const int W = 32, H = 8;
    const float fov = 30.0f;
    auto render_with = [&](const CameraPose& prev, const CameraPose& next) {
        TestScene ts;
        // Across a shutter of half a frame the quad moves 0.5 m (centre: left edge at -4); at the
        // previous frame's centre it is 0.5 m to the left, at the next's 1 m to the right. The
        // vectors start from the shutter centre, whatever time the pixel's sample had.
        TriangleMesh m = moving_quad({-4.25f, -3.75f}, 8.0f);
        auto centre_shifted = [&](float dx) {
            std::vector<float> p = m.positions[0];
            for (size_t v = 0; v < 4; ++v) p[3 * v] += 0.25f + dx;
            return p;
        };
        m.frame_positions = {centre_shifted(-0.5f), centre_shifted(1.0f)};
        ts.add(std::move(m), lambert(vec3(0.5f)), true);
        EXPECT_TRUE(ts.commit());
        look(ts.scene.camera, vec3(0), vec3(0, 0, -1), vec3(0, 1, 0), fov);
        ts.scene.camera.shutter_frames = 0.5f;
        ts.scene.camera.neighbour_poses = std::array<CameraPose, 2>{prev, next};
        return ts.render(box_settings(W, H, 4));
    };
    Camera here;
    look(here, vec3(0), vec3(0, 0, -1), vec3(0, 1, 0), fov);
    const CameraPose still = here.poses[0];
    const float px_per_m = H / (2.0f * 5.0f * std::tan(glm::radians(fov) / 2));
    const FrameImage a = render_with(still, still);
    EXPECT_NEAR(pixel(a, "forward.u", 16, 4), 1.0f * px_per_m, 1e-3);
    EXPECT_NEAR(pixel(a, "backward.u", 16, 4), -0.5f * px_per_m, 1e-3);
    EXPECT_NEAR(pixel(a, "forward.v", 16, 4), 0.0f, 1e-4);
    // The camera moving as well: 0.25 m right at the next frame (the point moves 0.25 m less to
    // the right on film), 0.5 m up at the previous (the point is seen lower: -v).
    CameraPose right = still, up = still;
    right.position.x += 0.25f;
    right.look_at.x += 0.25f;
    up.position.y += 0.5f;
    up.look_at.y += 0.5f;
    const FrameImage b = render_with(up, right);
    EXPECT_NEAR(pixel(b, "forward.u", 16, 4), 0.75f * px_per_m, 1e-3);
    EXPECT_NEAR(pixel(b, "forward.v", 16, 4), 0.0f, 1e-4);
    EXPECT_NEAR(pixel(b, "backward.u", 16, 4), -0.5f * px_per_m, 1e-3);
    EXPECT_NEAR(pixel(b, "backward.v", 16, 4), -0.5f * px_per_m, 1e-3);
    // Background pixels: no motion.
    EXPECT_EQ(pixel(b, "forward.u", 0, 4), 0.0f);
}

}  // namespace md3r::test
