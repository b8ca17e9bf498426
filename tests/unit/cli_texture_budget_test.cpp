// tests/unit/cli_texture_budget_test.cpp — the shot's texture pixel budget (kMaxShotTexturePixels):
// images past it are not kept, the surface gets the engine's default texture, and a warning names
// the image and the numbers.
#include <gtest/gtest.h>

#include <string>

#include "loaders/vfs/vfs.h"
#include "renderer/shot/shot_state.h"
#include "tests/support/zip_builder.h"

namespace {

using namespace md3r;

// An uncompressed 32-bit TGA of w x h opaque mid-grey pixels.
std::string tga(int w, int h) {
    std::string t(18, '\0');
    t[2] = 2;
    t[12] = static_cast<char>(w);
    t[14] = static_cast<char>(h);
    t[16] = 32;
    t[17] = 8;
    for (int i = 0; i < w * h; ++i) t += std::string("\x80\x80\x80\xff", 4);
    return t;
}

TEST(CliTextureBudget, ImagesPastTheShotBudgetGetTheDefaultTextureWithAWarning) {
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(test::make_zip({{"textures/a.tga", tga(8, 8)}, {"textures/b.tga", tga(8, 8)},
                                                     {"textures/c.tga", tga(4, 4)}}),
                                     "budget.pk3")
                    .ok());
    ShotState state(std::move(vfs));
    state.set_texture_pixel_budget(100);
    ASSERT_NE(state.image("textures/a.tga"), nullptr);  // 64 of 100
    EXPECT_EQ(state.texture_pixels(), 64u);
    EXPECT_EQ(state.image("textures/b.tga"), nullptr);  // 64 + 64 = 128 > 100: refused
    EXPECT_EQ(state.texture_pixels(), 64u);
    ASSERT_EQ(state.diagnostics().warning_count(), 1u);
    EXPECT_EQ(state.diagnostics().items().back().str(),
              "warning: textures/b.tga: 8x8 would take the shot's textures to 128 pixels, more than the budget of 100 "
              "(using the engine's default texture)");
    // The refused image is the default texture, and is not decoded (or warned about) again.
    EXPECT_EQ(state.texture("textures/b.tga"), state.texture("textures/missing.tga"));
    EXPECT_NE(state.texture("textures/a.tga"), state.texture("textures/missing.tga"));
    EXPECT_EQ(state.diagnostics().warning_count(), 2u);  // + the missing file
    ASSERT_NE(state.image("textures/c.tga"), nullptr);  // 64 + 16 = 80 still fits
    EXPECT_EQ(state.texture_pixels(), 80u);
}

}  // namespace
