// Real-data tests for loaders/q3 over the installed OpenArena paks: every animation.cfg, every
// .skin and every shader script parses, with the corpus facts of docs/md3-format.md §quirks.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "loaders/md3/md3_reader.h"
#include "loaders/q3/animation_cfg.h"
#include "loaders/q3/player_files.h"
#include "loaders/q3/shader_script.h"
#include "loaders/q3/skin.h"
#include "loaders/q3/surface_material.h"
#include "loaders/vfs/vfs.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {

const Vfs& base_vfs() {
    static Vfs vfs = [] {
        Vfs v;
        auto r = v.mount_base(test::baseoa_path());
        EXPECT_TRUE(r) << (r ? "" : r.error().str());
        return v;
    }();
    return vfs;
}

std::string leaf(const std::string& p) {
    std::string s = p;
    while (!s.empty() && s.back() == '/') s.pop_back();
    size_t k = s.rfind('/');
    return k == std::string::npos ? s : s.substr(k + 1);
}

// Every .skin under models/players/<m>/ and one level of sub-folders.
std::vector<std::string> all_skins(const Vfs& vfs) {
    std::vector<std::string> out;
    auto add = [&](const std::string& dir) {
        for (auto& f : vfs.list(dir, ".skin")) out.push_back(f.find('/') == std::string::npos ? dir + "/" + f : f);
    };
    for (auto& d : vfs.list_dirs("models/players")) {
        std::string dir = "models/players/" + leaf(d);
        add(dir);
        for (auto& sub : vfs.list_dirs(dir)) add(dir + "/" + leaf(sub));
    }
    return out;
}

int md3_frames(const Vfs& vfs, const std::string& path) {
    auto bytes = vfs.read(path);
    if (!bytes) return -1;
    Diagnostics d;
    auto m = read_md3(*bytes, path, Md3Options{}, d);
    return m ? m->num_frames : -1;
}

}  // namespace

TEST(Q3RealData, EveryPlayerAnimationCfgParsesWith25RecordsAndKnownSkips) {
    MD3R_REQUIRE_BASEOA();
    const Vfs& vfs = base_vfs();
    auto players = list_players(vfs);
    EXPECT_GE(players.size(), 16u);
    std::map<std::string, int> skips;
    for (const auto& p : players) {
        auto files = find_player_files(vfs, p);
        ASSERT_TRUE(files) << files.error().str();
        auto text = vfs.read_text(files->animation_cfg);
        ASSERT_TRUE(text);
        Diagnostics d;
        auto set = parse_animation_cfg(*text, files->animation_cfg, d);
        ASSERT_TRUE(set) << set.error().str();
        EXPECT_EQ(set->records_read, 25) << p;
        if (p == "merman") {
            // merman's LEGS_TURN record is "192 0 0 0": 0 frames and fps 0, both reported.
            EXPECT_EQ(d.warning_count(), 2u);
            EXPECT_TRUE(d.contains("LEGS_TURN has 0 frames (shows frame 191"));
            EXPECT_TRUE(d.contains("LEGS_TURN: fps 0"));
        } else {
            EXPECT_EQ(d.warning_count(), 0u) << p;
        }
        skips[p] = set->legs_skip;
        // With the skip applied every range fits in its MD3 (docs/md3-format.md §animcfg.skip).
        int lower = md3_frames(vfs, files->lower), upper = md3_frames(vfs, files->upper);
        ASSERT_GT(lower, 0) << files->lower;
        ASSERT_GT(upper, 0) << files->upper;
        auto fit = check_frame_ranges(*set, lower, upper, files->animation_cfg);
        EXPECT_TRUE(fit) << (fit ? "" : fit.error().str());
    }
    EXPECT_EQ(skips["sergei"], 0);
    EXPECT_EQ(skips["major"], 60);
    EXPECT_EQ(skips["penguin"], 63);
    EXPECT_EQ(skips["kyonshi"], 60);
    EXPECT_EQ(skips["ayumi"], 1);
    EXPECT_EQ(skips["beret"], 0);
}

