// tests/unit/accel_alphamask_test.cpp — AlphaMask::passes (nearest, wrap, functions) and
// TriangleMesh::allocate, the core pieces the accel filters rely on.
#include <gtest/gtest.h>

#include "renderer/core/mesh.h"

namespace md3r {
namespace {

AlphaMask ramp_4x2() {
    AlphaMask a;
    a.width = 4;
    a.height = 2;
    a.alpha = {0, 127, 128, 255,   // row 0 (t in [0, 0.5))
               1, 1, 1, 1};        // row 1
    return a;
}

TEST(AlphaMask, FunctionsUseTheQuakeThresholds) {
    AlphaMask a = ramp_4x2();
    const float s[] = {0.125f, 0.375f, 0.625f, 0.875f};  // texel centres of row 0
    a.func = AlphaMask::Func::GT0;
    EXPECT_FALSE(a.passes(s[0], 0.25f));
    EXPECT_TRUE(a.passes(s[1], 0.25f));
    a.func = AlphaMask::Func::LT128;
    EXPECT_TRUE(a.passes(s[1], 0.25f));
    EXPECT_FALSE(a.passes(s[2], 0.25f));
    a.func = AlphaMask::Func::GE128;
    EXPECT_FALSE(a.passes(s[1], 0.25f));
    EXPECT_TRUE(a.passes(s[2], 0.25f));
    EXPECT_TRUE(a.passes(s[3], 0.25f));
}

TEST(AlphaMask, NearestTexelWithWrapAddressing) {
    AlphaMask a = ramp_4x2();
    a.func = AlphaMask::Func::GE128;
    EXPECT_FALSE(a.passes(0.49f, 0.1f));  // texel 1 (127)
    EXPECT_TRUE(a.passes(0.51f, 0.1f));   // texel 2 (128)
    EXPECT_TRUE(a.passes(1.6f, 0.1f));    // wraps to 0.6 → texel 2
    EXPECT_TRUE(a.passes(-0.2f, 0.1f));   // wraps to 0.8 → texel 3
    EXPECT_FALSE(a.passes(-0.8f, 0.1f));  // wraps to 0.2 → texel 0
    EXPECT_FALSE(a.passes(0.6f, 0.75f));  // row 1: alpha 1
    EXPECT_TRUE(a.passes(0.6f, 2.1f));    // t wraps to 0.1 → row 0
    EXPECT_FALSE(a.passes(0.6f, -0.4f));  // t wraps to 0.6 → row 1
}

TEST(AlphaMask, NonFiniteOrEmptyNeverCrashes) {
    AlphaMask a = ramp_4x2();
    a.func = AlphaMask::Func::GT0;
    EXPECT_FALSE(a.passes(std::numeric_limits<float>::quiet_NaN(), 0.1f));  // → texel 0 (alpha 0)
    EXPECT_FALSE(a.passes(std::numeric_limits<float>::infinity(), 0.1f));
    AlphaMask empty;
    EXPECT_TRUE(empty.passes(0.3f, 0.3f));  // no mask: opaque
}

TEST(TriangleMesh, AllocatePadsPositionsAndSizesNormals) {
    TriangleMesh m;
    m.allocate(5, 3, true);
    EXPECT_EQ(m.num_vertices, 5u);
    ASSERT_EQ(m.time_steps(), 3);
    for (const auto& p : m.positions) EXPECT_EQ(p.size(), 16u);
    ASSERT_EQ(m.normals.size(), 3u);
    for (const auto& n : m.normals) EXPECT_EQ(n.size(), 5u);
    m.set_position(2, 4, {1, 2, 3});
    EXPECT_EQ(m.position(2, 4), vec3(1, 2, 3));
    m.allocate(2, 1, false);
    EXPECT_EQ(m.time_steps(), 1);
    EXPECT_EQ(m.positions[0].size(), 7u);
    EXPECT_TRUE(m.normals.empty());
}

}  // namespace
}  // namespace md3r
