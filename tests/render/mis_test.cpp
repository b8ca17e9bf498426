// tests/render/mis_test.cpp — BSDF-only, light-only and MIS sampling agree (and match the analytic
// irradiance of a sphere light) on a Lambert plane lit by a small sphere light.
//
// Mode agreement is tested pixel by pixel: d_i = A_i - B_i has zero expectation when both are
// unbiased, so |mean(d)| < 5 * stderr(d). The analytic check uses the sphere's exact irradiance
// E = pi L (r/d)^2 cos(theta) evaluated at each pixel centre's ground point, and per pixel (over
// independent renders, against the irradiance averaged over the pixel's footprint).
#include <gtest/gtest.h>

#include "renderer/light/area_lights.h"
#include "renderer/light/environment.h"
#include "renderer/light/light_selection.h"
#include "renderer/light/sun.h"
#include "tests/render/render_test_scene.h"

namespace md3r::test {

namespace {

struct SphereLightScene {
    TestScene ts;
    vec3 center{0.0f, 1.0f, 0.0f};
    float radius = 0.25f;
    float Le = 8.0f;
    float rho = 0.5f;
    SphereLightScene() {
        ts.add(make_ground(0.0f, 50.0f), lambert(vec3(rho)));
        EXPECT_TRUE(ts.commit());
        ts.scene.lights.push_back(std::make_shared<SphereLight>(center, radius, vec3(Le)));
        // Look down at ground to the side of the light, light outside the view.
        look(ts.scene.camera, vec3(0.8f, 2.5f, 0.0f), vec3(0.8f, 0.0f, 0.0f), vec3(0, 0, -1), 20.0f);
    }
    FrameImage render(Sampling mode, int spp) {
        RenderSettings s = box_settings(16, 16, spp);
        s.sampling = mode;
        s.max_depth = 1;  // direct light only, so the analytic value is exact
        s.seed = 100 + static_cast<int>(mode);
        return ts.render(s);
    }
    double analytic(int x, int y) const { return analytic_at(x + 0.5f, y + 0.5f); }
    // Mean over a 6 x 6 grid inside the pixel (the box filter's footprint).
    double analytic_pixel(int x, int y) const {
        double sum = 0.0;
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) sum += analytic_at(x + (i + 0.5f) / 6, y + (j + 0.5f) / 6);
        return sum / 36.0;
    }
    double analytic_at(float fx, float fy) const {
        const CameraRay cr = ts.scene.camera.generate_ray(vec2(fx, fy), vec2(0.5f), 0.5f);
        const float t = -cr.ray.origin.y / cr.ray.dir.y;
        const vec3 p = cr.ray.origin + t * cr.ray.dir;
        const vec3 d = center - p;
        const float dist = glm::length(d);
        const float cos_theta = d.y / dist;
        return rho * Le * (radius / dist) * (radius / dist) * cos_theta;  // rho/pi * pi L sin^2 cos
    }
};

Stats diff_stats(const FrameImage& a, const FrameImage& b) {
    FrameImage d = a;
    for (auto& c : d.channels) {
        const OutputChannel* cb = b.find(c.name);
        for (size_t i = 0; i < c.data.size(); ++i) c.data[i] -= cb->data[i];
    }
    return region_stats(d, "R", 0, 0, a.width, a.height);
}

}  // namespace

TEST(Mis, BsdfLightAndMisSamplingAgreeWithinNoise) {
    SphereLightScene sc;
    sc.ts.scene.camera.width = 16;
    sc.ts.scene.camera.height = 16;
    const FrameImage bsdf = sc.render(Sampling::Bsdf, 1024);
    const FrameImage light = sc.render(Sampling::Light, 256);
    const FrameImage mis = sc.render(Sampling::Mis, 256);
    for (auto [a, b, what] : {std::tuple{&bsdf, &light, "bsdf-light"}, std::tuple{&bsdf, &mis, "bsdf-mis"},
                              std::tuple{&light, &mis, "light-mis"}}) {
        const Stats d = diff_stats(*a, *b);
        EXPECT_NEAR(d.mean, 0.0, 5.0 * d.stderr_) << what << " stderr " << d.stderr_;
    }
    // All three against the analytic irradiance (pixel-centre evaluation; footprint error < 0.2%).
    double expected = 0.0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) expected += sc.analytic(x, y);
    expected /= 256.0;
    for (const FrameImage* img : {&bsdf, &light, &mis}) {
        const Stats st = region_stats(*img, "R", 0, 0, 16, 16);
        // stderr over pixels includes the (small) spatial variation: conservative.
        EXPECT_NEAR(st.mean, expected, 5.0 * st.stderr_ + 0.003 * expected);
    }
    // MIS must not be noisier than the worse single strategy (same spp).
    EXPECT_LE(region_stats(mis, "R", 0, 0, 16, 16).stderr_, 1.25 * region_stats(light, "R", 0, 0, 16, 16).stderr_ + 1e-6);
}

