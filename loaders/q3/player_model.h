// loaders/q3/player_model.h — a whole Quake III player loaded from the VFS: lower/upper/head MD3s
// (LOD0), their skins resolved to surface materials, the animation table, and an optional weapon
// (models/weapons2/<w>/<w>.md3 with its _barrel.md3). Required tags and animation frame ranges
// are checked here (docs/md3-format.md §assembly, §files, §animcfg.skip).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "loaders/base/error.h"
#include "loaders/base/expected.h"
#include "loaders/md3/md3_reader.h"
#include "loaders/q3/animation_cfg.h"
#include "loaders/q3/shader_script.h"
#include "loaders/q3/skin.h"
#include "loaders/q3/surface_material.h"

namespace md3r {

class Vfs;

struct PlayerPart {
    std::string vpath;                       // virtual path of the MD3
    Md3Model model;
    std::string skin_path;                   // empty for weapons (they use their MD3 shader names)
    std::vector<SurfaceMaterial> materials;  // one per model.surfaces entry
    std::vector<std::string> skin_values;    // what the skin (or MD3) named for each surface
};

struct PlayerModel {
    std::string name;       // model folder name ("sergei")
    std::string skin;       // skin name ("default")
    std::string team;       // "default", "red", "blue"
    PlayerPart lower, upper, head;
    std::optional<PlayerPart> weapon, barrel;
    std::string weapon_name;
    AnimationSet anims;
    std::string animation_cfg_path;
};

struct PlayerLoadOptions {
    std::string model;            // "sergei" or "sergei/blue" (model/skin, like the game's model cvar)
    std::string skin;             // overrides the skin in `model`; default "default"
    std::string team = "default"; // "default", "red", "blue"
    std::string weapon;           // "" = none, else a folder under models/weapons2 ("bfg")
    int lod = 0;                  // 0 full detail; 1 / 2 load <part>_1.md3 / <part>_2.md3 where the
                                  // model ships them (else the full model, with an info), like r_lodbias
    Md3Options md3;
    AnimationCfgOptions anim;
};

// Loads and validates one MD3 from the VFS (error messages use the virtual path).
Expected<Md3Model> load_md3(const Vfs& vfs, const std::string& vpath, const Md3Options& options, Diagnostics& diags);

Expected<PlayerModel> load_player(const Vfs& vfs, const ShaderLibrary& shaders, const PlayerLoadOptions& options,
                                  Diagnostics& diags);

// Weapons offered by the VFS: folders under models/weapons2 holding <name>/<name>.md3, sorted.
std::vector<std::string> list_weapons(const Vfs& vfs);
// Skin names offered for a model: X for every lower_X.skin in its folder, sorted.
std::vector<std::string> list_skins(const Vfs& vfs, const std::string& model);

}  // namespace md3r
