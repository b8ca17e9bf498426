// Tests for loaders/q3/surface_material and the VFS-backed lookups (skin files, player files):
// render classes from small in-memory shader text over a scratch folder of dummy textures.
#include <gtest/gtest.h>

#include <fstream>

#include "loaders/q3/player_files.h"
#include "loaders/q3/skin.h"
#include "loaders/q3/surface_material.h"
#include "loaders/vfs/vfs.h"
#include "tests/support/test_data.h"

using namespace md3r;
using Kind = SurfaceMaterial::Kind;

namespace {

void touch(const std::filesystem::path& root, const std::string& rel) {
    auto p = root / rel;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << "x";
}

const char* kShaders = R"(
models/p/cut { cull disable { map models/p/body.tga
  alphaFunc GE128
  rgbGen lightingDiffuse } }
models/p/glow { { map models/p/body.tga
  blendFunc add } }
models/p/alphaglow { { map models/p/body.tga
  blendFunc GL_SRC_ALPHA GL_ONE } }
models/p/trans { cull none { map models/p/body.tga
  blendFunc blend
  rgbGen lightingDiffuse } }
models/p/chrome { { map models/p/body.tga
  rgbGen lightingDiffuse }
  { map $whiteimage
  tcGen environment
  blendFunc GL_DST_COLOR GL_SRC_COLOR } }
models/p/broken { { map models/p/missing.tga
  rgbGen lightingDiffuse } }
models/p/partial { { map models/p/body.tga
  rgbGen lightingDiffuse }
  { map models/p/missing.tga
  blendFunc add }
  { map models/p/plain.tga
  blendFunc filter } }
models/p/unlit { { map models/p/body.tga } }
models/p/overlaycut { { map models/p/body.tga
  rgbGen lightingDiffuse }
  { map models/p/plain.tga
  alphaFunc GE128 } }
models/p/body { { map models/p/alt.jpg
  rgbGen lightingDiffuse } }
)";

class SurfaceMaterialTest : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = test::scratch_dir("q3_surface_material");
        touch(root_, "models/p/body.tga");
        touch(root_, "models/p/plain.tga");
        touch(root_, "models/p/alt.jpg");
        touch(root_, "models/p/TorsoBlue.tga");
        ASSERT_TRUE(vfs_.mount_dir(root_));
        lib_.add_script(kShaders, "scripts/test.shader", d_);
        ASSERT_EQ(d_.warning_count(), 0u);
    }
    SurfaceMaterial resolve(std::string_view v) { return resolve_surface_material(v, lib_, vfs_, d_); }

    std::filesystem::path root_;
    Vfs vfs_;
    ShaderLibrary lib_;
    Diagnostics d_;
};

}  // namespace

TEST_F(SurfaceMaterialTest, PlainImageIsOpaqueLitAndCulled) {
    auto m = resolve("models/p/plain.tga");
    EXPECT_EQ(m.kind, Kind::Opaque);
    EXPECT_EQ(m.image, "models/p/plain.tga");
    EXPECT_FALSE(m.two_sided);
    EXPECT_FALSE(m.unlit);
    EXPECT_EQ(m.alpha_func, ShaderStage::AlphaFunc::None);
    EXPECT_EQ(m.shader, nullptr);
}

TEST_F(SurfaceMaterialTest, ScriptOverridesSameNamedImage) {
    auto m = resolve("models/p/body.tga");  // body.tga exists, but script models/p/body wins
    ASSERT_NE(m.shader, nullptr);
    EXPECT_EQ(m.shader_name, "models/p/body");
    EXPECT_EQ(m.image, "models/p/alt.jpg");
    EXPECT_EQ(m.kind, Kind::Opaque);
}

TEST_F(SurfaceMaterialTest, AlphaTestedTwoSidedIsCutout) {
    auto m = resolve("models/p/cut.tga");
    EXPECT_EQ(m.kind, Kind::Cutout);
    EXPECT_TRUE(m.two_sided);
    EXPECT_EQ(m.alpha_func, ShaderStage::AlphaFunc::GE128);
    EXPECT_EQ(m.image, "models/p/body.tga");
    EXPECT_EQ(m.alpha_image, "models/p/body.tga");
    EXPECT_FALSE(m.unlit);
}

TEST_F(SurfaceMaterialTest, AlphaFuncIsTakenFromTheStageThatHasIt) {
    auto m = resolve("models/p/overlaycut");
    EXPECT_EQ(m.kind, Kind::Cutout);
    EXPECT_EQ(m.image, "models/p/body.tga");
    EXPECT_EQ(m.alpha_image, "models/p/plain.tga");
}

TEST_F(SurfaceMaterialTest, AdditiveAndTranslucentBases) {
    auto g = resolve("models/p/glow.tga");
    EXPECT_EQ(g.kind, Kind::Additive);
    EXPECT_TRUE(g.unlit);  // no rgbGen: identityLighting
    EXPECT_FALSE(g.additive_alpha);  // GL_ONE GL_ONE: alpha plays no part
    EXPECT_EQ(resolve("models/p/alphaglow").kind, Kind::Additive);
    EXPECT_TRUE(resolve("models/p/alphaglow").additive_alpha);  // GL_SRC_ALPHA GL_ONE
    auto t = resolve("models/p/trans");
    EXPECT_EQ(t.kind, Kind::Translucent);
    EXPECT_TRUE(t.two_sided);
    EXPECT_FALSE(t.unlit);
    auto u = resolve("models/p/unlit.tga");
    EXPECT_EQ(u.kind, Kind::Opaque);
    EXPECT_TRUE(u.unlit);
}

