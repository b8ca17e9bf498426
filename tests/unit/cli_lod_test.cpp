// tests/unit/cli_lod_test.cpp — level of detail: character.lod = 0|1|2 and --lod load the _1 / _2
// MD3s that players ship (fewer triangles), a model without them keeps the full one.
#include <gtest/gtest.h>

#include <filesystem>

#include "loaders/scene/scene_parser.h"
#include "renderer/shot/shot.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {
std::string exe() { return MD3R_EXE; }

std::string shot_text(const std::string& lod_line) {
    return "[camera]\nposition = [2, 1, 3]\nlook_at = \"s\"\n[[character]]\nname = \"s\"\nmodel = \"sergei\"\n" + lod_line +
           "  [[character.track]]\n  at = 0.0\n  legs = \"LEGS_IDLE\"\n  torso = \"TORSO_STAND\"\n";
}

// The lower part's virtual path and the character's triangle count for a scene text.
std::pair<std::string, size_t> loaded(const std::string& text) {
    auto desc = parse_scene(text, "t.toml", std::filesystem::temp_directory_path());
    EXPECT_TRUE(desc.ok()) << desc.error().str();
    if (!desc) return {};
    std::vector<Error> errors;
    auto shot = build_shot(*desc, errors);
    EXPECT_TRUE(errors.empty()) << errors.front().str();
    if (!errors.empty()) return {};
    const PlayerModel& m = shot->state->characters().front()->model;
    size_t tris = 0;
    for (const PlayerPart* p : {&m.lower, &m.upper, &m.head})
        for (const auto& s : p->model.surfaces) tris += s.triangles.size();
    return {m.lower.vpath, tris};
}
}  // namespace

TEST(CliLod, CharacterLodLoadsTheLodModels) {
    MD3R_REQUIRE_BASEOA();
    auto [path0, tris0] = loaded(shot_text(""));
    auto [path1, tris1] = loaded(shot_text("lod = 1\n"));
    auto [path2, tris2] = loaded(shot_text("lod = 2\n"));
    EXPECT_EQ(path0, "models/players/sergei/lower.md3");
    EXPECT_EQ(path1, "models/players/sergei/lower_1.md3");
    EXPECT_EQ(path2, "models/players/sergei/lower_2.md3");
    EXPECT_LT(tris1, tris0);
    EXPECT_LT(tris2, tris1);
}

TEST(CliLod, LodOutsideZeroToTwoIsRefused) {
    auto bad = parse_scene(shot_text("lod = 3\n"), "t.toml", std::filesystem::temp_directory_path());
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().str().find("character.lod"), std::string::npos) << bad.error().str();
    auto r = test::run_command(exe() + " render " + std::string(MD3R_SOURCE_DIR) + "/tests/farm/tiny.toml --check --lod 5");
    EXPECT_EQ(r.status, 2) << r.err;
}

TEST(CliLod, LodOptionOfInfoAndRender) {
    MD3R_REQUIRE_BASEOA();
    auto info = test::run_command(exe() + " info sergei --lod 2");
    ASSERT_EQ(info.status, 0) << info.err;
    EXPECT_NE(info.out.find("models/players/sergei/lower_2.md3"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("models/players/sergei/head_2.md3"), std::string::npos) << info.out;
    auto r = test::run_command(exe() + " render " + std::string(MD3R_SOURCE_DIR) + "/tests/farm/tiny.toml --check --lod 1");
    EXPECT_EQ(r.status, 0) << r.err;
}
