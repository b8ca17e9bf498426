// renderer/cli/character_scene.h — the scene description `preview` and `export` build for one
// posed character (no scene file): the player named on the command line playing its legs and torso
// animations from `time` seconds before frame 0, so frame 0 shows the pose at `time`. It goes
// through the same shot path as `render` (renderer/shot).
#pragma once

#include <string>

#include "loaders/base/expected.h"
#include "loaders/scene/scene_desc.h"
#include "renderer/cli/asset_options.h"

namespace md3r::cli {

struct CharacterArgs {
    std::string player, skin, team = "default", weapon;
    int lod = 0;
    std::string legs = "LEGS_IDLE", torso = "TORSO_STAND";
    double time = 0.0;  // seconds since the animations started
    AssetOptions assets;
};

// One character named "player" at the origin, frames 0-0, an instantaneous shutter, the default
// ground and lights, every AOV. Fails on a bad asset search path.
Expected<SceneDesc> character_scene(const CharacterArgs& a);

}  // namespace md3r::cli
