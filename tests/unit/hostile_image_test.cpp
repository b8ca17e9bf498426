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

// The first JPEG of textures/base_trim in the installed data (empty when it cannot be read).
std::vector<std::byte> real_jpeg() {
    Vfs vfs;
    if (!vfs.mount_base(md3r::test::baseoa_path()).ok()) return {};
    auto jpgs = vfs.list("textures/base_trim", ".jpg");
    if (jpgs.empty()) return {};
    auto bytes = vfs.read(jpgs.front());
    return bytes.ok() ? *bytes : std::vector<std::byte>{};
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
    const std::vector<std::byte> bytes = real_jpeg();
    ASSERT_FALSE(bytes.empty());
    auto full = decode_image(bytes, "whole.jpg");
    ASSERT_TRUE(full.ok()) << full.error().str();
    const std::string dims = std::to_string(full->width) + "x" + std::to_string(full->height);
    std::vector<std::byte> cut(bytes.begin(), bytes.begin() + static_cast<long>(bytes.size() / 2));
    auto r = decode_image(cut, "cut.jpg");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str().rfind("cut.jpg: corrupt jpg data (" + dims + "): ", 0), 0u) << r.error().str();
    // Only the SOI marker left: nothing to decode at all.
    std::vector<std::byte> soi(bytes.begin(), bytes.begin() + 2);
    auto r2 = decode_image(soi, "soi.jpg");
    ASSERT_FALSE(r2.ok());
    EXPECT_EQ(r2.error().str().rfind("soi.jpg: cannot decode jpg image: ", 0), 0u) << r2.error().str();
}

// Headers declaring more pixels than the file can hold are refused before the pixel buffer is
// allocated: memory stays proportional to the file size (encoded_size.h has the rules).
TEST(HostileImage, UncompressedTgaDeclaringMorePixelsThanItHoldsIsRefusedBeforeAllocating) {
    auto t = tga_header(1024, 1024, 32);
    t.resize(t.size() + 100, std::byte(7));
    auto r = decode_image(t, "big.tga");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(),
              "big.tga: truncated or corrupt tga: header declares 1024x1024 (1048576 pixels) but a 118-byte file holds "
              "at most 25 (uncompressed, 32 bits per pixel, 100 bytes of pixel data)");
    // The same header with all its pixel data decodes.
    auto whole = tga_header(16, 16, 32);
    whole.resize(whole.size() + 16 * 16 * 4, std::byte(200));
    auto ok = decode_image(whole, "whole.tga");
    ASSERT_TRUE(ok.ok()) << ok.error().str();
    EXPECT_EQ(ok->width, 16);
}

TEST(HostileImage, RunLengthTgaDeclaringMorePixelsThanItsPacketsCanHoldIsRefused) {
    auto t = tga_header(2048, 2048, 32);
    t[2] = std::byte(10);  // RLE true-colour
    for (int i = 0; i < 20; ++i) {  // 20 run packets of 128 pixels: 5 bytes each
        t.push_back(std::byte(0xff));
        for (int c = 0; c < 4; ++c) t.push_back(std::byte(9));
    }
    auto r = decode_image(t, "rle.tga");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(),
              "rle.tga: truncated or corrupt tga: header declares 2048x2048 (4194304 pixels) but a 118-byte file holds "
              "at most 2560 (run-length packets hold at most 128 pixels, 100 bytes of pixel data)");
}

TEST(HostileImage, PngDeclaringMoreRowsThanZlibCanInflateIsRefused) {
    const auto png = png_header_only(4096, 4096);  // 61 bytes: at most 62952 inflated bytes = 3 RGBA rows
    auto r = decode_image(png, "tiny.png");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(),
              "tiny.png: truncated or corrupt png: header declares 4096x4096 (16777216 pixels) but a 61-byte file holds "
              "at most 12288 (zlib inflates at most 1032:1 and each of its rows needs 16385 bytes)");
}

