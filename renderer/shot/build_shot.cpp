// renderer/shot/build_shot.cpp — SceneDesc → Shot: mounts the assets, loads and checks the
// characters (names, animation timelines, material overrides), then ground, props, lights, camera,
// render settings and the accel (the other steps are in build_steps.h).
#include <algorithm>
#include <cctype>

#include "loaders/q3/player_files.h"
#include "loaders/q3/player_model.h"
#include "loaders/scene/suggest.h"
#include "renderer/shot/build_steps.h"

namespace md3r {

namespace {

// " (did you mean 'y'?); available: a, b, c" for a name that is not among `known`.
std::string suggestion(const std::string& name, const std::vector<std::string>& known) {
    std::string msg;
    if (auto s = closest_name(name, known)) msg += " (did you mean '" + *s + "'?)";
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    return msg + "; available: " + (list.empty() ? "none" : list);
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool contains(const std::vector<std::string>& v, const std::string& name) {
    return std::any_of(v.begin(), v.end(), [&](const std::string& k) { return lower(k) == lower(name); });
}

// The player, skin and weapon names of a character exist, checked before loading so each error sits
// on its own key of the scene file and suggests the closest existing name.
bool check_character_names(const Vfs& vfs, const SceneCharacter& sc, std::vector<Error>& errors) {
    std::string model = sc.model, skin = sc.skin;
    if (auto slash = model.find('/'); slash != std::string::npos) {
        if (skin == "default") skin = model.substr(slash + 1);
        model = model.substr(0, slash);
    }
    const std::string who = "character '" + sc.name + "': ";
    if (!find_player_files(vfs, model)) {
        errors.push_back(located(sc.model_loc, who + "unknown player '" + model + "'" + suggestion(model, list_players(vfs))));
        return false;
    }
    bool ok = true;
    const auto skins = list_skins(vfs, model);
    // "default" is optional: a model without it uses its first skin (with a warning).
    if (skin != "default" && !contains(skins, skin)) {
        errors.push_back(located(sc.skin_loc, who + "player '" + model + "' has no skin '" + skin + "'" + suggestion(skin, skins)));
        ok = false;
    }
    if (!sc.weapon.empty()) {
        const auto weapons = list_weapons(vfs);
        if (!contains(weapons, sc.weapon)) {
            errors.push_back(located(sc.weapon_loc, who + "unknown weapon '" + sc.weapon + "'" + suggestion(lower(sc.weapon), weapons)));
            ok = false;
        }
    }
    return ok;
}

// The animation timeline of one character → AnimPlay lists per channel.
void build_timeline(const SceneCharacter& sc, ShotCharacter& c, std::vector<Error>& errors) {
    std::vector<AnimStart> legs, torso;
    auto add = [&](const SceneName& n, bool is_legs, double at, double speed, std::vector<AnimStart>& dst) {
        auto id = parse_channel_anim(n.name, is_legs);
        if (!id) { errors.push_back(located(n.loc, id.error().message)); return; }
        dst.push_back({*id, at, speed});
    };
    for (const SceneTrack& t : sc.tracks) {
        if (t.both) {
            auto id = anim_from_name(t.both->name);
            if (!id || anim_part(*id) != AnimPart::Both) {
                std::string hint = id ? "'both' takes a BOTH_* animation" : "did you mean " + suggest_anim_name(t.both->name) + "?";
                errors.push_back(located(t.both->loc, "unknown animation '" + t.both->name + "' (" + hint + ")"));
                continue;
            }
            legs.push_back({*id, t.at_seconds, t.speed});
            torso.push_back({*id, t.at_seconds, t.speed});
        }
        if (t.legs) add(*t.legs, true, t.at_seconds, t.speed, legs);
        if (t.torso) add(*t.torso, false, t.at_seconds, t.speed, torso);
    }
    if (legs.empty()) legs.push_back({AnimId::LEGS_IDLE, 0.0, 1.0});
    if (torso.empty()) torso.push_back({AnimId::TORSO_STAND, 0.0, 1.0});
    CharacterRig timeline = make_rig(c.model, legs, torso, {});
    c.rig.legs = timeline.legs;
    c.rig.torso = timeline.torso;
}

Vfs mount_assets(const SceneAssets& assets, std::vector<Error>& errors) {
    Vfs vfs;
    for (const auto& b : assets.base)
        if (auto r = vfs.mount_base(b); !r) errors.push_back(located(assets.loc, r.error().str()));
    for (const auto& p : assets.pk3)
        if (auto r = vfs.mount_pk3(p); !r) errors.push_back(located(assets.loc, r.error().str()));
    for (const auto& d : assets.dirs)
        if (auto r = vfs.mount_dir(d); !r) errors.push_back(located(assets.loc, r.error().str()));
    return vfs;
}

void add_characters(const SceneDesc& desc, const ShotClock& clock, ShotState& st, std::vector<Error>& errors) {
    Md3Options md3;
    md3.decode = desc.render.normal_decode == SceneNormalDecode::Engine   ? NormalDecode::Engine
                 : desc.render.normal_decode == SceneNormalDecode::Div256 ? NormalDecode::Div256
                                                                           : NormalDecode::Seed;
    for (const SceneCharacter& sc : desc.characters) {
        PlayerLoadOptions o;
        o.model = sc.model;
        o.skin = sc.skin == "default" ? "" : sc.skin;
        o.team = sc.team;
        o.weapon = sc.weapon;
        o.lod = sc.lod;
        o.md3 = md3;
        if (!check_character_names(st.vfs(), sc, errors)) continue;
        auto c = st.add_character(sc.name, o, clock.time_samples);
        if (!c) { errors.push_back(located(sc.model_loc, c.error().str())); continue; }  // keeps the file + offset
        (*c)->rig.placement = {sc.position, sc.yaw_deg, sc.scale};
        (*c)->rig.head_animates = sc.head_animates;
        (*c)->rig.cubic = sc.interpolation == SceneCharInterp::Cubic;
        build_timeline(sc, **c, errors);
    }
}

// [[material]] overrides on the characters' surfaces.
void apply_material_overrides(const SceneDesc& desc, ShotState& st, std::vector<Error>& errors) {
    for (const SceneMaterial& mo : desc.materials) {
        ShotCharacter* c = st.find_character(mo.character);
        if (!c) continue;  // the parser reported it
        int matched = 0;
        for (const auto& b : c->meshes.surfaces) {
            const PlayerPart* part = player_part(c->model, b.part);
            if (mo.surface != "*" && part->model.surfaces[b.surface].name != mo.surface) continue;
            Material& m = st.scene().materials[b.mesh->material];
            if (mo.roughness) m.roughness = *mo.roughness;
            if (mo.specular) m.specular = *mo.specular;
            if (mo.emission) m.emission = *mo.emission;
            if (mo.group) m.light_group = group_index(st.scene().light_groups, mo.group);
            ++matched;
        }
        if (matched == 0) errors.push_back(located(mo.loc, "character '" + mo.character + "' has no visible surface '" + mo.surface + "'"));
    }
}

BvhPolicy bvh_policy_of(SceneBvhUpdate u) {
    return u == SceneBvhUpdate::Refit ? BvhPolicy::Refit : u == SceneBvhUpdate::Rebuild ? BvhPolicy::Rebuild : BvhPolicy::Auto;
}

}  // namespace

std::unique_ptr<Shot> build_shot(const SceneDesc& desc, std::vector<Error>& errors) {
    auto shot = std::make_unique<Shot>();
    shot->desc = desc;
    shot->clock = scene_clock(desc);
    shot->state = std::make_unique<ShotState>(mount_assets(desc.assets, errors));
    ShotState& st = *shot->state;
    add_characters(desc, shot->clock, st, errors);
    st.scene().light_groups = scene_light_groups(desc);
    apply_material_overrides(desc, st, errors);
    st.add_ground(desc.ground);
    add_props(desc, st, errors);
    add_lights(desc, st, errors);
    build_camera(*shot, errors);
    shot->settings = render_settings_of(desc.render);
    if (!errors.empty()) return shot;
    if (auto r = st.build(bvh_policy_of(desc.render.bvh_update)); !r) errors.push_back(r.error());
    return shot;
}

}  // namespace md3r