// Each pixel of the MIS render against its own analytic value: mean and standard error over 32
// independent renders (seeds), |mean - analytic| < 5 stderr per pixel; and the relative bias
// averaged over the pixels below 0.3 % (its own standard error is ~0.05 %), so a 0.5 % bias fails.
TEST(Mis, EveryPixelMatchesTheAnalyticIrradiance) {
    SphereLightScene sc;
    sc.ts.scene.camera.width = 16;
    sc.ts.scene.camera.height = 16;
    constexpr int kRuns = 32;  // enough that the per-pixel stderr estimate itself is reliable
    std::vector<std::vector<float>> runs;
    for (int k = 0; k < kRuns; ++k) {
        RenderSettings s = box_settings(16, 16, 128);
        s.max_depth = 1;
        s.seed = 1000 + k;
        runs.push_back(channel(sc.ts.render(s), "R"));
    }
    double rel_sum = 0.0;
    int bad = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const size_t i = static_cast<size_t>(y) * 16 + x;
            double m = 0.0, m2 = 0.0;
            for (const auto& r : runs) {
                m += r[i];
                m2 += double(r[i]) * r[i];
            }
            m /= kRuns;
            const double se = std::sqrt(std::max(0.0, m2 / kRuns - m * m) / (kRuns - 1));
            const double a = sc.analytic_pixel(x, y);
            if (std::fabs(m - a) > 5.0 * se + 1e-4 * a) {
                ++bad;
                ADD_FAILURE() << "pixel " << x << "," << y << ": " << m << " +- " << se << " vs analytic " << a;
            }
            rel_sum += m / a - 1.0;
        }
    EXPECT_EQ(bad, 0);
    EXPECT_NEAR(rel_sum / 256.0, 0.0, 0.003);
}

TEST(Mis, DeltaSunIsLitInEveryMode) {
    TestScene ts;
    ts.add(make_ground(0.0f, 50.0f), lambert(vec3(0.5f)));
    ASSERT_TRUE(ts.commit());
    ts.scene.lights.push_back(std::make_shared<SunLight>(vec3(0, 1, 0), 0.0f, vec3(2.0f)));
    look(ts.scene.camera, vec3(0, 2, 0), vec3(0), vec3(0, 0, -1), 30.0f);
    for (Sampling m : {Sampling::Bsdf, Sampling::Light, Sampling::Mis}) {
        RenderSettings s = box_settings(8, 8, 4);
        s.sampling = m;
        const FrameImage img = ts.render(s);
        EXPECT_NEAR(region_stats(img, "R", 0, 0, 8, 8).mean, 0.5 / 3.14159265358979 * 2.0, 1e-4);
    }
}

// `runs` renders (16x16 px, 16 spp, direct light only) of the red channel at `light_samples`, each
// with its own seed (from seed_base).
static std::vector<std::vector<float>> direct_light_runs(TestScene& ts, int light_samples, int runs, int seed_base) {
    std::vector<std::vector<float>> out;
    for (int k = 0; k < runs; ++k) {
        RenderSettings s = box_settings(16, 16, 16);
        s.max_depth = 1;
        s.light_samples = light_samples;
        s.seed = static_cast<uint64_t>(seed_base + k + 100 * light_samples);
        out.push_back(channel(ts.render(s), "R"));
    }
    return out;
}

