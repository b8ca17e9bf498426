// tests/render/shading_test.cpp — correct shading through the whole renderer (docs/material.md):
// the white furnace with the full material at grazing angles, one visibility rule for every ray
// type (one-sided quads, alpha-tested strands), exact parallelogram lights, more than four lights,
// an environment map, counted NaN samples, and a shadow catcher that composites over a plate.
//
// Tolerances: means are compared within 5 standard errors measured from the pixels, and each test
// also requires its standard error to be small enough that a 0.5 % bias fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "renderer/integrator/path_tracer.h"
#include "renderer/light/area_lights.h"
#include "renderer/light/light_selection.h"
#include "renderer/light/environment.h"
#include "renderer/light/sun.h"
#include "tests/render/render_test_scene.h"

namespace md3r::test {

namespace {

constexpr double kPiD = 3.14159265358979323846;

Material full_material(float roughness, float specular) {
    Material m;
    m.base = Texture::constant(vec4(1.0f));
    m.base_factor = vec3(1.0f);
    m.roughness = roughness;
    m.specular = specular;
    return m;
}

// Ground point seen through pixel (x + fx, y + fy) of the camera (ray hits y = 0).
vec3 ground_point(const Camera& cam, float x, float y) {
    const CameraRay cr = cam.generate_ray(vec2(x, y), vec2(0.5f), 0.5f);
    const float t = -cr.ray.origin.y / cr.ray.dir.y;
    return cr.ray.origin + t * cr.ray.dir;
}

// Mean over an n x n grid inside pixel (x, y) of f(ground point).
template <class F>
double pixel_average(const Camera& cam, int x, int y, int n, F f) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) sum += f(ground_point(cam, x + (i + 0.5f) / n, y + (j + 0.5f) / n));
    return sum / (n * n);
}

}  // namespace

// A smooth white sphere (GGX + texture + interpolated normals) under a white sky reads 1 everywhere,
// including the ring of pixels at its silhouette where the view is grazing (the old BSDF lost ~24 %
// there: a grey outline).
class FullMaterialFurnace : public ::testing::TestWithParam<std::tuple<float, float>> {};

TEST_P(FullMaterialFurnace, WhiteSphereReadsOneUpToTheSilhouette) {
    const auto [roughness, specular] = GetParam();
    TestScene ts;
    ts.add(make_icosphere(vec3(0.0f), 1.0f, 5, true), full_material(roughness, specular));
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(1.0f)));
    look(ts.scene.camera, vec3(0, 0, 4), vec3(0), vec3(0, 1, 0), 30.0f);  // sphere radius ~ 0.5 of the frame
    RenderSettings s = box_settings(40, 40, 1024);
    s.max_depth = 64;
    ts.scene.camera.width = ts.scene.camera.height = 40;
    const FrameImage img = ts.render(s);
    // Pixels whose centre sees the sphere at a view angle of 70..88 degrees (the silhouette ring).
    const auto& g = channel(img, "G");
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
            const CameraRay cr = ts.scene.camera.generate_ray(vec2(x + 0.5f, y + 0.5f), vec2(0.5f), 0.5f);
            const float b = glm::dot(-cr.ray.origin, cr.ray.dir);
            const float d2 = glm::dot(cr.ray.origin, cr.ray.origin) - b * b;  // squared miss distance
            if (d2 >= 1.0f) continue;
            const vec3 p = cr.ray.origin + (b - std::sqrt(1.0f - d2)) * cr.ray.dir;
            const float view = glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(p), -cr.ray.dir), 0.0f, 1.0f)));
            if (view < 70.0f || view > 88.0f) continue;
            const size_t i = static_cast<size_t>(y) * 40 + x;  // partly covered: the sky is white too
            sum += g[i];
            sum2 += double(g[i]) * g[i];
            ++n;
        }
    ASSERT_GT(n, 40);
    const double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1));
    EXPECT_LT(5.0 * se, 0.005) << "test not sharp enough";
    EXPECT_NEAR(mean, 1.0, std::max(5.0 * se, 0.002)) << n << " silhouette pixels, stderr " << se;
    const Stats all = region_stats(img, "G", 0, 0, 40, 40);
    EXPECT_NEAR(all.mean, 1.0, std::max(5.0 * all.stderr_, 0.002));
}

