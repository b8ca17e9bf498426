// tests/unit/hostile_paths_test.cpp — hostile texture names in skins and shader scripts: "..",
// absolute paths, NUL bytes and overlong names must never read outside the mounts. A name the VFS
// refuses gives the surface the engine's default grey texture and a warning naming the path; a
// leading '/' is the engine's own rule (dropped: "/etc/passwd" is the virtual "etc/passwd").
// Covers a synthetic pk3 and a mounted folder with a real file just outside it, and a whole
// synthetic player loaded through load_player.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "loaders/q3/player_model.h"
#include "loaders/q3/shader_script.h"
#include "loaders/q3/skin.h"
#include "loaders/q3/surface_material.h"
#include "loaders/vfs/vfs.h"
#include "tests/support/md3_builder.h"
#include "tests/support/test_data.h"
#include "tests/support/zip_builder.h"

namespace {

using namespace md3r;
using Kind = SurfaceMaterial::Kind;
namespace fs = std::filesystem;

const std::string kGrey = "): the surface is drawn with the default grey texture";
const std::string kLong(300, 'L');  // a 300-character texture name

// <scratch>/secret.tga exists just outside the mounted folder <scratch>/mount.
struct FolderMount {
    fs::path root;
    Vfs vfs;
    explicit FolderMount(const std::string& name) {
        root = md3r::test::scratch_dir(name);
        fs::create_directories(root / "mount" / "textures");
        std::ofstream(root / "secret.tga") << "SECRET";
        std::ofstream(root / "mount" / "textures" / "a.tga") << "tga";
        EXPECT_TRUE(vfs.mount_dir(root / "mount").ok());
    }
};

size_t warnings_containing(const Diagnostics& d, const std::string& needle) {
    size_t n = 0;
    for (const auto& it : d.items())
        if (it.severity == Severity::Warning && it.message.find(needle) != std::string::npos) ++n;
    return n;
}

TEST(HostilePaths, SkinValueWithDotDotOutOfAFolderMountGetsDefaultGreyAndAWarning) {
    FolderMount m("hostile_paths_dotdot");
    ShaderLibrary lib;
    Diagnostics d;
    const SourceLoc where = SourceLoc::at_line("models/players/x/upper_default.skin", 3);
    auto mat = resolve_surface_material("../secret.tga", lib, m.vfs, d, where);
    EXPECT_EQ(mat.kind, Kind::DefaultGrey);
    EXPECT_TRUE(mat.image.empty());
    ASSERT_EQ(d.warning_count(), 1u);
    EXPECT_EQ(d.items().back().str(), "warning: models/players/x/upper_default.skin:3: texture path refused (../secret.tga: '..' "
                                      "components are not allowed" + kGrey);
    mat = resolve_surface_material("../../../etc/passwd", lib, m.vfs, d, where);
    EXPECT_EQ(mat.kind, Kind::DefaultGrey);
    EXPECT_EQ(d.items().back().message,
              "texture path refused (../../../etc/passwd: '..' components are not allowed" + kGrey);
    EXPECT_EQ(d.warning_count(), 2u);
}

TEST(HostilePaths, AbsoluteSkinValueIsAVirtualPathInsideTheMountsNeverTheHostFile) {
    FolderMount m("hostile_paths_abs");
    ShaderLibrary lib;
    Diagnostics d;
    // Not in the mount: hidden like any missing image (engine rule), nothing read from /etc.
    auto mat = resolve_surface_material("/etc/passwd", lib, m.vfs, d);
    EXPECT_EQ(mat.kind, Kind::Hidden);
    EXPECT_TRUE(mat.image.empty());
    EXPECT_TRUE(d.contains("/etc/passwd hidden (shader '/etc/passwd' not found)"));
    // Present as a virtual file: that one is used, proving '/' means the mount root.
    fs::create_directories(m.root / "mount" / "etc");
    std::ofstream(m.root / "mount" / "etc" / "passwd") << "virtual";
    Vfs vfs2;
    ASSERT_TRUE(vfs2.mount_dir(m.root / "mount").ok());
    mat = resolve_surface_material("/etc/passwd", lib, vfs2, d);
    EXPECT_EQ(mat.kind, Kind::Opaque);
    EXPECT_EQ(mat.image, "etc/passwd");
    EXPECT_EQ(vfs2.read_text(mat.image).value(), "virtual");
    EXPECT_EQ(d.warning_count(), 0u);
}

TEST(HostilePaths, NulByteInAValueIsRefusedAndNulInSkinTextEndsTheFileLikeTheEngine) {
    FolderMount m("hostile_paths_nul");
    ShaderLibrary lib;
    Diagnostics d;
    const std::string nul_name("textures/a.tga\0.jpg", 19);
    auto mat = resolve_surface_material(nul_name, lib, m.vfs, d);
    EXPECT_EQ(mat.kind, Kind::DefaultGrey);
    EXPECT_EQ(d.items().back().message,
              "texture path refused (textures/a.tga\\x00.jpg: path contains a NUL byte" + kGrey);

    // In skin text the engine's C string ends at the NUL: the value is "textures/a.tga", the rest is gone.
    const std::string text = "u_torso," + nul_name + "\nu_arms,textures/b.tga\n";
    Diagnostics sd;
    auto skin = parse_skin(text, "upper_default.skin", sd);
    ASSERT_TRUE(skin.ok()) << skin.error().str();
    ASSERT_EQ(skin->entries.size(), 1u);
    EXPECT_EQ(skin->entries[0].shader, "textures/a.tga");
    mat = resolve_surface_material(skin->entries[0].shader, lib, m.vfs, sd);
    EXPECT_EQ(mat.kind, Kind::Opaque);
    EXPECT_EQ(mat.image, "textures/a.tga");
}

TEST(HostilePaths, OverlongSkinValueIsRefusedWithItsLength) {
    FolderMount m("hostile_paths_long");
    ShaderLibrary lib;
    Diagnostics d;
    auto mat = resolve_surface_material("textures/" + kLong + ".tga", lib, m.vfs, d);
    EXPECT_EQ(mat.kind, Kind::DefaultGrey);
    // The VFS shortens the overlong name in its message; the length is exact.
    const std::string& msg = d.items().back().message;
    EXPECT_EQ(msg.rfind("texture path refused (textures/LLLL", 0), 0u) << msg;
    EXPECT_NE(msg.find(": path is 313 characters long, more than the 255-character limit" + kGrey), std::string::npos)
        << msg;
    EXPECT_EQ(d.warning_count(), 1u);
    // 255 characters is still a lookup (missing here, so hidden, no warning).
    Diagnostics d2;
    mat = resolve_surface_material("textures/" + std::string(242, 'k') + ".tga", lib, m.vfs, d2);
    EXPECT_EQ(mat.kind, Kind::Hidden);
    EXPECT_EQ(d2.warning_count(), 0u);
}

TEST(HostilePaths, ShaderStageMapWithHostileNamesMakesTheSurfaceDefaultGrey) {
    FolderMount m("hostile_paths_shader");
    const std::string script = "models/p/dotdot { { map ../secret.tga } }\n"
                               "models/p/etc { { map ../../../etc/passwd } }\n"
                               "models/p/long { { map textures/" + kLong + ".tga } }\n"
                               "models/p/abs { { map /etc/passwd } }\n"
                               "models/p/late { { map textures/a.tga } { map ../secret.tga\n blendFunc add } }\n";
    ShaderLibrary lib;
    Diagnostics load;
    lib.add_script(script, "scripts/evil.shader", load);
    ASSERT_EQ(load.warning_count(), 0u);
    ASSERT_NE(lib.find("models/p/dotdot"), nullptr);

    Diagnostics d;
    auto mat = resolve_surface_material("models/p/dotdot.tga", lib, m.vfs, d);
    EXPECT_EQ(mat.kind, Kind::DefaultGrey);
    EXPECT_TRUE(mat.image.empty());
    EXPECT_EQ(d.items().back().message, "shader 'models/p/dotdot' stage 1: texture path refused (../secret.tga: '..' "
                                        "components are not allowed" + kGrey);
    mat = resolve_surface_material("models/p/etc", lib, m.vfs, d);
    EXPECT_EQ(mat.kind, Kind::DefaultGrey);
    EXPECT_EQ(warnings_containing(d, "(../../../etc/passwd: '..' components are not allowed"), 1u);
    mat = resolve_surface_material("models/p/long", lib, m.vfs, d);
    EXPECT_EQ(mat.kind, Kind::DefaultGrey);
    EXPECT_EQ(warnings_containing(d, "path is 313 characters long, more than the 255-character limit"), 1u);
    // A refused name in a later stage also wins over the usable first stage: the script is hostile.
    mat = resolve_surface_material("models/p/late", lib, m.vfs, d);
    EXPECT_EQ(mat.kind, Kind::DefaultGrey);
    EXPECT_EQ(d.items().back().message, "shader 'models/p/late' stage 2: texture path refused (../secret.tga: '..' "
                                        "components are not allowed" + kGrey);
    EXPECT_EQ(d.warning_count(), 4u);
    // A leading '/' is the engine's rule (merman's shaders use it): the virtual etc/passwd, missing here.
    mat = resolve_surface_material("models/p/abs", lib, m.vfs, d);
    EXPECT_EQ(mat.kind, Kind::Hidden);
    EXPECT_EQ(d.warning_count(), 4u);
}

TEST(HostilePaths, NulByteInAShaderScriptEndsTheScriptLikeTheEngine) {
    FolderMount m("hostile_paths_shader_nul");
    const std::string script("models/p/a { { map textures/a.tga\0../secret.tga } }\nmodels/p/b { { map x.tga } }\n", 74);
    ShaderLibrary lib;
    Diagnostics load;
    lib.add_script(script, "scripts/nul.shader", load);
    EXPECT_EQ(lib.find("models/p/b"), nullptr);  // after the NUL: never parsed
    if (const ShaderDef* a = lib.find("models/p/a")) {
        ASSERT_FALSE(a->stages.empty());
        EXPECT_EQ(a->stages[0].map, "textures/a.tga");
    }
}

// --- A whole player from a synthetic pk3 whose skins name hostile textures. ---

std::string md3_of(const std::string& surface, std::initializer_list<const char*> tags) {
    test::Md3Builder b;
    b.add_frame();
    for (const char* t : tags) b.add_tag(0, t, {0, 0, 0});
    auto& s = b.add_surface(surface, 3);
    s.triangles = {{0, 1, 2}};
    s.st = {{0, 0}, {1, 0}, {0, 1}};
    s.set_vertex(0, 0, {0, 0, 0}, test::encode_normal({0, 0, 1}));
    s.set_vertex(0, 1, {64, 0, 0}, test::encode_normal({0, 0, 1}));
    s.set_vertex(0, 2, {0, 64, 0}, test::encode_normal({0, 0, 1}));
    auto bytes = b.build();
    return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

TEST(HostilePaths, PlayerWithHostileSkinValuesLoadsWithDefaultGreySurfacesAndWarnings) {
    std::string cfg;
    for (int i = 0; i < 25; ++i) cfg += "0 1 0 20\n";
    const std::string p = "models/players/evil/";
    auto zip = test::make_zip({
        {p + "lower.md3", md3_of("l_legs", {"tag_torso"})},
        {p + "upper.md3", md3_of("u_torso", {"tag_head", "tag_weapon"})},
        {p + "head.md3", md3_of("h_head", {})},
        {p + "animation.cfg", cfg},
        {p + "lower_default.skin", "l_legs,../../../etc/passwd\n"},
        {p + "upper_default.skin", "u_torso,models/players/evil/" + kLong + ".tga\n"},
        {p + "head_default.skin", "tag_head,\nh_head,/etc/passwd\n"},
        {"../escape.tga", "zip-slip"},
    });
    Vfs vfs;
    ASSERT_TRUE(vfs.mount_pk3_memory(zip, "evil.pk3").ok());
    ShaderLibrary lib;
    Diagnostics d;
    PlayerLoadOptions o;
    o.model = "evil";
    auto pm = load_player(vfs, lib, o, d);
    ASSERT_TRUE(pm.ok()) << pm.error().str();
    ASSERT_EQ(pm->lower.materials.size(), 1u);
    EXPECT_EQ(pm->lower.materials[0].kind, Kind::DefaultGrey);
    EXPECT_EQ(pm->upper.materials[0].kind, Kind::DefaultGrey);
    EXPECT_EQ(pm->head.materials[0].kind, Kind::Hidden);  // "/etc/passwd": virtual, missing
    // Exactly two refusals (the synthetic MD3s add unrelated geometry warnings), located at the skin lines.
    EXPECT_EQ(warnings_containing(d, "texture path refused ("), 2u);
    bool lower_seen = false, upper_seen = false;
    for (const auto& it : d.items()) {
        if (it.severity != Severity::Warning) continue;
        const std::string s = it.where.str() + ": " + it.message;
        lower_seen = lower_seen || s == p + "lower_default.skin:1: texture path refused (../../../etc/passwd: '..' "
                                           "components are not allowed" + kGrey;
        upper_seen = upper_seen ||
                     (s.rfind(p + "upper_default.skin:1: texture path refused (models/players/evil/LLLL", 0) == 0 &&
                      s.find(": path is 324 characters long, more than the 255-character limit" + kGrey) != std::string::npos);
    }
    EXPECT_TRUE(lower_seen);
    EXPECT_TRUE(upper_seen);
}

}  // namespace
