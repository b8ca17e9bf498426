// tests/unit/cli_skin_colour_test.cpp — every skin of every installed player (all teams) renders
// with the straight colour of its texture: the material built for each textured surface returns
// the decoded texel's colour at texel centres, alpha-0 texels included, and alpha only where the
// surface's kind gives it a meaning (never for opaque or cut-out colour). Sergei's blue skin, whose
// texture is alpha 0 on most texels, rendered near-black when texels were premultiplied.
#include <gtest/gtest.h>

#include <cmath>

#include "loaders/q3/player_files.h"
#include "loaders/q3/player_model.h"
#include "renderer/shot/shot_state.h"
#include "tests/support/test_data.h"

namespace md3r {

namespace {

struct Checked {
    int surfaces = 0, texels = 0, alpha_zero_texels = 0;
};

// Compares the material's colour with the image at a 7 x 7 grid of texel centres.
void check_surface(const Material& mat, const ImageRGBA& img, const std::string& what, Checked& c) {
    ++c.surfaces;
    for (int gy = 0; gy < 7; ++gy)
        for (int gx = 0; gx < 7; ++gx) {
            const int x = (2 * gx + 1) * img.width / 14, y = (2 * gy + 1) * img.height / 14;
            const vec2 st((x + 0.5f) / img.width, (y + 0.5f) / img.height);
            const float* t = img.at(x, y);
            const vec4 got = mat.base_color(st);
            for (int k = 0; k < 3; ++k) {
                ASSERT_NEAR(got[k], t[k] * mat.base_factor[k], 1e-5f) << what << " texel " << x << "," << y;
            }
            if (mat.kind == Material::Opaque || mat.kind == Material::Cutout) {
                ASSERT_EQ(got.a, 1.0f) << what;
            }
            ++c.texels;
            c.alpha_zero_texels += t[3] == 0.0f;
        }
}

}  // namespace

TEST(SkinColour, EveryTeamSkinOfEveryPlayerKeepsItsTextureColour) {
    MD3R_REQUIRE_BASEOA();
    Vfs probe;
    ASSERT_TRUE(probe.mount_base(test::baseoa_path()).ok());
    const auto players = list_players(probe);
    ASSERT_GE(players.size(), 17u);
    Checked total;
    int sergei_blue_alpha_zero = 0;
    for (const auto& name : players)
        for (const auto& skin : list_skins(probe, name)) {
            Vfs vfs;
            ASSERT_TRUE(vfs.mount_base(test::baseoa_path()).ok());
            ShotState state(std::move(vfs));
            PlayerLoadOptions o;
            o.model = name;
            o.skin = skin;
            auto ch = state.add_character("c", o, 1);
            ASSERT_TRUE(ch.ok()) << name << "/" << skin << ": " << ch.error().str();
            for (const SurfaceBinding& b : (*ch)->meshes.surfaces) {
                const SurfaceMaterial& sm = player_part((*ch)->model, b.part)->materials[b.surface];
                if (sm.image.empty() || sm.image[0] == '$') continue;
                const ImageRGBA* img = state.image(sm.image);
                if (!img) continue;
                const Checked before = total;
                check_surface(state.scene().materials[b.mesh->material], *img, name + "/" + skin + " " + sm.image, total);
                if (name == "sergei" && skin == "blue") sergei_blue_alpha_zero += total.alpha_zero_texels - before.alpha_zero_texels;
            }
        }
    EXPECT_GT(total.surfaces, 100);
    EXPECT_GT(total.alpha_zero_texels, 0) << "no alpha-0 texel was checked";
    EXPECT_GT(sergei_blue_alpha_zero, 20) << "sergei/blue: its alpha-0 texels must be among those checked";
}

}  // namespace md3r
