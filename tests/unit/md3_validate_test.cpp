// Tests for the fatal checks of read_md3 (docs/md3-format.md §checks): each corrupted field gives
// the exact message at the exact byte offset, and nothing crashes, loops or over-allocates.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "loaders/md3/md3_reader.h"
#include "tests/support/md3_builder.h"

using namespace md3r;
using test::Md3Builder;
using test::Md3FileLayout;

namespace {

Md3Builder sample_builder() {
    Md3Builder b;
    b.add_frame({0, 0, 0}, {1, 1, 1}, 1.8f);
    b.add_frame({0, 0, 0}, {1, 1, 1}, 1.8f);
    b.add_tag(0, "tag_head", {0, 0, 10}).add_tag(0, "tag_weapon", {5, -1, 2});
    b.add_tag(1, "tag_head", {0, 0, 11}).add_tag(1, "tag_weapon", {6, -1, 2});
    auto& s = b.add_surface("u_torso", 4);
    s.triangles = {{0, 1, 2}, {0, 2, 3}};
    s.st = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const int16_t q[4][2] = {{0, 0}, {64, 0}, {64, 64}, {0, 64}};
    for (int f = 0; f < 2; ++f)
        for (int v = 0; v < 4; ++v) s.set_vertex(f, v, {q[v][0], q[v][1], 0}, 0x0080);
    return b;
}

std::string read_error(const std::vector<std::byte>& bytes, Md3Options o = {}) {
    Diagnostics d;
    auto r = read_md3(bytes, "upper.md3", o, d);
    if (r.ok()) return "<loaded>";
    return r.error().str();
}

std::string hex(uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
    return buf;
}

// Builds the sample with one patch and returns the error plus the layout.
std::string error_with(std::string field, int32_t value, Md3FileLayout* L = nullptr) {
    Md3Builder b = sample_builder();
    b.patch_i32(std::move(field), value);
    return read_error(b.build(L));
}

}  // namespace

TEST(Md3Validate, RejectsFileSmallerThanHeader) {
    auto bytes = sample_builder().build();
    bytes.resize(50);
    EXPECT_EQ(read_error(bytes), "upper.md3: offset 0x0: file too small (50 bytes, the header needs 108)");
    EXPECT_EQ(read_error({}), "upper.md3: offset 0x0: file too small (0 bytes, the header needs 108)");
}

TEST(Md3Validate, RejectsTruncatedFile) {
    Md3FileLayout L;
    auto bytes = sample_builder().build(&L);
    bytes.resize(L.end - 60);
    EXPECT_EQ(read_error(bytes), "upper.md3: offset 0x68: end offset " + std::to_string(L.end) + " outside file (size " +
                                     std::to_string(L.end - 60) + ")");
}

TEST(Md3Validate, RejectsTruncatedSurface) {
    Md3FileLayout L;
    (void)sample_builder().build(&L);  // layout first: argument evaluation order is unspecified
    Md3Builder b = sample_builder();
    (void)b.build(&L);
    b.patch_i32("ofsEnd", static_cast<int32_t>(L.surface[0].xyz + 4));  // header claims the cut size
    auto bytes = b.build(&L);
    bytes.resize(L.surface[0].xyz + 4);
    const uint64_t end = L.surface[0].end;
    EXPECT_EQ(read_error(bytes), "upper.md3: offset " + hex(L.surface[0].start + 104) + ": surface 'u_torso': ofsEnd " +
                                     std::to_string(end - L.surface[0].start) + " gives surface [" + hex(L.surface[0].start) +
                                     ", " + hex(end) + ") outside file (size " + std::to_string(bytes.size()) + ")");
}

TEST(Md3Validate, RejectsBadIdent) {
    Md3Builder b = sample_builder();
    b.patch_bytes("ident", {std::byte{'A'}, std::byte{'B'}, std::byte{'C'}, std::byte{'D'}});
    EXPECT_EQ(read_error(b.build()), "upper.md3: offset 0x0: bad ident 44434241 (expected IDP3)");
}

TEST(Md3Validate, ReportsByteSwappedFileAsSuch) {
    Md3Builder b = sample_builder();
    b.patch_bytes("ident", {std::byte{'3'}, std::byte{'P'}, std::byte{'D'}, std::byte{'I'}});
    EXPECT_EQ(read_error(b.build()), "upper.md3: offset 0x0: byte-swapped (big-endian) MD3: ident reads '3PDI'; not supported");
}

