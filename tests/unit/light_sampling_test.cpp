// tests/unit/light_sampling_test.cpp — light sampling: pdfs match between sample() and pdf(),
// importance-sampled estimates of known integrals (environment map power, sphere/quad irradiance).
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/core/frame.h"
#include "renderer/core/rng.h"
#include "renderer/core/sampling.h"
#include "renderer/light/area_lights.h"
#include "renderer/light/distribution.h"
#include "renderer/light/environment.h"
#include "renderer/light/light_selection.h"
#include "renderer/light/sun.h"

namespace md3r {

namespace {

ImageRGBA test_envmap() {
    ImageRGBA im;
    im.width = 32;
    im.height = 16;
    im.pixels.assign(4 * 32 * 16, 0.0f);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x) {
            float* p = im.at(x, y);
            const float v = 0.1f + (x == 5 && y == 4 ? 50.0f : 0.0f) + 0.05f * float(x % 7);
            p[0] = v;
            p[1] = 0.5f * v;
            p[2] = 2.0f * v;
            p[3] = 1.0f;
        }
    return im;
}

}  // namespace

TEST(EnvironmentMap, ImportanceSampledIntegralMatchesExactSum) {
    const ImageRGBA im = test_envmap();
    const EnvironmentMap env(im, 30.0f, 2.0f);
    // Exact integral of the green channel over the sphere: sum L * solid angle of the texel row.
    double exact = 0.0;
    for (int y = 0; y < im.height; ++y) {
        const double t0 = kPi * y / im.height, t1 = kPi * (y + 1) / im.height;
        const double dw = 2 * kPi / im.width * (std::cos(t0) - std::cos(t1));
        for (int x = 0; x < im.width; ++x) exact += 2.0 * im.at(x, y)[1] * dw;
    }
    double est = 0.0, est2 = 0.0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const LightSample s = env.sample(vec3(0), SampleRng(1, 0, i, 0, 0).uniform2(0));
        ASSERT_GT(s.pdf, 0.0f);
        ASSERT_NEAR(s.pdf, env.pdf(vec3(0), s.wi), 2e-3f * s.pdf);
        ASSERT_NEAR(s.radiance.g, env.radiance(s.wi).g, 1e-5f);
        const double v = s.radiance.g / s.pdf;
        est += v;
        est2 += v * v;
    }
    est /= n;
    const double sigma = std::sqrt(std::max(0.0, est2 / n - est * est) / n);
    EXPECT_NEAR(est, exact, 5 * sigma + 1e-4 * exact) << "sigma " << sigma;
}

TEST(EnvironmentMap, RotationTurnsTheMapAboutY) {
    const ImageRGBA im = test_envmap();
    const EnvironmentMap a(im, 0.0f, 1.0f), b(im, 90.0f, 1.0f);
    const vec3 d = glm::normalize(vec3(0.3f, 0.4f, -0.8f));
    // b rotated by +90 deg about +Y: direction R(d) in b looks up what d looks up in a.
    const float c = 0.0f, s = 1.0f;
    const vec3 rd(c * d.x + s * d.z, d.y, -s * d.x + c * d.z);
    EXPECT_EQ(a.radiance(d).r, b.radiance(rd).r);
    const vec2 uv = a.dir_to_uv(a.uv_to_dir(vec2(0.3f, 0.6f)));
    EXPECT_NEAR(uv.x, 0.3f, 1e-5f);
    EXPECT_NEAR(uv.y, 0.6f, 1e-5f);
    EXPECT_NEAR(a.uv_to_dir(vec2(0.0f, 0.5f)).z, -1.0f, 1e-5f);  // u = 0 looks down -Z
}

TEST(SphereLight, ConeSamplingGivesExactIrradiance) {
    const SphereLight l(vec3(0, 2, 0), 0.5f, vec3(3.0f));
    const vec3 p(0.7f, 0, 0), n(0, 1, 0);
    double est = 0.0;
    const int n_s = 50000;
    for (int i = 0; i < n_s; ++i) {
        const LightSample s = l.sample(p, SampleRng(2, 0, i, 0, 0).uniform2(0));
        ASSERT_GT(s.pdf, 0.0f);
        ASSERT_NEAR(s.pdf, l.pdf(p, s.wi), 1e-3f * s.pdf);
        // The sampled point lies on the sphere.
        ASSERT_NEAR(glm::length(p + s.dist * s.wi - vec3(0, 2, 0)), 0.5f, 1e-3f);
        est += s.radiance.r * std::max(0.0f, glm::dot(s.wi, n)) / s.pdf;
    }
    est /= n_s;
    const vec3 d = vec3(0, 2, 0) - p;
    const double dist = glm::length(d);
    const double exact = kPi * 3.0 * (0.25 / (dist * dist)) * (d.y / dist);
    EXPECT_NEAR(est, exact, 0.01 * exact);
}

