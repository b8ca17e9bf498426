// renderer/anim/character_pose.cpp — tag chain composition (see character_pose.h).
#include "renderer/anim/character_pose.h"

#include "loaders/md3/tag_lerp.h"

namespace md3r {

std::string_view part_name(PartId p) {
    switch (p) {
        case PartId::Lower: return "lower";
        case PartId::Upper: return "upper";
        case PartId::Head: return "head";
        case PartId::Weapon: return "weapon";
        case PartId::Barrel: return "barrel";
        default: return "?";
    }
}

FrameBlend clamp_blend(const FrameBlend& b, const Md3Model& model) {
    auto bad = [&](int f) { return f < 0 || f >= model.num_frames; };
    if (bad(b.frame_a) || bad(b.frame_b)) return {0, 0, 0.0f};
    return b;
}

Orientation tag_at(const Md3Model& model, const FrameBlend& blend, std::string_view name) {
    FrameBlend b = clamp_blend(blend, model);
    const Md3Tag* a = model.find_tag(b.frame_a, name);
    const Md3Tag* c = model.find_tag(b.frame_b, name);
    if (!a || !c) return Orientation{};
    return normalized_tag_lerp(*a, *c, b.alpha);
}

CharacterPose evaluate_pose(const CharacterParts& parts, const FrameBlend& legs, const FrameBlend& torso,
                            bool head_animates) {
    CharacterPose pose;
    if (!parts.lower) return pose;
    PartPose& lower = pose[PartId::Lower];
    lower.blend = clamp_blend(legs, *parts.lower);
    lower.present = true;

    PartPose& upper = pose[PartId::Upper];
    if (parts.upper) {
        upper.blend = clamp_blend(torso, *parts.upper);
        upper.orient = lower.orient.compose_child(tag_at(*parts.lower, lower.blend, "tag_torso"));
        upper.present = true;
    }
    if (parts.head && upper.present) {
        PartPose& head = pose[PartId::Head];
        head.blend = head_animates ? clamp_blend(torso, *parts.head) : FrameBlend{0, 0, 0.0f};
        head.orient = upper.orient.compose_child(tag_at(*parts.upper, upper.blend, "tag_head"));
        head.present = true;
    }
    if (parts.weapon && upper.present) {
        PartPose& weapon = pose[PartId::Weapon];
        weapon.blend = {0, 0, 0.0f};
        weapon.orient = upper.orient.compose_child(tag_at(*parts.upper, upper.blend, "tag_weapon"));
        weapon.present = true;
        if (parts.barrel) {
            PartPose& barrel = pose[PartId::Barrel];
            barrel.blend = {0, 0, 0.0f};
            barrel.orient = weapon.orient.compose_child(tag_at(*parts.weapon, weapon.blend, "tag_barrel"));
            barrel.present = true;
        }
    }
    return pose;
}

mat4 placement_matrix(const CharacterPlacement& p) {
    mat4 m = glm::translate(mat4(1.0f), p.position);
    m = m * quake_to_world_matrix();
    m = glm::scale(m, vec3(p.scale));
    m = glm::rotate(m, glm::radians(p.yaw_degrees), vec3(0, 0, 1));  // Quake +Z = up
    m = glm::translate(m, vec3(0, 0, 24.0f));                        // entity origin above the floor
    return m;
}

}  // namespace md3r