INSTANTIATE_TEST_SUITE_P(RoughnessSpecular, FullMaterialFurnace,
                         ::testing::Values(std::tuple{0.55f, 0.04f}, std::tuple{0.2f, 0.08f}, std::tuple{1.0f, 0.5f}));

// A shading normal facing away from the viewer is bent into view: the sample is lit, not black.
TEST(ShadingNormal, FacingAwayFromTheViewerIsBentIntoView) {
    const vec3 ng(0, 0, 1), wo = glm::normalize(vec3(1, 0, 0.2f));
    const vec3 n = glm::normalize(vec3(-1, 0, 0.3f));  // dot(n, wo) < 0
    const vec3 b = visible_shading_normal(n, ng, wo);
    EXPECT_NEAR(glm::length(b), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(b, wo), 0.01f, 1e-4f);
    EXPECT_EQ(visible_shading_normal(ng, ng, wo), ng);  // a visible normal is left alone
    // Through the renderer: a quad whose shading normals all face away from the camera still
    // reflects the sky (old behaviour: black).
    TestScene ts;
    TriangleMesh q = make_quad(vec3(-2, -2, -3), vec3(4, 0, 0), vec3(0, 4, 0));
    q.normals.assign(1, std::vector<vec3>(4, glm::normalize(vec3(0.0f, 0.999f, 0.04f))));
    ts.add(std::move(q), lambert(vec3(0.5f)));
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(1.0f)));
    look(ts.scene.camera, vec3(0, 0, 0), vec3(0, 0, -1), vec3(0, 1, 0), 20.0f);
    const FrameImage img = ts.render(box_settings(8, 8, 64));
    EXPECT_GT(region_stats(img, "G", 0, 0, 8, 8).mean, 0.2);
}

// One visibility rule: a one-sided quad facing up over a ground under a sky is invisible to the rays
// leaving the ground upwards (they meet its back), sky and sun alike, so the ground reads exactly the
// no-quad value (the old rule kept a sun shadow and lost ~93 % of the sky's light).
TEST(Visibility, OneSidedQuadSeenFromBehindCastsNoShadowForAnyRayType) {
    const float rho = 0.5f;
    auto render = [&](bool with_quad, bool sun) {
        TestScene ts;
        ts.add(make_ground(0.0f, 50.0f), lambert(vec3(rho)));
        if (with_quad) ts.add(make_quad(vec3(-20, 0.5f, 20), vec3(40, 0, 0), vec3(0, 0, -40)), lambert(vec3(0.5f)));
        EXPECT_TRUE(ts.commit());
        if (sun) ts.scene.lights.push_back(std::make_shared<SunLight>(vec3(0.3f, 1, 0.2f), 0.0f, vec3(3.0f)));
        else ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(1.0f)));
        look(ts.scene.camera, vec3(0, 0.3f, 0), vec3(0, 0, 0), vec3(0, 0, -1), 60.0f);  // under the quad
        RenderSettings s = box_settings(24, 24, 256);
        s.max_depth = 1;
        return ts.render(s);
    };
    for (bool sun : {false, true}) {
        const Stats without = region_stats(render(false, sun), "R", 0, 0, 24, 24);
        const Stats with = region_stats(render(true, sun), "R", 0, 0, 24, 24);
        SCOPED_TRACE(sun ? "sun" : "sky");
        EXPECT_LT(5.0 * with.stderr_, 0.005 * without.mean) << "not sharp enough";
        EXPECT_NEAR(with.mean, without.mean, 5.0 * std::hypot(with.stderr_, without.stderr_) + 1e-6);
    }
}

