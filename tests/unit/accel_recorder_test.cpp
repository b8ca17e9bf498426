// tests/unit/accel_recorder_test.cpp — the opt-in ray recorder (renderer/accel/ray_recorder.h):
// with MD3R_RECORD_RAYS set, a commit writes the triangles and every query its ray and result.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "renderer/accel/ray_recorder.h"
#include "tests/unit/accel_test_meshes.h"

namespace md3r {
namespace {

TEST(AccelRecorder, RecordsTheCommittedTrianglesAndEveryQueryWithItsResult) {
    const std::string path = ::testing::TempDir() + "md3r_rays_" + std::to_string(::getpid()) + ".bin";
    ::setenv("MD3R_RECORD_RAYS", path.c_str(), 1);
    RayRecorder* rec = RayRecorder::from_env();  // read once per process
    ::unsetenv("MD3R_RECORD_RAYS");
    if (!rec) GTEST_SKIP() << "the recorder was already fixed off in this process (run this test alone)";
    {
        TriangleMesh quad = test::quad_mesh(-1, -1, 1, 1, -1);
        auto accel = test::make_accel();
        accel->add_dynamic_mesh(quad);
        ASSERT_TRUE(accel->commit_frame().ok());
        Hit h;
        EXPECT_TRUE(accel->intersect(test::down_ray(0.5f, 0.5f), h));
        EXPECT_FALSE(accel->intersect(test::down_ray(3.0f, 0.0f), h));
        Ray s = test::down_ray(0.0f, 0.0f);
        s.tmax = 0.5f;
        EXPECT_FALSE(accel->occluded(s));
        s.tmax = 2.0f;
        EXPECT_TRUE(accel->occluded(s));
    }  // the accel flushes the recorder
    std::FILE* f = std::fopen(path.c_str(), "rb");
    ASSERT_NE(f, nullptr);
    std::vector<uint32_t> kinds;
    std::vector<float> tfars;
    int geoms = 0;
    char tag[4];
    uint32_t accel_id;
    uint64_t bytes;
    while (std::fread(tag, 1, 4, f) == 4 && std::fread(&accel_id, 4, 1, f) == 1 && std::fread(&bytes, 8, 1, f) == 1) {
        std::vector<char> buf(bytes);
        ASSERT_EQ(std::fread(buf.data(), 1, bytes, f), bytes);
        if (!std::memcmp(tag, "GEOM", 4)) {
            ++geoms;
            const auto* p = reinterpret_cast<const uint32_t*>(buf.data());
            EXPECT_EQ(p[1], 1u);                      // one mesh
            EXPECT_EQ(p[2], 1u);                      // dynamic
            EXPECT_EQ(p[3], 1u);                      // one time step
            EXPECT_EQ(p[4], 4u);                      // vertices
            EXPECT_EQ(p[5], 2u);                      // triangles
            EXPECT_EQ(bytes, 4u * (2 + 5 + 12 + 6));  // header, mesh header, positions, indices
        } else if (!std::memcmp(tag, "RAYS", 4)) {
            for (size_t i = 0; i < bytes / sizeof(RecordedRay); ++i) {
                RecordedRay r;
                std::memcpy(&r, buf.data() + i * sizeof r, sizeof r);
                kinds.push_back(r.kind);
                tfars.push_back(r.tfar);
            }
        }
    }
    std::fclose(f);
    std::remove(path.c_str());
    EXPECT_EQ(geoms, 1);
    EXPECT_EQ(kinds, (std::vector<uint32_t>{kRecIntersectHit, kRecIntersectMiss, kRecOccludedClear, kRecOccludedBlocked}));
    ASSERT_EQ(tfars.size(), 4u);
    EXPECT_EQ(tfars[2], 0.5f);  // as traced, not as Embree left it
    EXPECT_EQ(tfars[3], 2.0f);
}

}  // namespace
}  // namespace md3r
