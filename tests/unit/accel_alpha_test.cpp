// tests/unit/accel_alpha_test.cpp — the visibility filters (renderer/accel/ray_filter.h): alpha
// cut-outs, back faces of one-sided meshes and shadowless meshes, for closest-hit and shadow queries.
#include <gtest/gtest.h>

#include "tests/unit/accel_test_meshes.h"

namespace md3r {
namespace {

// 8x8 checker: texel (col,row) opaque (255) when col+row is odd, else 0.
AlphaMask checker_mask(AlphaMask::Func f) {
    AlphaMask a;
    a.width = a.height = 8;
    a.func = f;
    a.alpha.resize(64);
    for (int r = 0; r < 8; ++r)
        for (int c = 0; c < 8; ++c) a.alpha[r * 8 + c] = ((c + r) & 1) ? 255 : 0;
    return a;
}

// Independent expectation: is the front quad [-1,1]^2 opaque at (x, y)? uv = ((x+1)/2, (1-y)/2).
bool front_opaque_at(float x, float y) {
    const int col = static_cast<int>((x + 1) * 0.5f * 8), row = static_cast<int>((1 - y) * 0.5f * 8);
    return ((col + row) & 1) != 0;
}

TEST(AccelAlpha, CheckerCutoutLetsHalfTheCameraAndShadowRaysThrough) {
    const AlphaMask mask = checker_mask(AlphaMask::Func::GE128);
    TriangleMesh front = test::quad_mesh(-1, -1, 1, 1, -1);
    front.alpha = &mask;
    TriangleMesh back = test::quad_mesh(-2, -2, 2, 2, -2);
    auto accel = test::make_accel();
    const uint32_t f = accel->add_dynamic_mesh(front), b = accel->add_dynamic_mesh(back);
    ASSERT_TRUE(accel->commit_frame().ok());

    const int g = 64;  // 8 rays per texel, at texel-interior positions
    int back_hits = 0, unoccluded = 0, expected_back = 0;
    for (int j = 0; j < g; ++j)
        for (int i = 0; i < g; ++i) {
            const float x = -1 + 2 * (i + 0.5f) / g, y = -1 + 2 * (j + 0.5f) / g;
            const bool opaque = front_opaque_at(x, y);
            expected_back += opaque ? 0 : 1;
            Hit h;
            Ray r = test::down_ray(x, y);
            ASSERT_TRUE(accel->intersect(r, h));
            EXPECT_EQ(h.mesh, opaque ? f : b) << x << "," << y;
            back_hits += h.mesh == b ? 1 : 0;
            r.tmax = 1.5f;  // shadow ray ending between the quads
            const bool occ = accel->occluded(r);
            EXPECT_EQ(occ, opaque) << x << "," << y;
            unoccluded += occ ? 0 : 1;
        }
    EXPECT_EQ(expected_back, g * g / 2);
    EXPECT_EQ(back_hits, expected_back);
    EXPECT_EQ(unoccluded, expected_back);
}

// One-sided meshes exist only on their front for every query; two-sided ones on both sides; a mesh
// that casts no shadow is hit by closest-hit queries but never occludes.
TEST(AccelVisibility, BackFacesOfOneSidedMeshesAreInvisibleToEveryQuery) {
    TriangleMesh one = test::quad_mesh(-1, -1, 1, 1, -1);  // faces +z
    one.visibility.one_sided = true;
    TriangleMesh two = test::quad_mesh(2, -1, 4, 1, -1);
    TriangleMesh glow = test::quad_mesh(5, -1, 7, 1, -1);
    glow.visibility.occludes = false;
    auto accel = test::make_accel();
    const uint32_t a = accel->add_dynamic_mesh(one), b = accel->add_dynamic_mesh(two), c = accel->add_dynamic_mesh(glow);
    ASSERT_TRUE(accel->commit_frame().ok());
    for (float x : {0.0f, 3.0f, 6.0f}) {
        Ray down = test::down_ray(x, 0.0f);  // meets the fronts
        Ray up = test::down_ray(x, 0.0f, -2.0f);
        up.dir = vec3(0, 0, 1);  // meets the backs
        up.tmax = down.tmax = 10.0f;
        Hit h;
        SCOPED_TRACE(x);
        const uint32_t expect = x == 0.0f ? a : x == 3.0f ? b : c;
        ASSERT_TRUE(accel->intersect(down, h));
        EXPECT_EQ(h.mesh, expect);
        EXPECT_EQ(accel->occluded(down), x != 6.0f);
        EXPECT_EQ(accel->intersect(up, h), x != 0.0f);
        EXPECT_EQ(accel->occluded(up), x == 3.0f);
    }
}

TEST(AccelAlpha, InvertedFunctionCutsTheComplement) {
    AlphaMask mask = checker_mask(AlphaMask::Func::LT128);
    TriangleMesh front = test::quad_mesh(-1, -1, 1, 1, -1);
    front.alpha = &mask;
    TriangleMesh back = test::quad_mesh(-2, -2, 2, 2, -2);
    auto accel = test::make_accel();
    const uint32_t f = accel->add_dynamic_mesh(front);
    accel->add_dynamic_mesh(back);
    ASSERT_TRUE(accel->commit_frame().ok());
    for (float x : {-0.9f, -0.3f, 0.1f, 0.7f})
        for (float y : {-0.8f, -0.2f, 0.4f, 0.95f}) {
            Hit h;
            ASSERT_TRUE(accel->intersect(test::down_ray(x, y), h));
            EXPECT_EQ(h.mesh == f, !front_opaque_at(x, y)) << x << "," << y;
        }
}

TEST(AccelAlpha, AlphaMeshWithoutUvsIsRejected) {
    const AlphaMask mask = checker_mask(AlphaMask::Func::GT0);
    TriangleMesh front = test::quad_mesh(-1, -1, 1, 1, -1);
    front.uvs.clear();
    front.alpha = &mask;
    auto accel = test::make_accel();
    accel->add_dynamic_mesh(front);
    auto r = accel->commit_frame();
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().str().find("uvs"), std::string::npos) << r.error().str();
}

}  // namespace
}  // namespace md3r
