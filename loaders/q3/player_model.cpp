// loaders/q3/player_model.cpp — loading a complete player (parts, skins, materials, animations, weapon).
#include "loaders/q3/player_model.h"

#include <algorithm>
#include <cctype>

#include "loaders/q3/file_limits.h"
#include "loaders/q3/player_files.h"
#include "loaders/vfs/vfs.h"

namespace md3r {

namespace {

std::string lower_copy(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// A weapon surface whose shader and image are both missing from the installed data (the BFG's with
// only the 081 packages) is drawn by the engine with its default shader, not left out: default grey,
// with a warning saying what is missing (a skin's surfaces keep the hidden rule: skins hide on purpose).
void default_look_for_missing_texture(SurfaceMaterial& m, const std::string& surface, const std::string& value,
                                      const std::string& vpath, Diagnostics& diags) {
    if (m.kind != SurfaceMaterial::Kind::Hidden) return;
    const bool missing = m.note.rfind("hidden: no script", 0) == 0 || m.note.find("' missing") != std::string::npos;
    if (!missing) return;  // a script without any stage hides on purpose
    m.kind = SurfaceMaterial::Kind::DefaultGrey;
    m.note = "default grey (engine default shader): " + m.note;
    diags.warn(SourceLoc{vpath}, "surface '" + surface + "': texture '" + value +
                                     "' is not installed: drawn with the engine's default shader (package openarena-data has "
                                     "every weapon's textures)");
}

// Resolve every surface of a part through its skin (players) or MD3 shader names (weapons).
void resolve_materials(PlayerPart& part, const Skin* skin, const Vfs& vfs, const ShaderLibrary& shaders,
                       Diagnostics& diags) {
    part.materials.clear();
    part.skin_values.clear();
    for (const Md3Surface& s : part.model.surfaces) {
        std::string value;
        bool have = false;
        SourceLoc where{part.vpath};
        if (skin) {
            if (const SkinEntry* e = skin->find(s.name)) {
                value = e->shader;
                have = true;
                where = SourceLoc::at_line(part.skin_path, e->line);
            } else {
                diags.warn(SourceLoc{part.skin_path, -1, 0, 0},
                           "surface '" + s.name + "' has no skin entry (engine draws default grey)");
            }
        } else if (!s.shaders.empty()) {
            value = s.shaders.front();
            have = true;
        }
        SurfaceMaterial m;
        if (have && !value.empty()) {
            m = resolve_surface_material(value, shaders, vfs, diags, where);
            if (!skin) default_look_for_missing_texture(m, s.name, value, part.vpath, diags);
        } else {
            m.kind = SurfaceMaterial::Kind::DefaultGrey;
            m.note = have ? "empty skin value: default grey" : "no skin entry: default grey";
        }
        part.materials.push_back(std::move(m));
        part.skin_values.push_back(value);
    }
}

Expected<PlayerPart> load_part(const Vfs& vfs, const ShaderLibrary& shaders, const std::string& vpath,
                               const std::string& skin_path, const Md3Options& opts, Diagnostics& diags) {
    PlayerPart part;
    part.vpath = vpath;
    MD3R_TRY(part.model, load_md3(vfs, vpath, opts, diags));
    if (skin_path.empty()) {
        resolve_materials(part, nullptr, vfs, shaders, diags);
        return part;
    }
    part.skin_path = skin_path;
    MD3R_TRY(std::string text, vfs.read_text(skin_path, kMaxSkinFileBytes));
    MD3R_TRY(Skin skin, parse_skin(text, skin_path, diags));
    resolve_materials(part, &skin, vfs, shaders, diags);
    return part;
}

// Level of detail: "models/players/x/lower.md3" -> "models/players/x/lower_1.md3" when it exists;
// a model without that level keeps the full one (an info, like the engine's r_lodbias fallback).
void use_lod(const Vfs& vfs, std::string& vpath, int lod, Diagnostics& diags) {
    if (lod <= 0 || vpath.size() < 4) return;
    const std::string lod_path = vpath.substr(0, vpath.size() - 4) + "_" + std::to_string(lod) + ".md3";
    if (vfs.exists(lod_path)) {
        vpath = lod_path;
        return;
    }
    diags.info(SourceLoc{vpath}, "no level of detail " + std::to_string(lod) + " (" + lod_path + "); using the full model");
}

}  // namespace

Expected<Md3Model> load_md3(const Vfs& vfs, const std::string& vpath, const Md3Options& options, Diagnostics& diags) {
    MD3R_TRY(std::vector<std::byte> bytes, vfs.read(vpath, options.max_file_bytes));
    return read_md3(bytes, vpath, options, diags);
}

Expected<PlayerModel> load_player(const Vfs& vfs, const ShaderLibrary& shaders, const PlayerLoadOptions& o,
                                  Diagnostics& diags) {
    PlayerModel pm;
    std::string model = o.model;
    std::string skin = "default";
    if (auto slash = model.find('/'); slash != std::string::npos) {
        skin = model.substr(slash + 1);
        model = model.substr(0, slash);
    }
    if (!o.skin.empty()) skin = o.skin;
    if (model.empty()) return fail(Error("player: empty model name"));
    pm.name = model;
    pm.skin = skin;
    pm.team = o.team.empty() ? "default" : lower_copy(o.team);
    if (pm.team != "default" && pm.team != "red" && pm.team != "blue")
        return fail(Error("player '" + model + "': unknown team '" + o.team + "' (expected default, red or blue)"));

    auto files = find_player_files(vfs, model);
    if (!files) return fail(files.error());  // already names the player

    if (o.lod < 0 || o.lod > 2) return fail(Error("player '" + model + "': lod " + std::to_string(o.lod) + " (expected 0, 1 or 2)"));
    for (std::string* part : {&files->lower, &files->upper, &files->head}) use_lod(vfs, *part, o.lod, diags);
    const char* parts[3] = {"lower", "upper", "head"};
    PlayerPart* dst[3] = {&pm.lower, &pm.upper, &pm.head};
    const std::string* paths[3] = {&files->lower, &files->upper, &files->head};
    // A model without the requested implicit "default" skin (sorceress ships only red/blue) uses
    // the first skin it has, with a warning, instead of failing like the engine.
    if (o.skin.empty() && skin == "default" && !find_skin_file(vfs, model, "lower", skin, pm.team)) {
        auto skins = list_skins(vfs, model);
        if (!skins.empty()) {
            diags.warn(SourceLoc{files->lower, -1, 0, 0},
                       "model has no default skin; using '" + skins.front() + "'");
            skin = skins.front();
            pm.skin = skin;
        }
    }
    for (int i = 0; i < 3; ++i) {
        auto skin_file = find_skin_file(vfs, model, parts[i], skin, pm.team);
        if (!skin_file) return fail(skin_file.error().context("player '" + model + "' skin '" + skin + "'"));
        auto part = load_part(vfs, shaders, *paths[i], *skin_file, o.md3, diags);
        if (!part) return fail(part.error().context("player '" + model + "'"));
        *dst[i] = std::move(*part);
    }

    if (!pm.lower.model.has_tag("tag_torso"))
        return fail(SourceLoc{pm.lower.vpath, -1, 0, 0}, "lower has no tag_torso");
    if (!pm.upper.model.has_tag("tag_head"))
        diags.warn(SourceLoc{pm.upper.vpath, -1, 0, 0}, "upper has no tag_head (the head lands at the torso origin)");
    if (!pm.upper.model.has_tag("tag_weapon"))
        diags.warn(SourceLoc{pm.upper.vpath, -1, 0, 0}, "upper has no tag_weapon (the weapon lands at the torso origin)");
    if (pm.head.model.num_frames > 1)
        diags.info(SourceLoc{pm.head.vpath, -1, 0, 0},
                   "head has " + std::to_string(pm.head.model.num_frames) + " frames; drawn at frame 0 like the engine");

    pm.animation_cfg_path = files->animation_cfg;
    MD3R_TRY(std::string cfg, vfs.read_text(files->animation_cfg, kMaxAnimationCfgFileBytes));
    MD3R_TRY(pm.anims, parse_animation_cfg(cfg, files->animation_cfg, diags, o.anim));
    if (auto r = check_frame_ranges(pm.anims, pm.lower.model.num_frames, pm.upper.model.num_frames,
                                    files->animation_cfg);
        !r)
        return fail(r.error());

    if (!o.weapon.empty()) {
        std::string w = lower_copy(o.weapon);
        std::string base = "models/weapons2/" + w + "/" + w;
        if (!vfs.exists(base + ".md3")) {
            std::string known;
            for (const auto& n : list_weapons(vfs)) known += (known.empty() ? "" : ", ") + n;
            return fail(Error("weapon '" + o.weapon + "': " + base + ".md3 not found (available: " +
                              (known.empty() ? "none" : known) + ")"));
        }
        auto weapon = load_part(vfs, shaders, base + ".md3", "", o.md3, diags);
        if (!weapon) return fail(weapon.error());
        pm.weapon = std::move(*weapon);
        pm.weapon_name = w;
        if (vfs.exists(base + "_barrel.md3")) {
            auto barrel = load_part(vfs, shaders, base + "_barrel.md3", "", o.md3, diags);
            if (!barrel) return fail(barrel.error());
            pm.barrel = std::move(*barrel);
        }
    }
    return pm;
}

std::vector<std::string> list_weapons(const Vfs& vfs) {
    std::vector<std::string> out;
    for (const std::string& dir : vfs.list_dirs("models/weapons2")) {
        std::string name = dir.substr(dir.find_last_of('/') + 1);
        std::string lname = lower_copy(name);
        if (vfs.exists("models/weapons2/" + lname + "/" + lname + ".md3")) out.push_back(lname);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<std::string> list_skins(const Vfs& vfs, const std::string& model) {
    std::vector<std::string> out;
    for (const std::string& f : vfs.list("models/players/" + model, ".skin")) {
        std::string name = lower_copy(f.substr(f.find_last_of('/') + 1));
        if (name.rfind("lower_", 0) != 0) continue;
        out.push_back(name.substr(6, name.size() - 6 - 5));
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace md3r
