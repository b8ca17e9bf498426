// loaders/scene/parse_character.cpp — [[character]] with its [[character.track]] timeline, and
// [[material]] overrides (which name characters).
#include <algorithm>

#include "loaders/scene/scene_sections.h"

namespace md3r::scene_detail {

namespace {

std::optional<SceneName> take_name(TableReader& r, std::string_view key) {
    const toml::node* n = r.take(key);
    if (!n) return std::nullopt;
    auto s = node_string(*n, r.full(key), r.ctx());
    if (!s) return std::nullopt;
    if (s->empty()) {
        r.ctx().error(r.ctx().loc(*n), r.full(key) + " is empty (expected an animation name)");
        return std::nullopt;
    }
    return SceneName{*s, r.ctx().loc(*n)};
}

void parse_track(TableReader& r, double fps, SceneTrack& t) {
    ParseCtx& ctx = r.ctx();
    t.loc = r.loc();
    if (r.has("at") && r.has("at_frame")) {
        ctx.error(r.key_loc("at_frame"), "character.track.at and at_frame are both given; use one of them");
        r.mark_used("at_frame");
    } else if (!r.has("at") && !r.has("at_frame")) {
        ctx.error(t.loc, "[[character.track]] is missing 'at' (seconds) or 'at_frame' (frame number)");
    }
    r.get_double("at", t.at_seconds, between(0, 1e7));
    double frame = 0.0;
    if (r.get_double("at_frame", frame, between(0, 1e9))) {
        t.from_frame = true;
        t.at_seconds = frame / fps;
    }
    if (r.has("both") && (r.has("legs") || r.has("torso"))) {
        ctx.error(r.key_loc("both"), "character.track.both drives legs and torso; it cannot be combined with legs/torso");
        r.mark_used("legs");
        r.mark_used("torso");
    } else if (!r.has("both") && !r.has("legs") && !r.has("torso")) {
        ctx.error(t.loc, "[[character.track]] sets no animation (give legs, torso, or both)");
    }
    t.legs = take_name(r, "legs");
    t.torso = take_name(r, "torso");
    t.both = take_name(r, "both");
    r.get_float("speed", t.speed, {0.0, 1000.0, false, true});
    r.finish();
}

}  // namespace

void parse_character(TableReader& r, double fps, SceneCharacter& out) {
    ParseCtx& ctx = r.ctx();
    out.loc = r.loc();
    if (r.require("name") && r.get_string("name", out.name)) {
        if (out.name.empty() || out.name.find(':') != std::string::npos)
            ctx.error(r.key_loc("name"), "character.name '" + out.name + "' must be non-empty and contain no ':'");
    }
    if (r.require("model") && r.get_string("model", out.model)) {
        out.model_loc = ctx.loc(*r.table().get("model"));
        if (out.model.empty()) ctx.error(out.model_loc, "character.model is empty (expected a model name, e.g. \"sergei\")");
    }
    out.skin_loc = out.model_loc;
    if (r.get_string("skin", out.skin)) {
        out.skin_loc = ctx.loc(*r.table().get("skin"));
        if (out.skin.empty()) ctx.error(r.key_loc("skin"), "character.skin is empty (expected a skin name, e.g. \"default\")");
    }
    r.get_enum("team", out.team, {{"default", std::string("default")}, {"red", std::string("red")},
                                  {"blue", std::string("blue")}});
    if (r.get_string("weapon", out.weapon)) out.weapon_loc = ctx.loc(*r.table().get("weapon"));
    r.get_vec3("position", out.position, between(-1e7, 1e7));
    r.get_float("yaw", out.yaw_deg, between(-36000, 36000));
    r.get_float("scale", out.scale, {0.0, 1000.0, false, true});
    r.get_bool("head_animates", out.head_animates);
    r.get_int("lod", out.lod, between(0, 2));
    r.get_enum("interpolation", out.interpolation,
               {{"linear", SceneCharInterp::Linear}, {"cubic", SceneCharInterp::Cubic}});
    if (const toml::node* n = r.take("track")) {
        const auto* a = n->as_array();
        if (!a || !a->is_array_of_tables()) {
            ctx.error(ctx.loc(*n), "character.track: expected [[character.track]] tables, got " + type_phrase(*n));
        } else if (a->size() > kMaxArrayTables) {
            ctx.error(ctx.loc(*n), "character.track: " + std::to_string(a->size()) +
                                       " [[character.track]] tables, more than the limit of " +
                                       std::to_string(kMaxArrayTables));
        } else {
            for (size_t i = 0; i < a->size(); ++i) {
                TableReader tr(*(*a)[i].as_table(), "character.track", "[[character.track]]", ctx);
                SceneTrack t;
                parse_track(tr, fps, t);
                out.tracks.push_back(t);
            }
        }
    }
    std::stable_sort(out.tracks.begin(), out.tracks.end(),
                     [](const SceneTrack& a, const SceneTrack& b) { return a.at_seconds < b.at_seconds; });
    if (out.tracks.empty()) {
        SceneTrack t;
        t.loc = out.loc;
        t.legs = SceneName{"LEGS_IDLE", out.loc};
        t.torso = SceneName{"TORSO_STAND", out.loc};
        out.tracks.push_back(t);
    }
    r.finish();
}

void parse_material(TableReader& r, const SceneDesc& scene, SceneMaterial& out) {
    ParseCtx& ctx = r.ctx();
    out.loc = r.loc();
    if (r.require("character") && r.get_string("character", out.character))
        check_character_name(out.character, ctx.loc(*r.table().get("character")), "material.character", scene, ctx);
    if (r.require("surface") && r.get_string("surface", out.surface) && out.surface.empty())
        ctx.error(r.key_loc("surface"), "material.surface is empty (expected a surface name or \"*\")");
    float v = 0.0f;
    if (r.get_float("roughness", v, between(0, 1))) out.roughness = v;
    if (r.get_float("specular", v, between(0, 1))) out.specular = v;
    vec3 e{0.0f};
    if (r.get_vec3("emission", e, between(0, 1e6))) out.emission = e;
    std::string group;
    if (r.get_string("group", group)) out.group = SceneName{group, ctx.loc(*r.table().get("group"))};
    if (!r.has("roughness") && !r.has("specular") && !r.has("emission") && !r.has("group"))
        ctx.error(out.loc, "[[material]] overrides nothing (give roughness, specular, emission or group)");
    r.finish();
}

}  // namespace md3r::scene_detail
