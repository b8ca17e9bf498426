// tests/unit/cli_assets_test.cpp — the asset options every command shares: `render` takes
// --base/--pk3/--dir and honours $MD3R_BASE like info/preview/export; repeatable options take one
// value each and never swallow the positional player; `info` accepts files and folders on disk.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;
namespace fs = std::filesystem;

namespace {
std::string exe() { return MD3R_EXE; }
std::string tiny() { return std::string(MD3R_SOURCE_DIR) + "/tests/farm/tiny.toml"; }
std::string q(const fs::path& p) { return test::shell_quote(p); }
std::string players_pk3() { return (test::baseoa_path() / "pak2-players.pk3").string(); }
}  // namespace

TEST(CliAssets, RenderHonoursMd3rBaseAndBase) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_assets_render");
    const std::string missing = (dir / "no-game-here").string();
    // $MD3R_BASE is the default base for a scene without assets.base ...
    auto env = test::run_command("MD3R_BASE=" + q(missing) + " " + exe() + " render " + tiny() + " --check");
    EXPECT_EQ(env.status, 2) << env.err;
    EXPECT_NE(env.err.find(missing), std::string::npos) << env.err;
    // ... and --base wins over it.
    auto flag = test::run_command("MD3R_BASE=" + q(missing) + " " + exe() + " render " + tiny() + " --check --base " +
                                  q(test::baseoa_path()));
    EXPECT_EQ(flag.status, 0) << flag.err;
    EXPECT_NE(flag.out.find("scene ok: 1 character(s), 8 frame(s)"), std::string::npos) << flag.out;
    // --pk3 alone on an empty base: the player comes from the archive.
    fs::create_directories(dir / "empty");
    auto pk3 = test::run_command(exe() + " render " + tiny() + " --check --base " + q(dir / "empty") + " --pk3 " + q(players_pk3()));
    EXPECT_EQ(pk3.status, 0) << pk3.err;
}

TEST(CliAssets, SceneAssetsBaseIsKeptUnlessBaseIsGiven) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_assets_scene");
    fs::copy_file(tiny(), dir / "shot.toml");
    std::ofstream(dir / "shot.toml", std::ios::app) << "\n[assets]\nbase = [\"" << test::baseoa_path().string() << "\"]\n";
    auto r = test::run_command("MD3R_BASE=/nonexistent " + exe() + " render " + q(dir / "shot.toml") + " --check");
    EXPECT_EQ(r.status, 0) << r.err;
    auto over = test::run_command(exe() + " render " + q(dir / "shot.toml") + " --check --base /nonexistent-base");
    EXPECT_EQ(over.status, 2);
    EXPECT_NE(over.err.find("/nonexistent-base"), std::string::npos) << over.err;
}

TEST(CliAssets, RepeatableOptionsDoNotSwallowThePositionalPlayer) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_assets_positional");
    fs::create_directories(dir / "mod");
    auto info = test::run_command(exe() + " info --pk3 " + q(players_pk3()) + " sergei");
    EXPECT_EQ(info.status, 0) << info.err;
    EXPECT_NE(info.out.find("player sergei"), std::string::npos) << info.out;
    auto exp = test::run_command(exe() + " export --dir " + q(dir / "mod") + " sergei --out " + q(dir / "s.glb"));
    EXPECT_EQ(exp.status, 0) << exp.err;
    EXPECT_TRUE(fs::exists(dir / "s.glb"));
    auto pre = test::run_command(exe() + " preview --pk3 " + q(players_pk3()) + " sergei --res 8x6 --spp 1 --out " + q(dir / "p.exr"));
    EXPECT_EQ(pre.status, 0) << pre.err;
    EXPECT_TRUE(fs::exists(dir / "p.exr"));
    // Repeating an option still adds each value.
    auto two = test::run_command(exe() + " info --dir " + q(dir / "mod") + " --dir " + q(dir / "mod") + " sergei");
    EXPECT_EQ(two.status, 0) << two.err;
}

