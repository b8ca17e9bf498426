// tests/unit/hostile_scene_test.cpp — hostile scene files: asset paths that climb out of the scene
// folder, and arrays of tables past kMaxArrayTables (which would otherwise make the parser's duplicate
// checks quadratic). prop.file / light.map / assets.dirs escapes are pinned by
// SceneErrors.EachBrokenFileReportsItsExactLocatedMessage (scene_errors_test.cpp).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "loaders/scene/scene_parser.h"

namespace {

using namespace md3r;

const char* kDir = "/scenes/shot";
const std::string kCam = "[camera]\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\n";

std::string first_error(const std::string& text) {
    std::vector<Error> all;
    auto r = parse_scene(text, "shot.toml", kDir, &all);
    if (r.ok()) return "OK";
    EXPECT_FALSE(all.empty());
    return r.error().str();
}

TEST(HostileScene, AssetPk3AndBasePathsWithDotDotAreRefused) {
    EXPECT_EQ(first_error(kCam + "[assets]\npk3 = [\"../../etc/evil.pk3\"]\n"),
              "shot.toml:5:8: assets.pk3 '../../etc/evil.pk3' leaves the scene folder /scenes/shot (relative paths "
              "must stay inside it; type an absolute path for files elsewhere)");
    EXPECT_EQ(first_error(kCam + "[assets]\nbase = [\"data/../../baseoa\"]\n"),
              "shot.toml:5:9: assets.base 'data/../../baseoa' leaves the scene folder /scenes/shot (relative paths "
              "must stay inside it; type an absolute path for files elsewhere)");
    // Climbing down and back up again stays inside: allowed.
    EXPECT_EQ(first_error(kCam + "[assets]\npk3 = [\"mods/../mods/x.pk3\"]\n"), "OK");
}

TEST(HostileScene, PropPathOfDotDotSegmentsOnlyIsRefused) {
    EXPECT_EQ(first_error(kCam + "[[prop]]\nfile = \"./a/../../b.glb\"\n"),
              "shot.toml:5:8: prop.file './a/../../b.glb' leaves the scene folder /scenes/shot (relative paths must "
              "stay inside it; type an absolute path for files elsewhere)");
}

std::string many(const std::string& table, const std::string& body, size_t n) {
    std::string s;
    for (size_t i = 0; i < n; ++i) s += "[[" + table + "]]\n" + body;
    return s;
}

TEST(HostileScene, TooManyLightsAreRefusedAtTheArrayLimit) {
    const std::string sun = "type = \"sun\"\ndirection = [0, 1, 0]\n";
    EXPECT_EQ(first_error(kCam + many("light", sun, 4096)), "OK");
    EXPECT_EQ(first_error(kCam + many("light", sun, 4097)),
              "shot.toml:4:1: light: 4097 [[light]] tables, more than the limit of 4096");
}

TEST(HostileScene, TooManyCharactersAreRefusedBeforeTheDuplicateNameCheck) {
    std::string text = kCam;
    for (int i = 0; i < 4097; ++i) text += "[[character]]\nname = \"c" + std::to_string(i) + "\"\nmodel = \"sarge\"\n";
    EXPECT_EQ(first_error(text), "shot.toml:4:1: character: 4097 [[character]] tables, more than the limit of 4096");
}

TEST(HostileScene, TooManyCameraKeysAndTracksAreRefused) {
    std::string keys = "[camera]\n";
    for (int i = 0; i < 4097; ++i)
        keys += "[[camera.key]]\nframe = " + std::to_string(i + 1) + "\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\n";
    EXPECT_EQ(first_error(keys), "shot.toml:2:1: camera.key: 4097 [[camera.key]] tables, more than the limit of 4096");

    std::string tracks = kCam + "[[character]]\nname = \"a\"\nmodel = \"sarge\"\n";
    for (int i = 0; i < 4097; ++i) tracks += "[[character.track]]\nat = " + std::to_string(i) + ".0\nlegs = \"LEGS_RUN\"\n";
    EXPECT_EQ(first_error(tracks),
              "shot.toml:7:1: character.track: 4097 [[character.track]] tables, more than the limit of 4096");
}

}  // namespace
