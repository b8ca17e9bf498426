// Tests for loaders/md3 read_md3 on well-formed built models: round trip of every field, winding
// conversion, block order independence, legal edge cases (0 surfaces, 0-vertex surfaces) and the
// non-fatal warnings (Q3 and gl1 limits, scaled tags, "_X" strip, duplicate names).
#include <gtest/gtest.h>

#include "loaders/md3/md3_reader.h"
#include "tests/support/md3_builder.h"

using namespace md3r;
using test::encode_normal;
using test::Md3Builder;

namespace {

// 2 frames, 2 tags, one 4-vertex quad surface (2 triangles, file CW order).
Md3Builder sample_builder() {
    Md3Builder b;
    b.add_frame({0, 0, 0}, {1, 1, 1}, 1.8f, "frame_1");
    b.add_frame({0, 0, 1}, {1, 1, 2}, 2.5f, "frame_2");
    b.add_tag(0, "tag_head", {0, 0, 10}).add_tag(0, "tag_weapon", {5, -1, 2}, {0, 1, 0}, {-1, 0, 0}, {0, 0, 1});
    b.add_tag(1, "tag_head", {0, 0, 11}).add_tag(1, "tag_weapon", {6, -1, 2});
    auto& s = b.add_surface("u_torso", 4);
    s.shaders = {"models/players/x/torso.tga"};
    s.triangles = {{0, 1, 2}, {0, 2, 3}};
    s.st = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const int16_t q[4][2] = {{0, 0}, {64, 0}, {64, 64}, {0, 64}};
    for (int f = 0; f < 2; ++f)
        for (int v = 0; v < 4; ++v)
            s.set_vertex(f, v, {q[v][0], q[v][1], static_cast<int16_t>(64 * f)}, encode_normal({0, 0, -1}));
    return b;
}

Md3Model read_ok(const std::vector<std::byte>& bytes, Diagnostics& d, const Md3Options& o = {}) {
    auto r = read_md3(bytes, "t.md3", o, d);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().str());
    return r.ok() ? std::move(r).value() : Md3Model{};
}

}  // namespace

TEST(Md3Reader, RoundTripsFramesTagsAndSurfaces) {
    Diagnostics d;
    const Md3Model m = read_ok(sample_builder().build(), d);
    EXPECT_EQ(m.file_name, "t.md3");
    ASSERT_EQ(m.num_frames, 2);
    ASSERT_EQ(m.num_tags, 2);
    EXPECT_EQ(m.frames[1].name, "frame_2");
    EXPECT_EQ(m.frames[1].mins, vec3(0, 0, 1));
    EXPECT_EQ(m.frames[1].maxs, vec3(1, 1, 2));
    EXPECT_FLOAT_EQ(m.frames[0].radius, 1.8f);
    const Md3Tag* w = m.find_tag(0, "tag_weapon");
    ASSERT_NE(w, nullptr);
    EXPECT_EQ(w->origin, vec3(5, -1, 2));
    EXPECT_EQ(w->axis[0], vec3(0, 1, 0));
    EXPECT_EQ(w->axis[1], vec3(-1, 0, 0));
    EXPECT_EQ(m.find_tag(1, "tag_head")->origin, vec3(0, 0, 11));
    EXPECT_EQ(m.find_tag(0, "TAG_HEAD"), nullptr);  // case-sensitive like the engine
    EXPECT_TRUE(m.has_tag("tag_weapon"));

    ASSERT_EQ(m.surfaces.size(), 1u);
    const Md3Surface& s = m.surfaces[0];
    EXPECT_EQ(s.name, "u_torso");
    EXPECT_EQ(s.shaders, std::vector<std::string>{"models/players/x/torso.tga"});
    EXPECT_EQ(s.num_frames, 2);
    EXPECT_EQ(s.num_verts, 4);
    EXPECT_EQ(s.st[2], vec2(1, 1));
    // positions are xyz / 64
    EXPECT_EQ(s.position(0, 2), vec3(1, 1, 0));
    EXPECT_EQ(s.position(1, 3), vec3(0, 1, 1));
    EXPECT_EQ(s.xyz[4 + 1], (std::array<int16_t, 3>{64, 0, 64}));
    EXPECT_EQ(s.normal_codes[0], 0x0080);
    EXPECT_NEAR(s.normal(1, 3).z, -1.0f, 1e-4f);  // seed lng 128 = 180.7 deg: -Z is not exact
    EXPECT_EQ(d.warning_count(), 0u) << (d.items().empty() ? "" : d.items()[0].str());
}

