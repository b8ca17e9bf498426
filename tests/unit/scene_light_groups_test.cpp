// tests/unit/scene_light_groups_test.cpp — light.group / material.group / render.light_groups:
// the group list in AOV order, and located errors for bad names, unknown references and too many
// groups.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "loaders/scene/scene_parser.h"

using namespace md3r;

namespace {

const std::string kCam = "[camera]\nposition = [0, 1, 3]\nlook_at = [0, 1, 0]\n";  // lines 1-3

std::string light(const std::string& group) {
    return "[[light]]\ntype = \"sun\"\ndirection = [0, 1, 0]\ngroup = \"" + group + "\"\n";
}

std::vector<std::string> errors_of(const std::string& text) {
    std::vector<Error> errs;
    auto r = parse_scene(text, "shot.toml", "/scenes/shot", &errs);
    std::vector<std::string> out;
    for (const auto& e : errs) out.push_back(e.str());
    return out;
}

}  // namespace

TEST(SceneLightGroups, GroupsInFileOrderAfterDefault) {
    auto s = parse_scene(kCam + light("key") + light("rim") + light("key") + "[[light]]\ntype = \"environment\"\n",
                         "shot.toml", "/scenes/shot");
    ASSERT_TRUE(s.ok()) << s.error().str();
    EXPECT_EQ(scene_light_groups(*s), (std::vector<std::string>{"default", "key", "rim"}));
    ASSERT_TRUE(s->lights[0].group);
    EXPECT_EQ(s->lights[0].group->name, "key");
    EXPECT_FALSE(s->lights[3].group);
}

TEST(SceneLightGroups, NoGroupsNoList) {
    auto s = parse_scene(kCam + "[[light]]\ntype = \"environment\"\n", "shot.toml", "/scenes/shot");
    ASSERT_TRUE(s.ok());
    EXPECT_TRUE(scene_light_groups(*s).empty());
}

TEST(SceneLightGroups, DeclaredOrderWinsAndUnusedDeclaredGroupsStay) {
    auto s = parse_scene("[render]\nlight_groups = [\"rim\", \"key\", \"fill\"]\n" + kCam + light("key") + light("rim"),
                         "shot.toml", "/scenes/shot");
    ASSERT_TRUE(s.ok()) << s.error().str();
    EXPECT_EQ(scene_light_groups(*s), (std::vector<std::string>{"default", "rim", "key", "fill"}));
}

TEST(SceneLightGroups, UnknownReferenceIsLocatedWithASuggestion) {
    const auto e = errors_of("[render]\nlight_groups = [\"key\", \"rim\"]\n" + kCam + light("kee"));
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "shot.toml:9:9: light.group: unknown light group 'kee' (did you mean 'key'?); "
                    "render.light_groups declares: key, rim");
}

TEST(SceneLightGroups, MaterialGroupsAreCheckedToo) {
    const std::string character = "[[character]]\nname = \"a\"\nmodel = \"sergei\"\n";  // lines 6-8
    const auto e = errors_of("[render]\nlight_groups = [\"eyes\"]\n" + kCam + character +
                             "[[material]]\ncharacter = \"a\"\nsurface = \"*\"\ngroup = \"glow\"\n");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "shot.toml:12:9: material.group: unknown light group 'glow'; render.light_groups declares: eyes");
}

TEST(SceneLightGroups, BadNamesAndDuplicatesAreRefused) {
    auto e = errors_of(kCam + light("key light"));
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].rfind("shot.toml:7:9: light.group 'key light' is not a light group name", 0), 0u) << e[0];
    e = errors_of("[render]\nlight_groups = [\"key\", \"key\"]\n" + kCam);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "shot.toml:2:24: render.light_groups lists 'key' twice");
}

TEST(SceneLightGroups, MoreThanSevenNamedGroupsIsAnErrorAtTheEighth) {
    std::string text = kCam;
    for (int i = 1; i <= 8; ++i) {
        std::string name = "g";  // appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on "g" + s
        name += std::to_string(i);
        text += light(name);
    }
    text += light("default");  // "default" is never counted
    const auto e = errors_of(text);
    ASSERT_EQ(e.size(), 1u);
    // Light i (from 1) has its group on line 7 + 4 (i - 1).
    EXPECT_EQ(e[0], "shot.toml:35:9: light.group 'g8': more than 7 light groups besides 'default'");
}

TEST(SceneLightGroups, AovMemoryIsBounded) {
    // 7680x4320 with 16 Cryptomatte levels: 33 Mpixels x 768 bytes.
    const auto e = errors_of("[render]\nresolution = [7680, 4320]\ncryptomatte = true\ncryptomatte_levels = 16\n" + kCam);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].rfind("shot.toml:1:1: render.resolution 7680x4320 with 16 Cryptomatte levels and 0 light groups needs", 0), 0u)
        << e[0];
    EXPECT_TRUE(errors_of("[render]\nresolution = [1920, 1080]\ncryptomatte = true\ncryptomatte_levels = 16\n" + kCam).empty());
}
