// tests/unit/image_reader_test.cpp — decode_image / read_image_file: formats, sRGB, row order,
// channel expansion, TGA quirks, size limits before allocation, corrupt input, real OpenArena skins.
#include <OpenImageIO/Imath.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <zip.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "loaders/image/image_reader.h"
#include "tests/support/test_data.h"

namespace md3r {
namespace {

using Bytes = std::vector<std::byte>;

// Reference sRGB decode in double precision (IEC 61966-2-1), independent of the code under test.
double ref_srgb_to_linear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

// Encode pixels with OIIO into memory (format chosen by `format`, e.g. "png").
Bytes encode(const char* format, int w, int h, int nch, OIIO::TypeDesc type, const void* data, int quality = 95) {
    std::vector<unsigned char> buf;
    OIIO::Filesystem::IOVecOutput vec(buf);
    auto out = OIIO::ImageOutput::create(format);
    EXPECT_TRUE(out) << OIIO::geterror();
    if (!out) return {};
    OIIO::ImageSpec spec(w, h, nch, type);
    if (nch == 2 || nch == 4) spec.alpha_channel = nch - 1;
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (std::string(format) == "jpeg") spec.attribute("Compression", "jpeg:" + std::to_string(quality));
    EXPECT_TRUE(out->set_ioproxy(&vec));
    EXPECT_TRUE(out->open(std::string("mem.") + format, spec)) << out->geterror();
    EXPECT_TRUE(out->write_image(type, data)) << out->geterror();
    EXPECT_TRUE(out->close());
    Bytes b(buf.size());
    std::memcpy(b.data(), buf.data(), buf.size());
    return b;
}

// An uncompressed type-2 TGA; rows are given in *storage* order (bottom row first for bottom-left).
Bytes make_tga(int w, int h, int bpp, uint8_t descriptor, const std::vector<std::vector<uint8_t>>& stored_rows_bgra) {
    Bytes b(18, std::byte{0});
    b[2] = std::byte{2};
    b[12] = std::byte(w & 255);
    b[13] = std::byte(w >> 8);
    b[14] = std::byte(h & 255);
    b[15] = std::byte(h >> 8);
    b[16] = std::byte(bpp);
    b[17] = std::byte(descriptor);
    for (const auto& row : stored_rows_bgra)
        for (uint8_t v : row) b.push_back(std::byte(v));
    return b;
}

std::vector<uint8_t> solid_row(int w, uint8_t r, uint8_t g, uint8_t bl, int bpp, uint8_t a = 255) {
    std::vector<uint8_t> row;
    for (int x = 0; x < w; ++x) {
        row.push_back(bl);
        row.push_back(g);
        row.push_back(r);
        if (bpp == 32) row.push_back(a);
    }
    return row;
}

ImageLoadOptions raw() {
    ImageLoadOptions o;
    o.srgb_to_linear = false;
    return o;
}

TEST(ImageSrgb, HalfDecodesToReferenceValue) {
    EXPECT_NEAR(srgb_to_linear(0.5f), 0.21404, 1e-4);
    EXPECT_NEAR(srgb_to_linear(0.02f), 0.02 / 12.92, 1e-7);
    for (float v : {0.0f, 0.01f, 0.2f, 0.5f, 0.9f, 1.0f}) EXPECT_NEAR(linear_to_srgb(srgb_to_linear(v)), v, 1e-5);
}

TEST(ImageReader, Png16BitMidValueDecodesToLinear021404) {
    const uint16_t px[4] = {32768, 32768, 32768, 65535};  // 0.500008 in RGB
    auto bytes = encode("png", 1, 1, 4, OIIO::TypeDesc::UINT16, px);
    auto img = decode_image(bytes, "mid.png", {});
    ASSERT_TRUE(img.ok()) << img.error().str();
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(img->pixels[c], 0.21404, 1e-4);
    EXPECT_FLOAT_EQ(img->pixels[3], 1.0f);
}

TEST(ImageReader, Png8BitMatchesReferenceSrgbAndLeavesAlphaLinear) {
    const uint8_t px[8] = {188, 64, 3, 128, 255, 0, 10, 51};
    auto bytes = encode("png", 2, 1, 4, OIIO::TypeDesc::UINT8, px);
    auto img = decode_image(bytes, "skin.png", {});
    ASSERT_TRUE(img.ok()) << img.error().str();
    ASSERT_EQ(img->width, 2);
    for (int i = 0; i < 2; ++i) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(img->at(i, 0)[c], ref_srgb_to_linear(px[4 * i + c] / 255.0), 1e-6);
        EXPECT_NEAR(img->at(i, 0)[3], px[4 * i + 3] / 255.0, 1e-6) << "alpha must stay linear and straight";
    }
    auto lin = decode_image(bytes, "skin.png", raw());
    ASSERT_TRUE(lin.ok());
    EXPECT_NEAR(lin->pixels[0], 188 / 255.0, 1e-6);
}

TEST(ImageReader, PngTopRowIsRowZero) {
    // 1x2: top red, bottom blue.
    const uint8_t px[6] = {255, 0, 0, 0, 0, 255};
    auto img = decode_image(encode("png", 1, 2, 3, OIIO::TypeDesc::UINT8, px), "tb.png", raw());
    ASSERT_TRUE(img.ok());
    EXPECT_FLOAT_EQ(img->at(0, 0)[0], 1.0f);
    EXPECT_FLOAT_EQ(img->at(0, 0)[2], 0.0f);
    EXPECT_FLOAT_EQ(img->at(0, 1)[2], 1.0f);
}

TEST(ImageReader, GrayExpandsToRgbWithOpaqueAlpha) {
    const uint8_t px[2] = {51, 204};
    auto img = decode_image(encode("png", 2, 1, 1, OIIO::TypeDesc::UINT8, px), "g.png", raw());
    ASSERT_TRUE(img.ok()) << img.error().str();
    for (int x = 0; x < 2; ++x) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(img->at(x, 0)[c], px[x] / 255.0, 1e-6);
        EXPECT_FLOAT_EQ(img->at(x, 0)[3], 1.0f);
    }
}