TEST(Q3RealData, EverySkinParsesAndBeretEmptyValueIsReported) {
    MD3R_REQUIRE_BASEOA();
    const Vfs& vfs = base_vfs();
    auto skins = all_skins(vfs);
    EXPECT_GE(skins.size(), 233u);
    int parsed = 0;
    bool beret_warned = false;
    for (const auto& s : skins) {
        auto text = vfs.read_text(s);
        ASSERT_TRUE(text) << s;
        Diagnostics d;
        auto skin = parse_skin(*text, s, d);
        EXPECT_TRUE(skin) << (skin ? "" : skin.error().str());
        if (skin) ++parsed;
        if (s == "models/players/beret/upper_cooldude.skin") {
            beret_warned = d.contains("empty value swallows next token 'tag_head'");
            ASSERT_TRUE(skin);
            const SkinEntry* vest = skin->find("u_vest");
            ASSERT_NE(vest, nullptr);
            EXPECT_EQ(vest->shader, "tag_head");
        }
    }
    EXPECT_EQ(parsed, static_cast<int>(skins.size()));
    EXPECT_TRUE(beret_warned);
}

TEST(Q3RealData, ShaderLibraryFindsAllPlayerShadersDespiteBanners) {
    MD3R_REQUIRE_BASEOA();
    const Vfs& vfs = base_vfs();
    Diagnostics d;
    ShaderLibrary lib = load_shader_library(vfs, d);
    EXPECT_GE(lib.size(), 177u);
    EXPECT_FALSE(d.contains("ignoring shader file"));  // no script is lost to the brace check
    // The only warnings in the player scripts: ayumi's "cull front", which the engine also rejects.
    for (const auto& item : d.items())
        if (item.severity == Severity::Warning && item.where.file.find("player_") != std::string::npos) {
            EXPECT_NE(item.message.find("invalid cull parm 'front'"), std::string::npos) << item.str();
        }
    // Independently: each player_*.shader parsed on its own; all of its names must be in the library.
    int assassin = 0, player_shaders = 0;
    for (const auto& f : vfs.list("scripts", ".shader")) {
        std::string path = f.find('/') == std::string::npos ? "scripts/" + f : f;
        auto text = vfs.read_text(path);
        ASSERT_TRUE(text);
        ShaderLibrary one;
        Diagnostics d1;
        one.add_script(*text, path, d1);
        for (const auto& def : one.all()) {
            EXPECT_NE(lib.find(def->name), nullptr) << def->name << " from " << path;
            if (path.find("player_assassin") != std::string::npos) ++assassin;
            if (path.find("scripts/player_") == 0) ++player_shaders;
        }
    }
    EXPECT_GT(assassin, 0);
    EXPECT_GE(player_shaders, 177);
    // player_assassin.shader opens with a "//****" banner; its first shader must survive it.
    auto assassin_text = vfs.read_text("scripts/player_assassin.shader");
    ASSERT_TRUE(assassin_text);
    EXPECT_EQ(assassin_text->rfind("//*", 0), 0u);
    // Independent count: shader names start a line with "models/" in this file.
    int name_lines = 0;
    for (size_t p = 0; p != std::string::npos; p = assassin_text->find('\n', p + 1))
        if (assassin_text->compare(p == 0 ? 0 : p + 1, 7, "models/") == 0) ++name_lines;
    EXPECT_GE(name_lines, 6);
    EXPECT_EQ(assassin, name_lines);
    EXPECT_NE(lib.find("models/players/assassin/upper"), nullptr);
}

TEST(Q3RealData, SergeiDefaultSkinSurfacesResolveToVisibleImages) {
    MD3R_REQUIRE_BASEOA();
    const Vfs& vfs = base_vfs();
    Diagnostics d;
    ShaderLibrary lib = load_shader_library(vfs, d);
    int checked = 0;
    for (const char* part : {"lower", "upper", "head"}) {
        auto file = find_skin_file(vfs, "sergei", part, "default");
        ASSERT_TRUE(file) << file.error().str();
        auto text = vfs.read_text(*file);
        ASSERT_TRUE(text);
        auto skin = parse_skin(*text, *file, d);
        ASSERT_TRUE(skin);
        for (const auto& e : skin->entries) {
            SurfaceMaterial m = resolve_surface_material(e.shader, lib, vfs, d);
            EXPECT_NE(m.kind, SurfaceMaterial::Kind::Hidden) << e.surface << " " << m.note;
            EXPECT_NE(m.kind, SurfaceMaterial::Kind::DefaultGrey) << e.surface;
            EXPECT_TRUE(vfs.exists(m.image)) << e.surface << " -> " << m.image;
            ++checked;
        }
    }
    EXPECT_GE(checked, 4);
}
