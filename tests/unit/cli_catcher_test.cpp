// tests/unit/cli_catcher_test.cpp — the shadow catcher through `md3render render` (the demo
// turntable): the EXR is a premultiplied layer (background RGB 0 and A 0 although the scene has a
// visible sky, the shadow in A), the PNG preview is that layer composited over the neutral backdrop
// (docs/material.md), and the stats sidecar reports the rejected-sample count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "loaders/image/image_reader.h"
#include "renderer/output/exr_writer.h"
#include "renderer/output/preview_writer.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {
int srgb8(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    const float e = v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    return static_cast<int>(std::lround(e * 255.0f));
}
}  // namespace

TEST(CliShadowCatcher, ExrIsAPremultipliedLayerAndThePngShowsItOverTheBackdrop) {
    MD3R_REQUIRE_BASEOA();
    const auto dir = test::scratch_dir("cli_catcher");
    const auto r = test::run_command(std::string(MD3R_EXE) + " render " + MD3R_SOURCE_DIR +
                                     "/scenes/turntable.toml --frames 1 --res 64x48 --spp 4 --set render.max_depth=2 "
                                     "--set output.view=standard --set render.exposure=0 --out " +
                                     (dir / "c.####.exr").string());
    ASSERT_EQ(r.status, 0) << r.err << r.out;
    auto exr = read_exr(dir / "c.0001.exr");
    ASSERT_TRUE(exr.ok()) << exr.error().str();
    ImageLoadOptions raw;
    auto png = read_image_file(dir / "c.0001.png", raw);
    ASSERT_TRUE(png.ok()) << png.error().str();
    ASSERT_EQ(png->width, 64);
    const auto& R = exr->find("R")->data;
    const auto& G = exr->find("G")->data;
    const auto& B = exr->find("B")->data;
    const auto& A = exr->find("A")->data;
    const auto& id = exr->find("id.object")->data;
    int background = 0, shadowed = 0, character = 0;
    for (size_t i = 0; i < A.size(); ++i) {
        if (id[i] == 0.0f && A[i] == 0.0f) {  // no surface and no light (the demo's rim light is seen)
            ++background;
            EXPECT_EQ(R[i] + G[i] + B[i], 0.0f) << "background pixel " << i << " keeps the sky";
        }
        shadowed += id[i] != 1.0f && A[i] > 0.2f;  // ground (not the character) with a shadow
        character += id[i] == 1.0f;
        const float rgb[3] = {R[i], G[i], B[i]};
        const float* p = png->pixels.data() + 4 * i;
        for (int c = 0; c < 3; ++c) {
            const int expect = srgb8(rgb[c] + (1.0f - std::clamp(A[i], 0.0f, 1.0f)) * kPreviewBackdrop);
            EXPECT_NEAR(srgb8(p[c]), expect, 1) << "pixel " << i << " channel " << c;
        }
        EXPECT_EQ(p[3], 1.0f) << "the preview is opaque";
    }
    EXPECT_GT(background, 0);
    EXPECT_GT(shadowed, 0);
    EXPECT_GT(character, 0);
    const std::string sidecar = test::read_text(dir / "c.0001.exr.json");
    EXPECT_NE(sidecar.find("\"rejected_samples\": 0"), std::string::npos) << sidecar;
}