TEST(QuadLight, AreaSamplingPdfMatchesAndEmitsOneSided) {
    const QuadLight q(vec3(-0.5f, 2, -0.5f), vec3(1, 0, 0), vec3(0, 0, 1), vec3(1.0f));  // normal -Y
    const vec3 p(0.2f, 0, 0.1f);
    double est = 0.0;
    const int n = 50000;
    for (int i = 0; i < n; ++i) {
        const LightSample s = q.sample(p, SampleRng(3, 0, i, 0, 0).uniform2(0));
        ASSERT_GT(s.pdf, 0.0f);
        ASSERT_NEAR(s.pdf, q.pdf(p, s.wi), 1e-3f * s.pdf);
        est += s.radiance.r * s.wi.y / s.pdf;
    }
    est /= n;
    // Exact irradiance by midpoint integration over the square: E = int L cos_p cos_l / r^2 dA.
    double exact = 0.0;
    const int m = 400;
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
            const vec3 d = vec3(-0.5f + (i + 0.5f) / m, 2.0f, -0.5f + (j + 0.5f) / m) - p;
            const double r2 = glm::dot(d, d);
            exact += (d.y * d.y / (r2 * r2)) / (double(m) * m);
        }
    EXPECT_NEAR(est, exact, 0.01 * exact);
    EXPECT_EQ(q.sample(vec3(0, 3, 0), vec2(0.5f)).pdf, 0.0f);  // behind the emitting side
    Ray r;
    r.origin = p;
    r.dir = vec3(0, 1, 0);
    float t;
    EXPECT_TRUE(q.intersect(r, t));
    EXPECT_NEAR(t, 2.0f, 1e-5f);
}

TEST(SunLight, DiskRadianceGivesNormalIncidenceIrradiance) {
    const SunLight sun(vec3(0, 1, 0), 2.0f, vec3(5.0f));
    double est = 0.0;
    const int n = 10000;
    for (int i = 0; i < n; ++i) {
        const LightSample s = sun.sample(vec3(0), SampleRng(4, 0, i, 0, 0).uniform2(0));
        ASSERT_NEAR(s.pdf, sun.pdf(vec3(0), s.wi), 1e-3f * s.pdf);
        est += s.radiance.r * s.wi.y / s.pdf;
    }
    EXPECT_NEAR(est / n, 5.0, 1e-3);
    EXPECT_TRUE(SunLight(vec3(0, 1, 0), 0.0f, vec3(1)).delta());
}

TEST(Distribution1D, SamplesProportionallyToWeights) {
    const Distribution1D d({1.0f, 0.0f, 3.0f});
    int counts[3] = {0, 0, 0};
    for (int i = 0; i < 40000; ++i) {
        float pdf;
        int idx;
        d.sample(SampleRng(5, 0, i, 0, 0).uniform(0), pdf, idx);
        ++counts[idx];
    }
    EXPECT_EQ(counts[1], 0);
    EXPECT_NEAR(counts[0] / 40000.0, 0.25, 0.01);
}

// sample_at_n computes side by side what sample_at computes one at a time: the same bits (the
// integrator relies on it for pixel-identical renders), for any count and normal.
TEST(LightSampling, BatchedSamplesAreBitForBitTheSingleOnes) {
    const ConstantEnvironment env(vec3(0.7f, 0.8f, 1.1f));
    const SunLight sun(glm::normalize(vec3(0.3f, 1.0f, 0.2f)), 0.53f, vec3(2.0f));
    SampleRng rng(11, 0, 0, 0, 0);
    const Light* lights[] = {&env, &sun};
    for (int trial = 0; trial < 200; ++trial) {
        vec3 n = sample_uniform_sphere(rng.uniform2(3 * trial));
        if (trial == 0) n = vec3(0.0f, 0.0f, 1.0f);
        if (trial == 1) n = vec3(0.0f, 0.0f, -1.0f);
        const Frame frame(n);
        vec2 u[Light::kMaxBatch];
        for (int i = 0; i < Light::kMaxBatch; ++i) u[i] = rng.uniform2(3 * trial + 1 + 1000 * i);
        u[0] = vec2(0.5f);  // the disk's centre
        u[1] = vec2(0.0f, 0.99999994f);
        for (const Light* light : lights)
            for (int count = 1; count <= Light::kMaxBatch; ++count) {
                LightSample out[Light::kMaxBatch];
                light->sample_at_n(vec3(1.0f, 2.0f, 3.0f), frame, u, count, out);
                for (int i = 0; i < count; ++i) {
                    const LightSample one = light->sample_at(vec3(1.0f, 2.0f, 3.0f), n, u[i]);
                    for (int c = 0; c < 3; ++c) {
                        EXPECT_EQ(out[i].wi[c], one.wi[c]) << "trial " << trial << " count " << count << " i " << i;
                        EXPECT_EQ(out[i].radiance[c], one.radiance[c]);
                    }
                    EXPECT_EQ(out[i].pdf, one.pdf);
                    EXPECT_EQ(out[i].dist, one.dist);
                    EXPECT_EQ(out[i].delta, one.delta);
                }
            }
    }
}

}  // namespace md3r

