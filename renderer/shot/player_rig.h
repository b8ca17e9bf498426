// renderer/shot/player_rig.h — turning a loaded PlayerModel and animation choices into a
// CharacterRig (anim module input): which MD3 drives which part, animation tables → timings.
#pragma once

#include <string>
#include <vector>

#include "loaders/base/expected.h"
#include "loaders/q3/player_model.h"
#include "renderer/anim/character_frame.h"

namespace md3r {

// Engine timing of one animation.cfg record.
AnimTiming anim_timing(const Animation& a);

// Parses an animation name for a channel: legs accept LEGS_* and BOTH_*, torso TORSO_* and BOTH_*.
// Errors say what would be right ("unknown animation 'LEGS_RUNN' (did you mean LEGS_RUN?)").
Expected<AnimId> parse_channel_anim(const std::string& name, bool legs);

struct AnimStart {
    AnimId anim;
    double start_seconds = 0.0;
    double speed = 1.0;
};

// A rig whose legs/torso channels play the given animations; parts point into `player`.
CharacterRig make_rig(const PlayerModel& player, const std::vector<AnimStart>& legs,
                      const std::vector<AnimStart>& torso, const CharacterPlacement& placement);

// Hidden surfaces (the engine draws nothing) are not turned into geometry.
SurfaceFilter visible_surfaces(const PlayerModel& player);
const PlayerPart* player_part(const PlayerModel& player, PartId id);

}  // namespace md3r