TEST_F(SurfaceMaterialTest, EnvironmentOverlayKeepsOpaqueBase) {
    auto m = resolve("models/p/chrome.tga");
    EXPECT_EQ(m.kind, Kind::Opaque);
    EXPECT_EQ(m.image, "models/p/body.tga");
    EXPECT_TRUE(m.environment_overlay);
    EXPECT_EQ(m.kept_stages, 2);
}

TEST_F(SurfaceMaterialTest, MissingImagesHideOrTruncate) {
    auto b = resolve("models/p/broken.tga");
    EXPECT_EQ(b.kind, Kind::Hidden);
    EXPECT_TRUE(b.image.empty());
    auto p = resolve("models/p/partial.tga");
    EXPECT_EQ(p.kind, Kind::Opaque);
    EXPECT_EQ(p.kept_stages, 1);  // stage 2's image is missing: stages 2 and 3 are dropped
    EXPECT_NE(p.note.find("stage 2 image 'models/p/missing.tga' missing"), std::string::npos) << p.note;
    auto n = resolve("null");
    EXPECT_EQ(n.kind, Kind::Hidden);
    EXPECT_TRUE(d_.contains("null hidden (shader 'null' not found)"));
}

TEST_F(SurfaceMaterialTest, EmptyValueIsDefaultGrey) {
    auto m = resolve("");
    EXPECT_EQ(m.kind, Kind::DefaultGrey);
    EXPECT_TRUE(m.image.empty());
}

TEST_F(SurfaceMaterialTest, CaseMismatchAndExtensionFallbackAreInfo) {
    auto m = resolve("models/p/torsoblue.tga");
    EXPECT_EQ(m.kind, Kind::Opaque);
    EXPECT_EQ(m.image, "models/p/TorsoBlue.tga");
    EXPECT_TRUE(d_.contains("case mismatch"));
    auto f = resolve("models/p/alt.tga");
    EXPECT_EQ(f.image, "models/p/alt.jpg");
    EXPECT_TRUE(d_.contains("'models/p/alt.tga' not present, using 'models/p/alt.jpg' instead"));
    EXPECT_EQ(d_.warning_count(), 0u);
}

TEST(PlayerLookup, SkinFileSearchFollowsEngineOrder) {
    auto root = test::scratch_dir("q3_skin_lookup");
    touch(root, "models/players/foo/lower_default.skin");
    touch(root, "models/players/characters/foo/lower_default_default.skin");
    touch(root, "models/players/foo/rai/head_default.skin");
    touch(root, "models/players/foo/head_rai.skin");
    touch(root, "models/players/foo/upper_red.skin");
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_dir(root));
    auto l = find_skin_file(vfs, "foo", "lower", "default");
    ASSERT_TRUE(l);
    EXPECT_EQ(*l, "models/players/foo/lower_default.skin");
    auto h = find_skin_file(vfs, "foo", "head", "rai");
    ASSERT_TRUE(h);
    EXPECT_EQ(*h, "models/players/foo/rai/head_default.skin");
    auto u = find_skin_file(vfs, "foo", "upper", "default", "red");
    ASSERT_TRUE(u);
    EXPECT_EQ(*u, "models/players/foo/upper_red.skin");
    auto missing = find_skin_file(vfs, "foo", "upper", "nope");
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("models/players/foo/upper_nope_default.skin"), std::string::npos);
}

TEST(PlayerLookup, PlayerFilesFallBackAndListing) {
    auto root = test::scratch_dir("q3_player_files");
    for (const char* f : {"lower.md3", "upper.md3", "animation.cfg"}) touch(root, std::string("models/players/foo/") + f);
    touch(root, "models/players/heads/foo/foo.md3");
    for (const char* f : {"lower.md3", "upper.md3", "head.md3", "animation.cfg"}) {
        touch(root, std::string("models/players/characters/bar/") + f);  // head.md3 here is not looked for
        touch(root, std::string("models/players/baz/") + f);
    }
    touch(root, "models/players/heads/bar/bar.md3");
    touch(root, "models/players/empty/lower.md3");
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_dir(root));
    auto foo = find_player_files(vfs, "foo");
    ASSERT_TRUE(foo) << foo.error().str();
    EXPECT_EQ(foo->lower, "models/players/foo/lower.md3");
    EXPECT_EQ(foo->head, "models/players/heads/foo/foo.md3");
    auto bar = find_player_files(vfs, "bar");
    ASSERT_TRUE(bar);
    EXPECT_EQ(bar->upper, "models/players/characters/bar/upper.md3");
    EXPECT_EQ(bar->animation_cfg, "models/players/characters/bar/animation.cfg");
    EXPECT_EQ(bar->head, "models/players/heads/bar/bar.md3");
    auto empty = find_player_files(vfs, "empty");
    ASSERT_FALSE(empty);
    EXPECT_NE(empty.error().message.find("upper.md3"), std::string::npos);
    EXPECT_FALSE(find_player_files(vfs, "../x"));
    EXPECT_EQ(list_players(vfs), (std::vector<std::string>{"baz"}));
}
