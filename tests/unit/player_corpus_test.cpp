// Every player model in the installed OpenArena packages assembles (with every skin it ships),
// archive priority is the engine's, weapons attach to tag_weapon, and animation ranges fit.
#include <gtest/gtest.h>

#include <cstdio>

#include "loaders/q3/player_model.h"
#include "loaders/vfs/vfs.h"
#include "renderer/anim/character_frame.h"
#include "tests/support/test_data.h"

using namespace md3r;

namespace {
struct Corpus {
    Vfs vfs;
    ShaderLibrary shaders;
    Diagnostics shader_diags;
};
Corpus& corpus() {
    static Corpus* c = [] {
        auto* k = new Corpus;
        auto r = k->vfs.mount_base(test::baseoa_path());
        EXPECT_TRUE(r.ok()) << r.error().str();
        k->shaders = load_shader_library(k->vfs, k->shader_diags);
        return k;
    }();
    return *c;
}
}  // namespace

TEST(PlayerCorpus, EveryPlayerAssemblesWithEverySkinItShips) {
    MD3R_REQUIRE_BASEOA();
    Corpus& c = corpus();
    auto players = list_players(c.vfs);
    // Independently: every folder under models/players holding a lower.md3 is a player (17 in
    // Debian's openarena-081/085/088 packages: the 16 of 0.8.1 + neko of 0.8.8; dmo, hnt, slshish
    // have no models).
    size_t with_models = 0;
    for (const auto& dir : c.vfs.list_dirs("models/players")) {
        std::string leaf = dir.substr(dir.find_last_of('/') + 1);
        with_models += c.vfs.exists("models/players/" + leaf + "/lower.md3");
    }
    EXPECT_EQ(players.size(), with_models);
    EXPECT_GE(players.size(), 17u);
    int loads = 0, surfaces = 0, textured = 0, hidden = 0, grey = 0;
    for (const auto& name : players) {
        auto skins = list_skins(c.vfs, name);
        EXPECT_FALSE(skins.empty()) << name;
        for (const auto& skin : skins) {
            Diagnostics d;
            PlayerLoadOptions o;
            o.model = name;
            o.skin = skin;
            auto pm = load_player(c.vfs, c.shaders, o, d);
            ASSERT_TRUE(pm.ok()) << name << "/" << skin << ": " << pm.error().str();
            ++loads;
            for (const PlayerPart* part : {&pm->lower, &pm->upper, &pm->head}) {
                ASSERT_EQ(part->materials.size(), part->model.surfaces.size());
                for (const auto& m : part->materials) {
                    ++surfaces;
                    if (m.kind == SurfaceMaterial::Kind::Hidden) { ++hidden; continue; }
                    if (m.kind == SurfaceMaterial::Kind::DefaultGrey) { ++grey; continue; }
                    ++textured;
                    if (m.image != "$whiteimage") {
                        EXPECT_TRUE(c.vfs.exists(m.image)) << name << "/" << skin << ": " << m.image;
                    }
                }
            }
        }
    }
    std::printf("players %zu, player+skin loads %d, surfaces %d: textured %d, hidden %d, default grey %d\n",
                players.size(), loads, surfaces, textured, hidden, grey);
    EXPECT_GT(textured, 9 * (hidden + grey));
}

TEST(PlayerCorpus, Patch088OverridesOlderModelsAndAddsNeko) {
    MD3R_REQUIRE_BASEOA();
    Corpus& c = corpus();
    for (const char* name : {"angelyss", "gargoyle", "liz"}) {
        std::string lower = std::string("models/players/") + name + "/lower.md3";
        EXPECT_NE(c.vfs.describe(lower).find("pak6-patch088.pk3"), std::string::npos) << c.vfs.describe(lower);
    }
    Diagnostics d;
    PlayerLoadOptions o;
    o.model = "neko";
    auto pm = load_player(c.vfs, c.shaders, o, d);
    ASSERT_TRUE(pm.ok()) << pm.error().str();
    EXPECT_NE(c.vfs.describe(pm->lower.vpath).find("pak6-patch088.pk3"), std::string::npos);
}

TEST(PlayerCorpus, WeaponsAttachToTagWeaponWithTheirBarrels) {
    MD3R_REQUIRE_BASEOA();
    Corpus& c = corpus();
    auto weapons = list_weapons(c.vfs);
    for (const char* w : {"bfg", "grapple"}) {
        ASSERT_NE(std::find(weapons.begin(), weapons.end(), w), weapons.end()) << w;
        Diagnostics d;
        PlayerLoadOptions o;
        o.model = "sergei";
        o.weapon = w;
        auto pm = load_player(c.vfs, c.shaders, o, d);
        ASSERT_TRUE(pm.ok()) << pm.error().str();
        ASSERT_TRUE(pm->weapon.has_value());
        ASSERT_TRUE(pm->barrel.has_value()) << w << " has a _barrel.md3";
        CharacterRig rig;
        rig.parts = {&pm->lower.model, &pm->upper.model, &pm->head.model, &pm->weapon->model, &pm->barrel->model};
        AnimPlay run{{}, 0.0, 1.0};
        const Animation& a = pm->anims[AnimId::LEGS_RUN];
        run.timing = {a.first_frame, a.num_frames, a.loop_frames, a.frame_duration_ms, a.frame_duration_ms, false};
        rig.legs = {run};
        CharacterPose pose = pose_at(rig, 300.0);
        ASSERT_TRUE(pose[PartId::Weapon].present);
        ASSERT_TRUE(pose[PartId::Barrel].present);
        vec3 tag;
        ASSERT_TRUE(tag_world_position(rig, "tag_weapon", 300.0, tag));
        vec3 weapon_origin = vec3(placement_at(rig, 300.0) * vec4(pose[PartId::Weapon].orient.origin, 1.0f));
        EXPECT_LT(glm::distance(tag, weapon_origin), 1e-5f);
        // The hand is within arm's reach of the torso, not at the origin.
        vec3 torso;
        ASSERT_TRUE(tag_world_position(rig, "tag_torso", 300.0, torso));
        EXPECT_LT(glm::distance(tag, torso), 1.0f);
    }
}

TEST(PlayerCorpus, EveryAnimationRangeFitsItsPart) {
    MD3R_REQUIRE_BASEOA();
    Corpus& c = corpus();
    std::printf("%-10s %6s %6s %12s %12s %5s\n", "player", "lower", "upper", "max legs", "max torso", "skip");
    for (const auto& name : list_players(c.vfs)) {
        Diagnostics d;
        PlayerLoadOptions o;
        o.model = name;
        auto pm = load_player(c.vfs, c.shaders, o, d);
        ASSERT_TRUE(pm.ok()) << pm.error().str();
        FrameNeeds needs = frame_needs(pm->anims);
        std::printf("%-10s %6d %6d %12d %12d %5d\n", name.c_str(), pm->lower.model.num_frames,
                    pm->upper.model.num_frames, needs.lower, needs.upper, pm->anims.legs_skip);
        EXPECT_LT(needs.lower, pm->lower.model.num_frames) << name << " needs lower frame " << needs.lower << " for "
                                                           << anim_name(needs.lower_by);
        EXPECT_LT(needs.upper, pm->upper.model.num_frames) << name;
    }
}
