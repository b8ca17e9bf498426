// tests/unit/output_contact_test.cpp — contact sheet layout, thumbnails, labels and missing frames.
#include <OpenImageIO/Imath.h>

#include <sys/resource.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "renderer/output/contact_sheet.h"
#include "renderer/output/exr_writer.h"
#include "renderer/output/preview_writer.h"
#include "tests/support/test_data.h"

namespace md3r {
namespace {

FrameImage solid(int w, int h, vec3 c) {
    FrameImage fb;
    fb.width = w;
    fb.height = h;
    const size_t n = static_cast<size_t>(w) * h;
    fb.channels.push_back({"R", true, std::vector<float>(n, c.r)});
    fb.channels.push_back({"G", true, std::vector<float>(n, c.g)});
    fb.channels.push_back({"B", true, std::vector<float>(n, c.b)});
    return fb;
}

// A written sheet read back as 8-bit RGB.
struct Sheet {
    int W = 0, H = 0;
    std::vector<uint8_t> px;
    std::array<int, 3> at(int x, int y) const {
        const uint8_t* p = px.data() + 3 * (static_cast<size_t>(y) * W + x);
        return {p[0], p[1], p[2]};
    }
};

Sheet read_sheet(const std::filesystem::path& path) {
    Sheet s;
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        ADD_FAILURE() << "cannot open " << path;
        return s;
    }
    s.W = in->spec().width;
    s.H = in->spec().height;
    s.px.resize(static_cast<size_t>(s.W) * s.H * 3);
    EXPECT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, s.px.data()));
    in->close();
    return s;
}

TEST(OutputContactSheet, GridOfThumbnailsWithLabelsAndMissingTiles) {
    const auto dir = test::scratch_dir("output_contact");
    ASSERT_TRUE(write_preview(solid(40, 20, vec3(1, 0, 0)), dir / "f7.png").ok());
    ASSERT_TRUE(write_preview(solid(40, 20, vec3(0, 1, 0)), dir / "f8.png").ok());
    ASSERT_TRUE(write_exr(solid(40, 20, vec3(0, 0, 1)), dir / "f9.exr").ok());
    std::vector<std::pair<int, std::filesystem::path>> frames = {
        {7, dir / "f7.png"}, {8, dir / "f8.png"}, {9, dir / "f9.exr"}, {10, dir / "missing.png"}};
    auto r = write_contact_sheet(frames, dir / "sheet.png", {20, 2});
    ASSERT_TRUE(r.ok()) << r.error().str();

    const Sheet sheet = read_sheet(dir / "sheet.png");
    EXPECT_EQ(sheet.W, 2 * (20 + 4) + 4);
    EXPECT_EQ(sheet.H, 2 * (10 + 4) + 4);  // thumbnails keep the 2:1 aspect
    ASSERT_FALSE(sheet.px.empty());
    auto at = [&](int x, int y) { return sheet.at(x, y); };
    EXPECT_EQ(at(23, 4), (std::array<int, 3>{255, 0, 0}));   // tile 0 top-right: red
    EXPECT_EQ(at(47, 4), (std::array<int, 3>{0, 255, 0}));   // tile 1: green
    EXPECT_EQ(at(23, 18), (std::array<int, 3>{0, 0, 255}));  // tile 2 (from EXR): blue
    EXPECT_EQ(at(47, 18), (std::array<int, 3>{96, 0, 0}));   // tile 3: missing frame
    EXPECT_EQ(at(0, 0), (std::array<int, 3>{24, 24, 24}));   // padding
    // Label of frame 7 at the bottom-left of tile 0 (box from y = 4 + 10 - 7): black box, white '7'.
    EXPECT_EQ(at(4, 7), (std::array<int, 3>{0, 0, 0}));
    EXPECT_EQ(at(5, 8), (std::array<int, 3>{255, 255, 255}));  // glyph 7, top row
    EXPECT_EQ(at(7, 9), (std::array<int, 3>{255, 255, 255}));  // glyph 7, right column
    EXPECT_EQ(at(5, 9), (std::array<int, 3>{0, 0, 0}));        // glyph 7, empty left column
    // Label "10" of the missing tile: '1' then '0' (its left column is set in every row).
    EXPECT_EQ(at(28 + 5, 18 + 4), (std::array<int, 3>{255, 255, 255}));
}