// libpng allocates an ancillary chunk by its declared length before reading it: a 1.9 GB tEXt
// length in a tiny file (found by fuzz_image as an out-of-memory) is refused by the chunk walk.
TEST(HostileImage, PngChunkDeclaringMoreBytesThanTheFileHoldsIsRefusedBeforeLibpngAllocates) {
    std::vector<std::byte> png = png_header_only(64, 64);
    std::vector<std::byte> text;
    put_chunk(text, "tEXt", {std::byte('a'), std::byte(0), std::byte('b')});
    text[0] = std::byte(0x70), text[1] = std::byte(0x69), text[2] = std::byte(0x63), text[3] = std::byte(0x2a);
    png.insert(png.begin() + 33, text.begin(), text.end());  // after the signature and IHDR
    auto r = decode_image(png, "text.png");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "text.png: truncated or corrupt png: chunk 'tEXt' at offset 0x21 declares 1885954858 "
                               "bytes but the file has " + std::to_string(png.size() - 33 - 12) + " left");
    // The same file with an honest length decodes past the chunk walk (and fails only on its pixels).
    text[0] = text[1] = text[2] = std::byte(0), text[3] = std::byte(3);
    std::vector<std::byte> honest = png_header_only(64, 64);
    honest.insert(honest.begin() + 33, text.begin(), text.end());
    auto h = decode_image(honest, "honest.png");
    ASSERT_FALSE(h.ok());
    EXPECT_EQ(h.error().str().find("chunk"), std::string::npos) << h.error().str();
}

TEST(HostileImage, RealJpegWithItsFrameHeaderEnlargedIsRefusedByTheHuffmanBound) {
    MD3R_REQUIRE_BASEOA();
    std::vector<std::byte> b = real_jpeg();
    ASSERT_FALSE(b.empty());
    // The frame header (SOF0..SOF2): FF Cn, length(2), precision(1), height(2), width(2).
    size_t sof = 0;
    for (size_t i = 2; i + 9 < b.size() && !sof; ++i)
        if (b[i] == std::byte(0xff) && (b[i + 1] == std::byte(0xc0) || b[i + 1] == std::byte(0xc1) ||
                                        b[i + 1] == std::byte(0xc2)))
            sof = i;
    ASSERT_NE(sof, 0u);
    for (size_t k : {sof + 5, sof + 7}) {  // 8000 = 0x1f40 rows and columns
        b[k] = std::byte(0x1f);
        b[k + 1] = std::byte(0x40);
    }
    auto r = decode_image(b, "stretched.jpg");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(), "stretched.jpg: truncated or corrupt jpg: header declares 8000x8000 (64000000 pixels) but a " +
                                   std::to_string(b.size()) + "-byte file holds at most " + std::to_string(b.size() * 512) +
                                   " (Huffman-coded JPEG needs at least 1 bit per 8x8 block, 512 pixels per byte)");
}

// fuzz_image crash-65693cb0: an RLE colour-mapped TGA whose map starts at entry 65279 made OIIO's
// TGA decoder read outside its palette (SEGV). Colour-mapped TGAs are refused before decoding.
TEST(HostileImage, ColourMappedTgaWithAHostilePaletteIsRefusedBeforeDecoding) {
    const unsigned char crash[] = {0x00, 0x01, 0x09, 0xff, 0xfe, 0x00, 0x00, 0x20, 0x00, 0x00, 0x00, 0x04,
                                   0x00, 0x02, 0x00, 0x18, 0x8b, 0xb7, 0x88, 0x3c, 0xb3, 0xb3};
    std::vector<std::byte> t;
    for (unsigned char c : crash) t.push_back(std::byte(c));
    auto r = decode_image(t, "palette.tga");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().str(),
              "palette.tga: colour-mapped TGA (type 9) is not supported (the engine reads types 2, 3, 10 and 11)");
    t[2] = std::byte(1);  // uncompressed colour-mapped
    auto r1 = decode_image(t, "palette1.tga");
    ASSERT_FALSE(r1.ok());
    EXPECT_EQ(r1.error().str(),
              "palette1.tga: colour-mapped TGA (type 1) is not supported (the engine reads types 2, 3, 10 and 11)");
}

}  // namespace