// More shadow-ray samples at the first hit (render.light_samples) combine with the BSDF sample by
// the multi-sample power heuristic: the mean is unchanged and the noise falls. Per pixel over 16
// independent renders each, |mean_1 - mean_4| < 5 stderr; and 4 samples must cut the pixels'
// standard deviation below 0.75 x that of 1 (ideal: 0.5 for light-sampled direct light).
TEST(Mis, MoreLightSamplesAtTheFirstHitKeepTheMeanAndCutTheNoise) {
    SphereLightScene sc;
    sc.ts.scene.camera.width = 16;
    sc.ts.scene.camera.height = 16;
    constexpr int kRuns = 16;
    const auto one = direct_light_runs(sc.ts, 1, kRuns, 2000), four = direct_light_runs(sc.ts, 4, kRuns, 2000);
    int bad = 0;
    double sd1 = 0.0, sd4 = 0.0;
    for (size_t i = 0; i < 256; ++i) {
        double m[2] = {0, 0}, m2[2] = {0, 0};
        for (int k = 0; k < kRuns; ++k) {
            m[0] += one[k][i], m2[0] += double(one[k][i]) * one[k][i];
            m[1] += four[k][i], m2[1] += double(four[k][i]) * four[k][i];
        }
        double var[2];
        for (int j = 0; j < 2; ++j) {
            m[j] /= kRuns;
            var[j] = std::max(0.0, m2[j] / kRuns - m[j] * m[j]) * kRuns / (kRuns - 1);
        }
        sd1 += std::sqrt(var[0]);
        sd4 += std::sqrt(var[1]);
        if (std::fabs(m[0] - m[1]) > 5.0 * std::sqrt((var[0] + var[1]) / kRuns) + 1e-5) ++bad;
    }
    EXPECT_EQ(bad, 0);
    EXPECT_LT(sd4, 0.75 * sd1) << "mean pixel sd: 1 sample " << sd1 / 256 << ", 4 samples " << sd4 / 256;
}

// With two lights the first hit shares its light_samples (LightSelector::samples_of: here 3 to a
// bright sky, 1 to a large dim sphere), and a BSDF sample reaching a light must weigh itself against
// that light's own count (both are hit often). The image mean must equal the one-sample render's:
// over the pixels' differences of 16-render means, |mean| < 5 stderr (weighing the BSDF hits against
// 4 samples instead of the lights' own counts fails this: a 5 % bias).
TEST(Mis, SharedLightSamplesOfTwoLightsKeepTheMean) {
    TestScene ts;
    ts.add(make_ground(0.0f, 50.0f), lambert(vec3(0.5f)));
    ASSERT_TRUE(ts.commit());
    auto sky = std::make_shared<ConstantEnvironment>(vec3(1.0f));
    auto large = std::make_shared<SphereLight>(vec3(0.0f, 2.0f, 0.0f), 1.2f, vec3(1.0f));
    sky->visibility.camera = large->visibility.camera = false;  // the ground's light only
    ts.scene.lights = {sky, large};
    ASSERT_EQ(LightSelector(ts.scene.lights).samples_of(0, 4, vec3(0.0f), vec3(0, 1, 0)), 3);
    ASSERT_EQ(LightSelector(ts.scene.lights).samples_of(1, 4, vec3(0.0f), vec3(0, 1, 0)), 1);
    look(ts.scene.camera, vec3(0.3f, 3.5f, 0.0f), vec3(0.3f, 0.0f, 0.0f), vec3(0, 0, -1), 30.0f);
    constexpr int kRuns = 16, kPixels = 256;
    auto pixel_means = [&](int light_samples) {
        std::vector<double> mean(kPixels, 0.0);
        for (const auto& r : direct_light_runs(ts, light_samples, kRuns, 3000))
            for (int i = 0; i < kPixels; ++i) mean[i] += r[i] / kRuns;
        return mean;
    };
    const auto one = pixel_means(1), four = pixel_means(4);
    double sum = 0.0, sum2 = 0.0, level = 0.0;
    for (int i = 0; i < kPixels; ++i) {
        const double d = one[i] - four[i];
        sum += d, sum2 += d * d, level += one[i];
    }
    const double mean = sum / kPixels, sd = std::sqrt(std::max(0.0, sum2 / kPixels - mean * mean));
    const double stderr_mean = sd / std::sqrt(double(kPixels));
    EXPECT_LT(std::fabs(mean), 5.0 * stderr_mean) << "mean difference " << mean << " of a level " << level / kPixels;
    EXPECT_LT(stderr_mean, 0.001 * level / kPixels);  // it resolves a 0.5 % bias
}

}  // namespace md3r::test