TEST(OutputContactSheet, FailsWhenNothingIsReadable) {
    const auto dir = test::scratch_dir("output_contact_none");
    EXPECT_FALSE(write_contact_sheet({{1, dir / "a.png"}}, dir / "s.png", {32, 4}).ok());
    EXPECT_FALSE(write_contact_sheet({}, dir / "s.png", {32, 4}).ok());
    EXPECT_FALSE(std::filesystem::exists(dir / "s.png"));
}

TEST(OutputContactSheet, FramesOverTheReadLimitsAreMissingTilesNotAllocations) {
    const auto dir = test::scratch_dir("output_contact_limits");
    ASSERT_TRUE(write_preview(solid(40, 20, vec3(1, 0, 0)), dir / "ok.png").ok());
    ASSERT_TRUE(write_preview(solid(16385, 1, vec3(1, 1, 1)), dir / "wide.png").ok());  // > 16384 a side
    ASSERT_TRUE(write_exr(solid(65537, 1, vec3(1, 1, 1)), dir / "wide.exr").ok());      // > 65536 a side
    auto wide = read_exr(dir / "wide.exr");
    ASSERT_FALSE(wide.ok());
    EXPECT_NE(wide.error().str().find("EXR data window 65537x1 not supported"), std::string::npos)
        << wide.error().str();
    // A header-only EXR whose data window holds 2^30 + 65536 samples (the file is a few KB): refused
    // from the header, before the 4 GiB of channel buffers would be allocated.
    {
        Imf::Header h(65536, 16385);
        h.channels().insert("Y", Imf::Channel(Imf::HALF));
        Imf::OutputFile out((dir / "huge.exr").c_str(), h);  // no pixels written: an incomplete file
    }
    EXPECT_LT(std::filesystem::file_size(dir / "huge.exr"), 1u << 20);
    auto huge = read_exr(dir / "huge.exr");
    ASSERT_FALSE(huge.ok());
    EXPECT_NE(huge.error().str().find("EXR too large to read"), std::string::npos) << huge.error().str();

    auto r = write_contact_sheet({{1, dir / "ok.png"}, {2, dir / "wide.png"}, {3, dir / "wide.exr"}},
                                 dir / "sheet.png", {20, 3});
    ASSERT_TRUE(r.ok()) << r.error().str();
    const Sheet sheet = read_sheet(dir / "sheet.png");
    ASSERT_EQ(sheet.W, 3 * (20 + 4) + 4);
    auto at = [&](int x, int y) { return sheet.at(x, y); };
    EXPECT_EQ(at(23, 4), (std::array<int, 3>{255, 0, 0}));  // tile 0: the readable frame
    EXPECT_EQ(at(47, 4), (std::array<int, 3>{96, 0, 0}));   // tile 1: PNG over 16384 a side, missing
    EXPECT_EQ(at(71, 4), (std::array<int, 3>{96, 0, 0}));   // tile 2: EXR over 65536 a side, missing
}