// Alpha-tested strands (1-texel stripes, strongly minified) are cut by one mask for every ray: seen
// from the light's own direction, every ground point the camera sees through a gap is lit (its shadow
// ray goes back through the same gap). The image must equal the camera's view of the ground times the
// lit value, pixel by pixel. The old rule (camera rays on mip-filtered alpha, shadow rays on the
// level-0 mask) saw the ground through minified strands that still shadowed it.
TEST(Visibility, AlphaTestedStrandsShadowExactlyWhereTheyAreSeen) {
    ImageRGBA im;
    im.width = im.height = 256;
    im.pixels.assign(4 * 256 * 256, 0.0f);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) im.at(x, y)[3] = (x % 3 == 0) ? 1.0f : 0.0f;  // a strand every 3 texels
    const auto tex = Texture::create(im);
    auto render = [&](bool lit) {
        TestScene ts;
        Material ground = lambert(vec3(1.0f));
        ground.unlit = !lit;  // unlit: the pixel is the camera's coverage of the ground
        ts.add(make_ground(0.0f, 50.0f), ground);
        Material strands = lambert(vec3(0.0f));
        strands.kind = Material::Cutout;
        strands.base = tex;
        strands.two_sided = true;
        AlphaMask* mask = new AlphaMask(make_alpha_mask(im, AlphaMask::Func::GE128));
        TriangleMesh q = make_quad(vec3(-2, 0.002f, 2), vec3(4, 0, 0), vec3(0, 0, -4));
        q.alpha = mask;
        ts.add(std::move(q), strands);
        EXPECT_TRUE(ts.commit());
        if (lit) ts.scene.lights.push_back(std::make_shared<SunLight>(vec3(0, 1, 0), 0.0f, vec3(kPiD)));
        look(ts.scene.camera, vec3(0, 40, 0), vec3(0), vec3(0, 0, -1), 4.0f);  // 256 texels on ~16 pixels
        RenderSettings s = box_settings(16, 16, 64);
        s.max_depth = 1;
        FrameImage img = ts.render(s);
        ts.meshes.clear();
        delete mask;
        return img;
    };
    const FrameImage seen = render(false), lit = render(true);
    const auto& cov = channel(seen, "R");
    const auto& val = channel(lit, "R");
    double coverage = 0.0, diff = 0.0;
    for (size_t i = 0; i < cov.size(); ++i) {
        // Lit value rho/pi * pi = 1. Camera rays diverge from the sun's direction by < 2 degrees,
        // so a sample within 7e-5 of a strand's edge may see a gap whose shadow ray meets the
        // strand: a few of 64 samples per pixel at most.
        EXPECT_NEAR(val[i], cov[i], 4.0 / 64.0) << "pixel " << i;
        diff += val[i] - cov[i];
        coverage += cov[i];
    }
    coverage /= static_cast<double>(cov.size());
    EXPECT_NEAR(diff / static_cast<double>(cov.size()), 0.0, 0.003);
    EXPECT_NEAR(coverage, 2.0 / 3.0, 0.05);  // the gaps are seen (not all strands, not none)
}

// Parallelogram lights: irradiance under a skewed quad light equals the numerically integrated
// value per pixel, and the camera sees the parallelogram's shape.
TEST(AreaLights, SkewedQuadLightIsAnExactParallelogram) {
    const float rho = 0.5f, Le = 4.0f;
    const vec3 corner(-0.4f, 1.0f, 0.3f), e1(0.8f, 0.0f, 0.0f), e2(0.5f, 0.0f, -0.6f);  // 58 deg apart
    TestScene ts;
    ts.add(make_ground(0.0f, 50.0f), lambert(vec3(rho)));
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<QuadLight>(corner, e2, e1, vec3(Le)));  // e2 x e1 faces down
    look(ts.scene.camera, vec3(0.2f, 0.8f, 1.6f), vec3(0.2f, 0.0f, 0.6f), vec3(0, 1, 0), 50.0f);  // below the light
    RenderSettings s = box_settings(12, 12, 4096);
    s.max_depth = 1;
    ts.scene.camera.width = ts.scene.camera.height = 12;  // for the expected values' rays
    const FrameImage img = ts.render(s);
    auto irradiance = [&](const vec3& p) {  // E = int Le cos_p cos_l / d^2 dA, 64 x 64 midpoint rule
        const vec3 n = glm::normalize(glm::cross(e2, e1));
        const float area = glm::length(glm::cross(e1, e2));
        double E = 0.0;
        for (int i = 0; i < 64; ++i)
            for (int j = 0; j < 64; ++j) {
                const vec3 q = corner + (i + 0.5f) / 64 * e1 + (j + 0.5f) / 64 * e2;
                const vec3 d = q - p;
                const double d2 = glm::dot(d, d), cp = d.y / std::sqrt(d2), cl = -glm::dot(d, n) / std::sqrt(d2);
                if (cp > 0 && cl > 0) E += Le * cp * cl / d2;
            }
        return E * area / (64.0 * 64.0);
    };
    double rel_sum = 0.0;
    int n = 0;
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 12; ++x) {
            const double expect = rho / kPiD * pixel_average(ts.scene.camera, x, y, 3, irradiance);
            const float got = pixel(img, "R", x, y);
            if (expect <= 0.0) continue;
            EXPECT_NEAR(got, expect, 0.03 * expect) << x << "," << y;  // per pixel: ~6 sigma at 4096 spp
            rel_sum += got / expect - 1.0;
            ++n;
        }
    EXPECT_NEAR(rel_sum / n, 0.0, 0.004) << "mean relative bias over " << n << " pixels";
    // Seen by the camera: a point inside the parallelogram but outside its bounding rectangle in
    // (e1, e2/|e2|) coordinates is hit; one just outside the slanted edge is not.
    QuadLight ql(corner, e1, e2, vec3(1.0f));
    float t;
    const vec3 inside = corner + 0.95f * e1 + 0.9f * e2;  // near the far slanted corner
    const vec3 outside = corner - 0.05f * e1 + 0.5f * e2;
    Ray up;
    up.dir = vec3(0, 1, 0);
    up.origin = inside - vec3(0, 1, 0);
    EXPECT_TRUE(ql.intersect(up, t));
    up.origin = outside - vec3(0, 1, 0);
    EXPECT_FALSE(ql.intersect(up, t));
}