TEST(Md3Validate, RejectsVersion14) {
    EXPECT_EQ(error_with("version", 14), "upper.md3: offset 0x4: unsupported version 14 (expected 15)");
}

TEST(Md3Validate, RejectsZeroFrames) {
    Md3Builder b;
    EXPECT_EQ(read_error(b.build()), "upper.md3: offset 0x4c: no frames");
}

TEST(Md3Validate, RejectsNegativeCounts) {
    EXPECT_EQ(error_with("numFrames", -3), "upper.md3: offset 0x4c: negative numFrames (-3)");
    EXPECT_EQ(error_with("numTags", -1), "upper.md3: offset 0x50: negative numTags (-1)");
    EXPECT_EQ(error_with("numSurfaces", INT32_MIN), "upper.md3: offset 0x54: negative numSurfaces (-2147483648)");
    EXPECT_EQ(error_with("surface[0].numVerts", -4), "upper.md3: offset " + hex(108 + 2 * 56 + 4 * 112 + 80) +
                                                         ": surface 'u_torso': negative numVerts (-4)");
}

TEST(Md3Validate, RejectsHugeCountsBeforeAllocating) {
    EXPECT_EQ(error_with("numFrames", 2000000000), "upper.md3: offset 0x4c: numFrames 2000000000 exceeds the reader limit 4096");
    EXPECT_EQ(error_with("numSurfaces", 100000), "upper.md3: offset 0x54: numSurfaces 100000 exceeds the reader limit 256");
    // Under the cap but more than the file can hold.
    Md3FileLayout L;
    (void)sample_builder().build(&L);  // layout first: argument evaluation order is unspecified
    EXPECT_EQ(error_with("numFrames", 3000), "upper.md3: offset 0x4c: 3000 frames with 2 tags need " +
                                                 std::to_string(3000 * (56 + 2 * 112)) + " bytes, file has " +
                                                 std::to_string(L.end));
    EXPECT_EQ(error_with("numSurfaces", 200), "upper.md3: offset 0x54: 200 surfaces need at least 21600 bytes, file has " +
                                                  std::to_string(L.end));
    Md3Options tight;
    tight.max_verts = 3;
    EXPECT_EQ(read_error(sample_builder().build(), tight),
              "upper.md3: offset " + hex(L.surface[0].start + 80) + ": surface 'u_torso': numVerts 4 exceeds the reader limit 3");
}

TEST(Md3Validate, RejectsXyzExtentThatOverflowsInt32) {
    // 65536 verts x 4096 frames x 8 bytes = 2^31: wraps in 32-bit arithmetic, must not pass.
    Md3Builder b = sample_builder();
    b.patch_i32("surface[0].numVerts", 65536);
    Md3FileLayout L;
    (void)sample_builder().build(&L);  // layout first: argument evaluation order is unspecified
    const std::string e = read_error(b.build(&L));
    EXPECT_EQ(e, "upper.md3: offset " + hex(L.surface[0].start + 96) + ": surface 'u_torso': st block [" +
                     hex(L.surface[0].st) + ", " + hex(L.surface[0].st + 65536ull * 8) + ") outside surface [" +
                     hex(L.surface[0].start + 108) + ", " + hex(L.surface[0].end) + ")");
}

TEST(Md3Validate, RejectsSurfaceFrameCountMismatch) {
    Md3FileLayout L;
    (void)sample_builder().build(&L);  // layout first: argument evaluation order is unspecified
    const std::string e = error_with("surface[0].numFrames", 3, &L);
    EXPECT_EQ(e, "upper.md3: offset " + hex(L.surface[0].start + 72) + ": surface 'u_torso' has 3 frames, model has 2");
}

TEST(Md3Validate, RejectsNonPositiveSurfaceOfsEnd) {
    Md3FileLayout L;
    (void)sample_builder().build(&L);  // layout first: argument evaluation order is unspecified
    EXPECT_EQ(error_with("surface[0].ofsEnd", 0, &L),
              "upper.md3: offset " + hex(L.surface[0].start + 104) + ": surface 'u_torso': non-positive ofsEnd (0)");
    EXPECT_EQ(error_with("surface[0].ofsEnd", -108, &L),
              "upper.md3: offset " + hex(L.surface[0].start + 104) + ": surface 'u_torso': non-positive ofsEnd (-108)");
}