// Peak resident memory of this test process (each ctest test is its own process), in MB.
double peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// PNG's CRC-32 (bitwise; a few bytes only).
uint32_t crc32(const std::string& bytes) {
    uint32_t c = 0xffffffffu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

// A PNG signature and a valid IHDR chunk for w x h 8-bit RGB, then `rest` (no image data).
std::string png_header(uint32_t w, uint32_t h, const std::string& rest) {
    auto be32 = [](uint32_t v) {
        return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    };
    const std::string ihdr = "IHDR" + be32(w) + be32(h) + std::string("\x08\x02\x00\x00\x00", 5);
    return "\x89PNG\r\n\x1a\n" + be32(13) + ihdr + be32(crc32(ihdr)) + rest;
}

TEST(OutputContactSheet, HostileHeadersAreRefusedBeforeTheirPixelsAreAllocated) {
    // Each file is a few bytes: a PNG header declaring 16000x16000 (768 MB of 8-bit RGB, which the
    // sheet once allocated and zeroed from the header alone) and a PNG declaring a 1.9 GB tEXt chunk
    // (libpng allocates ancillary chunks by their declared length). Both must be missing tiles, read
    // without the process growing by more than a few MB.
    const auto dir = test::scratch_dir("output_contact_hostile");
    ASSERT_TRUE(write_preview(solid(40, 20, vec3(0, 1, 0)), dir / "ok.png").ok());
    std::ofstream(dir / "huge.png", std::ios::binary) << png_header(16000, 16000, "");
    std::ofstream(dir / "text.png", std::ios::binary)
        << png_header(1, 1, std::string("\x70\x69\x63\x2a", 4) + "tEXtCreation Time");
    const double before = peak_rss_mb();
    auto r = write_contact_sheet({{1, dir / "huge.png"}, {2, dir / "ok.png"}, {3, dir / "text.png"}}, dir / "sheet.png", {20, 3});
    ASSERT_TRUE(r.ok()) << r.error().str();
    EXPECT_LT(peak_rss_mb() - before, 64.0) << "reading the hostile headers allocated their declared sizes";
    const Sheet sheet = read_sheet(dir / "sheet.png");
    EXPECT_EQ(sheet.at(23, 4), (std::array<int, 3>{96, 0, 0}));  // tile 0: 16000x16000 header, missing
    EXPECT_EQ(sheet.at(47, 4), (std::array<int, 3>{0, 255, 0}));  // tile 1: the readable frame
    EXPECT_EQ(sheet.at(71, 4), (std::array<int, 3>{96, 0, 0}));  // tile 2: 1.9 GB tEXt chunk, missing
}

}  // namespace
TEST(OutputContactSheet, TransparentFramesShowOverTheChosenBackdrop) {
    // A shadow catcher's empty floor: black, alpha 0. Over the default grey it must not be black.
    const auto dir = test::scratch_dir("output_contact_backdrop");
    FrameImage clear = solid(64, 32, vec3(0.0f));
    clear.channels.push_back({"A", true, std::vector<float>(64 * 32, 0.0f)});
    ASSERT_TRUE(write_exr(clear, dir / "c.exr").ok());
    auto sheet_of = [&](const ContactSheetOptions& o) {
        EXPECT_TRUE(write_contact_sheet({{1, dir / "c.exr"}}, dir / "s.png", o).ok());
        return read_sheet(dir / "s.png");
    };
    const int grey = 118;  // sRGB encoding of 0.18
    EXPECT_EQ(sheet_of({32, 1}).at(30, 6), (std::array<int, 3>{grey, grey, grey}));
    ContactSheetOptions black{32, 1};
    black.backdrop = vec3(0.0f);
    EXPECT_EQ(sheet_of(black).at(30, 6), (std::array<int, 3>{0, 0, 0}));
    ContactSheetOptions checker{32, 1};
    checker.checker = true;
    const Sheet c = sheet_of(checker);
    // Squares of 8 thumbnail pixels: the tile's first square is dark (0.10 → 89), the next light (0.30 → 149).
    EXPECT_EQ(c.at(4 + 3, 4 + 1), (std::array<int, 3>{89, 89, 89}));
    EXPECT_EQ(c.at(4 + 11, 4 + 1), (std::array<int, 3>{149, 149, 149}));
    EXPECT_EQ(c.at(4 + 11, 4 + 9), (std::array<int, 3>{89, 89, 89}));
}

}  // namespace md3r
