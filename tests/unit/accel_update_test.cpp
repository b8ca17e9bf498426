// tests/unit/accel_update_test.cpp — per-frame updates (refit / rebuild / auto), static instancing,
// repeated commits and determinism.
#include <gtest/gtest.h>

#include <random>

#include "renderer/accel/embree_accel.h"
#include "tests/unit/accel_test_meshes.h"

namespace md3r {
namespace {

using test::down_ray;

void move_quad(TriangleMesh& m, float dx, float z) {
    for (uint32_t v = 0; v < m.num_vertices; ++v) {
        vec3 p = m.position(0, v);
        m.set_position(0, v, {p.x + dx, p.y, z});
    }
}

void expect_hits_follow_vertices(BvhPolicy policy, bool expect_refit) {
    TriangleMesh m = test::quad_mesh(-1, -1, 1, 1, -3);
    auto accel = test::make_accel(policy);
    accel->add_dynamic_mesh(m);
    ASSERT_TRUE(accel->commit_frame().ok());
    EXPECT_FALSE(accel->stats().last_commit_refit);  // the first commit always builds
    Hit h;
    ASSERT_TRUE(accel->intersect(down_ray(-0.5f, 0), h));
    EXPECT_NEAR(h.t, 3.0f, 1e-6f);

    for (int frame = 1; frame <= 3; ++frame) {
        move_quad(m, 1.0f, -3.0f - frame);   // x range [-1+frame, 1+frame]
        ASSERT_TRUE(accel->commit_frame().ok());
        EXPECT_EQ(accel->stats().last_commit_refit, expect_refit) << frame;
        EXPECT_EQ(accel->stats().last_commit_policy, policy);
        ASSERT_TRUE(accel->intersect(down_ray(frame + 0.5f, 0), h)) << frame;
        EXPECT_NEAR(h.t, 3.0f + frame, 1e-5f);
        EXPECT_FALSE(accel->intersect(down_ray(frame - 1.5f, 0), h)) << frame;  // old position
        EXPECT_TRUE(accel->occluded(down_ray(frame + 0.5f, 0.5f)));
    }
    EXPECT_EQ(accel->stats().commits, 4u);
}

TEST(AccelUpdate, RefitHitsFollowMovedVertices) { expect_hits_follow_vertices(BvhPolicy::Refit, true); }
TEST(AccelUpdate, RebuildHitsFollowMovedVertices) { expect_hits_follow_vertices(BvhPolicy::Rebuild, false); }

TEST(AccelUpdate, RefitWithForcedRebuildEveryThirdCommit) {
    TriangleMesh m = test::quad_mesh(-1, -1, 1, 1, -3);
    auto accel = test::make_accel(BvhPolicy::Refit);
    accel->force_rebuild_every(3);
    accel->add_dynamic_mesh(m);
    std::vector<bool> refit;
    for (int i = 0; i < 7; ++i) {
        move_quad(m, 0.1f, -3.0f);
        ASSERT_TRUE(accel->commit_frame().ok());
        refit.push_back(accel->stats().last_commit_refit);
        Hit h;
        ASSERT_TRUE(accel->intersect(down_ray(0.1f * (i + 1), 0), h));
    }
    EXPECT_EQ(refit, (std::vector<bool>{false, true, true, false, true, true, false}));
}

TEST(AccelUpdate, AutoRefitsOnlyFewRaysOnSingleStepGeometry) {
    TriangleMesh m = test::quad_mesh(-1, -1, 1, 1, -3);
    auto accel = test::make_accel(BvhPolicy::Auto);
    accel->add_dynamic_mesh(m);
    ASSERT_TRUE(accel->commit_frame().ok());
    EXPECT_EQ(accel->stats().last_commit_policy, BvhPolicy::Rebuild);  // rays unknown → rebuild
    accel->set_expected_rays(100);
    ASSERT_TRUE(accel->commit_frame().ok());
    EXPECT_EQ(accel->stats().last_commit_policy, BvhPolicy::Refit);
    EXPECT_FALSE(accel->stats().last_commit_refit);  // switching settings builds once
    ASSERT_TRUE(accel->commit_frame().ok());
    EXPECT_TRUE(accel->stats().last_commit_refit);
    accel->set_expected_rays(100'000'000);  // an offline frame
    ASSERT_TRUE(accel->commit_frame().ok());
    EXPECT_EQ(accel->stats().last_commit_policy, BvhPolicy::Rebuild);
    EXPECT_FALSE(accel->stats().last_commit_refit);

    // A motion-blurred dynamic mesh forces rebuild settings whatever the ray count.
    TriangleMesh mb = test::triangle_mesh({{vec3{0, 0, -5}, vec3{1, 0, -5}, vec3{0, 1, -5}},
                                           {vec3{0, 0, -6}, vec3{1, 0, -6}, vec3{0, 1, -6}}});
    accel->set_expected_rays(100);
    accel->add_dynamic_mesh(mb);
    ASSERT_TRUE(accel->commit_frame().ok());
    EXPECT_EQ(accel->stats().last_commit_policy, BvhPolicy::Rebuild);
}

TEST(AccelUpdate, StaticMeshIsInstancedWithItsIdAndWorldNormal) {
    const vec3 p0{-3, -3, -8}, p1{3, -3, -6}, p2{-3, 3, -7};  // tilted
    TriangleMesh ground = test::triangle_mesh({{p0, p1, p2}});
    TriangleMesh character = test::quad_mesh(0.5f, 0.5f, 1.0f, 1.0f, -2);
    auto accel = test::make_accel(BvhPolicy::Refit);
    const uint32_t c = accel->add_dynamic_mesh(character);
    const uint32_t s = accel->add_static_mesh(ground);
    ASSERT_TRUE(accel->commit_frame().ok());
    EXPECT_EQ(&accel->mesh(s), &ground);
    const vec3 ng = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    for (int frame = 0; frame < 3; ++frame) {
        Hit h;
        ASSERT_TRUE(accel->intersect(down_ray(-1.0f, -1.0f), h));
        EXPECT_EQ(h.mesh, s);
        EXPECT_EQ(h.prim, 0u);
        EXPECT_NEAR(h.ng.x, ng.x, 1e-5f);
        EXPECT_NEAR(h.ng.y, ng.y, 1e-5f);
        EXPECT_NEAR(h.ng.z, ng.z, 1e-5f);
        // Plane through p0 with normal ng: z at (x,y) = p0.z - (ng.x (x-p0.x) + ng.y (y-p0.y)) / ng.z.
        const float z = p0.z - (ng.x * (-1.0f - p0.x) + ng.y * (-1.0f - p0.y)) / ng.z;
        EXPECT_NEAR(h.t, -z, 1e-4f);
        ASSERT_TRUE(accel->intersect(down_ray(0.75f + 0.1f * frame, 0.75f), h));
        EXPECT_EQ(h.mesh, c);
        move_quad(character, 0.1f, -2);
        ASSERT_TRUE(accel->commit_frame().ok());
    }
}

// Small static meshes live in the top-level scene, large ones in the instanced static scene
// (EmbreeAccel::kInlineStaticMaxTriangles): both are hit with their own ids and exact distances,
// next to a moving dynamic mesh, under either BVH policy.
TEST(AccelUpdate, SmallAndLargeStaticMeshesAreBothHitWithTheirIds) {
    TriangleMesh small = test::quad_mesh(-2, -2, -1, -1, -4);
    // A large static grid: more triangles than the inline limit, at z = -5 over x, y in [1, 3].
    const int n = 48;  // 2 * 48 * 48 = 4608 triangles
    ASSERT_GT(2u * n * n, EmbreeAccel::kInlineStaticMaxTriangles);
    TriangleMesh large;
    large.allocate(static_cast<uint32_t>((n + 1) * (n + 1)), 1, false);
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            large.set_position(0, static_cast<uint32_t>(j * (n + 1) + i), vec3(1.0f + 2.0f * i / n, 1.0f + 2.0f * j / n, -5.0f));
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const uint32_t a = static_cast<uint32_t>(j * (n + 1) + i), b = a + 1, c = a + n + 1, d = c + 1;
            large.indices.insert(large.indices.end(), {a, b, d, a, d, c});
        }
    for (BvhPolicy p : {BvhPolicy::Refit, BvhPolicy::Rebuild}) {
        TriangleMesh character = test::quad_mesh(-0.5f, -0.5f, 0.5f, 0.5f, -2);
        auto accel = test::make_accel(p);
        const uint32_t c = accel->add_dynamic_mesh(character);
        const uint32_t s = accel->add_static_mesh(small);
        const uint32_t l = accel->add_static_mesh(large);
        for (int frame = 0; frame < 3; ++frame) {
            ASSERT_TRUE(accel->commit_frame().ok());
            Hit h;
            ASSERT_TRUE(accel->intersect(down_ray(-1.5f, -1.5f), h));
            EXPECT_EQ(h.mesh, s);
            EXPECT_NEAR(h.t, 4.0f, 1e-5f);
            ASSERT_TRUE(accel->intersect(down_ray(2.1f, 1.7f), h));
            EXPECT_EQ(h.mesh, l);
            EXPECT_NEAR(h.t, 5.0f, 1e-5f);
            ASSERT_TRUE(accel->intersect(down_ray(0.1f * frame, 0.0f), h));
            EXPECT_EQ(h.mesh, c);
            move_quad(character, 0.1f, -2);
        }
    }
}

TEST(AccelUpdate, CommitWithoutChangesKeepsIdenticalHits) {
    TriangleMesh m = test::quad_mesh(-1, -1, 1, 1, -3);
    for (BvhPolicy p : {BvhPolicy::Refit, BvhPolicy::Rebuild}) {
        auto accel = test::make_accel(p);
        accel->add_dynamic_mesh(m);
        ASSERT_TRUE(accel->commit_frame().ok());
        Hit a;
        ASSERT_TRUE(accel->intersect(down_ray(0.3f, 0.2f), a));
        for (int i = 0; i < 3; ++i) {
            ASSERT_TRUE(accel->commit_frame().ok());
            Hit b;
            ASSERT_TRUE(accel->intersect(down_ray(0.3f, 0.2f), b));
            EXPECT_EQ(a.t, b.t);
            EXPECT_EQ(a.prim, b.prim);
            EXPECT_EQ(a.u, b.u);
            EXPECT_EQ(a.v, b.v);
        }
        EXPECT_GE(accel->stats().last_commit_ms, 0.0);
    }
}

// Random triangle soup, K steps.
TriangleMesh soup(uint32_t tris, int steps, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    TriangleMesh m;
    m.allocate(3 * tris, steps, false);
    for (uint32_t v = 0; v < 3 * tris; ++v) {
        const vec3 base{u(rng), u(rng), u(rng)};
        for (int k = 0; k < steps; ++k)
            m.set_position(k, v, base + 0.1f * vec3(u(rng), u(rng), u(rng)) + 0.05f * vec3(u(rng)) * float(k));
        m.indices.push_back(v);
    }
    return m;
}

TEST(AccelUpdate, SameRaysGiveSameHitsAcrossTwoAccels) {
    TriangleMesh a_mesh = soup(3000, 1, 7), b_mesh = soup(1500, 3, 8);
    auto a = test::make_accel(BvhPolicy::Rebuild), b = test::make_accel(BvhPolicy::Rebuild);
    for (Accel* acc : {a.get(), b.get()}) {
        acc->add_dynamic_mesh(a_mesh);
        acc->add_dynamic_mesh(b_mesh);
        ASSERT_TRUE(acc->commit_frame().ok());
    }
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), t01(0.0f, 1.0f);
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
        Ray r;
        r.origin = 2.0f * vec3(u(rng), u(rng), u(rng));
        r.dir = glm::normalize(vec3(u(rng), u(rng), u(rng)) - 0.5f * r.origin);
        r.time = t01(rng);
        Hit ha, hb;
        const bool ia = a->intersect(r, ha), ib = b->intersect(r, hb);
        ASSERT_EQ(ia, ib);
        ASSERT_EQ(a->occluded(r), b->occluded(r));
        if (!ia) continue;
        ++hits;
        ASSERT_EQ(ha.t, hb.t);
        ASSERT_EQ(ha.mesh, hb.mesh);
        ASSERT_EQ(ha.prim, hb.prim);
        ASSERT_EQ(ha.u, hb.u);
        ASSERT_EQ(ha.v, hb.v);
    }
    EXPECT_GT(hits, 5000);  // the comparison covered real hits
}

}  // namespace
}  // namespace md3r

#include "renderer/accel/bvh_policy.h"

namespace md3r {
namespace {

TEST(BvhPolicyRule, AutoRefitsUpToTheMeasuredRayThresholdOnly) {
    const uint64_t k = kAutoRefitMaxRaysPerFrame;
    EXPECT_EQ(resolve_policy(BvhPolicy::Auto, {false, 0}), BvhPolicy::Rebuild);
    EXPECT_EQ(resolve_policy(BvhPolicy::Auto, {false, 1}), BvhPolicy::Refit);
    EXPECT_EQ(resolve_policy(BvhPolicy::Auto, {false, k}), BvhPolicy::Refit);
    EXPECT_EQ(resolve_policy(BvhPolicy::Auto, {false, k + 1}), BvhPolicy::Rebuild);
    EXPECT_EQ(resolve_policy(BvhPolicy::Auto, {true, 1}), BvhPolicy::Rebuild);
    EXPECT_EQ(resolve_policy(BvhPolicy::Refit, {true, 1u << 30}), BvhPolicy::Refit);
    EXPECT_EQ(resolve_policy(BvhPolicy::Rebuild, {false, 1}), BvhPolicy::Rebuild);
}

}  // namespace
}  // namespace md3r