TEST(Md3Validate, RejectsTriangleIndexOutOfRangeAtItsOffset) {
    Md3FileLayout L;
    (void)sample_builder().build(&L);  // layout first: argument evaluation order is unspecified
    const std::string e = error_with("surface[0].triangle[1][2]", 907, &L);
    const uint64_t at = L.surface[0].triangles + 12 + 8;
    EXPECT_EQ(e, "upper.md3: offset " + hex(at) + ": surface 'u_torso': triangle 1 index 907 >= 4 vertices");
    EXPECT_EQ(error_with("surface[0].triangle[0][1]", -1, &L),
              "upper.md3: offset " + hex(L.surface[0].triangles + 4) + ": surface 'u_torso': triangle 0 index -1 is negative");
}

TEST(Md3Validate, RejectsNonFiniteSt) {
    Md3Builder b = sample_builder();
    b.patch_f32("surface[0].st[2]", std::nanf(""), 4);
    Md3FileLayout L;
    (void)sample_builder().build(&L);  // layout first: argument evaluation order is unspecified
    EXPECT_EQ(read_error(b.build(&L)),
              "upper.md3: offset " + hex(L.surface[0].st + 16) + ": surface 'u_torso': st of vertex 2 is not finite");
    Md3Builder b2 = sample_builder();
    b2.patch_f32("surface[0].st[0]", INFINITY);
    EXPECT_EQ(read_error(b2.build(&L)),
              "upper.md3: offset " + hex(L.surface[0].st) + ": surface 'u_torso': st of vertex 0 is not finite");
}

TEST(Md3Validate, RejectsNonFiniteTagsAndFrames) {
    Md3Builder b = sample_builder();
    b.patch_f32("tag[1][0].origin", NAN, 8);
    Md3FileLayout L;
    (void)sample_builder().build(&L);  // layout first: argument evaluation order is unspecified
    EXPECT_EQ(read_error(b.build(&L)), "upper.md3: offset " + hex(L.tags + 2 * 112) + ": tag 'tag_head' frame 1: origin or axis not finite");
    Md3Builder b2 = sample_builder();
    b2.patch_f32("frame[1].radius", INFINITY);
    EXPECT_EQ(read_error(b2.build(&L)), "upper.md3: offset " + hex(L.frames + 56) + ": frame 1: bounds, origin or radius not finite");
}

TEST(Md3Validate, RejectsZeroTagAxisRow) {
    Md3Builder b = sample_builder();
    b.patch_f32("tag[0][1].axis", 0.0f, 12 + 4);  // row 1 = (0, 1, 0) -> (0, 0, 0)
    Md3FileLayout L;
    (void)sample_builder().build(&L);  // layout first: argument evaluation order is unspecified
    EXPECT_EQ(read_error(b.build(&L)),
              "upper.md3: offset " + hex(L.tags + 112 + 76 + 12) + ": tag 'tag_weapon' frame 0: zero axis (row 1 length 0)");
}

TEST(Md3Validate, RejectsHeaderOffsetsOutsideFile) {
    Md3FileLayout L;
    (void)sample_builder().build(&L);  // layout first: argument evaluation order is unspecified
    const std::string size = std::to_string(L.end);
    EXPECT_EQ(error_with("ofsFrames", static_cast<int32_t>(L.end + 10)),
              "upper.md3: offset 0x5c: frames offset " + std::to_string(L.end + 10) + " outside file (size " + size + ")");
    EXPECT_EQ(error_with("ofsSurfaces", 12), "upper.md3: offset 0x64: surfaces offset 12 outside file (size " + size + ")");
    EXPECT_EQ(error_with("ofsTags", static_cast<int32_t>(L.end - 100)),
              "upper.md3: offset 0x60: tags block [" + hex(L.end - 100) + ", " + hex(L.end - 100 + 4 * 112) +
                  ") outside file (size " + size + ")");
    EXPECT_EQ(error_with("ofsEnd", static_cast<int32_t>(L.end + 1)),
              "upper.md3: offset 0x68: end offset " + std::to_string(L.end + 1) + " outside file (size " + size + ")");
}

