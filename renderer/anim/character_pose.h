// renderer/anim/character_pose.h — a character's parts placed on each other's tags at one instant.
//
// Chain (docs/md3-format.md §assembly): lower at the character origin; upper on lower's tag_torso
// (lerped with the legs frames); head on upper's tag_head (lerped with the torso frames); weapon on
// upper's tag_weapon; barrel on the weapon's tag_barrel. Tags are lerped, row-normalised and
// re-orthonormalised, so scaled tags never scale a part. All orientations are in the character's
// local Quake space (X forward, Y left, Z up, Quake units, origin = entity origin 24 units above
// the floor). CharacterPlacement maps that space to world space.
#pragma once

#include <optional>
#include <string_view>

#include "loaders/base/math.h"
#include "loaders/md3/md3_model.h"
#include "renderer/anim/anim_clock.h"

namespace md3r {

struct PartPose {
    FrameBlend blend;        // frames of this part's own vertex animation
    Orientation orient;      // part-local → character-local (Quake space)
    bool present = false;
};

struct CharacterParts {
    const Md3Model* lower = nullptr;
    const Md3Model* upper = nullptr;
    const Md3Model* head = nullptr;
    const Md3Model* weapon = nullptr;   // optional
    const Md3Model* barrel = nullptr;   // optional, on the weapon's tag_barrel
};

enum class PartId { Lower = 0, Upper = 1, Head = 2, Weapon = 3, Barrel = 4, Count = 5 };
std::string_view part_name(PartId p);

struct CharacterPose {
    PartPose part[static_cast<int>(PartId::Count)];
    const PartPose& operator[](PartId p) const { return part[static_cast<int>(p)]; }
    PartPose& operator[](PartId p) { return part[static_cast<int>(p)]; }
};

// Clamp a blend to a model's frames like the engine: any frame out of range → both frames 0.
FrameBlend clamp_blend(const FrameBlend& b, const Md3Model& model);

// The tag `name` of `model` at blend `b`, normalised; identity when the tag is missing (engine).
Orientation tag_at(const Md3Model& model, const FrameBlend& b, std::string_view name);

CharacterPose evaluate_pose(const CharacterParts& parts, const FrameBlend& legs, const FrameBlend& torso,
                            bool head_animates = false);

// Where a character stands in the world.
struct CharacterPlacement {
    vec3 position{0.0f};     // world metres: the point between the feet (floor level)
    float yaw_degrees = 0.0f;  // about world +Y (Quake +Z); 0 faces world +Z
    float scale = 1.0f;
};
// Character-local Quake space → world (column-vector 4x4): floor offset of 24 units, yaw, scale,
// quake_to_world, translation.
mat4 placement_matrix(const CharacterPlacement& p);

}  // namespace md3r