TEST(CliAssets, InfoAcceptsFilesAndFoldersOnDisk) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_assets_disk");
    ASSERT_EQ(test::run_command("cd " + q(dir) + " && unzip -q " + q(players_pk3()) + " 'models/players/sergei/*'").status, 0);
    // A file under a game folder on disk (relative to the current folder, as a user types it).
    auto rel = test::run_command("cd " + q(dir) + " && " + exe() + " info ./models/players/sergei/lower.md3");
    EXPECT_EQ(rel.status, 0) << rel.err;
    EXPECT_NE(rel.out.find("surfaces"), std::string::npos) << rel.out;
    EXPECT_NE(rel.out.find(dir.string()), std::string::npos) << "the summary should name the folder it came from:\n" << rel.out;
    // A lone file outside any models/ tree.
    fs::copy_file(dir / "models/players/sergei/head.md3", dir / "lone.md3");
    auto lone = test::run_command(exe() + " info " + q(dir / "lone.md3"));
    EXPECT_EQ(lone.status, 0) << lone.err;
    EXPECT_NE(lone.out.find("surface h_face"), std::string::npos) << lone.out;
    // A player folder on disk.
    auto folder = test::run_command(exe() + " info " + q(dir / "models/players/sergei"));
    EXPECT_EQ(folder.status, 0) << folder.err;
    EXPECT_NE(folder.out.find("player sergei"), std::string::npos) << folder.out;
}

// Mods stack like the engine's fs_game (--game mymod = baseoa + the mymod folder beside it), and the
// user's home game folder ($HOME/.openarena/baseoa, $HOME/.openarena/<mod>) is searched.
TEST(CliAssets, GameModStacksOnTheBaseAndTheHomeFolderIsSearched) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_assets_game");
    const fs::path base = dir / "oa" / "baseoa";
    fs::create_directories(base);
    fs::create_symlink(players_pk3(), base / "pak2-players.pk3");
    auto put = [&](const fs::path& root, const std::string& name) {  // a copy of sergei's head as <name>.md3
        fs::create_directories(root / "models/players/sergei");
        return test::run_command("unzip -p " + q(players_pk3()) + " models/players/sergei/head.md3 > " +
                                 q(root / "models/players/sergei" / (name + ".md3")))
            .status;
    };
    ASSERT_EQ(put(dir / "oa" / "mymod", "frommod"), 0);
    ASSERT_EQ(put(dir / "home" / ".openarena" / "baseoa", "fromhome"), 0);
    ASSERT_EQ(put(dir / "home" / ".openarena" / "homemod", "fromhomemod"), 0);
    const std::string env = "HOME=" + q(dir / "home") + " ";
    const std::string info = env + exe() + " info --base " + q(base) + " ";

    auto mod = test::run_command(info + "--game mymod models/players/sergei/frommod.md3");
    EXPECT_EQ(mod.status, 0) << mod.err;
    EXPECT_NE(mod.out.find((dir / "oa" / "mymod").string()), std::string::npos) << mod.out;
    EXPECT_EQ(test::run_command(info + "models/players/sergei/frommod.md3").status, 2);  // not without --game
    auto home = test::run_command(info + "models/players/sergei/fromhome.md3");
    EXPECT_EQ(home.status, 0) << home.err;
    auto home_mod = test::run_command(info + "--game homemod models/players/sergei/fromhomemod.md3");
    EXPECT_EQ(home_mod.status, 0) << home_mod.err;
    auto none = test::run_command(info + "--game nosuch sergei");
    EXPECT_EQ(none.status, 2);
    EXPECT_NE(none.err.find("--game: no folder 'nosuch' beside the base folders"), std::string::npos) << none.err;

    auto render = test::run_command(env + exe() + " render " + tiny() + " --check --base " + q(base) + " --game mymod");
    EXPECT_EQ(render.status, 0) << render.err;
    auto bad = test::run_command(env + exe() + " render " + tiny() + " --check --base " + q(base) + " --game nosuch");
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("no folder 'nosuch'"), std::string::npos) << bad.err;
}
