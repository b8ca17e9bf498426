// Tests against the installed OpenArena data (baseoa): player discovery, shader script listing,
// case-insensitive texture resolution and the priority of pak6-patch088 over earlier paks.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "loaders/vfs/vfs.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {
const Vfs& baseoa() {
    static Vfs vfs = [] {
        Vfs v;
        auto r = v.mount_base(md3r::test::baseoa_path());
        EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().str());
        return v;
    }();
    return vfs;
}
bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }
}  // namespace

TEST(VfsBaseoa, FindsSergeiLowerInAnyCase) {
    MD3R_REQUIRE_BASEOA();
    const Vfs& vfs = baseoa();
    EXPECT_GE(vfs.mount_count(), 5u);  // 4+ paks plus the loose folder
    for (const char* p : {"models/players/sergei/lower.md3", "MODELS/Players/Sergei/LOWER.MD3",
                          "\\models\\players\\sergei\\lower.md3"}) {
        auto r = vfs.read(p);
        ASSERT_TRUE(r.ok()) << r.error().str();
        ASSERT_GE(r->size(), 4u);
        EXPECT_EQ(std::string(reinterpret_cast<const char*>(r->data()), 4), "IDP3") << p;
    }
    EXPECT_EQ(vfs.describe("models/players/sergei/lower.md3"), "pak2-players.pk3:models/players/sergei/lower.md3");
}

TEST(VfsBaseoa, ResolvesTexturesWithCaseAndExtensionFallback) {
    MD3R_REQUIRE_BASEOA();
    const Vfs& vfs = baseoa();
    // Skins name torsoblue.tga; the archive stores TorsoBlue.tga (docs/md3-format.md §quirk.texture-case).
    auto t = vfs.resolve_image("models/players/arachna/torsoblue.tga");
    ASSERT_TRUE(t.has_value());
    EXPECT_EQ(*t, "models/players/arachna/TorsoBlue.tga");
    // A .jpg name whose file is a .tga falls back to the .tga.
    auto j = vfs.resolve_image("models/players/arachna/TorsoBlue.jpg");
    ASSERT_TRUE(j.has_value());
    EXPECT_EQ(*j, "models/players/arachna/TorsoBlue.tga");
    EXPECT_FALSE(vfs.resolve_image("models/players/hnt/blade.tga").has_value());  // known missing texture
}

TEST(VfsBaseoa, ListsShaderScriptsAndPlayerFolders) {
    MD3R_REQUIRE_BASEOA();
    const Vfs& vfs = baseoa();
    auto shaders = vfs.list("scripts", ".shader");
    EXPECT_GE(shaders.size(), 17u);
    EXPECT_TRUE(contains(shaders, "scripts/player_sergei.shader"));
    EXPECT_TRUE(contains(shaders, "scripts/player_neko.shader"));  // only in pak6-patch088
    for (const auto& s : shaders) EXPECT_TRUE(vfs.exists(s)) << s;
    // De-duplicated: player_angelyss.shader is in several paks but listed once.
    EXPECT_EQ(std::count(shaders.begin(), shaders.end(), "scripts/player_angelyss.shader"), 1);
    auto players = vfs.list_dirs("models/players");
    EXPECT_TRUE(contains(players, "models/players/sergei"));
    EXPECT_TRUE(contains(players, "models/players/neko"));
    // 18 folders hold files under models/players in the four Debian paks (counted with Python's
    // zipfile), including hnt, which has textures but no MD3.
    EXPECT_GE(players.size(), 18u);
    EXPECT_TRUE(contains(players, "models/players/hnt"));
}

TEST(VfsBaseoa, Patch088OverridesEarlierPaks) {
    MD3R_REQUIRE_BASEOA();
    const Vfs& vfs = baseoa();
    // gargoyle is in pak2-players.pk3 and again in pak6-patch088.pk3 (docs/md3-format.md §quirk.patch-override);
    // angelyss' shader script is in pak2-players, pak6-patch085 and pak6-patch088.
    EXPECT_EQ(vfs.describe("models/players/gargoyle/head.md3"), "pak6-patch088.pk3:models/players/gargoyle/head.md3");
    EXPECT_EQ(vfs.describe("scripts/player_angelyss.shader"), "pak6-patch088.pk3:scripts/player_angelyss.shader");
    // The override really serves different bytes than the base pak.
    Vfs only_pak2;
    ASSERT_TRUE(only_pak2.mount_pk3(md3r::test::baseoa_path() / "pak2-players.pk3").ok());
    EXPECT_EQ(only_pak2.describe("models/players/gargoyle/head.md3"), "pak2-players.pk3:models/players/gargoyle/head.md3");
    auto old_bytes = only_pak2.read("models/players/gargoyle/head.md3");
    auto new_bytes = vfs.read("models/players/gargoyle/head.md3");
    ASSERT_TRUE(old_bytes.ok()) << old_bytes.error().str();
    ASSERT_TRUE(new_bytes.ok()) << new_bytes.error().str();
    EXPECT_NE(*old_bytes, *new_bytes);
}
