// tests/unit/hostile_md3_test.cpp — the Md3Options caps not pinned by md3_validate_test.cpp
// (Md3Validate.RejectsHugeCountsBeforeAllocating covers numFrames, numSurfaces and numVerts):
// numTags, numShaders, numTriangles and the file size, each refused with its located message.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "loaders/md3/md3_reader.h"
#include "tests/support/md3_builder.h"

namespace {

using namespace md3r;
using md3r::test::Md3Builder;
using md3r::test::Md3FileLayout;

Md3Builder one_triangle() {
    Md3Builder b;
    b.add_frame();
    b.add_tag(0, "tag_head", {0, 0, 10});
    auto& s = b.add_surface("u_torso", 3);
    s.triangles = {{0, 1, 2}};
    s.st = {{0, 0}, {1, 0}, {0, 1}};
    s.set_vertex(0, 0, {0, 0, 0}, 0);
    s.set_vertex(0, 1, {64, 0, 0}, 0);
    s.set_vertex(0, 2, {0, 64, 0}, 0);
    return b;
}

std::string hex(uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
    return buf;
}

std::string error_with(const std::string& field, int32_t value, Md3FileLayout* L) {
    Md3Builder b = one_triangle();
    b.patch_i32(field, value);
    Diagnostics d;
    auto r = read_md3(b.build(L), "hostile.md3", {}, d);
    return r.ok() ? "<loaded>" : r.error().str();
}

TEST(HostileMd3, TagCountOverTheReaderLimitIsRefused) {
    Md3FileLayout L;
    EXPECT_EQ(error_with("numTags", 257, &L), "hostile.md3: offset 0x50: numTags 257 exceeds the reader limit 256");
}

TEST(HostileMd3, ShaderAndTriangleCountsOverTheReaderLimitsAreRefused) {
    Md3FileLayout L;
    const std::string shaders = error_with("surface[0].numShaders", 4097, &L);
    EXPECT_EQ(shaders, "hostile.md3: offset " + hex(*L.field("surface[0].numShaders")) +
                           ": surface 'u_torso': numShaders 4097 exceeds the reader limit 4096");
    const std::string tris = error_with("surface[0].numTriangles", 131073, &L);
    EXPECT_EQ(tris, "hostile.md3: offset " + hex(*L.field("surface[0].numTriangles")) +
                        ": surface 'u_torso': numTriangles 131073 exceeds the reader limit 131072");
}

TEST(HostileMd3, FileOverTheSizeLimitIsRefusedBeforeParsing) {
    std::vector<std::byte> bytes = one_triangle().build();
    Md3Options o;
    o.max_file_bytes = bytes.size() - 1;
    Diagnostics d;
    auto r = read_md3(bytes, "hostile.md3", o, d);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "hostile.md3: offset 0x0: file too large (" + std::to_string(bytes.size()) +
                                   " bytes, limit " + std::to_string(bytes.size() - 1) + ")");
    o.max_file_bytes = bytes.size();
    EXPECT_TRUE(read_md3(bytes, "hostile.md3", o, d).ok());
}

}  // namespace