TEST(Md3Validate, WarnsWhenHeaderOfsEndIsNotFileSize) {
    Md3FileLayout L;
    (void)sample_builder().build(&L);  // layout first: argument evaluation order is unspecified
    Md3Builder b = sample_builder();
    auto bytes = b.build(&L);
    bytes.resize(bytes.size() + 16);  // trailing junk
    Diagnostics d;
    EXPECT_TRUE(read_md3(bytes, "upper.md3", {}, d).ok());
    EXPECT_TRUE(d.contains("header ofsEnd " + std::to_string(L.end) + " != file size " + std::to_string(L.end + 16)));
}

TEST(Md3Validate, RejectsSurfacePayloadOutsideSurface) {
    Md3FileLayout L;
    (void)sample_builder().build(&L);  // layout first: argument evaluation order is unspecified
    const std::string e = error_with("surface[0].ofsXyzNormals", 40, &L);
    const auto& s = L.surface[0];
    EXPECT_EQ(e, "upper.md3: offset " + hex(s.start + 100) + ": surface 'u_torso': xyzNormals block [" + hex(s.start + 40) +
                     ", " + hex(s.start + 40 + 64) + ") outside surface [" + hex(s.start + 108) + ", " + hex(s.end) + ")");
    const std::string e2 = error_with("surface[0].ofsTriangles", static_cast<int32_t>(s.end - s.start), &L);
    EXPECT_EQ(e2, "upper.md3: offset " + hex(s.start + 88) + ": surface 'u_torso': triangles block [" + hex(s.end) + ", " +
                      hex(s.end + 24) + ") outside surface [" + hex(s.start + 108) + ", " + hex(s.end) + ")");
}

TEST(Md3Validate, NeverCrashesOnSingleByteCorruption) {
    // Every byte of the header and the first surface header set to 0xff, one at a time: each file
    // either loads or fails cleanly (a crash, hang or huge allocation fails the test run).
    Md3FileLayout L;
    const auto good = sample_builder().build(&L);
    int loaded = 0, failed = 0;
    for (uint64_t at = 0; at < L.surface[0].start + 108; ++at) {
        auto bytes = good;
        bytes[at] = std::byte{0xff};
        Diagnostics d;
        read_md3(bytes, "upper.md3", {}, d).ok() ? ++loaded : ++failed;
    }
    EXPECT_GT(failed, 40);  // counts, offsets and idents are all checked
    EXPECT_GT(loaded, 40);  // names and unused fields are not
}

TEST(Md3Validate, RandomMutationsEitherFailCleanlyOrYieldConsistentModels) {
    Md3Builder b = sample_builder();
    test::add_sphere_surface(b, "ball", 10.0f, 1);
    const auto good = b.build();
    uint32_t rng = 99;
    auto next = [&rng] { return rng = rng * 1664525u + 1013904223u; };
    int loaded = 0, failed = 0;
    for (int iter = 0; iter < 3000; ++iter) {
        auto bytes = good;
        const int flips = 1 + static_cast<int>(next() % 4);
        for (int k = 0; k < flips; ++k) bytes[next() % bytes.size()] = static_cast<std::byte>(next() >> 24);
        if (next() % 8 == 0) bytes.resize(next() % bytes.size());
        Diagnostics d;
        auto r = read_md3(bytes, "fuzz.md3", {}, d);
        if (!r.ok()) {
            ++failed;
            continue;
        }
        ++loaded;
        const Md3Model& m = *r;
        ASSERT_EQ(m.frames.size(), static_cast<size_t>(m.num_frames));
        ASSERT_EQ(m.tags.size(), static_cast<size_t>(m.num_frames) * m.num_tags);
        for (const auto& s : m.surfaces) {
            const size_t nvf = static_cast<size_t>(s.num_verts) * s.num_frames;
            ASSERT_EQ(s.xyz.size(), nvf);
            ASSERT_EQ(s.normals.size(), nvf);
            ASSERT_EQ(s.st.size(), static_cast<size_t>(s.num_verts));
            for (const auto& t : s.triangles)
                for (uint32_t i : t) ASSERT_LT(i, static_cast<uint32_t>(s.num_verts));
            for (const vec3& n : s.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
        }
    }
    EXPECT_GT(loaded, 100);
    EXPECT_GT(failed, 100);
}
