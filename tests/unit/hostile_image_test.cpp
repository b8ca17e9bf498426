// tests/unit/hostile_image_test.cpp — hostile image headers and truncated files given to decode_image:
// each is refused from its header, before any pixel allocation, with the module's exact message.
// (ImageReader.HugeTgaHeaderIsRefusedBeforeAllocation in image_reader_test.cpp covers a 65535x65535
// TGA, the largest a TGA header can declare.)
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "loaders/image/image_reader.h"
#include "loaders/vfs/vfs.h"
#include "tests/support/test_data.h"

namespace {

using namespace md3r;

void put_be32(std::vector<std::byte>& b, uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) b.push_back(std::byte((v >> s) & 0xff));
}

uint32_t crc32_of(const std::byte* p, size_t n) {  // the PNG CRC (ISO 3309), bitwise
    uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; ++i) {
        c ^= std::to_integer<uint32_t>(p[i]);
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

void put_chunk(std::vector<std::byte>& png, const char* type, const std::vector<std::byte>& data) {
    put_be32(png, static_cast<uint32_t>(data.size()));
    std::vector<std::byte> body;
    for (int i = 0; i < 4; ++i) body.push_back(std::byte(type[i]));
    body.insert(body.end(), data.begin(), data.end());
    png.insert(png.end(), body.begin(), body.end());
    put_be32(png, crc32_of(body.data(), body.size()));
}

// A PNG signature + a valid IHDR (8-bit RGBA) declaring w x h, + an IDAT of a few zero bytes + IEND.
std::vector<std::byte> png_header_only(uint32_t w, uint32_t h) {
    std::vector<std::byte> png;
    for (int v : {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a}) png.push_back(std::byte(v));
    std::vector<std::byte> ihdr;
    put_be32(ihdr, w);
    put_be32(ihdr, h);
    for (int v : {8, 6, 0, 0, 0}) ihdr.push_back(std::byte(v));  // depth 8, RGBA, deflate, filter 0, no interlace
    put_chunk(png, "IHDR", ihdr);
    put_chunk(png, "IDAT", {std::byte(0x78), std::byte(0x9c), std::byte(0x03), std::byte(0x00)});
    put_chunk(png, "IEND", {});
    return png;
}

std::vector<std::byte> tga_header(uint16_t w, uint16_t h, uint8_t bpp) {
    std::vector<std::byte> t(18, std::byte(0));
    t[2] = std::byte(2);  // uncompressed true-colour
    t[12] = std::byte(w & 0xff);
    t[13] = std::byte(w >> 8);
    t[14] = std::byte(h & 0xff);
    t[15] = std::byte(h >> 8);
    t[16] = std::byte(bpp);
    return t;
}

TEST(HostileImage, Png65536By65536HeaderIsRefusedByTheDimensionLimit) {
    auto r = decode_image(png_header_only(65536, 65536), "huge.png");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "huge.png: image 65536x65536 exceeds the 8192-pixel limit");
}

TEST(HostileImage, TgaOnePixelOverTheDimensionLimitIsRefused) {
    auto ok_dims = tga_header(8192, 1, 24);
    auto r = decode_image(tga_header(8193, 1, 24), "wide.tga");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "wide.tga: image 8193x1 exceeds the 8192-pixel limit");
    // 8192 wide passes the dimension check and fails later for the missing pixels instead.
    auto at_limit = decode_image(ok_dims, "edge.tga");
    ASSERT_FALSE(at_limit.ok());
    EXPECT_EQ(at_limit.error().str().find("exceeds"), std::string::npos) << at_limit.error().str();
}

TEST(HostileImage, TgaPixelCountOverTheLimitIsRefusedWithTheCount) {
    ImageLoadOptions o;
    o.max_pixels = 4096;
    auto r = decode_image(tga_header(65, 64, 32), "many.tga", o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "many.tga: image 65x64 has 4160 pixels, more than the limit of 4096");
}

TEST(HostileImage, TruncatedRealJpegIsACorruptDataError) {
    MD3R_REQUIRE_BASEOA();
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_base(md3r::test::baseoa_path()).ok());
    auto jpgs = vfs.list("textures/base_trim", ".jpg");
    ASSERT_FALSE(jpgs.empty());
    auto bytes = vfs.read(jpgs.front());
    ASSERT_TRUE(bytes.ok()) << bytes.error().str();
    auto full = decode_image(*bytes, "whole.jpg");
    ASSERT_TRUE(full.ok()) << full.error().str();
    const std::string dims = std::to_string(full->width) + "x" + std::to_string(full->height);
    std::vector<std::byte> cut(bytes->begin(), bytes->begin() + static_cast<long>(bytes->size() / 2));
    auto r = decode_image(cut, "cut.jpg");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str().rfind("cut.jpg: corrupt jpg data (" + dims + "): ", 0), 0u) << r.error().str();
    // Only the SOI marker left: nothing to decode at all.
    std::vector<std::byte> soi(bytes->begin(), bytes->begin() + 2);
    auto r2 = decode_image(soi, "soi.jpg");
    ASSERT_FALSE(r2.ok());
    EXPECT_EQ(r2.error().str().rfind("soi.jpg: cannot decode jpg image: ", 0), 0u) << r2.error().str();
}

}  // namespace