namespace md3r {

// The first hit's samples per light when every light is sampled: a lone light takes the whole
// budget; several share it by importance times the part of the hemisphere they cover, rounded, at
// least 1 each, none above the budget.
TEST(LightSelection, FirstHitSamplesFollowTheLightsShares) {
    const vec3 p(0.0f), n(0.0f, 1.0f, 0.0f);
    LightList lone = {std::make_shared<SunLight>(n, 0.53f, vec3(1.0f))};
    EXPECT_EQ(LightSelector(lone).samples_of(0, 4, p, n), 4);
    // A sky of irradiance 3 pi and a sun of irradiance pi straight above: importance shares 3/4 and
    // 1/4; the sky covers the hemisphere, the sun's disk almost nothing.
    LightList two = {std::make_shared<ConstantEnvironment>(vec3(3.0f)), std::make_shared<SunLight>(n, 0.53f, vec3(kPi))};
    EXPECT_EQ(two[0]->hemisphere_share(p), 1.0f);
    EXPECT_LT(two[1]->hemisphere_share(p), 1e-4f);
    const LightSelector sel(two);
    EXPECT_EQ(sel.samples_of(0, 4, p, n), 3);
    EXPECT_EQ(sel.samples_of(1, 4, p, n), 1);
    EXPECT_EQ(sel.samples_of(0, 8, p, n), 6);
    EXPECT_EQ(sel.samples_of(1, 8, p, n), 1);
    EXPECT_EQ(sel.samples_of(0, 1, p, n), 1);
    // Facing away from the sun, the sky's share is all.
    EXPECT_EQ(sel.samples_of(0, 4, p, -n), 4);
    EXPECT_EQ(sel.samples_of(1, 4, p, -n), 1);
    // Uniform selection has no importances: every light takes the budget.
    const LightSelector uniform(two, LightSelection::Uniform);
    EXPECT_EQ(uniform.samples_of(0, 4, p, n), 4);
    EXPECT_EQ(uniform.samples_of(1, 4, p, n), 4);
    // A sphere of radius 1.2 at distance 2 covers 1 - cos(asin 0.6) = 0.2 of the hemisphere.
    EXPECT_NEAR(SphereLight(vec3(0, 2, 0), 1.2f, vec3(1.0f)).hemisphere_share(p), 0.2f, 1e-6f);
}

// samples_of_all (the first hit's loop) gives each light what samples_of gives it alone.
TEST(LightSelection, AllLightsCountsAreEachLightsOwn) {
    const vec3 p(0.0f), n(0.0f, 1.0f, 0.0f);
    LightList three = {std::make_shared<ConstantEnvironment>(vec3(3.0f)), std::make_shared<SunLight>(n, 0.53f, vec3(kPi)),
                       std::make_shared<SphereLight>(vec3(0, 2, 0), 1.2f, vec3(0.1f))};
    for (const LightSelection mode : {LightSelection::Importance, LightSelection::Uniform})
        for (const vec3 normal : {n, -n, vec3(1, 0, 0)})
            for (const int budget : {1, 4, 8}) {
                const LightSelector sel(three, mode);
                int all[LightSelector::kSampleAllMax] = {};
                sel.samples_of_all(budget, p, normal, all);
                for (int i = 0; i < 3; ++i) EXPECT_EQ(all[i], sel.samples_of(i, budget, p, normal)) << i << " " << budget;
            }
    const LightSelector sel(three);
    int all[LightSelector::kSampleAllMax] = {};
    sel.samples_of_all(4, p, n, all);
    EXPECT_GT(all[0], 1);  // the sky takes more than the sun's one
    EXPECT_EQ(all[1], 1);
}

}  // namespace md3r
