// tests/unit/cli_errors_test.cpp — errors a user can act on, through `render` on a scene file: a
// corrupt MD3 keeps the whole chain (scene location, then the MD3's file and offset), no doubled
// prefixes, "did you mean" for player, skin and weapon names, a missing skin located at the skin key
// with the skins that exist.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;
namespace fs = std::filesystem;

namespace {
std::string exe() { return MD3R_EXE; }
std::string q(const fs::path& p) {  // shell-quoted (test paths hold no single quote)
    std::string s = "'";
    s += p.string();
    s += '\'';
    return s;
}

// A one-character shot; `character_keys` are the lines after name (line 10 on).
fs::path write_shot(const fs::path& dir, const std::string& character_keys) {
    std::ofstream(dir / "shot.toml") << "[render]\n"                                // 1
                                        "resolution = [8, 6]\n"                     // 2
                                        "[output]\n"                                // 3
                                        "path = \"out/s.####.exr\"\n"               // 4
                                        "[camera]\n"                                // 5
                                        "position = [0.0, 1.0, 3.0]\n"              // 6
                                        "look_at = [0.0, 1.0, 0.0]\n"               // 7
                                        "[[character]]\n"                           // 8
                                        "name = \"hero\"\n"                         // 9
                                     << character_keys
                                     << "  [[character.track]]\n  at = 0.0\n  legs = \"LEGS_IDLE\"\n  torso = \"TORSO_STAND\"\n";
    return dir / "shot.toml";
}

size_t count(const std::string& hay, const std::string& needle) {
    size_t n = 0;
    for (size_t p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
    return n;
}
}  // namespace

TEST(CliErrors, CorruptMd3ThroughASceneKeepsSceneLocationFileAndOffset) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_errors_corrupt");
    ASSERT_EQ(test::run_command("cd " + q(dir) + " && unzip -q " + q(test::baseoa_path() / "pak2-players.pk3") +
                                " 'models/players/sergei/*'")
                  .status,
              0);
    fs::resize_file(dir / "models/players/sergei/lower.md3", 4096);  // the surfaces now end outside the file
    auto scene = write_shot(dir, "model = \"sergei\"\n");
    auto r = test::run_command(exe() + " render " + q(scene) + " --check --dir " + q(dir));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(std::regex_search(
        r.err, std::regex("shot\\.toml:10:9: character 'hero': player 'sergei': models/players/sergei/lower\\.md3: offset 0x[0-9a-f]+: ")))
        << r.err;
    EXPECT_EQ(count(r.err, "player 'sergei'"), 1u) << r.err;
}

TEST(CliErrors, UnknownPlayerSuggestsTheClosestOnceWithoutDoubledPrefixes) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_errors_player");
    auto r = test::run_command(exe() + " render " + q(write_shot(dir, "model = \"sergie\"\n")) + " --check");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("shot.toml:10:9: character 'hero': unknown player 'sergie' (did you mean 'sergei'?); available: "),
              std::string::npos)
        << r.err;
    EXPECT_EQ(count(r.err, "sergie"), 1u) << r.err;
    auto info = test::run_command(exe() + " info sergie");
    EXPECT_EQ(info.status, 2);
    EXPECT_EQ(count(info.err, "player 'sergie'"), 1u) << info.err;
}

TEST(CliErrors, MissingSkinIsAtTheSkinKeyAndListsTheSkins) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_errors_skin");
    auto r = test::run_command(exe() + " render " + q(write_shot(dir, "model = \"sergei\"\nskin = \"bleu\"\n")) + " --check");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("shot.toml:11:8: character 'hero': player 'sergei' has no skin 'bleu' (did you mean 'blue'?); "
                         "available: blue, default, red"),
              std::string::npos)
        << r.err;
}

TEST(CliErrors, UnknownWeaponSuggestsTheClosest) {
    MD3R_REQUIRE_BASEOA();
    auto dir = test::scratch_dir("cli_errors_weapon");
    auto r = test::run_command(exe() + " render " + q(write_shot(dir, "model = \"sergei\"\nweapon = \"grapel\"\n")) + " --check");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("shot.toml:11:10: character 'hero': unknown weapon 'grapel' (did you mean 'grapple'?); available: "),
              std::string::npos)
        << r.err;
}