TEST(ImageReader, GrayAlphaExpandsToRgbaKeepingAlpha) {
    const uint8_t px[2] = {102, 51};
    auto img = decode_image(encode("png", 1, 1, 2, OIIO::TypeDesc::UINT8, px), "ga.png", raw());
    ASSERT_TRUE(img.ok()) << img.error().str();
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(img->pixels[c], 0.4, 1e-6);
    EXPECT_NEAR(img->pixels[3], 0.2, 1e-6);
}

TEST(ImageReader, BottomLeftTgaComesOutTopRowFirst) {
    // Stored bottom-up: first stored row (red) is the bottom, last (blue) is the top.
    auto tga = make_tga(3, 2, 24, 0x00, {solid_row(3, 255, 0, 0, 24), solid_row(3, 0, 0, 255, 24)});
    auto img = decode_image(tga, "rows.tga", raw());
    ASSERT_TRUE(img.ok()) << img.error().str();
    EXPECT_EQ(img->width, 3);
    EXPECT_EQ(img->height, 2);
    EXPECT_FLOAT_EQ(img->at(1, 0)[2], 1.0f);  // top = blue
    EXPECT_FLOAT_EQ(img->at(1, 0)[0], 0.0f);
    EXPECT_FLOAT_EQ(img->at(1, 1)[0], 1.0f);  // bottom = red
    EXPECT_FLOAT_EQ(img->at(1, 1)[3], 1.0f);
}

TEST(ImageReader, TopDownFlagIsIgnoredLikeTheEngine) {
    // Same storage as above but declaring top-left origin: the engine still reads it bottom-up.
    auto tga = make_tga(3, 2, 24, 0x20, {solid_row(3, 255, 0, 0, 24), solid_row(3, 0, 0, 255, 24)});
    auto img = decode_image(tga, "topdown.tga", raw());
    ASSERT_TRUE(img.ok()) << img.error().str();
    EXPECT_FLOAT_EQ(img->at(0, 0)[2], 1.0f);
    EXPECT_FLOAT_EQ(img->at(0, 1)[0], 1.0f);
}

TEST(ImageReader, Tga32WithZeroAlphaBitsKeepsItsAlpha) {
    auto tga = make_tga(2, 2, 32, 0x00, {solid_row(2, 10, 20, 30, 32, 0), solid_row(2, 10, 20, 30, 32, 77)});
    auto img = decode_image(tga, "noalphabits.tga", raw());
    ASSERT_TRUE(img.ok()) << img.error().str();
    EXPECT_NEAR(img->at(0, 0)[3], 77 / 255.0, 1e-6);
    EXPECT_NEAR(img->at(0, 1)[3], 0.0, 1e-6);
    // Straight alpha: colour of an alpha-0 texel survives (not premultiplied away).
    EXPECT_NEAR(img->at(0, 1)[0], 10 / 255.0, 1e-6);
    EXPECT_NEAR(img->at(0, 0)[2], 30 / 255.0, 1e-6);
}