// Eight sphere lights (past LightSelector::kSampleAllMax, so one is picked per vertex): each pixel
// matches the sum of the lights' exact irradiances, and so does the image-wide mean to 0.5 %.
TEST(ManyLights, EightSphereLightsMatchTheAnalyticSumPerPixel) {
    const float rho = 0.5f;
    TestScene ts;
    ts.add(make_ground(0.0f, 50.0f), lambert(vec3(rho)));
    ASSERT_TRUE(ts.commit());
    struct L {
        vec3 c;
        float r, Le;
    };
    std::vector<L> ls;
    for (int i = 0; i < 8; ++i) {
        const float a = 2.0f * float(kPiD) * i / 8.0f;
        ls.push_back({vec3(1.2f * std::cos(a), 0.8f + 0.1f * i, 1.2f * std::sin(a)), 0.1f + 0.01f * i, 10.0f + i});
        ts.scene.lights.push_back(std::make_shared<SphereLight>(ls.back().c, ls.back().r, vec3(ls.back().Le)));
    }
    look(ts.scene.camera, vec3(0, 3, 0), vec3(0), vec3(0, 0, -1), 30.0f);  // no light in view
    RenderSettings s = box_settings(12, 12, 16384);
    s.max_depth = 1;
    ts.scene.camera.width = ts.scene.camera.height = 12;
    const FrameImage img = ts.render(s);
    auto radiance = [&](const vec3& p) {
        double E = 0.0;
        for (const L& l : ls) {
            const vec3 d = l.c - p;
            const double dist = glm::length(d);
            E += kPiD * l.Le * (l.r / dist) * (l.r / dist) * (d.y / dist);
        }
        return rho / kPiD * E;
    };
    double rel = 0.0;
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 12; ++x) {
            const double expect = pixel_average(ts.scene.camera, x, y, 3, radiance);
            const float got = pixel(img, "R", x, y);
            EXPECT_NEAR(got, expect, 0.06 * expect) << x << "," << y;  // ~5 sigma per pixel
            rel += got / expect - 1.0;
        }
    EXPECT_NEAR(rel / 144.0, 0.0, 0.004);
}