TEST(Md3Reader, SwapsWindingToCounterClockwiseFront) {
    Diagnostics d;
    const Md3Model m = read_ok(sample_builder().build(), d);
    const Md3Surface& s = m.surfaces[0];
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_EQ(s.triangles[0], (std::array<uint32_t, 3>{0, 2, 1}));
    EXPECT_EQ(s.triangles[1], (std::array<uint32_t, 3>{0, 3, 2}));
    // File order (0,1,2) has its cross product along +Z; MD3 front faces are clockwise, so the
    // front (outward) side is -Z - which is what the stored normals say, and what the converted
    // CCW triangle's cross product must give.
    const auto& t = s.triangles[0];
    const vec3 n = glm::cross(s.position(0, t[1]) - s.position(0, t[0]), s.position(0, t[2]) - s.position(0, t[0]));
    EXPECT_LT(n.z, 0.0f);
    EXPECT_GT(glm::dot(n, s.normal(0, 0)), 0.0f);
}

TEST(Md3Reader, ReadsEveryBlockThroughItsOffset) {
    Diagnostics d0;
    const Md3Model ref = read_ok(sample_builder().build(), d0);
    for (auto order : {test::SurfaceBlockOrder::ShadersFirst, test::SurfaceBlockOrder::Reversed}) {
        Md3Builder b = sample_builder();
        b.surface_order = order;
        test::Md3FileLayout L;
        const auto bytes = b.build(&L);
        if (order == test::SurfaceBlockOrder::Reversed) EXPECT_LT(L.surface[0].xyz, L.surface[0].triangles);
        else EXPECT_LT(L.surface[0].shaders, L.surface[0].triangles);
        Diagnostics d;
        const Md3Model m = read_ok(bytes, d);
        ASSERT_EQ(m.surfaces.size(), 1u);
        EXPECT_EQ(m.surfaces[0].triangles, ref.surfaces[0].triangles);
        EXPECT_EQ(m.surfaces[0].st, ref.surfaces[0].st);
        EXPECT_EQ(m.surfaces[0].xyz, ref.surfaces[0].xyz);
        EXPECT_EQ(m.surfaces[0].normals, ref.surfaces[0].normals);
        EXPECT_EQ(m.surfaces[0].shaders, ref.surfaces[0].shaders);
    }
}

TEST(Md3Reader, ReadsTwoSurfacesByFollowingOfsEnd) {
    Md3Builder b = sample_builder();
    auto& s2 = b.add_surface("u_belt", 3);
    s2.triangles = {{0, 1, 2}};
    s2.st = {{0.5f, 0.5f}, {0, 0}, {1, 1}};
    for (int f = 0; f < 2; ++f)
        for (int v = 0; v < 3; ++v) s2.set_vertex(f, v, {static_cast<int16_t>(v * 10), static_cast<int16_t>(v * v * 7), 3}, 0);
    Diagnostics d;
    const Md3Model m = read_ok(b.build(), d);
    ASSERT_EQ(m.surfaces.size(), 2u);
    EXPECT_EQ(m.surfaces[1].name, "u_belt");
    EXPECT_EQ(m.surfaces[1].xyz[3 + 2], (std::array<int16_t, 3>{20, 28, 3}));
    EXPECT_NE(m.find_surface("u_belt"), nullptr);
}

TEST(Md3Reader, AcceptsModelWithoutSurfaces) {
    Md3Builder b;
    b.add_frame();
    b.add_tag(0, "tag_head", {0, 0, 4});
    Diagnostics d;
    const Md3Model m = read_ok(b.build(), d);
    EXPECT_TRUE(m.surfaces.empty());
    EXPECT_TRUE(m.has_tag("tag_head"));
}

TEST(Md3Reader, AcceptsZeroVertexSurfaces) {
    Md3Builder b = sample_builder();
    b.add_surface("l_belt", 0);  // like tony's l_belt: header and shader only
    Diagnostics d;
    const Md3Model m = read_ok(b.build(), d);
    ASSERT_EQ(m.surfaces.size(), 2u);
    EXPECT_EQ(m.surfaces[1].num_verts, 0);
    EXPECT_TRUE(m.surfaces[1].triangles.empty());
    EXPECT_EQ(m.surfaces[1].shaders.size(), 1u);
}

TEST(Md3Reader, LowercasesNamesAndWarnsWhenEngineStripFires) {
    Md3Builder b = sample_builder();
    b.surface(0).name = "U_Torso_1";
    Diagnostics d;
    const Md3Model m = read_ok(b.build(), d);
    EXPECT_EQ(m.surfaces[0].name, "u_torso");
    EXPECT_EQ(m.surfaces[0].stored_name, "U_Torso_1");
    EXPECT_TRUE(d.contains("surface 'U_Torso_1': name ends in '_X'; the engine strips it to 'u_torso'"));
    // The engine only strips names longer than 2 characters.
    Md3Builder b2 = sample_builder();
    b2.surface(0).name = "_A";
    Diagnostics d2;
    EXPECT_EQ(read_ok(b2.build(), d2).surfaces[0].name, "_a");
    EXPECT_FALSE(d2.contains("strips"));
}