TEST(ImageReader, Tga32WithEightAlphaBitsIsStraightAlpha) {
    auto tga = make_tga(1, 1, 32, 0x08, {solid_row(1, 200, 100, 50, 32, 64)});
    auto img = decode_image(tga, "a8.tga", raw());
    ASSERT_TRUE(img.ok()) << img.error().str();
    EXPECT_NEAR(img->pixels[0], 200 / 255.0, 1e-6);
    EXPECT_NEAR(img->pixels[3], 64 / 255.0, 1e-6);
}

TEST(ImageReader, HugeTgaHeaderIsRefusedBeforeAllocation) {
    auto tga = make_tga(65535, 65535, 32, 0x08, {{1, 2, 3, 4, 5, 6, 7, 8}});
    testing::internal::CaptureStderr();
    auto img = decode_image(tga, "huge.tga", {});
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    ASSERT_FALSE(img.ok());
    EXPECT_EQ(img.error().str(), "huge.tga: image 65535x65535 exceeds the 8192-pixel limit");
}

TEST(ImageReader, PixelCountLimitIsEnforced) {
    auto tga = make_tga(4000, 4000, 24, 0x00, {{1, 2, 3}});
    ImageLoadOptions o;
    o.max_pixels = 1000000;
    auto img = decode_image(tga, "big.tga", o);
    ASSERT_FALSE(img.ok());
    EXPECT_NE(img.error().str().find("4000x4000 has 16000000 pixels"), std::string::npos) << img.error().str();
}

TEST(ImageReader, TruncatedTgaIsAnError) {
    auto tga = make_tga(64, 64, 24, 0x00, {solid_row(8, 1, 2, 3, 24)});
    testing::internal::CaptureStderr();
    auto img = decode_image(tga, "short.tga", {});
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    ASSERT_FALSE(img.ok());
    EXPECT_EQ(img.error().where.file, "short.tga");
}

TEST(ImageReader, TruncatedJpegIsAnError) {
    std::vector<uint8_t> px(64 * 64 * 3);
    for (size_t i = 0; i < px.size(); ++i) px[i] = static_cast<uint8_t>((i * 37) & 255);
    auto jpg = encode("jpeg", 64, 64, 3, OIIO::TypeDesc::UINT8, px.data());
    ASSERT_GT(jpg.size(), 400u);
    auto full = decode_image(jpg, "ok.jpg", {});
    ASSERT_TRUE(full.ok()) << full.error().str();
    EXPECT_EQ(full->width, 64);
    jpg.resize(jpg.size() / 2);
    testing::internal::CaptureStderr();
    auto img = decode_image(jpg, "cut.jpg", {});
    const std::string err = testing::internal::GetCapturedStderr();
    ASSERT_FALSE(img.ok());
    EXPECT_EQ(img.error().where.file, "cut.jpg");
    EXPECT_EQ(err, "");
}

TEST(ImageReader, GarbageBytesAreAnErrorForEveryFormat) {
    Bytes junk(300);
    for (size_t i = 0; i < junk.size(); ++i) junk[i] = std::byte((i * 131 + 7) & 255);
    for (const char* name : {"x.tga", "x.jpg", "x.jpeg", "x.png", "x.hdr", "x.exr"}) {
        testing::internal::CaptureStderr();
        auto img = decode_image(junk, name, {});
        const std::string err = testing::internal::GetCapturedStderr();
        EXPECT_FALSE(img.ok()) << name;
        EXPECT_EQ(err, "") << name;
    }
}

TEST(ImageReader, EmptyInputAndUnknownExtensionAreErrors) {
    EXPECT_FALSE(decode_image({}, "e.tga", {}).ok());
    Bytes some(40, std::byte{1});
    auto r = decode_image(some, "skin.pcx", {});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("unsupported image type 'pcx'"), std::string::npos);
}

