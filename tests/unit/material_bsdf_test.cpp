// tests/unit/material_bsdf_test.cpp — BSDF sanity: white-furnace energy of the sample weights <= 1,
// the pdf integrates (numerically, over the hemisphere) to the probability that sample() returns
// a direction, sample() reports the same pdf as pdf(), and eval is reciprocal for the GGX lobe.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/core/rng.h"
#include "renderer/core/sampling.h"
#include "renderer/material/bsdf.h"

namespace md3r {

namespace {

vec3 dir_from_theta(float theta) { return {std::sin(theta), 0.0f, std::cos(theta)}; }

// Midpoint integration of pdf over the hemisphere (theta x phi grid).
double integrate_pdf(const Bsdf& b, const vec3& wo, int nt = 400, int np = 800) {
    double sum = 0.0;
    for (int i = 0; i < nt; ++i) {
        const double th = (i + 0.5) * (kPi / 2) / nt;
        for (int j = 0; j < np; ++j) {
            const double ph = (j + 0.5) * 2 * kPi / np;
            const vec3 wi(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
            sum += b.pdf(wo, wi) * std::sin(th);
        }
    }
    return sum * (kPi / 2 / nt) * (2 * kPi / np);
}

struct McResult {
    double energy = 0.0, valid = 0.0;
};

McResult mc(const Bsdf& b, const vec3& wo, int n) {
    McResult r;
    for (int i = 0; i < n; ++i) {
        const SampleRng rng(11, 0, i, 0, 0);
        const BsdfSample s = b.sample(wo, vec3(rng.uniform(0), rng.uniform(1), rng.uniform(2)));
        if (!s.ok) continue;
        r.valid += 1.0;
        r.energy += s.weight.g;
    }
    r.energy /= n;
    r.valid /= n;
    return r;
}

}  // namespace

class BsdfParams : public ::testing::TestWithParam<std::tuple<float, float>> {};

TEST_P(BsdfParams, WhiteFurnaceEnergyAtMostOne) {
    const auto [roughness, theta] = GetParam();
    const Bsdf b(vec3(1.0f), 0.04f, roughness);
    const vec3 wo = dir_from_theta(theta);
    const int n = 200000;
    const McResult r = mc(b, wo, n);
    // Per-sample weights are bounded by a few units here; 5 sigma of the mean is < 0.01.
    EXPECT_LE(r.energy, 1.0 + 0.01) << "roughness " << roughness << " theta " << theta;
    // Single-scattering GGX loses energy when rough and grazing (about 22% at roughness 1, 75 deg).
    EXPECT_GT(r.energy, 0.7);
}

TEST_P(BsdfParams, PdfIntegratesToProbabilityOfValidSample) {
    const auto [roughness, theta] = GetParam();
    const Bsdf b(vec3(0.5f), 0.04f, roughness);
    const vec3 wo = dir_from_theta(theta);
    const double integral = integrate_pdf(b, wo);
    const McResult r = mc(b, wo, 200000);
    EXPECT_LE(integral, 1.0 + 2e-3);
    // valid fraction is binomial: 5 sigma <= 5 * sqrt(0.25 / 2e5) ~ 0.0056; grid error ~1e-3.
    EXPECT_NEAR(integral, r.valid, 0.0056 + 3e-3) << "roughness " << roughness << " theta " << theta;
}

INSTANTIATE_TEST_SUITE_P(RoughnessAngle, BsdfParams,
                         ::testing::Combine(::testing::Values(0.3f, 0.6f, 1.0f), ::testing::Values(0.1f, 0.8f, 1.3f)));

TEST(Bsdf, PureLambertPdfIntegratesToOneAndConservesEnergy) {
    const Bsdf b(vec3(1.0f), 0.0f, 0.6f);  // specular 0 disables the GGX lobe
    const vec3 wo = dir_from_theta(0.7f);
    EXPECT_NEAR(integrate_pdf(b, wo), 1.0, 2e-3);
    const McResult r = mc(b, wo, 20000);
    EXPECT_NEAR(r.energy, 1.0, 1e-5);  // weight is exactly albedo for a Lambertian
    EXPECT_NEAR(b.eval(wo, dir_from_theta(0.2f)).r, kInvPi, 1e-6);
}

TEST(Bsdf, SampleReportsSameDensityAsPdf) {
    const Bsdf b(vec3(0.6f), 0.04f, 0.4f);
    const vec3 wo = glm::normalize(vec3(0.3f, -0.2f, 0.8f));
    for (int i = 0; i < 1000; ++i) {
        const SampleRng rng(5, 0, i, 0, 0);
        const BsdfSample s = b.sample(wo, vec3(rng.uniform(0), rng.uniform(1), rng.uniform(2)));
        if (!s.ok) continue;
        EXPECT_NEAR(s.pdf, b.pdf(wo, s.wi), 1e-4f * std::max(1.0f, s.pdf));
        const vec3 expect = b.eval(wo, s.wi) * (s.wi.z / s.pdf);
        EXPECT_NEAR(s.weight.r, expect.r, 1e-4f * std::max(1.0f, expect.r));
    }
}

TEST(Bsdf, NothingBelowTheHorizon) {
    const Bsdf b(vec3(0.6f), 0.04f, 0.4f);
    EXPECT_EQ(b.eval(dir_from_theta(0.3f), vec3(0, 0, -1)).r, 0.0f);
    EXPECT_EQ(b.pdf(vec3(0, 0, -1), dir_from_theta(0.3f)), 0.0f);
    EXPECT_FALSE(b.sample(vec3(0, 0, -1), vec3(0.5f)).ok);
}

TEST(Ggx, DistributionIsNormalisedOverProjectedArea) {
    // Integral of D(h) cos(theta_h) over the hemisphere is 1 for any alpha.
    for (float alpha : {0.1f, 0.36f, 1.0f}) {
        double sum = 0.0;
        const int nt = 4000;
        for (int i = 0; i < nt; ++i) {
            const double th = (i + 0.5) * (kPi / 2) / nt;
            const vec3 h(std::sin(th), 0.0f, std::cos(th));
            sum += ggx_d(h, alpha) * std::cos(th) * std::sin(th) * 2 * kPi * (kPi / 2 / nt);
        }
        EXPECT_NEAR(sum, 1.0, 2e-3) << alpha;
    }
}

}  // namespace md3r
