// tests/unit/accel_motion_test.cpp — deformation motion blur (K = 2, 3) and shutter-time clamping.
#include <gtest/gtest.h>

#include "tests/unit/accel_test_meshes.h"

namespace md3r {
namespace {

// Triangle in z = -2 whose cross-section at y = 0 is x ∈ [c-1, c]: it covers the ray at x = 0
// exactly when c ∈ [0, 1].
std::array<vec3, 3> strip_at(float c) {
    return {vec3{c - 1, -5, -2}, vec3{c + 1, -5, -2}, vec3{c - 1, 5, -2}};
}

// Fraction of N midpoint-sampled shutter times at which the ray at x = y = 0 hits.
double hit_fraction(const Accel& accel, int n) {
    int hits = 0;
    for (int i = 0; i < n; ++i) {
        Hit h;
        hits += accel.intersect(test::down_ray(0, 0, 0, (i + 0.5f) / n), h) ? 1 : 0;
    }
    return static_cast<double>(hits) / n;
}

// Analytic fraction for piecewise-linear c(time) through equidistant steps: measure of
// {time : 0 <= c(time) <= 1}, integrated segment by segment.
double analytic_fraction(const std::vector<float>& c) {
    const int segs = static_cast<int>(c.size()) - 1;
    double total = 0;
    for (int s = 0; s < segs; ++s) {
        const double a = c[s], b = c[s + 1];
        if (a == b) { total += (a >= 0 && a <= 1) ? 1.0 / segs : 0.0; continue; }
        // c = a + (b-a) f, f ∈ [0,1]; solve 0 <= c <= 1.
        double f0 = (0 - a) / (b - a), f1 = (1 - a) / (b - a);
        if (f0 > f1) std::swap(f0, f1);
        f0 = std::max(f0, 0.0); f1 = std::min(f1, 1.0);
        if (f1 > f0) total += (f1 - f0) / segs;
    }
    return total;
}

void expect_fraction(const std::vector<float>& c, double known) {
    std::vector<std::array<vec3, 3>> steps;
    for (float ci : c) steps.push_back(strip_at(ci));
    TriangleMesh m = test::triangle_mesh(steps);
    auto accel = test::make_accel(BvhPolicy::Auto);
    accel->add_dynamic_mesh(m);
    ASSERT_TRUE(accel->commit_frame().ok());
    const int n = 1000;
    const double expect = analytic_fraction(c);
    EXPECT_NEAR(expect, known, 1e-9);  // the analytic helper itself
    EXPECT_NEAR(hit_fraction(*accel, n), expect, 1.0 / n);
    EXPECT_EQ(accel->stats().last_commit_policy, BvhPolicy::Rebuild);  // Auto never refits MB
}

TEST(AccelMotion, TwoStepHitFractionMatchesAnalyticCoverage) {
    expect_fraction({-1.0f, 2.0f}, 1.0 / 3.0);   // c ∈ [0,1] for time ∈ [1/3, 2/3]
}

TEST(AccelMotion, ThreeStepInterpolatesPiecewiseLinearly) {
    // Straight interpolation from step 0 to 2 would never cover the ray; piecewise: [0.2,0.4] ∪ [0.6,0.8].
    expect_fraction({-1.0f, 1.5f, -1.0f}, 0.4);
}

TEST(AccelMotion, ShutterEndpointsAndOutOfRangeTimesAreClampedNotFatal) {
    TriangleMesh m = test::triangle_mesh({strip_at(0.5f), strip_at(3.0f)});  // covered at 0, not at 1
    auto accel = test::make_accel();
    accel->add_dynamic_mesh(m);
    ASSERT_TRUE(accel->commit_frame().ok());
    Hit h;
    EXPECT_TRUE(accel->intersect(test::down_ray(0, 0, 0, 0.0f), h));
    EXPECT_FALSE(accel->intersect(test::down_ray(0, 0, 0, 1.0f), h));
    EXPECT_TRUE(accel->occluded(test::down_ray(0, 0, 0, 0.0f)));
    EXPECT_FALSE(accel->occluded(test::down_ray(0, 0, 0, 1.0f)));
    // Debug builds assert (a caller bug); release builds clamp into [0, 1] and never reach Embree's abort.
    bool below = false, above = true, occ_below = false;
    EXPECT_DEBUG_DEATH(below = accel->intersect(test::down_ray(0, 0, 0, -0.1f), h), "time");
    EXPECT_DEBUG_DEATH(above = accel->intersect(test::down_ray(0, 0, 0, 1.1f), h), "time");
    EXPECT_DEBUG_DEATH(occ_below = accel->occluded(test::down_ray(0, 0, 0, -0.1f)), "time");
#ifdef NDEBUG
    EXPECT_TRUE(below);
    EXPECT_FALSE(above);
    EXPECT_TRUE(occ_below);
#else
    (void)below; (void)above; (void)occ_below;
#endif
}

}  // namespace
}  // namespace md3r