TEST(ImageReader, FloatExrIsNotSrgbDecoded) {
    const float px[4] = {0.5f, 2.0f, 0.25f, 1.0f};
    auto exr = encode("openexr", 1, 1, 4, OIIO::TypeDesc::FLOAT, px);
    auto img = decode_image(exr, "env.exr", {});  // srgb_to_linear on: must be ignored for float files
    ASSERT_TRUE(img.ok()) << img.error().str();
    EXPECT_FLOAT_EQ(img->pixels[0], 0.5f);
    EXPECT_FLOAT_EQ(img->pixels[1], 2.0f);
    EXPECT_FLOAT_EQ(img->pixels[2], 0.25f);
}

TEST(ImageReader, HdrFileOnDiskIsReadLinear) {
    const float px[6] = {0.5f, 0.5f, 0.5f, 4.0f, 4.0f, 4.0f};
    auto hdr = encode("hdr", 1, 2, 3, OIIO::TypeDesc::FLOAT, px);
    auto dir = test::scratch_dir("image_hdr");
    {
        std::ofstream f(dir / "sky.hdr", std::ios::binary);
        f.write(reinterpret_cast<const char*>(hdr.data()), static_cast<std::streamsize>(hdr.size()));
    }
    auto img = read_image_file(dir / "sky.hdr", {});
    ASSERT_TRUE(img.ok()) << img.error().str();
    EXPECT_EQ(img->height, 2);
    EXPECT_NEAR(img->at(0, 0)[0], 0.5f, 0.01f);  // RGBE quantisation
    EXPECT_NEAR(img->at(0, 1)[0], 4.0f, 0.05f);
    EXPECT_FLOAT_EQ(img->at(0, 1)[3], 1.0f);
    EXPECT_FALSE(read_image_file(dir / "missing.hdr", {}).ok());
}

TEST(ImageDefault, IsGreyWithWhiteBorder) {
    ImageRGBA d = engine_default_image();
    ASSERT_EQ(d.width, 16);
    ASSERT_EQ(d.height, 16);
    EXPECT_FLOAT_EQ(d.at(0, 7)[0], 1.0f);
    EXPECT_FLOAT_EQ(d.at(15, 15)[1], 1.0f);
    EXPECT_FLOAT_EQ(d.at(7, 0)[2], 1.0f);
    EXPECT_NEAR(d.at(1, 1)[0], ref_srgb_to_linear(32 / 255.0), 1e-6);
    EXPECT_NEAR(d.at(8, 8)[2], ref_srgb_to_linear(32 / 255.0), 1e-6);
    EXPECT_FLOAT_EQ(d.at(8, 8)[3], 1.0f);
}

// Reads one entry from a pk3 with libzip directly (the VFS is a separate module).
Bytes read_pk3_entry(const std::string& pk3, const std::string& suffix, std::string& name_out) {
    int err = 0;
    zip_t* z = zip_open(pk3.c_str(), ZIP_RDONLY, &err);
    if (!z) return {};
    Bytes out;
    const zip_int64_t n = zip_get_num_entries(z, 0);
    for (zip_int64_t i = 0; i < n; ++i) {
        const char* nm = zip_get_name(z, static_cast<zip_uint64_t>(i), 0);
        if (!nm) continue;
        std::string s(nm);
        if (s.size() < suffix.size() || s.compare(s.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
        zip_stat_t st;
        if (zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st) != 0) continue;
        zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
        if (!f) continue;
        out.resize(static_cast<size_t>(st.size));
        const zip_int64_t got = zip_fread(f, out.data(), out.size());
        zip_fclose(f);
        if (got != static_cast<zip_int64_t>(out.size())) out.clear();
        name_out = s;
        break;
    }
    zip_close(z);
    return out;
}

TEST(ImageReader, RealOpenArenaSkinTgaDecodesWithHeaderSize) {
    MD3R_REQUIRE_BASEOA();
    std::string name;
    Bytes tga = read_pk3_entry((test::baseoa_path() / "pak2-players.pk3").string(), "models/players/sarge/red.tga", name);
    if (tga.empty())
        tga = read_pk3_entry((test::baseoa_path() / "pak2-players.pk3").string(), ".tga", name);
    ASSERT_GE(tga.size(), 18u) << "no TGA found in pak2-players.pk3";
    const int w = std::to_integer<int>(tga[12]) | (std::to_integer<int>(tga[13]) << 8);
    const int h = std::to_integer<int>(tga[14]) | (std::to_integer<int>(tga[15]) << 8);
    auto img = decode_image(tga, name, {});
    ASSERT_TRUE(img.ok()) << img.error().str();
    EXPECT_EQ(img->width, w) << name;
    EXPECT_EQ(img->height, h) << name;
    EXPECT_EQ(img->pixels.size(), static_cast<size_t>(w) * h * 4);
    for (float v : img->pixels) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
}

TEST(ImageReader, RealOpenArenaSkinTruncatedIsAnError) {
    MD3R_REQUIRE_BASEOA();
    std::string name;
    Bytes tga = read_pk3_entry((test::baseoa_path() / "pak2-players.pk3").string(), ".tga", name);
    ASSERT_GE(tga.size(), 1000u);
    tga.resize(tga.size() / 3);
    auto img = decode_image(tga, name, {});
    EXPECT_FALSE(img.ok()) << name;
}

}  // namespace
}  // namespace md3r

