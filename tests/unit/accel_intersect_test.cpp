// tests/unit/accel_intersect_test.cpp — closest-hit and occlusion queries against analytic geometry.
#include <gtest/gtest.h>

#include "tests/unit/accel_test_meshes.h"

namespace md3r {
namespace {

using test::down_ray;
using test::make_accel;

TEST(AccelIntersect, TriangleHitReportsDistanceBarycentricsAndCcwNormal) {
    const vec3 p0{0.3f, -1.2f, -4.0f}, p1{2.1f, 0.4f, -5.5f}, p2{-0.8f, 1.7f, -3.2f};
    TriangleMesh m = test::triangle_mesh({{p0, p1, p2}});
    auto accel = make_accel(BvhPolicy::Rebuild);
    ASSERT_TRUE(accel);
    const uint32_t id = accel->add_dynamic_mesh(m);
    ASSERT_TRUE(accel->commit_frame().ok());

    const vec3 expect_ng = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    const float us[] = {0.1f, 0.25f, 0.6f}, vs[] = {0.2f, 0.5f, 0.15f};
    for (int i = 0; i < 3; ++i) {
        const vec3 target = (1 - us[i] - vs[i]) * p0 + us[i] * p1 + vs[i] * p2;
        Ray r;
        r.origin = {0.2f, 0.1f, 1.0f};
        const float dist = glm::length(target - r.origin);
        r.dir = (target - r.origin) / dist;
        Hit h;
        ASSERT_TRUE(accel->intersect(r, h));
        EXPECT_EQ(h.mesh, id);
        EXPECT_EQ(h.prim, 0u);
        EXPECT_NEAR(h.t, dist, 1e-4f * dist);
        EXPECT_NEAR(h.u, us[i], 1e-4f);
        EXPECT_NEAR(h.v, vs[i], 1e-4f);
        EXPECT_NEAR(h.ng.x, expect_ng.x, 1e-5f);
        EXPECT_NEAR(h.ng.y, expect_ng.y, 1e-5f);
        EXPECT_NEAR(h.ng.z, expect_ng.z, 1e-5f);
        EXPECT_TRUE(accel->occluded(r));
    }
}

TEST(AccelIntersect, UnitQuadReportsTriangleOfEachHalf) {
    TriangleMesh m = test::quad_mesh(0, 0, 1, 1, -2);
    auto accel = make_accel();
    accel->add_dynamic_mesh(m);
    ASSERT_TRUE(accel->commit_frame().ok());
    Hit h;
    // Triangle 0 = (0,0)(1,0)(1,1): below the diagonal; p = (1-u-v)p0 + u p1 + v p2.
    ASSERT_TRUE(accel->intersect(down_ray(0.75f, 0.25f), h));
    EXPECT_EQ(h.prim, 0u);
    EXPECT_NEAR(h.t, 2.0f, 1e-6f);
    EXPECT_NEAR(h.u, 0.5f, 1e-5f);   // x = u + v, y = v
    EXPECT_NEAR(h.v, 0.25f, 1e-5f);
    EXPECT_NEAR(h.ng.z, 1.0f, 1e-6f);
    // Triangle 1 = (0,0)(1,1)(0,1): x = u, y = u + v.
    ASSERT_TRUE(accel->intersect(down_ray(0.25f, 0.75f), h));
    EXPECT_EQ(h.prim, 1u);
    EXPECT_NEAR(h.u, 0.25f, 1e-5f);
    EXPECT_NEAR(h.v, 0.5f, 1e-5f);
    EXPECT_FALSE(accel->intersect(down_ray(1.25f, 0.5f), h));
}

TEST(AccelIntersect, RespectsRayInterval) {
    TriangleMesh m = test::quad_mesh(-1, -1, 1, 1, -2);
    auto accel = make_accel();
    accel->add_dynamic_mesh(m);
    ASSERT_TRUE(accel->commit_frame().ok());
    Hit h;
    Ray r = down_ray(0.1f, 0.2f);
    r.tmax = 1.9f;
    EXPECT_FALSE(accel->intersect(r, h));
    EXPECT_FALSE(accel->occluded(r));
    r.tmax = 2.1f;
    EXPECT_TRUE(accel->intersect(r, h));
    EXPECT_TRUE(accel->occluded(r));
    r.tmin = 2.05f;
    EXPECT_FALSE(accel->intersect(r, h));
    EXPECT_FALSE(accel->occluded(r));
}

TEST(AccelIntersect, ClosestOfTwoSurfacesWins) {
    TriangleMesh back = test::quad_mesh(-1, -1, 1, 1, -3), front = test::quad_mesh(-1, -1, 1, 1, -2);
    auto accel = make_accel();
    const uint32_t b = accel->add_dynamic_mesh(back), f = accel->add_dynamic_mesh(front);
    ASSERT_TRUE(accel->commit_frame().ok());
    Hit h;
    ASSERT_TRUE(accel->intersect(down_ray(0.3f, -0.4f), h));
    EXPECT_EQ(h.mesh, f);
    EXPECT_NEAR(h.t, 2.0f, 1e-6f);
    Ray r = down_ray(0.3f, -0.4f);
    r.tmin = 2.5f;
    ASSERT_TRUE(accel->intersect(r, h));
    EXPECT_EQ(h.mesh, b);
}

TEST(AccelIntersect, NoHitsBeforeFirstCommitAndForNonFiniteRays) {
    TriangleMesh m = test::quad_mesh(-1, -1, 1, 1, -2);
    auto accel = make_accel();
    accel->add_dynamic_mesh(m);
    Hit h;
    EXPECT_FALSE(accel->intersect(down_ray(0, 0), h));
    EXPECT_FALSE(accel->occluded(down_ray(0, 0)));
    ASSERT_TRUE(accel->commit_frame().ok());
    Ray r = down_ray(0, 0);
    r.origin.x = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(accel->intersect(r, h));
    EXPECT_FALSE(accel->occluded(r));
    EXPECT_TRUE(accel->intersect(down_ray(0, 0), h));
}

TEST(AccelIntersect, InvalidMeshIsReportedByCommitNotCrash) {
    TriangleMesh bad = test::quad_mesh(-1, -1, 1, 1, -2);
    bad.indices[4] = 17;  // >= 4 vertices
    TriangleMesh short_positions = test::quad_mesh(-1, -1, 1, 1, -3);
    short_positions.positions[0].pop_back();  // drops the padding float
    TriangleMesh good = test::quad_mesh(-1, -1, 1, 1, -5);
    auto accel = make_accel();
    accel->add_dynamic_mesh(bad);
    auto r = accel->commit_frame();
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().str().find("index 17"), std::string::npos) << r.error().str();
    accel->add_dynamic_mesh(short_positions);
    r = accel->commit_frame();
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().str().find("padding"), std::string::npos) << r.error().str();
    const uint32_t g = accel->add_dynamic_mesh(good);
    ASSERT_TRUE(accel->commit_frame().ok());
    Hit h;
    ASSERT_TRUE(accel->intersect(down_ray(0, 0), h));  // the bad meshes are never hit
    EXPECT_EQ(h.mesh, g);
}

}  // namespace
}  // namespace md3r
