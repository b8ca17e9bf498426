// tests/unit/output_preview_test.cpp — PNG/JPEG previews: size, sRGB encoding, exposure, alpha, background.
#include <OpenImageIO/Imath.h>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/output/preview_writer.h"
#include "tests/support/test_data.h"

namespace md3r {
namespace {

double ref_linear_to_srgb(double v) { return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }
int ref_byte(double lin) { return static_cast<int>(std::lround(std::clamp(ref_linear_to_srgb(lin), 0.0, 1.0) * 255.0)); }

FrameImage grey_frame(int w, int h, float v, float a = 1.0f, bool with_alpha = true) {
    FrameImage fb;
    fb.width = w;
    fb.height = h;
    const size_t n = static_cast<size_t>(w) * h;
    for (const char* c : {"R", "G", "B"}) fb.channels.push_back({c, true, std::vector<float>(n, v * a)});
    if (with_alpha) fb.channels.push_back({"A", true, std::vector<float>(n, a)});
    return fb;
}

struct Read {
    int w = 0, h = 0, nch = 0;
    std::vector<uint8_t> px;
};
Read read_back(const std::filesystem::path& p) {
    Read r;
    OIIO::ImageSpec cfg;
    cfg.attribute("oiio:UnassociatedAlpha", 1);  // the raw stored (straight) bytes, not premultiplied
    auto in = OIIO::ImageInput::open(p.string(), &cfg);
    if (!in) {
        (void)OIIO::geterror();
        return r;
    }
    const auto& spec = in->spec();
    r.w = spec.width;
    r.h = spec.height;
    r.nch = spec.nchannels;
    r.px.resize(static_cast<size_t>(r.w) * r.h * r.nch);
    EXPECT_TRUE(in->read_image(0, 0, 0, r.nch, OIIO::TypeDesc::UINT8, r.px.data()));
    in->close();
    return r;
}

TEST(OutputPreview, PngHasFrameSizeAndSrgbMidGrey) {
    const auto dir = test::scratch_dir("output_preview_grey");
    ASSERT_TRUE(write_preview(grey_frame(40, 30, 0.18f), dir / "p.png").ok());
    Read r = read_back(dir / "p.png");
    ASSERT_EQ(r.w, 40);
    ASSERT_EQ(r.h, 30);
    ASSERT_EQ(r.nch, 3);
    EXPECT_EQ(ref_byte(0.18), 118);
    EXPECT_EQ(r.px[0], 118);
    EXPECT_EQ(r.px[r.px.size() - 1], 118);
    EXPECT_EQ(count_if(r.px.begin(), r.px.end(), [](uint8_t v) { return v != 118; }), 0);
    // sRGB 0.5 is linear 0.21404: encodes to 127 or 128.
    ASSERT_TRUE(write_preview(grey_frame(2, 2, 0.21404f), dir / "h.png").ok());
    Read h = read_back(dir / "h.png");
    EXPECT_NEAR(h.px[0], 127.5, 0.5);
}

TEST(OutputPreview, ExposureScalesLinearValuesAndClamps) {
    const auto dir = test::scratch_dir("output_preview_exposure");
    PreviewOptions o;
    o.exposure = 1.0f;
    ASSERT_TRUE(write_preview(grey_frame(4, 4, 0.1f), dir / "e.png", o).ok());
    EXPECT_EQ(read_back(dir / "e.png").px[5], ref_byte(0.2));
    ASSERT_TRUE(write_preview(grey_frame(4, 4, 7.0f), dir / "c.png").ok());
    EXPECT_EQ(read_back(dir / "c.png").px[0], 255);
}

TEST(OutputPreview, AlphaKeptStraightOrCompositedOverBackground) {
    const auto dir = test::scratch_dir("output_preview_alpha");
    // Straight colour 0.18 at alpha 0.5 (premultiplied 0.09 in the frame).
    PreviewOptions keep;
    keep.keep_alpha = true;
    ASSERT_TRUE(write_preview(grey_frame(3, 3, 0.18f, 0.5f), dir / "a.png", keep).ok());
    Read a = read_back(dir / "a.png");
    ASSERT_EQ(a.nch, 4);
    EXPECT_EQ(a.px[0], ref_byte(0.18));
    EXPECT_EQ(a.px[3], 128);
    PreviewOptions over;
    over.background = vec3(1.0f, 0.0f, 0.0f);
    ASSERT_TRUE(write_preview(grey_frame(3, 3, 0.18f, 0.5f), dir / "b.png", over).ok());
    Read b = read_back(dir / "b.png");
    ASSERT_EQ(b.nch, 3);
    EXPECT_EQ(b.px[0], ref_byte(0.09 + 0.5));
    EXPECT_EQ(b.px[1], ref_byte(0.09));
}

TEST(OutputPreview, JpegByExtensionAndErrors) {
    const auto dir = test::scratch_dir("output_preview_jpeg");
    PreviewOptions keep;
    keep.keep_alpha = true;  // ignored for JPEG
    ASSERT_TRUE(write_preview(grey_frame(16, 8, 0.18f, 0.5f), dir / "j.jpg", keep).ok());
    Read j = read_back(dir / "j.jpg");
    EXPECT_EQ(j.w, 16);
    EXPECT_EQ(j.nch, 3);
    EXPECT_NEAR(j.px[0], ref_byte(0.09), 2);
    EXPECT_FALSE(write_preview(grey_frame(2, 2, 0.5f), dir / "x.tiff").ok());
    FrameImage no_rgb = grey_frame(2, 2, 0.5f);
    no_rgb.channels.erase(no_rgb.channels.begin());
    EXPECT_FALSE(write_preview(no_rgb, dir / "n.png").ok());
    EXPECT_FALSE(std::filesystem::exists(dir / "n.png"));
    EXPECT_FALSE(std::filesystem::exists(dir / "x.tiff"));
}

}  // namespace
TEST(ViewTransform, StandardIsExactSrgbAndFilmicRollsOffWithoutClipping) {
    for (double v : {0.0, 0.002, 0.05, 0.18, 0.5, 1.0})
        EXPECT_NEAR(view_encode(static_cast<float>(v), ViewTransform::Standard), std::clamp(ref_linear_to_srgb(v), 0.0, 1.0), 1e-6);
    EXPECT_EQ(view_encode(4.0f, ViewTransform::Standard), 1.0f);
    // Filmic: middle grey shows at about sRGB 105, 1.0 is not white yet, 16 is nearly white.
    EXPECT_NEAR(view_encode(0.18f, ViewTransform::Filmic) * 255.0f, 105.0f, 1.5f);
    EXPECT_LT(view_encode(1.0f, ViewTransform::Filmic), 0.9f);
    EXPECT_GT(view_encode(8.0f, ViewTransform::Filmic), 0.97f);
    EXPECT_EQ(view_encode(16.0f, ViewTransform::Filmic), 1.0f);
    float prev = -1.0f;  // strictly increasing from 1e-4 up to where it reaches white (12.07)
    for (float x = 1e-4f; x < 12.0f; x *= 1.2f) {
        const float y = view_encode(x, ViewTransform::Filmic);
        EXPECT_GT(y, prev) << x;
        prev = y;
    }
    for (ViewTransform v : {ViewTransform::Standard, ViewTransform::Filmic}) {
        EXPECT_EQ(view_encode(std::nanf(""), v), 0.0f);
        EXPECT_EQ(view_encode(-1.0f, v), 0.0f);
        EXPECT_EQ(view_encode(INFINITY, v), 1.0f);
    }
    EXPECT_EQ(parse_view("filmic"), ViewTransform::Filmic);
    EXPECT_FALSE(parse_view("Filmic").has_value());
}

}  // namespace md3r