namespace md3r {
namespace {

// Every image in the player pak decodes (all TGAs and JPEGs of the corpus) with its header size.
TEST(ImageReader, EveryPlayerPakImageDecodes) {
    MD3R_REQUIRE_BASEOA();
    int err = 0;
    zip_t* z = zip_open((test::baseoa_path() / "pak2-players.pk3").c_str(), ZIP_RDONLY, &err);
    ASSERT_NE(z, nullptr);
    int decoded = 0, tgas_with_alpha = 0;
    const zip_int64_t n = zip_get_num_entries(z, 0);
    for (zip_int64_t i = 0; i < n; ++i) {
        std::string s = zip_get_name(z, static_cast<zip_uint64_t>(i), 0);
        std::string lower = s;
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        const bool tga = lower.ends_with(".tga");
        if (!tga && !lower.ends_with(".jpg") && !lower.ends_with(".png")) continue;
        zip_stat_t st;
        ASSERT_EQ(zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st), 0);
        Bytes bytes(static_cast<size_t>(st.size));
        zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
        ASSERT_NE(f, nullptr);
        ASSERT_EQ(zip_fread(f, bytes.data(), bytes.size()), static_cast<zip_int64_t>(bytes.size()));
        zip_fclose(f);
        auto img = decode_image(bytes, s, {});
        ASSERT_TRUE(img.ok()) << img.error().str();
        if (tga) {
            EXPECT_EQ(img->width, std::to_integer<int>(bytes[12]) | (std::to_integer<int>(bytes[13]) << 8)) << s;
            EXPECT_EQ(img->height, std::to_integer<int>(bytes[14]) | (std::to_integer<int>(bytes[15]) << 8)) << s;
            bool any = false;
            for (size_t p = 3; p < img->pixels.size(); p += 4) any |= img->pixels[p] < 1.0f;
            if (std::to_integer<int>(bytes[16]) == 32 && any) ++tgas_with_alpha;
        }
        ++decoded;
    }
    zip_close(z);
    EXPECT_GT(decoded, 100);
    EXPECT_GT(tgas_with_alpha, 0);
    std::printf("decoded %d images, %d 32-bit TGAs with alpha < 1\n", decoded, tgas_with_alpha);
}

}  // namespace
// The encoded-size bounds (encoded_size.h) must never refuse a real file: flat images compress the
// most, and both stay inside the bounds.
TEST(ImageReader, FlatImagesCompressedAsFarAsTheEncodersGoStillDecode) {
    std::vector<uint8_t> flat(2048 * 2048 * 3, 77);
    auto png = encode("png", 2048, 2048, 3, OIIO::TypeDesc::UINT8, flat.data());
    auto p = decode_image(png, "flat.png", {});
    ASSERT_TRUE(p.ok()) << p.error().str();
    EXPECT_EQ(p->width, 2048);
    auto jpg = encode("jpeg", 2048, 2048, 3, OIIO::TypeDesc::UINT8, flat.data(), 50);
    auto j = decode_image(jpg, "flat.jpg", {});
    ASSERT_TRUE(j.ok()) << j.error().str();
    EXPECT_EQ(j->height, 2048);
    // Both really are highly compressed (else the test would not exercise the bounds).
    EXPECT_LT(png.size(), 2048u * 2048u * 3u / 200u);
    EXPECT_LT(jpg.size(), 2048u * 2048u / 32u);  // > 32 pixels per byte (the bound: 512)
}

}  // namespace md3r