TEST(Md3Reader, WarnsOnDuplicateSurfaceNames) {
    Md3Builder b = sample_builder();
    b.add_surface("U_TORSO", 0);
    Diagnostics d;
    (void)read_ok(b.build(), d);
    EXPECT_TRUE(d.contains("surface 'U_TORSO': duplicate surface name 'u_torso'"));
}

TEST(Md3Reader, WarnsAboutIoq3Gl1VertexLimit) {
    Md3Builder b;
    b.add_frame({-100, -100, -100}, {100, 100, 100}, 200);
    auto& s = b.add_surface("big", 1000);
    for (int v = 0; v < 1000; ++v) s.set_vertex(0, v, {static_cast<int16_t>(v), 0, 0}, 0);
    s.triangles = {{0, 1, 2}};
    Diagnostics d;
    (void)read_ok(b.build(), d);
    EXPECT_TRUE(d.contains("surface 'big': 1000 vertices, 1 triangles: exceeds ioq3 gl1 limit"));
    EXPECT_FALSE(d.contains("exceeds MD3 limit"));
    EXPECT_TRUE(d.contains("997 unreferenced vertex(es)"));
}

TEST(Md3Reader, WarnsWhenQ3TagLimitIsExceeded) {
    Md3Builder b;
    b.add_frame();
    for (int t = 0; t < 17; ++t) b.add_tag(0, "tag_" + std::to_string(t), {});
    Diagnostics d;
    const Md3Model m = read_ok(b.build(), d);
    EXPECT_EQ(m.num_tags, 17);
    EXPECT_TRUE(d.contains("numTags 17 exceeds Q3 limit 16"));
}

TEST(Md3Reader, KeepsScaledTagsAsStoredAndWarnsOncePerTag) {
    Md3Builder b;
    for (int f = 0; f < 3; ++f) {
        b.add_frame();
        b.add_tag(f, "tag_weapon", {1, 2, 3}, {30.193f, 0, 0}, {0, 30.193f, 0}, {0, 0, 30.193f});
    }
    Diagnostics d;
    const Md3Model m = read_ok(b.build(), d);
    EXPECT_EQ(m.find_tag(2, "tag_weapon")->axis[0], vec3(30.193f, 0, 0));
    EXPECT_TRUE(d.contains("tag 'tag_weapon': axis scaled (x30.19) in 3 frame(s) - normalised at evaluation"));
    EXPECT_EQ(d.warning_count(), 1u);
}

TEST(Md3Reader, WarnsOnDegenerateAndDuplicateTriangles) {
    Md3Builder b = sample_builder();
    b.surface(0).triangles.push_back({0, 1, 2});  // duplicate of triangle 0
    b.surface(0).triangles.push_back({1, 1, 3});  // repeated index
    Diagnostics d;
    (void)read_ok(b.build(), d);
    EXPECT_TRUE(d.contains("surface 'u_torso': 1 duplicate triangle(s)"));
    EXPECT_TRUE(d.contains("surface 'u_torso': 1 degenerate triangle(s) with a repeated index"));
}

TEST(Md3Reader, WarnsWhenFrameBoundsMissVertices) {
    Md3Builder b = sample_builder();
    b.patch_f32("frame[1].maxs", 0.5f);  // x max 0.5 while vertices reach x = 1
    Diagnostics d;
    (void)read_ok(b.build(), d);
    EXPECT_TRUE(d.contains("1 frame(s) have bounds that do not contain their vertices (first: frame 1)"));
}

TEST(Md3Reader, EngineDecodeIsNormalisedWhenStored) {
    Md3Builder b = sample_builder();
    for (auto& c : b.surface(0).normals) c = 0x1234;
    Md3Options o;
    o.decode = NormalDecode::Engine;
    o.fix_rotated = o.fix_recompute = false;
    Diagnostics d;
    const Md3Model m = read_ok(b.build(), d, o);
    const vec3 raw = decode_normal(0x1234, NormalDecode::Engine);
    ASSERT_GT(std::fabs(glm::length(raw) - 1.0f), 1e-5f);  // the table value itself is not unit
    EXPECT_NEAR(glm::length(m.surfaces[0].normals[0]), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(m.surfaces[0].normals[0], glm::normalize(raw)), 1.0f, 1e-6f);
}