// Lights of very different reach (one bright sphere near the ground, five dim ones far up): picking
// by estimated irradiance keeps every pixel's mean (both modes match the analytic sum) and has less
// error than picking uniformly (0.21 x the RMSE of uniform picking at 64 spp, measured; the test
// allows 0.6 x).
TEST(ManyLights, PickingByImportanceKeepsTheMeanAndCutsTheError) {
    const float rho = 0.5f;
    TestScene ts;
    ts.add(make_ground(0.0f, 50.0f), lambert(vec3(rho)));
    ASSERT_TRUE(ts.commit());
    struct L {
        vec3 c;
        float r, Le;
    };
    std::vector<L> ls = {{vec3(1.6f, 0.4f, 0.2f), 0.1f, 40.0f}};  // just outside the view
    for (int i = 0; i < 5; ++i) {
        const float a = 2.0f * float(kPiD) * i / 5.0f;
        ls.push_back({vec3(6.0f * std::cos(a), 5.0f, 6.0f * std::sin(a)), 0.2f, 4.0f});
    }
    for (const L& l : ls) ts.scene.lights.push_back(std::make_shared<SphereLight>(l.c, l.r, vec3(l.Le)));
    look(ts.scene.camera, vec3(0, 3, 0), vec3(0), vec3(0, 0, -1), 40.0f);
    auto radiance = [&](const vec3& p) {
        double E = 0.0;
        for (const L& l : ls) {
            const vec3 d = l.c - p;
            const double dist = glm::length(d);
            E += kPiD * l.Le * (l.r / dist) * (l.r / dist) * (d.y / dist);
        }
        return rho / kPiD * E;
    };
    constexpr int kRes = 16;
    ts.scene.camera.width = ts.scene.camera.height = kRes;
    std::vector<double> expect(kRes * kRes);
    for (int y = 0; y < kRes; ++y)
        for (int x = 0; x < kRes; ++x) expect[y * kRes + x] = pixel_average(ts.scene.camera, x, y, 3, radiance);
    auto relative_rmse = [&](LightSelection mode, int spp, double* bias) {
        RenderSettings s = box_settings(kRes, kRes, spp);
        s.max_depth = 1;
        s.light_selection = mode;
        const FrameImage img = ts.render(s);
        double se = 0.0, rel = 0.0;
        for (int i = 0; i < kRes * kRes; ++i) {
            const double e = pixel(img, "R", i % kRes, i / kRes) / expect[i] - 1.0;
            se += e * e;
            rel += e;
        }
        if (bias) *bias = rel / (kRes * kRes);
        return std::sqrt(se / (kRes * kRes));
    };
    const double uniform = relative_rmse(LightSelection::Uniform, 64, nullptr);
    const double importance = relative_rmse(LightSelection::Importance, 64, nullptr);
    EXPECT_LT(importance, 0.6 * uniform) << "importance " << importance << " uniform " << uniform;
    std::printf("relative RMSE at 64 spp: importance %.4f uniform %.4f\n", importance, uniform);
    // Unbiased: at 4096 spp the mean relative error over the pixels is far below 0.5 %.
    double bias_importance = 0.0, bias_uniform = 0.0;
    relative_rmse(LightSelection::Importance, 4096, &bias_importance);
    relative_rmse(LightSelection::Uniform, 4096, &bias_uniform);
    EXPECT_NEAR(bias_importance, 0.0, 0.003);
    EXPECT_NEAR(bias_uniform, 0.0, 0.003);
    std::printf("mean relative error at 4096 spp: importance %.5f uniform %.5f\n", bias_importance, bias_uniform);
}

// An environment map (a bright band above the horizon, a dim sky, black below): a Lambert plane reads
// rho/pi * int L cos, integrated here texel by texel.
TEST(EnvironmentMapRender, LambertPlaneMatchesTheIntegratedMap) {
    const float rho = 0.5f;
    ImageRGBA im;
    im.width = 64;
    im.height = 32;
    im.pixels.assign(4 * 64 * 32, 0.0f);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) {
            const float v = y < 16 ? ((y >= 10 && y < 14 && x < 20) ? 20.0f : 0.5f) : 0.0f;
            float* p = im.at(x, y);
            p[0] = p[1] = p[2] = v;
            p[3] = 1.0f;
        }
    const auto env = std::make_shared<EnvironmentMap>(im, 0.0f, 1.0f);
    TestScene ts;
    ts.add(make_ground(0.0f, 50.0f), lambert(vec3(rho)));
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(env);
    look(ts.scene.camera, vec3(0, 2, 0), vec3(0), vec3(0, 0, -1), 30.0f);
    RenderSettings s = box_settings(16, 16, 4096);
    s.max_depth = 1;
    const FrameImage img = ts.render(s);
    // E = sum over texels of L cos(theta) dOmega on a fine sub-grid (the map is nearest-sampled).
    double E = 0.0;
    const int sub = 8;
    for (int y = 0; y < 32 * sub; ++y)
        for (int x = 0; x < 64 * sub; ++x) {
            const vec2 uv((x + 0.5f) / (64 * sub), (y + 0.5f) / (32 * sub));
            const vec3 d = env->uv_to_dir(uv);
            if (d.y <= 0.0f) continue;
            const double theta = kPiD * uv.y;
            const double domega = (2.0 * kPiD / (64 * sub)) * (kPiD / (32 * sub)) * std::sin(theta);
            E += env->radiance(d).g * d.y * domega;
        }
    const double expect = rho / kPiD * E;
    const Stats st = region_stats(img, "G", 0, 0, 16, 16);
    EXPECT_LT(5.0 * st.stderr_, 0.005 * expect) << "not sharp enough";
    EXPECT_NEAR(st.mean, expect, 5.0 * st.stderr_ + 1e-4 * expect);
}

