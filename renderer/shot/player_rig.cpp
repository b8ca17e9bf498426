// renderer/shot/player_rig.cpp — PlayerModel + animation choices → CharacterRig.
#include "renderer/shot/player_rig.h"

#include "renderer/shot/shot_clock.h"

namespace md3r {

AnimTiming anim_timing(const Animation& a) {
    AnimTiming t;
    t.first_frame = a.first_frame;
    t.num_frames = a.num_frames;
    t.loop_frames = a.loop_frames;
    t.frame_lerp_ms = a.frame_duration_ms > 0.0 ? a.frame_duration_ms : static_cast<double>(a.frame_lerp_ms);
    t.initial_lerp_ms = t.frame_lerp_ms;
    t.reversed = a.reversed;
    return t;
}

Expected<AnimId> parse_channel_anim(const std::string& name, bool legs) {
    auto id = anim_from_name(name);
    if (!id) return fail(Error("unknown animation '" + name + "' (did you mean " + suggest_anim_name(name) + "?)"));
    AnimPart p = anim_part(*id);
    bool ok = p == AnimPart::Both || (legs ? p == AnimPart::Lower : p == AnimPart::Upper);
    if (!ok)
        return fail(Error("animation '" + name + "' cannot drive the " + (legs ? "legs" : "torso") +
                          (legs ? " (use LEGS_* or BOTH_*)" : " (use TORSO_* or BOTH_*)")));
    return *id;
}

CharacterRig make_rig(const PlayerModel& pm, const std::vector<AnimStart>& legs, const std::vector<AnimStart>& torso,
                      const CharacterPlacement& placement) {
    CharacterRig rig;
    rig.parts.lower = &pm.lower.model;
    rig.parts.upper = &pm.upper.model;
    rig.parts.head = &pm.head.model;
    rig.parts.weapon = pm.weapon ? &pm.weapon->model : nullptr;
    rig.parts.barrel = pm.barrel ? &pm.barrel->model : nullptr;
    rig.placement = placement;
    auto plays = [&](const std::vector<AnimStart>& list) {
        std::vector<AnimPlay> out;
        for (const auto& s : list) out.push_back({anim_timing(pm.anims[s.anim]), ShotClock::ms_of_seconds(s.start_seconds), s.speed});
        return out;
    };
    rig.legs = plays(legs);
    rig.torso = plays(torso);
    return rig;
}

const PlayerPart* player_part(const PlayerModel& pm, PartId id) {
    switch (id) {
        case PartId::Lower: return &pm.lower;
        case PartId::Upper: return &pm.upper;
        case PartId::Head: return &pm.head;
        case PartId::Weapon: return pm.weapon ? &*pm.weapon : nullptr;
        case PartId::Barrel: return pm.barrel ? &*pm.barrel : nullptr;
        default: return nullptr;
    }
}

SurfaceFilter visible_surfaces(const PlayerModel& pm) {
    return [&pm](PartId id, int s) {
        const PlayerPart* p = player_part(pm, id);
        if (!p || s >= static_cast<int>(p->materials.size())) return false;
        return p->materials[s].kind != SurfaceMaterial::Kind::Hidden;
    };
}

}  // namespace md3r
