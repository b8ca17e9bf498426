// Tests for loaders/gltf png_encode (checked against OIIO's independent PNG decoder and published
// CRC-32/Adler-32 values) and the builtin crate prop.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <fstream>
#include <string_view>

#include "loaders/gltf/builtin_props.h"
#include "loaders/gltf/gltf_reader.h"
#include "loaders/gltf/gltf_writer.h"
#include "loaders/gltf/png_encode.h"
#include "tests/support/test_data.h"

using namespace md3r;
namespace fs = std::filesystem;

namespace {

std::span<const unsigned char> bytes_of(std::string_view s) {
    return {reinterpret_cast<const unsigned char*>(s.data()), s.size()};
}

// Decodes a PNG with OIIO; returns width, height, channels and 8-bit pixels.
struct Decoded {
    int w = 0, h = 0, c = 0;
    std::vector<uint8_t> px;
};
Decoded decode_with_oiio(const fs::path& dir, const std::vector<std::byte>& png) {
    const fs::path f = dir / "img.png";
    std::ofstream(f, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    Decoded d;
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // keep straight alpha (OIIO premultiplies by default)
    auto in = OIIO::ImageInput::open(f.string(), &config);
    if (!in) return d;
    const OIIO::ImageSpec& spec = in->spec();
    d.w = spec.width;
    d.h = spec.height;
    d.c = spec.nchannels;
    d.px.resize(size_t(d.w) * size_t(d.h) * size_t(d.c));
    if (!in->read_image(0, 0, 0, d.c, OIIO::TypeDesc::UINT8, d.px.data())) d.px.clear();
    return d;
}

}  // namespace

TEST(PngEncode, Crc32AndAdler32MatchPublishedCheckValues) {
    EXPECT_EQ(crc32(bytes_of("123456789")), 0xCBF43926u);
    EXPECT_EQ(adler32(bytes_of("Wikipedia")), 0x11E60398u);
}

TEST(PngEncode, OiioDecodesRgbaImageSpanningSeveralStoredBlocks) {
    const int w = 161, h = 123;  // 161*4+1 bytes/row * 123 rows > 65535: three stored blocks
    std::vector<uint8_t> px(size_t(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c) px[(size_t(y) * w + x) * 4 + c] = uint8_t((x * 3 + y * 5 + c * 71) & 0xFF);
    auto png = encode_png(w, h, 4, px);
    ASSERT_FALSE(png.empty());
    Decoded d = decode_with_oiio(test::scratch_dir("png_rgba"), png);
    ASSERT_EQ(d.w, w);
    ASSERT_EQ(d.h, h);
    ASSERT_EQ(d.c, 4);
    EXPECT_EQ(d.px, px);
}

TEST(PngEncode, RejectsSizeMismatch) {
    std::vector<uint8_t> px(10);
    EXPECT_TRUE(encode_png(2, 2, 3, px).empty());
    EXPECT_TRUE(encode_png(0, 2, 3, {}).empty());
}

TEST(CrateProp, IsAClosedOutwardFacingCubeStandingOnTheFloor) {
    const float s = 0.6f;
    GltfScene crate = make_crate_prop(s);
    ASSERT_EQ(crate.primitives.size(), 1u);
    const GltfPrimitive& p = crate.primitives[0];
    ASSERT_EQ(p.positions.size(), 24u);
    ASSERT_EQ(p.indices.size(), 36u);
    ASSERT_EQ(p.normals.size(), 24u);
    ASSERT_EQ(p.uvs.size(), 24u);
    const glm::vec3 centre(0, s / 2, 0);
    for (const glm::vec3& v : p.positions) {
        EXPECT_NEAR(std::abs(v.x), s / 2, 1e-6f);
        EXPECT_NEAR(std::abs(v.z), s / 2, 1e-6f);
        EXPECT_TRUE(std::abs(v.y) < 1e-6f || std::abs(v.y - s) < 1e-6f) << v.y;
    }
    float area = 0;
    for (size_t t = 0; t < 36; t += 3) {
        const glm::vec3 a = p.positions[p.indices[t]], b = p.positions[p.indices[t + 1]], c = p.positions[p.indices[t + 2]];
        const glm::vec3 g = glm::cross(b - a, c - a);
        area += 0.5f * glm::length(g);
        const glm::vec3 n = p.normals[p.indices[t]];
        EXPECT_GT(glm::dot(g, n), 0.0f) << "triangle " << t / 3 << " is not CCW around its normal";
        EXPECT_GT(glm::dot((a + b + c) / 3.0f - centre, n), 0.0f) << "triangle " << t / 3 << " faces inward";
    }
    EXPECT_NEAR(area, 6 * s * s, 1e-5f);
    ASSERT_EQ(crate.materials.size(), 1u);
    EXPECT_EQ(crate.materials[0].base_color_image, 0);
    ASSERT_EQ(crate.images.size(), 1u);
    EXPECT_EQ(crate.images[0].mime_type, "image/png");
}

TEST(CrateProp, CheckerTextureDecodesToTheGeneratedTexels) {
    GltfScene crate = make_crate_prop(1.0f);
    Decoded d = decode_with_oiio(test::scratch_dir("crate_png"), crate.images.at(0).encoded);
    ASSERT_EQ(d.w, kCrateTextureSize);
    ASSERT_EQ(d.h, kCrateTextureSize);
    ASSERT_EQ(d.c, 3);
    ASSERT_FALSE(d.px.empty());
    for (int y = 0; y < d.h; ++y)
        for (int x = 0; x < d.w; ++x) {
            const glm::u8vec3 t = crate_checker_texel(x, y);
            const uint8_t* q = &d.px[(size_t(y) * d.w + x) * 3];
            ASSERT_EQ(glm::u8vec3(q[0], q[1], q[2]), t) << x << "," << y;
        }
    // Neighbouring cells differ (it is a checker, not a flat colour).
    EXPECT_NE(crate_checker_texel(0, 0), crate_checker_texel(kCrateTextureSize / kCrateTextureCells, 0));
}

TEST(CrateProp, WritesAGlbThatReadsBack) {
    const fs::path d = test::scratch_dir("crate_glb");
    ASSERT_TRUE(write_glb(make_crate_prop(0.5f), d / "crate.glb").ok());
    Diagnostics diag;
    auto r = read_gltf(d / "crate.glb", GltfLimits{}, diag);
    ASSERT_TRUE(r.ok()) << r.error().str();
    EXPECT_EQ(r->primitives.at(0).indices.size(), 36u);
    EXPECT_EQ(r->images.at(0).encoded, make_crate_prop(0.5f).images[0].encoded);
}