// A NaN in one colour channel of a light is counted as rejected samples, reported in the stats and
// the image metadata (the sidecar's source), and never reaches a pixel.
TEST(RejectedSamples, NanInOneChannelIsCountedAndReported) {
    TestScene ts;
    ts.add(make_quad(vec3(-1, -1, -3), vec3(2, 0, 0), vec3(0, 2, 0)), lambert(vec3(0.5f)));  // small, centred
    ASSERT_TRUE(ts.commit());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(1.0f, nan, 1.0f)));
    look(ts.scene.camera, vec3(0), vec3(0, 0, -1), vec3(0, 1, 0), 90.0f);
    RenderStats stats;
    const RenderSettings s = box_settings(8, 8, 4);
    auto r = render_frame(ts.scene, s, nullptr, &stats);
    ASSERT_TRUE(r.ok());
    EXPECT_GT(stats.rejected_samples, 0u);
    EXPECT_LE(stats.rejected_samples, stats.camera_samples);
    EXPECT_EQ(r->extra.at("rejected_samples"), std::to_string(stats.rejected_samples));
    for (const char* ch : {"R", "G", "B"})
        for (float v : channel(*r, ch)) EXPECT_TRUE(std::isfinite(v));
}

// Shadow catcher: the EXR is a premultiplied layer. Composited over a constant plate it equals the
// plate wherever nothing is shadowed (sky: RGB 0, A 0 even with a visible sky light; lit catcher:
// RGB 0, A 0), and darkens it by the shadow's density where the blocker shadows it.
TEST(ShadowCatcher, CompositesOverAPlateWithoutAddingTheSky) {
    TestScene ts;
    Material ground = lambert(vec3(0.5f));
    ground.shadow_catcher = true;
    ts.add(make_ground(0.0f, 50.0f), ground);
    ts.add(make_quad(vec3(0, 1, -1), vec3(2, 0, 0), vec3(0, 0, 2)), lambert(vec3(0.5f)));  // faces down, x in [0, 2]
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<SunLight>(vec3(0, 1, 0), 0.0f, vec3(2.0f)));
    ts.scene.lights.push_back(std::make_shared<ConstantEnvironment>(vec3(0.3f, 0.5f, 0.9f)));
    // Tilted view: the top rows see the sky beyond the ground's far edge.
    look(ts.scene.camera, vec3(-4, 1.5f, 0), vec3(6, 0.0f, 0.0f), vec3(0, 1, 0), 60.0f);
    RenderSettings s = box_settings(24, 16, 16);
    const FrameImage img = ts.render(s);
    const vec3 plate(0.2f, 0.4f, 0.6f);
    const auto& A = channel(img, "A");
    int sky = 0, lit = 0, shadow = 0;
    for (size_t i = 0; i < A.size(); ++i) {
        const vec3 rgb(channel(img, "R")[i], channel(img, "G")[i], channel(img, "B")[i]);
        const vec3 over = rgb + (1.0f - A[i]) * plate;
        const float id = channel(img, "id.object")[i];
        if (id == 0.0f) {  // sky
            ++sky;
            EXPECT_EQ(A[i], 0.0f);
            for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(over[c], plate[c]) << "sky pixel " << i;
        } else if (A[i] == 0.0f) {  // lit catcher
            ++lit;
            for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(over[c], plate[c]) << "lit pixel " << i;
        } else {
            ++shadow;
            for (int c = 0; c < 3; ++c) EXPECT_LE(over[c], plate[c] + 1e-6f);
        }
    }
    EXPECT_GT(sky, 0);
    EXPECT_GT(lit, 0);
    EXPECT_GT(shadow, 0);
}

}  // namespace md3r::test
