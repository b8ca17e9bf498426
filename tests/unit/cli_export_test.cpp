// End-to-end tests of `md3render info` and `md3render export` on the installed OpenArena data.
#include <gtest/gtest.h>

#include "loaders/base/math.h"
#include "loaders/gltf/gltf_reader.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {
std::string exe() { return MD3R_EXE; }
}  // namespace

TEST(CliExport, SergeiRunningWritesAGlbThatReadsBackWithExpectedCountsAndBounds) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_export");
    auto glb = dir / "posed.glb";
    auto r = test::run_command(exe() + " export sergei --legs LEGS_RUN --torso TORSO_STAND --time 0.5 --out " +
                               glb.string());
    ASSERT_EQ(r.status, 0) << r.err;
    Diagnostics d;
    auto scene = read_gltf(glb, GltfLimits{}, d);
    ASSERT_TRUE(scene.ok()) << scene.error().str();
    size_t verts = 0, tris = 0;
    vec3 lo(1e9f), hi(-1e9f);
    for (const auto& p : scene->primitives) {
        verts += p.positions.size();
        tris += p.indices.size() / 3;
        for (const auto& v : p.positions) { lo = glm::min(lo, v); hi = glm::max(hi, v); }
        EXPECT_EQ(p.normals.size(), p.positions.size());
        EXPECT_EQ(p.uvs.size(), p.positions.size());
    }
    // sergei: lower 533 + upper 954 + head 590 vertices; 794 + 1220 + 538 triangles (docs/md3-format.md §corpus).
    EXPECT_EQ(verts, 2077u);
    EXPECT_EQ(tris, 2552u);
    // Y-up metres, feet near the floor (the entity origin is 24 units above it), about 1.4 m tall.
    EXPECT_NEAR(lo.y, 0.0f, 0.15f);
    EXPECT_GT(hi.y - lo.y, 1.1f);
    EXPECT_LT(hi.y - lo.y, 2.0f);
    EXPECT_EQ(scene->images.size(), 3u);  // skin.tga, face.tga, hairs.tga
}

TEST(CliExport, TypoInAnimationNameIsAUsageErrorWithASuggestion) {
    MD3R_REQUIRE_BASEOA();
    auto r = test::run_command(exe() + " export sergei --legs LEGS_RUNN --out /tmp/never.glb");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("unknown animation 'LEGS_RUNN' (did you mean LEGS_RUN?)"), std::string::npos) << r.err;
}

TEST(CliInfo, PlayerSummaryListsPartsSurfacesTexturesAndAnimations) {
    MD3R_REQUIRE_BASEOA();
    auto r = test::run_command(exe() + " info models/players/sergei");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("218 frames, 1 surfaces, 954 vertices, 1220 triangles"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("pak2-players.pk3:models/players/sergei/skin.tga"), std::string::npos);
    EXPECT_NE(r.out.find("LEGS_RUN           frames 128-138"), std::string::npos);
    auto j = test::run_command(exe() + " info sergei --json");
    ASSERT_EQ(j.status, 0);
    EXPECT_EQ(j.out.front(), '{');
    EXPECT_NE(j.out.find("\"name\":\"h_hairs\""), std::string::npos);
    EXPECT_NE(j.out.find("\"class\":\"cutout\""), std::string::npos);
}

TEST(CliInfo, UnknownPlayerExitsTwoAndListsPlayers) {
    MD3R_REQUIRE_BASEOA();
    auto r = test::run_command(exe() + " info nosuchguy");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("nosuchguy"), std::string::npos);
    EXPECT_NE(r.err.find("sergei"), std::string::npos) << r.err;
}

TEST(CliInfo, SingleMd3FileSummary) {
    MD3R_REQUIRE_BASEOA();
    auto r = test::run_command(exe() + " info models/players/sergei/head.md3 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\"vertices\":590"), std::string::npos) << r.out;
}
